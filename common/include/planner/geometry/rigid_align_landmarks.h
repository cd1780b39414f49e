#pragma once
#include <stdexcept>

#include "planner/export.h"
#include "planner/geometry/rigid_transform.h"
#include "planner/mesh.h"

namespace planner::geometry {

struct LandmarkAlignment {
    RigidTransform transform;  // maps `from` onto `to`
    double rmsResidual = 0.0;  // sqrt(mean |T(from_i) - to_i|²), the points' unit
    double maxResidual = 0.0;
};

// The rigid motion (rotation and translation, no scale, no reflection) that best maps the
// landmarks `from` (#P x 3) onto `to` (#P x 3, row i pairs with row i) in the least-squares
// sense: Kabsch / Horn by the SVD of the cross-covariance, with the sign fix that keeps det R = +1.
// Throws std::invalid_argument with a sentence for a person when there are fewer than 3 pairs,
// the counts differ, a position is not finite, or either set is degenerate (all points at one
// place or on one line: the rotation about that line is then undetermined).
PLANNER_API LandmarkAlignment rigidAlignLandmarks(const Vertices& from, const Vertices& to);

}  // namespace planner::geometry
