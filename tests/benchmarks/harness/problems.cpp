#include "problems.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "planner/geometry/area.h"
#include "planner/geometry/closing.h"
#include "planner/geometry/edges.h"
#include "planner/geometry/markups.h"
#include "planner/geometry/refine_region.h"
#include "planner/geometry/region.h"
#include "planner/geometry/snap_to_surface.h"
#include "planner/geometry/subdivide_midpoint.h"
#include "planner/geometry/volume.h"
#include "planner/io/mesh_io.h"
#include "planner/physics/test_shapes.h"
#include "planner/physics/vertex_areas.h"
#include "planner/physics/volume.h"
#include "test_paths.h"

namespace planner::bench {
namespace {

constexpr double kTissueSurfaceDensity = 1000.0 * 10e-3;  // kg/m²: 1000 kg/m³ × 10 mm (the module's default)
constexpr double kFatDensity = 900.0;                     // kg/m³ (the module's default)

// Surface in dm, markers in mm -> fan-closed InjectionProblem in metres.
Problem cheekProblem(const std::string& name, const std::string& description, TriMesh surfaceDm,
                     const std::string& markersPath, const CheekOptions& o) {
    for (int s = 0; s < o.subdivisions; ++s) surfaceDm = geometry::subdivideMidpoint(surfaceDm);
    const geometry::Markups markups = geometry::readMarkups(markersPath);
    std::vector<Vec3> positions;
    std::vector<std::string> labels;
    for (const auto& p : markups.points) {
        positions.push_back(p.positionMm / 100.0);  // mm -> dm
        labels.push_back(p.label);
    }
    const auto snapped = geometry::snapToSurface(surfaceDm, positions, 0.05 /* dm = 5 mm */, labels);
    geometry::Region region = geometry::buildRegion(surfaceDm, snapped);
    if (o.targetEdgeMm > 0.0) region = geometry::refineRegion(region, o.targetEdgeMm / 100.0, 10.0 * o.targetEdgeMm / 100.0);
    const geometry::ClosedRegion closed = geometry::closeRegion(region, geometry::Closing::Fan);

    Problem pb;
    pb.name = name;
    pb.description = description;
    physics::InjectionProblem& p = pb.injection;
    p.closed = closed.mesh;
    p.closed.V *= 0.1;  // dm -> m
    p.fixed = closed.fixed;
    p.masses = geometry::vertexMasses(p.closed, kTissueSurfaceDensity * geometry::surfaceArea(p.closed));
    p.edges = geometry::uniqueEdges(p.closed);
    p.stiffness = o.stiffness;
    p.gravity = o.gravity ? Vec3(0, -9.81, 0) : Vec3::Zero();
    p.density = o.gravity ? kFatDensity : 0.0;
    pb.deltaV = o.injectedCm3 * 1e-6;
    p.targetVolume = geometry::signedVolume(p.closed) + pb.deltaV;
    pb.regionVertices = static_cast<long long>(region.vertices.size());
    pb.freeVertices = static_cast<long long>(closed.movable.size());
    pb.patchTriangles = static_cast<int>(region.triangles.size());
    return pb;
}

std::string sizeSuffix(const CheekOptions& o) {
    if (o.targetEdgeMm > 0.0) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "-e%.3gmm", o.targetEdgeMm);
        return buf;
    }
    return o.subdivisions == 0 ? "-scan" : "-sub" + std::to_string(o.subdivisions);
}

}  // namespace

std::optional<Problem> headCheek(const CheekOptions& o) {
    const auto scan = test::sharedHeadScan();
    if (!scan) return std::nullopt;
    io::ImportOptions import;
    import.unit = LengthUnit::Decimetre;
    import.scale = 0.5;
    TriMesh head = io::readMesh(*scan, import).mesh;
    return cheekProblem("cheek" + sizeSuffix(o) + (o.gravity ? "-g" : ""),
                        "shared head scan, left cheek", std::move(head),
                        test::sourceDir() + "/tests/fixtures/head-left-cheek.mrk.json", o);
}

std::optional<Problem> headCheekOfSize(long long target, CheekOptions o) {
    o.subdivisions = 0;
    o.targetEdgeMm = 1.0;
    std::optional<Problem> best;
    for (int step = 0; step < 4; ++step) {
        auto p = headCheek(o);
        if (!p) return std::nullopt;
        if (!best || std::abs(std::log(double(p->regionVertices) / double(target))) <
                         std::abs(std::log(double(best->regionVertices) / double(target))))
            best = p;
        if (std::abs(double(p->regionVertices) / double(target) - 1.0) < 0.05) break;
        o.targetEdgeMm *= std::sqrt(double(p->regionVertices) / double(target));  // count ~ 1 / edge^2
    }
    return best;
}

Problem phantomCheek(const CheekOptions& o) {
    io::ImportOptions import;
    import.unit = LengthUnit::Millimetre;
    TriMesh head = io::readMesh(test::phantomHead(), import).mesh;
    return cheekProblem("phantom" + sizeSuffix(o) + (o.gravity ? "-g" : ""), "project phantom, left cheek",
                        std::move(head), test::sourceDir() + "/resources/models/phantom-left-cheek.mrk.json", o);
}

Problem discPatch(int rings, double injectedCm3, double stiffness) {
    physics::DiscProblemOptions d;
    d.rings = rings;
    d.injectedVolume = injectedCm3 * 1e-6;
    d.stiffness = stiffness;
    d.gravity = Vec3::Zero();
    Problem pb;
    pb.name = "disc-r" + std::to_string(rings);
    pb.description = "flat disc patch, radius 2 cm, fan-closed";
    pb.injection = physics::makeDiscProblem(d);
    pb.deltaV = d.injectedVolume;
    pb.regionVertices = 1 + 3LL * rings * (rings + 1);
    pb.freeVertices = pb.injection.closed.V.rows() - static_cast<long long>(pb.injection.fixed.size());
    pb.patchTriangles = static_cast<int>(pb.injection.closed.F.rows()) - 6 * rings;
    return pb;
}

Problem balloon(int subdivisions, double injectedCm3, double stiffness) {
    const double radius = 0.02;
    Problem pb;
    pb.name = "balloon-s" + std::to_string(subdivisions);
    pb.description = "icosphere balloon, radius 2 cm, bottom cap fixed";
    physics::InjectionProblem& p = pb.injection;
    p.closed = physics::makeIcosphere(subdivisions, radius);
    // A small cap (y < -0.95 R, 2.5 % of the area) holds it: one fixed triangle leaves near-rigid
    // rotations about it so soft that they dominate the position error at any tolerance.
    for (Eigen::Index i = 0; i < p.closed.V.rows(); ++i)
        if (p.closed.V(i, 1) < -0.95 * radius) p.fixed.push_back(static_cast<int>(i));
    p.masses = physics::massesByArea(p.closed.V, p.closed.F, 0.01);
    p.stiffness = stiffness;
    p.gravity = Vec3::Zero();
    pb.deltaV = injectedCm3 * 1e-6;
    p.targetVolume = physics::closedVolume(p.closed.V, p.closed.F) + pb.deltaV;
    pb.regionVertices = p.closed.V.rows();
    pb.freeVertices = pb.regionVertices - static_cast<long long>(p.fixed.size());
    pb.patchTriangles = static_cast<int>(p.closed.F.rows());
    return pb;
}

double balloonLaplacePressure(const Problem& b) {
    // Uniform scaling x = (1 + eps) X: E = k eps^2 sum L^2 / 2, V = (1 + eps)^3 V0, so
    // p = dE/dV = k eps sum L^2 / (3 (1 + eps)^2 V0); on a triangular lattice sum L^2 = 2 sqrt(3) A,
    // which is Laplace's law p = 2 T / R with the membrane tension T = sqrt(3) k eps / (1 + eps).
    const physics::InjectionProblem& p = b.injection;
    const double V0 = physics::closedVolume(p.closed.V, p.closed.F);
    const double eps = std::cbrt(p.targetVolume / V0) - 1.0;
    double sumL2 = 0.0;
    for (const auto& e : geometry::uniqueEdges(p.closed)) sumL2 += (p.closed.V.row(e[0]) - p.closed.V.row(e[1])).squaredNorm();
    return p.stiffness * eps * sumL2 / (3.0 * (1.0 + eps) * (1.0 + eps) * V0);
}

Problem subdivided(const Problem& in) {
    const physics::InjectionProblem& p = in.injection;
    Problem out = in;
    out.name = in.name + "-x4";
    out.description = in.description + ", 1->4 subdivided";
    physics::InjectionProblem& q = out.injection;
    q.closed = geometry::subdivideMidpoint(p.closed);
    // The children of a lid (fan) triangle hold only midpoints of boundary edges and spokes:
    // all of them stay put, as do the input's fixed vertices.
    std::vector<char> fixedVertex(static_cast<size_t>(q.closed.V.rows()), 0);
    for (int f : p.fixed) fixedVertex[static_cast<size_t>(f)] = 1;
    for (Eigen::Index t = 4 * Eigen::Index(in.patchTriangles); t < q.closed.F.rows(); ++t)
        for (int k = 0; k < 3; ++k) fixedVertex[static_cast<size_t>(q.closed.F(t, k))] = 1;
    q.fixed.clear();
    for (size_t i = 0; i < fixedVertex.size(); ++i)
        if (fixedVertex[i]) q.fixed.push_back(static_cast<int>(i));
    q.masses = geometry::vertexMasses(q.closed, p.masses.sum() / geometry::surfaceArea(p.closed) * geometry::surfaceArea(q.closed));
    q.edges.clear();
    q.restLengths.resize(0);
    q.targetVolume = geometry::signedVolume(q.closed) + in.deltaV;
    out.patchTriangles = 4 * in.patchTriangles;
    std::vector<char> inPatch(static_cast<size_t>(q.closed.V.rows()), 0);
    for (Eigen::Index t = 0; t < out.patchTriangles; ++t)
        for (int k = 0; k < 3; ++k) inPatch[static_cast<size_t>(q.closed.F(t, k))] = 1;
    out.regionVertices = std::count(inPatch.begin(), inPatch.end(), 1);
    out.freeVertices = q.closed.V.rows() - static_cast<long long>(q.fixed.size());
    return out;
}

Problem withGravity(const Problem& in, bool on) {
    Problem out = in;
    out.injection.gravity = on ? Vec3(0, -9.81, 0) : Vec3::Zero();
    out.injection.density = on ? kFatDensity : 0.0;
    if (on && in.name.find("-g") == std::string::npos) out.name += "-g";
    return out;
}

Problem withMaxStrain(const Problem& in, double maxStrain) {
    Problem out = in;
    out.injection.maxStrain = maxStrain;
    return out;
}

TriMesh regionSurfaceMm(const Problem& problem, const Vertices& x) {
    // Only the vertices the region's triangles use: a Hausdorff distance samples every vertex,
    // and the fan's apex is no part of the skin.
    const Triangles patch = problem.injection.closed.F.topRows(problem.patchTriangles);
    std::vector<int> local(static_cast<size_t>(x.rows()), -1);
    int n = 0;
    for (Eigen::Index t = 0; t < patch.rows(); ++t)
        for (int k = 0; k < 3; ++k)
            if (local[static_cast<size_t>(patch(t, k))] < 0) local[static_cast<size_t>(patch(t, k))] = n++;
    TriMesh m;
    m.V.resize(n, 3);
    for (Eigen::Index i = 0; i < x.rows(); ++i)
        if (local[static_cast<size_t>(i)] >= 0) m.V.row(local[static_cast<size_t>(i)]) = 1000.0 * x.row(i);
    m.F.resize(patch.rows(), 3);
    for (Eigen::Index t = 0; t < patch.rows(); ++t)
        for (int k = 0; k < 3; ++k) m.F(t, k) = local[static_cast<size_t>(patch(t, k))];
    return m;
}

}  // namespace planner::bench
