#pragma once
// The one worker thread of a module, owned by its logic (never by a view). A job polls the
// cancel flag; nobody joins a busy thread without having raised it first, so the main thread
// never waits for a computation.
#include <atomic>
#include <exception>
#include <functional>
#include <thread>

#include "planner/export.h"

namespace planner::sdk {

class PLANNER_API Worker {
public:
    using Job = std::function<void(const std::atomic<bool>& cancel)>;
    // Called on the worker thread with what a job let escape (it reports its own failures, but
    // a throw that is no std::exception passes a `catch (const std::exception&)`): it must end
    // the job as a failure, or the logic stays busy for ever. See sdk::userMessageFor.
    using Escaped = std::function<void(std::exception_ptr)>;

    Worker() = default;
    ~Worker();  // raises the cancel flag and joins
    Worker(const Worker&) = delete;
    Worker& operator=(const Worker&) = delete;

    // Main thread. Starts `job` on a new thread with the cancel flag lowered. The previous job
    // must have handed its end over already (the state machine guarantees it: a new job starts
    // only from NULL/READY, reached after the hand-over), so joining its thread is short.
    // `escaped` runs when `job` throws anything; whatever it throws in turn is dropped.
    void start(Job job, Escaped escaped);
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
