#include "logic/injection_setup.h"

#include <algorithm>

#include "logic/unit_conversion.h"
#include "planner/geometry/area.h"
#include "planner/geometry/edges.h"
#include "planner/geometry/volume.h"

namespace planner::fat_grafting {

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
    p.gravity = params.gravity ? Vec3(9.81 * params.gravityDirection.normalized()) : Vec3::Zero();
    p.density = params.gravity ? params.densityKgM3 : 0.0;  // no weight, no hydrostatic load
    s.v0M3 = geometry::signedVolume(p.closed);
    s.requestedM3 = units::cm3ToM3(params.volumeCm3);
    s.solverDeltaM3 = units::cm3ToM3(params.volumeCm3 - prepared.refinementVolumeCm3);
    p.targetVolume = s.v0M3 + s.solverDeltaM3;
    p.maxStrain = std::max(kSingleEdgeStrainGuard, params.maxStrain);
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
    return Json{{"description",
                 "E(x) = sum_edges k/2 (|x_i - x_j| - L_ij)^2 - sum_i m_i g.x_i - hydrostatic work (rho g h A per "
                 "vertex along g), subject to V(x) = target_volume_m3 and x_i = X_i for i in fixed; positions in "
                 "region-before.ply (metres)"},
                {"units", {{"length", "m"}, {"mass", "kg"}, {"time", "s"}}},
                {"vertex_count", p.closed.vertexCount()},
                {"triangle_count", p.closed.triangleCount()},
                {"fixed", p.fixed},
                {"masses_kg", masses},
                {"edges", edges},
                {"rest_lengths_m", rest},
                {"stiffness_n_per_m", p.stiffness},
                {"gravity_m_s2", {p.gravity.x(), p.gravity.y(), p.gravity.z()}},
                {"density_kg_m3", p.density},
                {"initial_volume_m3", setup.v0M3},
                {"target_volume_m3", p.targetVolume},
                {"solver", physics::solverName(params.solver)},
                {"tolerance", params.tolerance},
                {"max_strain_single_edge", p.maxStrain},
                {"max_strain_median", params.maxStrain},
                {"closing", params.closing == geometry::Closing::Fan ? "fan" : "double-layer"}};
}

}  // namespace planner::fat_grafting
