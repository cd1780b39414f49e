#pragma once
// The one worker thread of a module, owned by its logic (never by a view). A job polls the
// cancel flag; nobody joins a busy thread without having raised it first, so the main thread
// never waits for a computation.
#include <atomic>
#include <functional>
#include <thread>

#include "planner/export.h"

namespace planner::sdk {

class PLANNER_API Worker {
public:
    using Job = std::function<void(const std::atomic<bool>& cancel)>;

    Worker() = default;
    ~Worker();  // raises the cancel flag and joins
    Worker(const Worker&) = delete;
    Worker& operator=(const Worker&) = delete;

    // Main thread. Starts `job` on a new thread with the cancel flag lowered. The previous job
    // must have handed its end over already (the state machine guarantees it: a new job starts
    // only from NULL/READY, reached after the hand-over), so joining its thread is short.
    void start(Job job);
    // Any thread; never blocks.
    void requestCancel() { cancel_.store(true); }
    bool cancelRequested() const { return cancel_.load(); }
    // True from start() until the job function has returned.
    bool busy() const { return busy_.load(); }
    // Main thread: raises the cancel flag, then joins.
    void stopAndJoin();

private:
    std::thread thread_;
    std::atomic<bool> cancel_{false};
    std::atomic<bool> busy_{false};
};

}  // namespace planner::sdk
