#include "background.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <system_error>
#include <thread>
#include <utility>

namespace freecut::detail {

namespace {

/// How long a thread tries the helper's mutex before blocking on it: it is
/// held for well under a microsecond (a task pushed or taken), while a
/// thread that blocks on it sleeps, and waking it costs 8-100 us here
/// (traced bunny-8k cuts showed the caller waiting ~90-100 us for a helper
/// that had finished its task but slept on the mutex the caller kept taking).
constexpr std::chrono::microseconds kLockSpin{50};

// `lock` (not owning its mutex) made to own it, spinning a while before blocking.
void lockSpinning(std::unique_lock<std::mutex>& lock) {
    if (!spinUntil([&] { return lock.try_lock(); }, kLockSpin)) lock.lock();
}

// The helper's mutex, taken by lockSpinning.
std::unique_lock<std::mutex> spinLocked(std::mutex& mutex) {
    std::unique_lock<std::mutex> lock(mutex, std::defer_lock);
    lockSpinning(lock);
    return lock;
}

// Runs `task`, returning what it threw (null when nothing).
std::exception_ptr runTask(const std::function<void()>& task) {
    try {
        task();
    } catch (...) {
        return std::current_exception();
    }
    return nullptr;
}

}  // namespace

// The process's helper thread and the groups it may take tasks from.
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

    void run(TaskGroup& group, std::function<void()> task) {
        bool wake = false;
        {
            const std::unique_lock<std::mutex> lock = spinLocked(mutex_);
            group.tasks_.push_back(std::move(task));
            if (group.parallel_ && !group.queued_ && started()) {
                group.queued_ = true;
                groups_.push_back(&group);
                queuedGroups_.store(groups_.size(), std::memory_order_release);
                wake = true;
            }
        }
        if (wake) wake_.notify_one();
    }

    /// Whether a group has tasks not taken yet, without the lock (spinners poll it).
    [[nodiscard]] bool hasQueued() const { return queuedGroups_.load(std::memory_order_acquire) != 0; }

    /// The oldest group's next task, run on the calling thread; false when no task is queued.
    bool runQueued() {
        if (!hasQueued()) return false;
        std::unique_lock<std::mutex> lock = spinLocked(mutex_);
        if (groups_.empty()) return false;
        runTaken(*groups_.front(), lock);
        return true;
    }

    void wait(TaskGroup& group) {
        std::unique_lock<std::mutex> lock = spinLocked(mutex_);
        while (group.next_ < group.tasks_.size()) {
            std::function<void()> task = take(group);
            lock.unlock();
            std::exception_ptr error = runTask(task);
            lockSpinning(lock);
            if (error && !group.error_) group.error_ = error;
        }
        // The helper's last task of the group usually ends within a few
        // microseconds; sleeping on finished_ would cost a wake (8-50 us
        // here), so the caller looks again for a while first, without the
        // mutex the helper needs to say it is done.
        if (group.running_.load(std::memory_order_acquire) != 0) {
            lock.unlock();
            spinUntil([&] { return group.running_.load(std::memory_order_acquire) == 0; }, kSpinBeforeSleep);
            lockSpinning(lock);
        }
        finished_.wait(lock, [&] { return group.running_.load(std::memory_order_relaxed) == 0; });
        group.tasks_.clear();
        group.next_ = 0;
        if (std::exception_ptr error = std::exchange(group.error_, nullptr)) {
            lock.unlock();
            std::rethrow_exception(error);
        }
    }

private:
    HelperThread() = default;

    // Starts the thread at first use; false when none can be started (the groups run their own tasks).
    bool started() {
        if (thread_.joinable()) return true;
        if (failed_) return false;
        try {
            thread_ = std::thread([this] { serve(); });
        } catch (const std::system_error&) {
            failed_ = true;
        }
        return !failed_;
    }

    // The group's next task; with the mutex held. The group leaves the list when it has no more.
    std::function<void()> take(TaskGroup& group) {
        std::function<void()> task = std::move(group.tasks_[group.next_++]);
        if (group.next_ == group.tasks_.size() && group.queued_) {
            group.queued_ = false;
            groups_.erase(std::find(groups_.begin(), groups_.end(), &group));
            queuedGroups_.store(groups_.size(), std::memory_order_release);
        }
        return task;
    }

    // Looks for queued work without the lock for up to kSpinBeforeSleep (the caller then checks under it).
    void spinForWork() const {
        spinUntil([this] { return hasQueued(); }, kSpinBeforeSleep);
    }

    void serve() {
        std::unique_lock<std::mutex> lock = spinLocked(mutex_);
        for (;;) {
            if (groups_.empty() && !quit_) {
                lock.unlock();
                spinForWork();
                lockSpinning(lock);
            }
            wake_.wait(lock, [this] { return quit_ || !groups_.empty(); });
            if (quit_) return;
            runTaken(*groups_.front(), lock);
        }
    }

    // Takes the group's next task and runs it without the lock (held on entry and on return).
    void runTaken(TaskGroup& group, std::unique_lock<std::mutex>& lock) {
        std::function<void()> task = take(group);
        group.running_.fetch_add(1, std::memory_order_relaxed);
        lock.unlock();
        std::exception_ptr error = runTask(task);
        task = nullptr;  // its captures go before the group may end
        lockSpinning(lock);
        if (error && !group.error_) group.error_ = error;
        if (group.running_.fetch_sub(1, std::memory_order_release) == 1) finished_.notify_all();
    }

    std::mutex mutex_;
    std::condition_variable wake_;      // a group has tasks to take, or quit
    std::condition_variable finished_;  // a group's task the helper took has finished
    std::deque<TaskGroup*> groups_;     // groups with tasks not taken yet, oldest first
    std::atomic<std::size_t> queuedGroups_{0};  // groups_.size(), read without the lock while spinning
    bool quit_ = false;
    bool failed_ = false;
    std::thread thread_;
};

TaskGroup::TaskGroup(bool parallel) : parallel_(parallel) {}

TaskGroup::~TaskGroup() {
    try {
        wait();
    } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor must not throw; wait() reports it
    }
}

// A serial group is never in the helper's list, so its tasks are the
// caller's alone: no lock to take (a small cut's stages run several groups).
void TaskGroup::run(std::function<void()> task) {
    if (!parallel_) {
        tasks_.push_back(std::move(task));
        return;
    }
    HelperThread::instance().run(*this, std::move(task));
}

void TaskGroup::wait() {
    if (!parallel_) {
        runOwnTasks();
        return;
    }
    HelperThread::instance().wait(*this);
}

void TaskGroup::runOwnTasks() {
    std::exception_ptr error;
    while (next_ < tasks_.size()) {
        // Moved out: a task may queue another in this group (tasks_ may grow).
        const std::function<void()> task = std::move(tasks_[next_++]);
        std::exception_ptr thrown = runTask(task);
        if (thrown && !error) error = std::move(thrown);
    }
    tasks_.clear();
    next_ = 0;
    if (error) std::rethrow_exception(error);
}

std::vector<std::size_t> guidedPartEnds(std::size_t count, std::size_t minPart) {
    constexpr std::size_t kShareOfRest = 3;  // each part a third of what is left
    if (count == 0) return {0};
    std::vector<std::size_t> ends;
    for (std::size_t end = 0; end < count;) {
        end += std::max({std::size_t{1}, minPart, (count - end) / kShareOfRest});
        ends.push_back(std::min(end, count));
    }
    return ends;
}

bool runQueuedTask() {
    return HelperThread::instance().runQueued();
}

bool hasQueuedTask() {
    return HelperThread::instance().hasQueued();
}

}  // namespace freecut::detail
