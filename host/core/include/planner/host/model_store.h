#pragma once
// Every model of the session, in decimetres. Main thread only: the GUI's model list, the
// module ABI's model store and sessions all read and write this one object.
#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "planner/json.h"
#include "planner/mesh.h"

namespace planner::host {

struct StoredModel {
    std::string id;    // "m1", "m2", ... unique for the session
    std::string name;
    TriMesh mesh;      // decimetres
    Json metadata = Json::object();  // module results, source file, unit, ...
    bool visible = true;
    std::array<double, 3> color{0.85, 0.7, 0.6};
    double opacity = 1.0;
};

enum class ModelChange { Added, Removed, Changed };

class ModelStore {
public:
    using Listener = std::function<void(ModelChange, const std::string& id)>;

    // Throws std::invalid_argument for an empty or non-finite mesh or out-of-range indices.
    std::string add(std::string name, TriMesh mesh, Json metadata = Json::object());
    // Keeps a given id (sessions); throws if it exists.
    void addWithId(StoredModel model);
    bool remove(const std::string& id);
    const StoredModel* find(const std::string& id) const;
    StoredModel* findMutable(const std::string& id);  // call notifyChanged after editing
    void notifyChanged(const std::string& id);
    std::vector<std::string> ids() const;  // in insertion order
    void clear();

    int subscribe(Listener listener);
    void unsubscribe(int token);

private:
    void notify(ModelChange change, const std::string& id);
    std::vector<StoredModel> models_;
    std::map<int, Listener> listeners_;
    int nextId_ = 1;
    int nextToken_ = 1;
};

}  // namespace planner::host
