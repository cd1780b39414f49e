#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/export.h"
#include "planner/geometry/surface_point.h"
#include "planner/mesh.h"

namespace planner::geometry {

class MarkerError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Snaps each position (same frame and unit as `mesh`) to the closest point of the surface.
// A position farther than `tolerance` from the surface throws MarkerError naming it by
// `labels[i]` (or "marker i+1"). So does a non-finite position. With `mmPerUnit` > 0 the
// message gives the distances in mm (the surgeon's unit), else in the mesh's own unit.
PLANNER_API std::vector<SurfacePoint> snapToSurface(const TriMesh& mesh, const std::vector<Vec3>& positions,
                                                    double tolerance, const std::vector<std::string>& labels = {},
                                                    double mmPerUnit = 0.0);

}  // namespace planner::geometry
