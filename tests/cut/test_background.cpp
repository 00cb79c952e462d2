// A cut shares its work with the module's helper thread (CutOptions::parallel:
// candidates by subtree, the caps beside the split, the seam checks by piece).
// The helper takes queued tasks while it is free; the caller runs the rest
// at wait(); a task waiting for another thread runs the tasks queued
// meanwhile (runQueuedTask). Parallel and serial cuts must give the same pieces, bit for bit.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <future>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "../../modules/cut/src/background.h"
#include "cut_invariants.h"
#include "freecut/cut/cut.h"
#include "primitives.h"
#include "random_strokes.h"

namespace freecut {
namespace {

TEST(TaskGroup, ParallelTasksEachRunOnceAndTheHelperTakesSome) {
    std::atomic<int> runs{0}, onHelper{0};
    const std::thread::id caller = std::this_thread::get_id();
    detail::TaskGroup group(true);
    for (int i = 0; i < 64; ++i) {
        group.run([&] {
            std::this_thread::sleep_for(std::chrono::microseconds(200));
            if (std::this_thread::get_id() != caller) ++onHelper;
            ++runs;
        });
    }
    group.wait();
    EXPECT_EQ(runs.load(), 64);
    EXPECT_GT(onHelper.load(), 0) << "the helper takes tasks while the caller waits";
    EXPECT_LT(onHelper.load(), 64) << "the caller runs the tasks the helper has not taken";
    group.wait();  // nothing queued: returns at once
    EXPECT_EQ(runs.load(), 64);
}

TEST(TaskGroup, SerialTasksRunOnTheCallersThreadInOrderAtWait) {
    std::vector<int> order;
    std::thread::id ranOn;
    detail::TaskGroup group(false);
    for (int i = 0; i < 3; ++i) {
        group.run([&, i] {
            ranOn = std::this_thread::get_id();
            order.push_back(i);
        });
    }
    EXPECT_TRUE(order.empty()) << "a serial group runs its tasks at wait()";
    group.wait();
    EXPECT_EQ(order, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(ranOn, std::this_thread::get_id());
}

TEST(TaskGroup, SerialTaskQueuingAnotherInItsGroupHasItRunBeforeWaitReturns) {
    std::vector<int> order;
    detail::TaskGroup group(false);
    group.run([&] {
        order.push_back(0);
        // Enough to make the group's task list grow while this task runs.
        for (int i = 1; i <= 16; ++i) group.run([&, i] { order.push_back(i); });
    });
    group.wait();
    std::vector<int> expected(17);
    for (int i = 0; i <= 16; ++i) expected[i] = i;
    EXPECT_EQ(order, expected);
}

TEST(TaskGroup, SerialPartRangesAreOnePartOfEveryItem) {
    for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{1000}}) {
        const detail::PartRanges serial(count, 16, false);
        ASSERT_EQ(serial.size(), 1u);
        EXPECT_EQ(serial.begin(0), 0u);
        EXPECT_EQ(serial.end(0), count);
        const detail::PartRanges parallel(count, 16, true);
        ASSERT_GE(parallel.size(), 1u);
        EXPECT_EQ(parallel.end(parallel.size() - 1), count) << "the parts end at the last item";
        for (std::size_t p = 1; p < parallel.size(); ++p) EXPECT_EQ(parallel.begin(p), parallel.end(p - 1));
    }
}

TEST(TaskGroup, GroupWhoseTasksTheBusyHelperCannotTakeRunsThemItself) {
    std::promise<void> release;
    std::shared_future<void> released = release.get_future().share();
    std::atomic<bool> firstStarted{false};
    detail::TaskGroup first(true);
    first.run([&] {
        firstStarted = true;
        released.wait();
    });
    while (!firstStarted) std::this_thread::yield();
    std::thread::id secondRanOn;
    detail::TaskGroup second(true);
    second.run([&] { secondRanOn = std::this_thread::get_id(); });
    second.wait();  // must not wait for the helper, which is held by `first`
    EXPECT_EQ(secondRanOn, std::this_thread::get_id());
    release.set_value();
    first.wait();
}

TEST(TaskGroup, ATaskWaitingForTheCallerRunsTheTasksTheCallerQueuesMeanwhile) {
    EXPECT_FALSE(detail::runQueuedTask()) << "nothing is queued";
    // The helper holds `waiter`, which waits for this thread as the caps wait
    // for the split's boundary, running what is queued in the meantime.
    std::atomic<bool> waiting{false}, released{false}, ranOnHelper{false};
    std::atomic<std::thread::id> helper{};
    detail::TaskGroup waiter(true);
    waiter.run([&] {
        helper = std::this_thread::get_id();
        waiting = true;
        while (!released) {
            if (!detail::runQueuedTask()) std::this_thread::yield();
        }
    });
    while (!waiting) std::this_thread::yield();
    detail::TaskGroup queued(true);
    queued.run([&] { ranOnHelper = std::this_thread::get_id() == helper.load(); });
    // Left to the waiting task (queued.wait() would run it here if not taken yet).
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!ranOnHelper && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
    queued.wait();
    released = true;
    waiter.wait();
    EXPECT_TRUE(ranOnHelper) << "the waiting task runs the task queued meanwhile";
    EXPECT_FALSE(detail::runQueuedTask()) << "nothing is left queued";
}

TEST(TaskGroup, WaitRethrowsWhatATaskThrewAndTheGroupIsUsableAgain) {
    for (const bool parallel : {true, false}) {
        detail::TaskGroup group(parallel);
        std::atomic<int> runs{0};
        group.run([] { throw std::runtime_error("task failed"); });
        group.run([&] { ++runs; });
        EXPECT_THROW(group.wait(), std::runtime_error) << "parallel " << parallel;
        EXPECT_EQ(runs.load(), 1) << "the other tasks still run";
        group.run([&] { ++runs; });
        group.wait();
        EXPECT_EQ(runs.load(), 2);
    }
}

TEST(TaskGroup, PaddedOutputsSideBySideShareNoCacheLine) {
    // The parts' outputs in a vector: each starts kFalseSharingBytes after the one before, whatever its size.
    std::vector<detail::CacheLinePadded<std::vector<int>>> parts(3);
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
        const auto gap = reinterpret_cast<const char*>(&parts[i + 1].value) - reinterpret_cast<const char*>(&parts[i].value);
        EXPECT_GE(gap, static_cast<std::ptrdiff_t>(detail::kFalseSharingBytes));
    }
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(&parts[0].value) % detail::kFalseSharingBytes, 0u);
}

// The parts a group shares in order: every item once, in order; each part a
// third of the rest but never below the minimum (the last may be the rest);
// so long parts first and short ones last.
TEST(TaskGroup, GuidedPartsCoverEveryItemInOrderAndShrink) {
    EXPECT_EQ(detail::guidedPartEnds(0, 16), std::vector<std::size_t>{0});
    EXPECT_EQ(detail::guidedPartEnds(5, 16), std::vector<std::size_t>{5});
    EXPECT_EQ(detail::guidedPartEnds(5, 0), (std::vector<std::size_t>{1, 2, 3, 4, 5}));
    for (const std::size_t count : {17u, 100u, 303u, 481u, 2286u, 100000u}) {
        for (const std::size_t minPart : {1u, 8u, 16u}) {
            const std::vector<std::size_t> ends = detail::guidedPartEnds(count, minPart);
            ASSERT_FALSE(ends.empty());
            EXPECT_EQ(ends.back(), count) << count << " items";
            std::size_t begin = 0, previous = count;
            for (std::size_t i = 0; i < ends.size(); ++i) {
                ASSERT_GT(ends[i], begin) << count << " items, part " << i;
                const std::size_t size = ends[i] - begin;
                EXPECT_EQ(size, std::min(count - begin, std::max({std::size_t{1}, minPart, (count - begin) / 3})))
                    << count << " items, part " << i;
                EXPECT_LE(size, previous) << count << " items: the parts shrink, part " << i;
                previous = size;
                begin = ends[i];
            }
            if (count >= 100 && minPart <= 16) {
                EXPECT_GT(ends.size(), 4u) << count << " items: more parts than threads";
            }
        }
    }
}

TEST(TaskGroup, DestructorWaitsForTheTasks) {
    std::atomic<int> runs{0};
    {
        detail::TaskGroup group(true);
        group.run([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            ++runs;
        });
    }
    EXPECT_EQ(runs.load(), 1);
}

// A caller whose helper task outlasts the spin (kSpinBeforeSleep) sleeps
// until the helper says it is done, and returns only then.
TEST(TaskGroup, WaitOutlastingTheSpinReturnsOnlyOnceTheHelpersTaskEnds) {
    std::atomic<bool> started{false}, finished{false};
    std::thread::id ranOn;
    detail::TaskGroup group(true);
    group.run([&] {
        ranOn = std::this_thread::get_id();
        started = true;
        std::this_thread::sleep_for(10 * detail::kSpinBeforeSleep);
        finished = true;
    });
    // The caller does not wait before the helper has the task, so that wait() has nothing to run itself.
    ASSERT_TRUE(detail::spinUntil([&] { return started.load(); }, std::chrono::seconds(10))) << "the helper never took the task";
    group.wait();
    EXPECT_TRUE(finished.load());
    EXPECT_NE(ranOn, std::this_thread::get_id());
}

// spinUntil looks until the condition holds, exactly as often as it takes,
// and gives up (false) no sooner than its limit when it never does, past
// both its pausing and its yielding stretch.
TEST(SpinUntil, LooksUntilDoneAndGivesUpNoSoonerThanItsLimit) {
    int looks = 0;
    EXPECT_TRUE(detail::spinUntil([&] { return ++looks == 1000; }, std::chrono::seconds(10)));
    EXPECT_EQ(looks, 1000);
    const auto limit = 5 * detail::kPauseSpin;
    const auto start = std::chrono::steady_clock::now();
    looks = 0;
    EXPECT_FALSE(detail::spinUntil([&] { return ++looks < 0; }, limit));
    EXPECT_GE(std::chrono::steady_clock::now() - start, limit);
    EXPECT_GT(looks, 1);
}

void expectParallelAndSerialCutsAgree(const Mesh& mesh, const std::string& name) {
    const test::CutInput input = test::cutInput(mesh);
    std::mt19937_64 rng(std::hash<std::string>{}(name));
    CutOptions serial;
    serial.parallel = false;
    int cuts = 0;
    for (int i = 0; i < test::kStrokeShapes * test::kStrokeViews; ++i) {
        const Stroke stroke = test::randomStroke(input.prepared.bbox, rng, test::cycledSpec(i));
        const CutResult a = cutMesh(mesh, input.prepared, stroke, CutOptions{});
        const CutResult b = cutMesh(mesh, input.prepared, stroke, serial);
        ASSERT_EQ(a.status, b.status) << name << " stroke " << i;
        ASSERT_EQ(a.pieces.size(), b.pieces.size()) << name << " stroke " << i;
        for (std::size_t p = 0; p < a.pieces.size(); ++p) {
            EXPECT_EQ(a.pieces[p].mesh.positions, b.pieces[p].mesh.positions) << name << " stroke " << i << " piece " << p;
            EXPECT_EQ(a.pieces[p].mesh.indices, b.pieces[p].mesh.indices) << name << " stroke " << i << " piece " << p;
            EXPECT_EQ(a.pieces[p].volume, b.pieces[p].volume) << name << " stroke " << i << " piece " << p;
        }
        EXPECT_EQ(a.stats.degenerateFaces, b.stats.degenerateFaces) << name << " stroke " << i;
        EXPECT_EQ(a.stats.capVertices, b.stats.capVertices) << name << " stroke " << i;
        if (a.status == CutStatus::Cut) ++cuts;
    }
    EXPECT_GE(cuts, test::kStrokeShapes * test::kStrokeViews / 2) << name << ": strokes through the middle must mostly cut";
}

TEST(ParallelCut, ParallelAndSerialCutsGiveTheSamePiecesOnAnIcosphere) {
    expectParallelAndSerialCutsAgree(test::makeIcosphere(1.0, 4), "icosphere");
}

TEST(ParallelCut, ParallelAndSerialCutsGiveTheSamePiecesOnATorus) {
    expectParallelAndSerialCutsAgree(test::makeTorus(1.0, 0.3, 64, 24), "torus");
}

TEST(ParallelCut, ParallelAndSerialCutsGiveTheSamePiecesOnABox) {
    expectParallelAndSerialCutsAgree(test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 10), "box");  // 1,200 triangles: cut in parallel
}

// Two threads cutting at once share one helper: whichever finds it busy
// builds its caps itself, and both get valid pieces.
TEST(ParallelCut, TwoThreadsCuttingAtOnceBothGetValidPieces) {
    const Mesh sphere = test::makeIcosphere(1.0, 5);
    const test::CutInput input = test::cutInput(sphere);
    auto cutMany = [&](std::uint64_t seed) {
        std::mt19937_64 rng(seed);
        std::string failure;
        for (int i = 0; i < 12 && failure.empty(); ++i) {
            const Stroke stroke = test::randomStroke(input.prepared.bbox, rng, test::cycledSpec(i));
            const CutResult result = cutMesh(sphere, input.prepared, stroke);
            if (result.status != CutStatus::Cut) continue;
            const StrokeSurfaceResult surface = buildRuledSurface(stroke, CutOptions{}.fit);
            failure = test::solidCutFailure(input, surface.surface, result);
        }
        return failure;
    };
    std::future<std::string> other = std::async(std::launch::async, cutMany, 7);
    const std::string mine = cutMany(11);
    EXPECT_EQ(mine, "");
    EXPECT_EQ(other.get(), "");
}

}  // namespace
}  // namespace freecut
