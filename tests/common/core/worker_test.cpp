// The SDK's worker (issue 16): whatever a job throws, a std::exception or not, reaches the
// module's handler, so the job ends and the worker takes the next one.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "planner/sdk/error_boundary.h"
#include "planner/sdk/worker.h"

using namespace planner;

namespace {

// What the handler saw, handed to the test thread.
struct Seen {
    std::mutex mutex;
    std::condition_variable cv;
    int calls = 0;
    std::string message, logged;
    void record(std::exception_ptr caught) {
        std::string log;
        const std::string m = sdk::userMessageFor(caught, "the job", [&log](const std::string& d) { log = d; });
        std::lock_guard<std::mutex> lock(mutex);
        ++calls;
        message = m;
        logged = log;
        cv.notify_all();
    }
    bool waitCalls(int n) {
        std::unique_lock<std::mutex> lock(mutex);
        return cv.wait_for(lock, std::chrono::seconds(60), [&] { return calls >= n; });
    }
};

void waitNotBusy(const sdk::Worker& w) {
    while (w.busy()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

}  // namespace

TEST(Worker, ANonStdThrowReachesTheHandlerAndTheNextJobRuns) {
    Seen seen;
    sdk::Worker worker;
    worker.start([](const std::atomic<bool>&) { throw 42; }, [&](std::exception_ptr e) { seen.record(e); });
    ASSERT_TRUE(seen.waitCalls(1));
    EXPECT_EQ(seen.message, "internal error in the job (the details are in the log)");
    EXPECT_NE(seen.logged.find("not a std::exception"), std::string::npos) << seen.logged;
    waitNotBusy(worker);

    // The worker is free again: a std::exception escaping is handled the same way, with its text.
    worker.start([](const std::atomic<bool>&) { throw std::runtime_error("the mesh has no triangles"); },
                 [&](std::exception_ptr e) { seen.record(e); });
    ASSERT_TRUE(seen.waitCalls(2));
    EXPECT_EQ(seen.message, "the mesh has no triangles");
    waitNotBusy(worker);

    // A job that returns normally does not call the handler; a handler that throws is contained.
    bool ran = false;
    worker.start([&](const std::atomic<bool>&) { ran = true; }, [&](std::exception_ptr e) { seen.record(e); });
    worker.stopAndJoin();
    EXPECT_TRUE(ran);
    EXPECT_EQ(seen.calls, 2);
    worker.start([](const std::atomic<bool>&) { throw "a C string"; }, [](std::exception_ptr) { throw 7; });
    worker.stopAndJoin();
    EXPECT_FALSE(worker.busy());
}
