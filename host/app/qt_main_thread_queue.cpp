#include "qt_main_thread_queue.h"

#include <QCoreApplication>
#include <QMetaObject>

namespace planner::app {

QtMainThreadQueue::QtMainThreadQueue() : context_(new QObject) {}

// Deleting the context discards the invocations still queued for it.
QtMainThreadQueue::~QtMainThreadQueue() { delete context_; }

void QtMainThreadQueue::post(std::function<void()> task) {
    QMetaObject::invokeMethod(context_, [task = std::move(task)] { task(); }, Qt::QueuedConnection);
}

}  // namespace planner::app
