#pragma once
// The surgeon's markers (positions in decimetres, the model store's unit) with undo and redo.
// Every edit stores a snapshot: marker lists are short, so snapshots are simpler than inverses.
#include <string>
#include <vector>

#include "planner/mesh.h"

namespace planner::fat_grafting {

struct Marker {
    std::string label;
    Vec3 position = Vec3::Zero();  // dm
};

class MarkerEditor {
public:
    const std::vector<Marker>& markers() const { return markers_; }
    std::size_t size() const { return markers_.size(); }

    // Each throws std::invalid_argument (index out of range, non-finite position) and leaves
    // the markers unchanged. An empty label becomes "M<n>".
    void add(const Vec3& position, const std::string& label = "");
    void move(std::size_t index, const Vec3& position);
    void remove(std::size_t index);
    void clear();
    void replaceAll(std::vector<Marker> markers);  // e.g. loaded from a file; one undo step

    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    bool undo();  // false when there is nothing to undo
    bool redo();
    // Forget the history too (a different model was chosen).
    void reset();

private:
    void commit(std::vector<Marker> next);
    std::string nextLabel() const;

    std::vector<Marker> markers_;
    std::vector<std::vector<Marker>> undo_;
    std::vector<std::vector<Marker>> redo_;
};

}  // namespace planner::fat_grafting
