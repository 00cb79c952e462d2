#include "background.h"

#include <condition_variable>
#include <mutex>
#include <system_error>
#include <thread>
#include <utility>

#include "freecut/cut/assert.h"

namespace freecut::detail {

namespace {

// The process's helper thread: one task at a time, owned by the caller that
// posted it until that caller collects it (wait()).
class HelperThread {
public:
    static HelperThread& instance() {
        static HelperThread helper;
        return helper;
    }

    HelperThread(const HelperThread&) = delete;
    HelperThread& operator=(const HelperThread&) = delete;

    ~HelperThread() {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            quit_ = true;
        }
        wake_.notify_one();
        if (thread_.joinable()) thread_.join();
    }

    /// Takes `task` and runs it when the helper is free; false (task kept) when busy.
    bool tryPost(std::function<void()>& task) {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            if (owned_) return false;
            if (!thread_.joinable()) {
                try {
                    thread_ = std::thread([this] { serve(); });
                } catch (const std::system_error&) {
                    return false;  // no threads here: the caller runs it
                }
            }
            owned_ = true;
            done_ = false;
            error_ = nullptr;
            task_ = std::move(task);
        }
        wake_.notify_one();
        return true;
    }

    /// Waits for the posted task and frees the helper; rethrows what the task threw.
    void wait() {
        std::exception_ptr error;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            finished_.wait(lock, [this] { return done_; });
            owned_ = false;
            error = std::exchange(error_, nullptr);
        }
        if (error) std::rethrow_exception(error);
    }

private:
    HelperThread() = default;

    void serve() {
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;) {
            wake_.wait(lock, [this] { return quit_ || task_; });
            if (quit_) return;
            std::function<void()> task = std::move(task_);
            task_ = nullptr;
            lock.unlock();
            std::exception_ptr error;
            try {
                task();
            } catch (...) {
                error = std::current_exception();
            }
            lock.lock();
            error_ = error;
            done_ = true;
            finished_.notify_all();
        }
    }

    std::mutex mutex_;
    std::condition_variable wake_;      // a task posted, or quit
    std::condition_variable finished_;  // the task ran
    std::function<void()> task_;
    bool owned_ = false;  // posted and not yet collected
    bool done_ = false;
    bool quit_ = false;
    std::exception_ptr error_;
    std::thread thread_;
};

}  // namespace

BackgroundTask::~BackgroundTask() {
    try {
        join();
    } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor must not throw; join() reports it
    }
}

void BackgroundTask::start(bool parallel, std::function<void()> task) {
    FREECUT_ASSERT(!posted_ && !kept_, "one task at a time");
    if (parallel && HelperThread::instance().tryPost(task)) {
        posted_ = true;
        return;
    }
    kept_ = std::move(task);
}

void BackgroundTask::join() {
    if (posted_) {
        posted_ = false;
        HelperThread::instance().wait();
        return;
    }
    if (!kept_) return;
    const std::function<void()> task = std::move(kept_);
    kept_ = nullptr;
    task();
}

}  // namespace freecut::detail
