#include "planner/host/blocking_queue.h"

#include <chrono>

namespace planner::host {

void BlockingMainThreadQueue::post(std::function<void()> task) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        tasks_.push_back(std::move(task));
    }
    ready_.notify_one();
}

int BlockingMainThreadQueue::pump(double maxSeconds) {
    std::deque<std::function<void()>> batch;
    {
        std::unique_lock<std::mutex> lock(mutex_);
        ready_.wait_for(lock, std::chrono::duration<double>(maxSeconds), [this] { return !tasks_.empty(); });
        batch.swap(tasks_);
    }
    for (auto& task : batch) task();
    return static_cast<int>(batch.size());
}

}  // namespace planner::host
