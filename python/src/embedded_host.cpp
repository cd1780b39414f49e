#include "embedded_host.h"

#include <chrono>

#include "errors.h"

namespace planner::python {

const sdk::Model& EmbeddedHost::model(const std::string& id) const { return models_.at(id); }

void EmbeddedHost::postEvent(const Json& event) {
    std::lock_guard<std::mutex> lock(mutex_);
    incoming_.push_back(event);
    cv_.notify_all();
}

void EmbeddedHost::runOnMainThread(std::function<void()> task) {
    std::lock_guard<std::mutex> lock(mutex_);
    tasks_.push_back(std::move(task));
    cv_.notify_all();
}

std::vector<sdk::ModelInfo> EmbeddedHost::listModels() {
    std::vector<sdk::ModelInfo> out;
    for (const auto& [id, m] : models_)
        out.push_back({id, names_[id], m.mesh.vertexCount(), m.mesh.triangleCount(), m.metadata});
    return out;
}

std::optional<sdk::Model> EmbeddedHost::getModel(const std::string& id) {
    const auto it = models_.find(id);
    if (it == models_.end()) return std::nullopt;
    return it->second;
}

std::string EmbeddedHost::addModel(const std::string& name, const TriMesh& mesh, const Json& metadata) {
    const std::string id = "m" + std::to_string(nextId_++);
    models_[id] = sdk::Model{id, mesh, metadata.is_object() ? metadata : Json::object()};
    names_[id] = name;
    return id;
}

void EmbeddedHost::logWarning(const std::string& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    warnings_.push_back(message);
}

std::vector<std::string> EmbeddedHost::warnings() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return warnings_;
}

void EmbeddedHost::pump(double maxSeconds) {
    std::deque<std::function<void()>> tasks;
    {
        std::unique_lock<std::mutex> lock(mutex_);
        if (tasks_.empty() && incoming_.empty())
            cv_.wait_for(lock, std::chrono::duration<double>(maxSeconds));
        tasks.swap(tasks_);
        for (auto& e : incoming_) events_.push_back(std::move(e));
        incoming_.clear();
    }
    for (auto& task : tasks) task();
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& e : incoming_) events_.push_back(std::move(e));
    incoming_.clear();
}

void EmbeddedHost::skipEvents() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        for (auto& e : incoming_) events_.push_back(std::move(e));
        incoming_.clear();
    }
    consumed_ = events_.size();
}

Json EmbeddedHost::waitFor(const std::string& type, const InterruptCheck& interrupted) {
    for (;;) {
        for (; consumed_ < events_.size(); ++consumed_) {
            const Json& e = events_[consumed_];
            const std::string t = e.is_object() ? e.value("type", std::string()) : std::string();
            if (t == type) return events_[consumed_++];
            if (t == "error") {
                ++consumed_;
                throw InputError(e.value("message", std::string("the module reported an error")));
            }
        }
        if (interrupted && interrupted()) throw python::Interrupted();
        pump(0.1);
    }
}

}  // namespace planner::python
