#pragma once
// The host core's MainThreadQueue on Qt: tasks become queued invocations on the main thread.
#include <QObject>

#include "planner/host/event_loop.h"

namespace planner::app {

class QtMainThreadQueue : public host::MainThreadQueue {
public:
    QtMainThreadQueue();  // main thread (its context object lives there)
    ~QtMainThreadQueue() override;
    // any thread; never runs the task inline. Tasks still queued when this queue dies are dropped.
    void post(std::function<void()> task) override;

private:
    QObject* context_;
};

}  // namespace planner::app
