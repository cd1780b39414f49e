#pragma once
#include <functional>

namespace planner::host {

// The host's main thread, as seen by code that runs elsewhere. The CLI implements it with a
// queue it drains; the GUI with Qt's queued invocations.
class MainThreadQueue {
public:
    virtual ~MainThreadQueue() = default;
    // any thread. Never blocks, never runs `task` inline.
    virtual void post(std::function<void()> task) = 0;
};

}  // namespace planner::host
