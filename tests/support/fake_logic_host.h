#pragma once
// A LogicHost for driving a module's logic directly in its tests: an in-memory model store and
// a main-thread queue the test pumps, recording every event. Each module's tests add how to
// tell that their logic is idle (fake_host.h beside them).
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "planner/json.h"
#include "planner/mesh.h"
#include "planner/sdk/logic_host.h"

namespace planner::test {

class FakeLogicHost : public sdk::LogicHost {
public:
    void postEvent(const Json& event) override {
        if (beforePost) beforePost(event);  // a test's seam: may throw, as a job's own code could
        std::lock_guard<std::mutex> lock(mutex_);
        if (!event.is_object() || !event.contains("type")) badEvents_++;
        incoming_.push_back(event);
        cv_.notify_all();
    }
    void runOnMainThread(std::function<void()> task) override {
        std::lock_guard<std::mutex> lock(mutex_);
        tasks_.push_back(std::move(task));
        cv_.notify_all();
    }
    std::vector<sdk::ModelInfo> listModels() override {
        checkMainThread();
        std::vector<sdk::ModelInfo> out;
        for (const auto& [id, m] : models_)
            out.push_back({id, names_[id], m.mesh.vertexCount(), m.mesh.triangleCount(), m.metadata});
        return out;
    }
    std::optional<sdk::Model> getModel(const std::string& id) override {
        checkMainThread();
        auto it = models_.find(id);
        if (it == models_.end()) return std::nullopt;
        return it->second;
    }
    std::string addModel(const std::string& name, const TriMesh& mesh, const Json& metadata) override {
        checkMainThread();
        const std::string id = "m" + std::to_string(next_++);
        models_[id] = sdk::Model{id, mesh, metadata};
        names_[id] = name;
        return id;
    }

    // test side (main thread)
    std::string add(const std::string& name, const TriMesh& mesh, Json metadata = Json::object()) {
        return addModel(name, mesh, metadata);
    }
    // The surgeon deleting a model in the host's list.
    void remove(const std::string& id) {
        models_.erase(id);
        names_.erase(id);
    }
    std::string name(const std::string& id) const { return names_.at(id); }
    std::size_t modelCount() const { return models_.size(); }
    const sdk::Model& model(const std::string& id) const { return models_.at(id); }

    // Runs queued main-thread tasks and moves events into `events`; waits up to maxSeconds for work.
    void pump(double maxSeconds = 0.0) {
        std::deque<std::function<void()>> tasks;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            if (tasks_.empty() && incoming_.empty() && maxSeconds > 0)
                cv_.wait_for(lock, std::chrono::duration<double>(maxSeconds));
            tasks.swap(tasks_);
            for (auto& e : incoming_) events.push_back(std::move(e));
            incoming_.clear();
        }
        for (auto& t : tasks) t();
        std::lock_guard<std::mutex> lock(mutex_);
        for (auto& e : incoming_) events.push_back(std::move(e));
        incoming_.clear();
    }
    // Pumps until an event of `type` arrives (after index `from`); returns it, or null on timeout.
    Json waitFor(const std::string& type, double timeoutSeconds = 120.0, std::size_t* from = nullptr) {
        std::size_t start = from ? *from : 0;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
        while (true) {
            for (std::size_t i = start; i < events.size(); ++i)
                if (events[i].value("type", "") == type) {
                    if (from) *from = i + 1;
                    return events[i];
                }
            start = events.size();
            if (std::chrono::steady_clock::now() > deadline) return nullptr;
            pump(0.02);
        }
    }
    // Pumps until `idle()` holds (checked after each pump), then once more; false on timeout.
    bool waitUntil(const std::function<bool()>& idle, double timeoutSeconds = 120.0) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
        while (std::chrono::steady_clock::now() < deadline) {
            pump(0.01);
            if (idle()) {
                pump(0.0);
                return true;
            }
        }
        return false;
    }
    std::size_t count(const std::string& type) const {
        std::size_t n = 0;
        for (const auto& e : events) n += e.value("type", "") == type;
        return n;
    }

    std::vector<Json> events;
    int badEvents_ = 0;
    // Called first in every postEvent, on the poster's thread; set before a job starts.
    std::function<void(const Json& event)> beforePost;
    bool onMainThread() const { return std::this_thread::get_id() == mainThread_; }

private:
    void checkMainThread() const { EXPECT_EQ(std::this_thread::get_id(), mainThread_) << "store used off the main thread"; }

    std::thread::id mainThread_ = std::this_thread::get_id();
    std::mutex mutex_;
    std::condition_variable cv_;
    std::deque<std::function<void()>> tasks_;
    std::vector<Json> incoming_;
    std::map<std::string, sdk::Model> models_;
    std::map<std::string, std::string> names_;
    int next_ = 1;
};

}  // namespace planner::test
