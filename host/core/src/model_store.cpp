#include "planner/host/model_store.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace planner::host {
namespace {

void validate(const TriMesh& mesh, const std::string& name) {
    if (mesh.V.rows() == 0 || mesh.F.rows() == 0) throw std::invalid_argument(name + ": the mesh has no triangles");
    if (!mesh.V.allFinite()) throw std::invalid_argument(name + ": the mesh has a NaN or infinite coordinate");
    if (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= mesh.V.rows())
        throw std::invalid_argument(name + ": a triangle refers to a vertex that does not exist");
}

}  // namespace

std::string ModelStore::add(std::string name, TriMesh mesh, Json metadata) {
    validate(mesh, name);
    StoredModel model;
    do {
        model.id = "m" + std::to_string(nextId_++);
    } while (find(model.id) != nullptr);
    model.name = std::move(name);
    model.mesh = std::move(mesh);
    model.metadata = metadata.is_object() ? std::move(metadata) : Json::object();
    const std::string id = model.id;
    models_.push_back(std::move(model));
    notify(ModelChange::Added, id);
    return id;
}

void ModelStore::addWithId(StoredModel model) {
    validate(model.mesh, model.name);
    if (model.id.empty() || find(model.id) != nullptr) throw std::invalid_argument("model id '" + model.id + "' is taken");
    const std::string id = model.id;
    models_.push_back(std::move(model));
    notify(ModelChange::Added, id);
}

bool ModelStore::remove(const std::string& id) {
    const auto it = std::find_if(models_.begin(), models_.end(), [&](const StoredModel& m) { return m.id == id; });
    if (it == models_.end()) return false;
    models_.erase(it);
    notify(ModelChange::Removed, id);
    return true;
}

const StoredModel* ModelStore::find(const std::string& id) const {
    for (const auto& m : models_)
        if (m.id == id) return &m;
    return nullptr;
}

StoredModel* ModelStore::findMutable(const std::string& id) {
    return const_cast<StoredModel*>(static_cast<const ModelStore*>(this)->find(id));
}

void ModelStore::notifyChanged(const std::string& id) { notify(ModelChange::Changed, id); }

std::vector<std::string> ModelStore::ids() const {
    std::vector<std::string> out;
    out.reserve(models_.size());
    for (const auto& m : models_) out.push_back(m.id);
    return out;
}

void ModelStore::clear() {
    const auto all = ids();
    for (const auto& id : all) remove(id);
}

int ModelStore::subscribe(Listener listener) {
    const int token = nextToken_++;
    listeners_[token] = std::move(listener);
    return token;
}

void ModelStore::unsubscribe(int token) { listeners_.erase(token); }

void ModelStore::notify(ModelChange change, const std::string& id) {
    // A listener may unsubscribe while we iterate: walk a copy.
    const auto listeners = listeners_;
    for (const auto& [token, listener] : listeners) listener(change, id);
}

}  // namespace planner::host
