#pragma once
// Tasks the calling thread and the module's helper thread run together: a
// single helper for the whole process, started by the first group that
// needs it and joined at exit. A thread costs ~65 us to create on the 2-core
// bench machine and a waiting one ~8 us to wake, against a ~1 ms cut, so the
// helper is kept, and it looks for work for 200 us after its last task
// before it sleeps (a cut's bursts of tasks come tens of microseconds
// apart). The helper takes queued tasks while it is free; wait()
// runs on the caller's thread every task the helper has not taken, so a
// group never waits for a busy helper (another thread's cut) and never
// deadlocks, and a serial group runs everything at wait().

#include <atomic>
#include <chrono>
#include <cstddef>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace freecut::detail {

/// How long a thread waiting for another's work keeps looking before it
/// sleeps (the helper for tasks, a group's caller for the helper's last
/// task, the caps for the split's boundary): a cut hands over work in
/// bursts (candidates, crossings, caps, pieces, seam checks) tens of
/// microseconds apart, and waking a sleeping thread costs 8-100 us on the
/// 2-core bench machine, as long as a burst's tasks.
inline constexpr std::chrono::microseconds kSpinBeforeSleep{200};

/// A spinning thread's pause: tells the core it is waiting (cheaper for
/// the sibling hyper-thread, no memory-order mis-speculation when the
/// awaited value changes).
inline void relaxCpu() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#elif defined(__aarch64__)
    asm volatile("yield");
#endif
}

/// How long a spinning thread only pauses between looks before it yields
/// instead: a yield is a system call (~1.5 us on the bench machine, so a
/// thread yielding between looks saw the other's work up to that late),
/// while most handoffs come within a few microseconds; past this, the
/// spinner yields so that another thread on its core can run.
inline constexpr std::chrono::microseconds kPauseSpin{20};

/// Spins until `done()` is true or `limit` has passed, pausing for
/// kPauseSpin and yielding after it; returns done()'s last value.
template <typename Done>
bool spinUntil(const Done& done, std::chrono::microseconds limit) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point start = Clock::now();
    while (!done()) {
        const Clock::duration spun = Clock::now() - start;
        if (spun > limit) return false;
        if (spun < kPauseSpin) {
            relaxCpu();
        } else {
            std::this_thread::yield();
        }
    }
    return true;
}

class TaskGroup {
public:
    /// parallel = false: the tasks run on the caller's thread, in order, at wait().
    explicit TaskGroup(bool parallel);
    TaskGroup(const TaskGroup&) = delete;
    TaskGroup& operator=(const TaskGroup&) = delete;
    /// Waits for the tasks (what they threw is dropped: call wait() to see it).
    ~TaskGroup();

    /// Queues `task`; the helper may start it at once.
    void run(std::function<void()> task);
    /// Returns once every queued task has run, running those the helper has
    /// not taken; rethrows the first exception a task threw. The group can
    /// be used again after it.
    void wait();

private:
    friend class HelperThread;
    void runOwnTasks();  // a serial group's wait()
    bool parallel_;
    // Guarded by the helper's mutex; a serial group's are the caller's alone.
    std::vector<std::function<void()>> tasks_;
    std::size_t next_ = 0;      // tasks_[next_..] are not taken yet
    // Taken by the helper and not finished: changed under the mutex, read
    // without it while the caller waits for the helper's last task.
    std::atomic<std::size_t> running_{0};
    bool queued_ = false;       // in the helper's list of groups with tasks to take
    std::exception_ptr error_;
};

/// Where the parts of `count` items end (exclusive, increasing, the last
/// is `count`; one empty part for no items) when a group shares them in order: each
/// part a third of the items left, and at least `minPart`, so that the
/// first parts are long (few tasks to queue) and the last short, and both
/// threads run out of work together (with eight equal parts, bunny-8k's
/// tracing ended on one thread's last part while the other waited ~12 us).
[[nodiscard]] std::vector<std::size_t> guidedPartEnds(std::size_t count, std::size_t minPart);

/// The parts of `count` items a group runs in order: guidedPartEnds when
/// parallel, else one part of them all (a serial group gains nothing from more).
class PartRanges {
public:
    PartRanges(std::size_t count, std::size_t minPart, bool parallel)
        : count_(count), ends_(parallel ? guidedPartEnds(count, minPart) : std::vector<std::size_t>{}) {}
    [[nodiscard]] std::size_t size() const { return ends_.empty() ? 1 : ends_.size(); }
    [[nodiscard]] std::size_t begin(std::size_t part) const { return part == 0 ? 0 : ends_[part - 1]; }
    [[nodiscard]] std::size_t end(std::size_t part) const { return ends_.empty() ? count_ : ends_[part]; }

private:
    std::size_t count_;
    std::vector<std::size_t> ends_;  // empty for one part (serial: no allocation for a small cut)
};

/// Bytes between what two threads write for their data to stay on separate
/// cache lines: two lines, as x86's adjacent-line prefetcher fetches them in
/// pairs.
inline constexpr std::size_t kFalseSharingBytes = 128;

/// A value on cache lines of its own: for outputs of parallel tasks kept side
/// by side (one per part, in a vector). A task's push_backs write its
/// vectors' ends as it goes; with a neighbour's on the same line, the line
/// would move between the two cores on every write (false sharing).
template <typename T>
struct alignas(kFalseSharingBytes) CacheLinePadded {
    T value;
};

/// Runs one task some group queued that no thread has taken yet, on the
/// calling thread; false when there is none. For a task that must wait for
/// another thread's progress (the caps waiting for the split's boundary):
/// it does that thread's queued work meanwhile instead of idling.
bool runQueuedTask();

/// Whether some group has a task no thread has taken yet (a look without
/// the helper's lock, for a spinning thread deciding to call runQueuedTask).
[[nodiscard]] bool hasQueuedTask();

}  // namespace freecut::detail
