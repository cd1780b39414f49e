#include "logic/marker_editor.h"

#include <stdexcept>

namespace planner::fat_grafting {
namespace {

void requireFinite(const Vec3& p) {
    if (!p.allFinite()) throw std::invalid_argument("a marker position must be three finite numbers");
}

}  // namespace

void MarkerEditor::commit(std::vector<Marker> next) {
    undo_.push_back(markers_);
    redo_.clear();
    markers_ = std::move(next);
}

std::string MarkerEditor::nextLabel() const {
    // The first "M<n>" not in use, so labels stay unique after deletions.
    for (std::size_t n = markers_.size() + 1;; ++n) {
        const std::string label = "M" + std::to_string(n);
        bool used = false;
        for (const auto& m : markers_) used = used || m.label == label;
        if (!used) return label;
    }
}

void MarkerEditor::add(const Vec3& position, const std::string& label) {
    requireFinite(position);
    auto next = markers_;
    next.push_back(Marker{label.empty() ? nextLabel() : label, position});
    commit(std::move(next));
}

void MarkerEditor::move(std::size_t index, const Vec3& position) {
    requireFinite(position);
    if (index >= markers_.size())
        throw std::invalid_argument("there is no marker " + std::to_string(index + 1) + " (there are " +
                                    std::to_string(markers_.size()) + ")");
    auto next = markers_;
    next[index].position = position;
    commit(std::move(next));
}

void MarkerEditor::remove(std::size_t index) {
    if (index >= markers_.size())
        throw std::invalid_argument("there is no marker " + std::to_string(index + 1) + " (there are " +
                                    std::to_string(markers_.size()) + ")");
    auto next = markers_;
    next.erase(next.begin() + static_cast<std::ptrdiff_t>(index));
    commit(std::move(next));
}

void MarkerEditor::clear() {
    if (markers_.empty()) return;
    commit({});
}

void MarkerEditor::replaceAll(std::vector<Marker> markers) {
    for (const auto& m : markers) requireFinite(m.position);
    commit(std::move(markers));
}

bool MarkerEditor::undo() {
    if (undo_.empty()) return false;
    redo_.push_back(std::move(markers_));
    markers_ = std::move(undo_.back());
    undo_.pop_back();
    return true;
}

bool MarkerEditor::redo() {
    if (redo_.empty()) return false;
    undo_.push_back(std::move(markers_));
    markers_ = std::move(redo_.back());
    redo_.pop_back();
    return true;
}

void MarkerEditor::reset() {
    markers_.clear();
    undo_.clear();
    redo_.clear();
}

}  // namespace planner::fat_grafting
