#include "planner/geometry/volume_between.h"

#include <stdexcept>

#include "planner/geometry/volume.h"

namespace planner::geometry {

double volumeBetween(const TriMesh& before, const TriMesh& after) {
    if (before.V.rows() != after.V.rows() || before.F.rows() != after.F.rows() || before.F != after.F)
        throw std::invalid_argument(
            "volumeBetween: the two surfaces must have the same vertices count and the same triangles");
    if (before.V.rows() == 0) return 0.0;
    // After, plus before reversed, about one common point: the closed surface they bound.
    const Vec3 o = before.V.colwise().mean().transpose();
    return (sixTimesVolumeAbout(after.V, after.F, o) - sixTimesVolumeAbout(before.V, before.F, o)) / 6.0;
}

}  // namespace planner::geometry
