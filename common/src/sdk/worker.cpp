#include "planner/sdk/worker.h"

namespace planner::sdk {

Worker::~Worker() { stopAndJoin(); }

void Worker::start(Job job, Escaped escaped) {
    // The previous job has reported its end: its thread is at most returning.
    if (thread_.joinable()) thread_.join();
    cancel_.store(false);
    busy_.store(true);
    thread_ = std::thread([this, job = std::move(job), escaped = std::move(escaped)]() {
        std::exception_ptr caught;
        try {
            job(cancel_);
        } catch (...) {
            caught = std::current_exception();
        }
        if (caught && escaped) {
            try {
                escaped(caught);
            } catch (...) {
                // Nothing may escape a thread.
            }
        }
        busy_.store(false);
    });
}

void Worker::stopAndJoin() {
    cancel_.store(true);
    if (thread_.joinable()) thread_.join();
}

}  // namespace planner::sdk
