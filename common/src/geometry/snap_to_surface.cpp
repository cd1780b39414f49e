#include "planner/geometry/snap_to_surface.h"

#include <cmath>
#include <sstream>

#include "planner/geometry/bvh.h"

namespace planner::geometry {

std::vector<SurfacePoint> snapToSurface(const TriMesh& mesh, const std::vector<Vec3>& positions, double tolerance,
                                        const std::vector<std::string>& labels, double mmPerUnit) {
    auto nameOf = [&](size_t i) {
        return i < labels.size() && !labels[i].empty() ? "\"" + labels[i] + "\"" : "marker " + std::to_string(i + 1);
    };
    if (mesh.empty()) throw MarkerError("cannot place markers: the model has no surface");
    const TriangleBvh bvh(mesh);
    std::vector<SurfacePoint> out;
    out.reserve(positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
        if (!positions[i].allFinite()) throw MarkerError(nameOf(i) + " has an invalid (non-finite) position");
        const ClosestPoint c = bvh.closestPoint(positions[i]);
        if (c.distance > tolerance) {
            std::ostringstream msg;
            if (mmPerUnit > 0)
                msg << nameOf(i) << " is " << c.distance * mmPerUnit << " mm from the surface, farther than the allowed "
                    << tolerance * mmPerUnit << " mm: it is not on this model";
            else
                msg << nameOf(i) << " is " << c.distance << " (model units) from the surface, farther than the allowed "
                    << tolerance << ": it is not on this model";
            throw MarkerError(msg.str());
        }
        out.push_back(c.point);
    }
    return out;
}

}  // namespace planner::geometry
