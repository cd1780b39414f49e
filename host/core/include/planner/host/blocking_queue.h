#pragma once
// A MainThreadQueue for hosts without an event loop of their own (planner-cli, tests): the
// main thread calls pump() to run what other threads posted.
#include <condition_variable>
#include <deque>
#include <mutex>

#include "planner/host/event_loop.h"

namespace planner::host {

class BlockingMainThreadQueue final : public MainThreadQueue {
public:
    void post(std::function<void()> task) override;  // any thread
    // main thread. Runs every queued task; waits up to `maxSeconds` for the first. Returns
    // the number of tasks run.
    int pump(double maxSeconds);

private:
    std::mutex mutex_;
    std::condition_variable ready_;
    std::deque<std::function<void()>> tasks_;
};

}  // namespace planner::host
