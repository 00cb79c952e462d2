#pragma once
// One task run beside the calling thread, on the module's helper thread: a
// single thread for the whole process, started by the first task that needs
// it and joined at exit. A thread costs ~65 us to create on the 2-core bench
// machine and a waiting one ~8 us to wake, against a ~1 ms cut, so the
// helper is kept. A task that finds the helper busy (another thread's cut)
// or cannot start it runs on the caller's thread at join() instead: never a
// queue, never a deadlock.

#include <exception>
#include <functional>

namespace freecut::detail {

class BackgroundTask {
public:
    BackgroundTask() = default;
    BackgroundTask(const BackgroundTask&) = delete;
    BackgroundTask& operator=(const BackgroundTask&) = delete;
    /// Waits for a started task (what it threw is dropped: call join() to see it).
    ~BackgroundTask();

    /// Starts `task` on the helper thread when `parallel` and the helper is
    /// free, else keeps it for join(). Precondition: no task started since the last join().
    void start(bool parallel, std::function<void()> task);
    /// Returns once the task has run (running it here when it was kept);
    /// rethrows what it threw. No task started: returns at once.
    void join();

private:
    std::function<void()> kept_;
    bool posted_ = false;
};

}  // namespace freecut::detail
