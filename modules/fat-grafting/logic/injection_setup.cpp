#include "logic/injection_setup.h"

#include <algorithm>
#include <array>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "logic/unit_conversion.h"
#include "planner/geometry/area.h"
#include "planner/geometry/edges.h"
#include "planner/geometry/volume.h"
#include "planner/physics/membrane_spring_weights.h"

namespace planner::fat_grafting {

namespace {

// A triangle as a key independent of its starting corner (orientation kept).
std::array<int, 3> rotated(int a, int b, int c) {
    if (b < a && b < c) return {b, c, a};
    if (c < a && c < b) return {c, a, b};
    return {a, b, c};
}

// The bending triangles (rows indexing p.closed.V) and the deep layer's normals of the clinical
// model. Skin = the closed model's triangles that are triangles of the surface with the same
// orientation (not the fan, not the double layer's flipped copy). With a clamped rim, every
// surface triangle outside the closed model that touches one of its fixed skin vertices joins
// too, its vertices outside the model appended to p.closed.V as fixed with zero mass: the hinges
// across the rim then hold the skin's slope to the unmoved skin's (the fixed set is the closed
// model's, whatever the region side chose: a boundary loop or a feathering band's outer edge).
void addTissue(const PreparedRegion& prepared, const geometry::ClosedRegion& closed, const Parameters& params,
               physics::InjectionProblem& p) {
    const TriMesh& surface = prepared.region.surface;  // dm
    std::set<std::array<int, 3>> surfaceTris;
    for (Eigen::Index t = 0; t < surface.F.rows(); ++t)
        surfaceTris.insert(rotated(surface.F(t, 0), surface.F(t, 1), surface.F(t, 2)));
    const Triangles& F = p.closed.F;
    auto toSurface = [&](int local) { return closed.toSurface[static_cast<std::size_t>(local)]; };
    std::vector<std::array<int, 3>> bend;
    std::set<std::array<int, 3>> skinKeys;
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
        const int a = toSurface(F(t, 0)), b = toSurface(F(t, 1)), c = toSurface(F(t, 2));
        if (a < 0 || b < 0 || c < 0) continue;
        const auto key = rotated(a, b, c);
        if (!surfaceTris.count(key)) continue;
        skinKeys.insert(key);
        bend.push_back({F(t, 0), F(t, 1), F(t, 2)});
    }
    std::unordered_map<int, int> localOf;  // surface vertex -> local
    for (std::size_t i = 0; i < closed.toSurface.size(); ++i)
        if (closed.toSurface[i] >= 0) localOf[closed.toSurface[i]] = static_cast<int>(i);
    if (params.clampedRim && params.bendingStiffnessNm > 0) {
        std::unordered_set<int> rim;  // fixed skin vertices, as surface vertices
        std::unordered_set<int> skinVertex;
        for (const auto& t : bend)
            for (int v : t) skinVertex.insert(v);
        for (int f : closed.fixed)
            if (toSurface(f) >= 0 && skinVertex.count(f)) rim.insert(toSurface(f));
        std::vector<Vec3> appended;
        const Eigen::Index n0 = p.closed.V.rows();
        for (Eigen::Index t = 0; t < surface.F.rows(); ++t) {
            const int s0 = surface.F(t, 0), s1 = surface.F(t, 1), s2 = surface.F(t, 2);
            if (!rim.count(s0) && !rim.count(s1) && !rim.count(s2)) continue;
            if (skinKeys.count(rotated(s0, s1, s2))) continue;
            std::array<int, 3> tri{};
            for (int c = 0; c < 3; ++c) {
                const int sv = surface.F(t, c);
                auto it = localOf.find(sv);
                if (it == localOf.end()) {
                    const int local = static_cast<int>(n0 + static_cast<Eigen::Index>(appended.size()));
                    appended.push_back(units::kMetresPerDm * Vec3(surface.V.row(sv).transpose()));
                    it = localOf.emplace(sv, local).first;
                    p.fixed.push_back(local);
                }
                tri[static_cast<std::size_t>(c)] = it->second;
            }
            bend.push_back(tri);
        }
        p.closed.V.conservativeResize(n0 + static_cast<Eigen::Index>(appended.size()), 3);
        p.masses.conservativeResize(p.closed.V.rows());
        for (std::size_t k = 0; k < appended.size(); ++k) {
            p.closed.V.row(n0 + static_cast<Eigen::Index>(k)) = appended[k].transpose();
            p.masses(n0 + static_cast<Eigen::Index>(k)) = 0.0;
        }
    }
    if (params.bendingStiffnessNm > 0) {
        p.bendingTriangles.resize(static_cast<Eigen::Index>(bend.size()), 3);
        for (std::size_t k = 0; k < bend.size(); ++k)
            p.bendingTriangles.row(static_cast<Eigen::Index>(k)) << bend[k][0], bend[k][1], bend[k][2];
        p.bendingStiffness = params.bendingStiffnessNm;
    }
    if (params.deepLayer) {
        // Rest outward normals of the skin vertices: area-weighted over the surface's triangles.
        Vertices n = Vertices::Zero(surface.V.rows(), 3);
        for (Eigen::Index t = 0; t < surface.F.rows(); ++t) {
            const Vec3 a = surface.V.row(surface.F(t, 0)), b = surface.V.row(surface.F(t, 1)), c = surface.V.row(surface.F(t, 2));
            const Vec3 w = (b - a).cross(c - a);
            for (int k = 0; k < 3; ++k) n.row(surface.F(t, k)) += w.transpose();
        }
        p.deepLayerNormals = Vertices::Zero(p.closed.V.rows(), 3);
        for (const auto& t : bend)
            for (int v : t) {
                const int sv = v < static_cast<int>(closed.toSurface.size()) ? toSurface(v) : -1;
                if (sv >= 0 && n.row(sv).norm() > 0) p.deepLayerNormals.row(v) = n.row(sv).normalized();
            }
        // Injections: the skin does not sink at all; liposuction: as deep as the soft tissue.
        p.deepLayerAllowance = params.volumeCm3 >= 0 ? 0.0 : params.tissueThicknessMm * 1e-3;
        p.deepLayerStiffness = params.deepLayerStiffnessNM3;
    }
}

}  // namespace

InjectionSetup makeInjection(const PreparedRegion& prepared, const Parameters& params) {
    const geometry::ClosedRegion& closed = prepared.closed(params.closing);
    InjectionSetup s;
    physics::InjectionProblem& p = s.problem;
    p.closed = units::dmToMetres(closed.mesh);
    p.fixed = closed.fixed;
    const double surfaceDensity = kTissueDensityKgM3 * params.tissueThicknessMm * 1e-3;  // kg/m²
    p.masses = geometry::vertexMasses(p.closed, surfaceDensity * geometry::surfaceArea(p.closed));
    p.edges = geometry::uniqueEdges(p.closed);
    p.restLengths.resize(static_cast<Eigen::Index>(p.edges.size()));
    for (std::size_t e = 0; e < p.edges.size(); ++e)
        p.restLengths[static_cast<Eigen::Index>(e)] =
            (p.closed.V.row(p.edges[e][0]) - p.closed.V.row(p.edges[e][1])).norm();
    p.stiffness = params.stiffnessNPerM;
    // The same skin on any triangulation (membrane_spring_weights.h); pbd-thesis solves the source
    // system's uniform springs, so its region.json states none.
    if (params.solver != physics::SolverKind::PbdThesis)
        p.springWeights = physics::membraneSpringWeights(p.closed.V, p.closed.F, p.edges);
    p.gravity = params.gravity ? Vec3(9.81 * params.gravityDirection.normalized()) : Vec3::Zero();
    p.density = params.gravity ? params.densityKgM3 : 0.0;  // no weight, no hydrostatic load
    s.v0M3 = geometry::signedVolume(p.closed);
    s.requestedM3 = units::cm3ToM3(params.volumeCm3);
    s.solverDeltaM3 = units::cm3ToM3(params.volumeCm3 - prepared.refinementVolumeCm3);
    p.targetVolume = s.v0M3 + s.solverDeltaM3;
    p.maxStrain = std::max(kSingleEdgeStrainGuard, params.maxStrain);
    p.hydrostaticModel = params.potentialLoad ? physics::HydrostaticModel::Potential : physics::HydrostaticModel::Column;
    addTissue(prepared, closed, params, p);
    return s;
}

Json energyJson(const InjectionSetup& setup, const Parameters& params) {
    const physics::InjectionProblem& p = setup.problem;
    Json edges = Json::array();
    for (const auto& e : p.edges) edges.push_back({e[0], e[1]});
    Json rest = Json::array();
    for (Eigen::Index i = 0; i < p.restLengths.size(); ++i) rest.push_back(p.restLengths[i]);
    Json masses = Json::array();
    for (Eigen::Index i = 0; i < p.masses.size(); ++i) masses.push_back(p.masses[i]);
    Json weights = Json::array();
    for (Eigen::Index i = 0; i < p.springWeights.size(); ++i) weights.push_back(p.springWeights[i]);
    Json bendingTris = Json::array();
    for (Eigen::Index t = 0; t < p.bendingTriangles.rows(); ++t)
        bendingTris.push_back({p.bendingTriangles(t, 0), p.bendingTriangles(t, 1), p.bendingTriangles(t, 2)});
    int deepCount = 0;
    for (Eigen::Index i = 0; i < p.deepLayerNormals.rows(); ++i) deepCount += p.deepLayerNormals.row(i).squaredNorm() > 0;
    return Json{{"description",
                 "E(x) = sum_edges k w_ij/2 (|x_i - x_j| - L_ij)^2 (w: spring_weights, Van Gelder 1998: "
                 "(2/sqrt 3) sum of the edge's triangles' rest areas / L_ij^2; none = 1) - sum_i m_i g.x_i + hydrostatic load (potential: rho |g| "
                 "int_V height dV; column: -rho g h A per vertex along g, lagged) + D/2 sum_hinges w_e |sum_j K_ej "
                 "(x_j - X_j)|^2 over bending_triangles (Bergou 2006 quadratic bending, w_e = 1/(A0+A1)) + deep "
                 "layer sum_i kappa A_i phi(-n_i.(x_i - X_i) - allowance), subject to V(x) = target_volume_m3 and "
                 "x_i = X_i for i in fixed (vertices in no triangle: the unmoved skin outside the rim); X: the "
                 "positions of region-before.ply, which holds them in the unit and frame of result.* (report.json "
                 "mesh_files), converted to metres"},
                {"units", {{"length", "m"}, {"mass", "kg"}, {"time", "s"}}},
                {"vertex_count", p.closed.vertexCount()},
                {"triangle_count", p.closed.triangleCount()},
                {"fixed", p.fixed},
                {"masses_kg", masses},
                {"edges", edges},
                {"rest_lengths_m", rest},
                {"stiffness_n_per_m", p.stiffness},
                {"spring_weights", weights},
                {"gravity_m_s2", {p.gravity.x(), p.gravity.y(), p.gravity.z()}},
                {"density_kg_m3", p.density},
                {"initial_volume_m3", setup.v0M3},
                {"target_volume_m3", p.targetVolume},
                {"solver", physics::solverName(params.solver)},
                {"tolerance", params.tolerance},
                {"max_strain_single_edge", p.maxStrain},
                {"max_strain_median", params.maxStrain},
                {"closing", params.closing == geometry::Closing::Fan ? "fan" : "double-layer"},
                {"preset", params.preset},
                {"hydrostatic_load", p.hydrostaticModel == physics::HydrostaticModel::Potential ? "potential" : "column"},
                {"bending_stiffness_n_m", p.bendingStiffness},
                {"bending_triangles", bendingTris},
                {"deep_layer_normals_count", deepCount},
                {"deep_layer_allowance_m", p.deepLayerAllowance},
                {"deep_layer_stiffness_n_m3", p.deepLayerStiffness},
                {"deep_layer_smoothing_m", p.deepLayerSmoothing}};
}

}  // namespace planner::fat_grafting
