// The caps are built on the module's helper thread beside the split
// (CutOptions::parallel). The helper runs one task at a time; a task that
// finds it busy, or a serial cut, runs on the caller's thread at join().
// Parallel and serial cuts must give the same pieces, bit for bit.

#include <atomic>
#include <future>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "../../modules/cut/src/background.h"
#include "cut_invariants.h"
#include "freecut/cut/cut.h"
#include "primitives.h"
#include "random_strokes.h"

namespace freecut {
namespace {

TEST(BackgroundTask, ParallelTaskRunsOnceOnTheHelperThread) {
    std::atomic<int> runs{0};
    std::thread::id ranOn;
    detail::BackgroundTask task;
    task.start(true, [&] {
        ranOn = std::this_thread::get_id();
        ++runs;
    });
    task.join();
    EXPECT_EQ(runs.load(), 1);
    EXPECT_NE(ranOn, std::this_thread::get_id());
    task.join();  // nothing started: returns at once
    EXPECT_EQ(runs.load(), 1);
}

TEST(BackgroundTask, SerialTaskRunsOnTheCallersThreadAtJoin) {
    int runs = 0;
    std::thread::id ranOn;
    detail::BackgroundTask task;
    task.start(false, [&] {
        ranOn = std::this_thread::get_id();
        ++runs;
    });
    EXPECT_EQ(runs, 0) << "a serial task waits for join()";
    task.join();
    EXPECT_EQ(runs, 1);
    EXPECT_EQ(ranOn, std::this_thread::get_id());
}

TEST(BackgroundTask, TaskThatFindsTheHelperBusyRunsOnTheCallersThread) {
    std::promise<void> release;
    std::shared_future<void> released = release.get_future().share();
    std::atomic<bool> firstStarted{false};
    detail::BackgroundTask first;
    first.start(true, [&] {
        firstStarted = true;
        released.wait();
    });
    while (!firstStarted) std::this_thread::yield();
    std::thread::id secondRanOn;
    detail::BackgroundTask second;
    second.start(true, [&] { secondRanOn = std::this_thread::get_id(); });
    second.join();
    EXPECT_EQ(secondRanOn, std::this_thread::get_id());
    release.set_value();
    first.join();
}

TEST(BackgroundTask, JoinRethrowsWhatTheTaskThrew) {
    for (const bool parallel : {true, false}) {
        detail::BackgroundTask task;
        task.start(parallel, [] { throw std::runtime_error("task failed"); });
        EXPECT_THROW(task.join(), std::runtime_error) << "parallel " << parallel;
    }
    // The helper is free again after a task that threw.
    std::thread::id ranOn;
    detail::BackgroundTask task;
    task.start(true, [&] { ranOn = std::this_thread::get_id(); });
    task.join();
    EXPECT_NE(ranOn, std::this_thread::get_id());
}

TEST(BackgroundTask, DestructorWaitsForTheTask) {
    std::atomic<int> runs{0};
    {
        detail::BackgroundTask task;
        task.start(true, [&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            ++runs;
        });
    }
    EXPECT_EQ(runs.load(), 1);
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
    expectParallelAndSerialCutsAgree(test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 3), "box");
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
