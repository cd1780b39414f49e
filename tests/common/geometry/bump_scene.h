#pragma once
// Synthetic truth for comparing two surfaces: the phantom head (mm) and a copy of it with a
// known smooth bump on the left cheek (inside the cheek markers' outline), moved by a known
// rigid motion. Shared by the geometry tests and the compare module's tests.
#include <cmath>
#include <vector>

#include "planner/geometry/markups.h"
#include "planner/geometry/pseudo_normals.h"
#include "planner/geometry/region.h"
#include "planner/geometry/rigid_transform.h"
#include "planner/geometry/snap_to_surface.h"
#include "planner/geometry/volume_between.h"
#include "read_ply_for_tests.h"
#include "test_paths.h"

namespace planner::test {

struct BumpScene {
    TriMesh before;                 // the phantom, mm
    TriMesh after;                  // the same vertices, the bump added along the normals (same F)
    Eigen::VectorXd height;         // #V: the bump's height at each vertex, mm
    std::vector<Vec3> markers;      // the left-cheek markers, mm, on `before`
    Vec3 centre = Vec3::Zero();     // the bump's centre, on the surface
    double radius = 0.0;            // its support radius, mm (radiusFraction of the outline's nearest point)
    double volume = 0.0;            // volume between before and after, mm³ (closed-surface truth)
    geometry::RigidTransform motion;  // what the tests apply to `after` to make a second pose
};

// h(x) = H (1 - r²/R²)², r = |x - centre| < R: smooth (C¹), slopes at most ~1.54 H/R.
// `meshPath` read with `mmPerUnit` (the phantom: 1; the shared head scan: 50), markers in mm.
inline BumpScene makeBumpScene(double heightMm = 2.0, double radiusFraction = 0.85, const std::string& meshPath = "",
                               const std::string& markersPath = "", double mmPerUnit = 1.0) {
    BumpScene s;
    s.before = readPlyForTests(meshPath.empty() ? phantomHead() : meshPath);
    s.before.V *= mmPerUnit;
    const auto markups = geometry::readMarkups(
        markersPath.empty() ? sourceDir() + "/resources/models/phantom-left-cheek.mrk.json" : markersPath);
    Vec3 mean = Vec3::Zero();
    std::vector<Vec3> raw;
    for (const auto& p : markups.points) raw.push_back(p.positionMm);
    for (const auto& p : raw) mean += p;
    mean /= static_cast<double>(raw.size());
    const auto snapped = geometry::snapToSurface(s.before, raw, 5.0);
    for (const auto& sp : snapped) s.markers.push_back(sp.position);
    s.centre = geometry::snapToSurface(s.before, {mean}, 50.0).front().position;
    // The bump stays inside the outline as the module draws it (the smooth curve's cut).
    const geometry::Region region = geometry::buildRegion(s.before, snapped, geometry::RegionOptions{});
    // The moved copy is piecewise linear over the input's triangles: a bumped vertex tilts every
    // triangle it has, and one the outline cuts would carry the bump past the outline. So only
    // "deep" vertices move: inside the region, off its border, and so are all their neighbours;
    // the support ends before the nearest region vertex that is not deep.
    const Eigen::Index count = s.before.V.rows();
    std::vector<char> interior(static_cast<size_t>(count), 0), deep(static_cast<size_t>(count), 0);
    for (const int v : region.vertices)
        if (v < count) interior[static_cast<size_t>(v)] = 1;
    for (const int v : region.fixed)
        if (v < count) interior[static_cast<size_t>(v)] = 0;
    deep = interior;
    for (Eigen::Index t = 0; t < s.before.F.rows(); ++t)
        for (int k = 0; k < 3; ++k)
            for (int l = 0; l < 3; ++l)
                if (!interior[static_cast<size_t>(s.before.F(t, l))]) deep[static_cast<size_t>(s.before.F(t, k))] = 0;
    double nearest = 1e300;
    for (const int v : region.vertices)
        if (v < count && !deep[static_cast<size_t>(v)]) nearest = std::min(nearest, (s.before.V.row(v).transpose() - s.centre).norm());
    s.radius = radiusFraction * nearest;
    const geometry::PseudoNormals n = geometry::pseudoNormals(s.before);
    s.after = s.before;
    s.height = Eigen::VectorXd::Zero(s.before.V.rows());
    // Only on the outlined sheet: a ball round the cheek can also reach the nose or an eyelid.
    for (Eigen::Index v = 0; v < s.before.V.rows(); ++v) {
        const double r = (s.before.V.row(v).transpose() - s.centre).norm();
        if (r >= s.radius || !deep[static_cast<size_t>(v)]) continue;
        const double q = 1.0 - (r * r) / (s.radius * s.radius);
        s.height(v) = heightMm * q * q;
        s.after.V.row(v) += s.height(v) * n.vertex.row(v);
    }
    s.volume = geometry::volumeBetween(s.before, s.after);
    s.motion.rotation = Eigen::AngleAxisd(3.0 * M_PI / 180.0, Vec3(0.3, 1.0, 0.2).normalized()).toRotationMatrix();
    s.motion.translation = Vec3(4.0, -3.0, 2.0);
    return s;
}

// The triangles whose every corner passes `keep` (an open crop), vertices compacted.
template <class Keep>
TriMesh cropMesh(const TriMesh& mesh, Keep&& keep) {
    std::vector<int> index(static_cast<size_t>(mesh.V.rows()), -1);
    std::vector<Eigen::RowVector3i> faces;
    std::vector<Eigen::RowVector3d> verts;
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
        bool all = true;
        for (int c = 0; c < 3; ++c) all = all && keep(Vec3(mesh.V.row(mesh.F(t, c)).transpose()));
        if (!all) continue;
        Eigen::RowVector3i f;
        for (int c = 0; c < 3; ++c) {
            int& id = index[static_cast<size_t>(mesh.F(t, c))];
            if (id < 0) {
                id = static_cast<int>(verts.size());
                verts.push_back(mesh.V.row(mesh.F(t, c)));
            }
            f(c) = id;
        }
        faces.push_back(f);
    }
    TriMesh out;
    out.V.resize(static_cast<Eigen::Index>(verts.size()), 3);
    out.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
    for (size_t i = 0; i < verts.size(); ++i) out.V.row(static_cast<Eigen::Index>(i)) = verts[i];
    for (size_t i = 0; i < faces.size(); ++i) out.F.row(static_cast<Eigen::Index>(i)) = faces[i];
    return out;
}

}  // namespace planner::test
