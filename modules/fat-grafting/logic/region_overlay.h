#pragma once
// What the view draws of a confirmed region: its own (refined) triangles as a small mesh (the
// view.overlay's highlight_mesh). The region's triangle indices are rows of the refined surface,
// not of the model in the store: drawn on the stored model they would light up unrelated triangles.
#include "planner/geometry/region.h"
#include "planner/mesh.h"

namespace planner::fat_grafting {

// The region's triangles as a mesh of their own: V #V x 3 (dm), the vertices they use, renumbered
// from 0 in the order met; F #F x 3 into V, one row per region triangle (out-of-range ones skipped).
TriMesh regionMesh(const geometry::Region& region);

}  // namespace planner::fat_grafting
