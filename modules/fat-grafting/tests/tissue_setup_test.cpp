// The clinical tissue model as the module builds it (injection_setup.cpp) and the presets.
#include <gtest/gtest.h>

#include <set>

#include "logic/injection_setup.h"
#include "logic/parameters.h"
#include "logic/prepared_region.h"
#include "logic/result_builder.h"
#include "test_scenes.h"

using namespace planner;
using namespace planner::fat_grafting;

namespace {

PreparedRegion capRegion() {
    std::vector<Marker> markers;
    for (const Vec3& p : fat_grafting::test::capRing(25.0, 8)) markers.push_back({"", p});
    Parameters params;
    params.targetEdgeMm = 1.5 * 3;  // edge 4.5 mm on a 1 dm sphere
    return prepareRegion("sphere", fat_grafting::test::sphereDm(4), markers, params);
}

}  // namespace

TEST(TissueSetup, PresetsSetThePhysicalModelAndOtherKeysRefineIt) {
    const Parameters clinical = applyParameters(Parameters{}, Json::object());
    EXPECT_EQ(clinical.preset, "clinical");
    EXPECT_GT(clinical.bendingStiffnessNm, 0.0);
    EXPECT_TRUE(clinical.potentialLoad && clinical.deepLayer && clinical.clampedRim);
    const Parameters thesis = applyParameters(Parameters{}, Json{{"preset", "thesis"}, {"bending_stiffness_n_m", 2e-3}});
    EXPECT_EQ(thesis.solver, physics::SolverKind::PbdThesis);
    EXPECT_FALSE(thesis.potentialLoad || thesis.deepLayer || thesis.clampedRim);
    EXPECT_EQ(thesis.bendingStiffnessNm, 2e-3);  // the explicit key wins over the preset
    EXPECT_THROW(applyParameters(Parameters{}, Json{{"preset", "balloon"}}), ParameterError);
    EXPECT_THROW(applyParameters(Parameters{}, Json{{"hydrostatic_load", "rays"}}), ParameterError);
    // the existing keys and the round trip through toJson
    const Parameters back = applyParameters(Parameters{}, toJson(thesis));
    EXPECT_EQ(back.preset, "thesis");
    EXPECT_EQ(back.potentialLoad, thesis.potentialLoad);
    const Json keys = toJson(clinical), schema = parameterSchema();
    for (auto it = keys.begin(); it != keys.end(); ++it) EXPECT_TRUE(schema.contains(it.key())) << it.key();
}

TEST(TissueSetup, ClinicalProblemClampsTheRimWithFixedOutsideVerticesAndSolves) {
    const PreparedRegion region = capRegion();
    Parameters params = applyParameters(Parameters{}, Json{{"volume_cm3", 1.0}});
    for (auto closing : {geometry::Closing::Fan, geometry::Closing::DoubleLayer}) {
        params.closing = closing;
        const InjectionSetup s = makeInjection(region, params);
        const auto& p = s.problem;
        const auto& closed = region.closed(closing);
        ASSERT_GT(p.closed.V.rows(), closed.mesh.V.rows());  // the outside ring was appended
        std::set<int> fixed(p.fixed.begin(), p.fixed.end());
        for (Eigen::Index i = closed.mesh.V.rows(); i < p.closed.V.rows(); ++i) {
            EXPECT_TRUE(fixed.count(int(i)));
            EXPECT_EQ(p.masses(i), 0.0);
        }
        EXPECT_GT(p.bendingTriangles.rows(), region.region.triangles.size());
        EXPECT_EQ(p.hydrostaticModel, physics::HydrostaticModel::Potential);
        physics::SolveOptions o;
        const physics::SolveResult r = physics::solveInjection(p, physics::SolverKind::Equilibrium, o);
        ASSERT_EQ(r.status, physics::SolveStatus::Converged) << r.message;
        EXPECT_LE(r.iterations, 30);
        // nothing sinks by more than 0.1 mm
        double inward = 0.0;
        for (Eigen::Index i = 0; i < p.deepLayerNormals.rows(); ++i)
            if (p.deepLayerNormals.row(i).squaredNorm() > 0)
                inward = std::max(inward, -p.deepLayerNormals.row(i).dot(r.x.row(i) - p.closed.V.row(i)));
        EXPECT_LE(inward, 1e-4);
        const SimulationResult res = buildResult(region, s, r, params);
        ASSERT_TRUE(res.ok) << res.message;
        EXPECT_GT(res.report["strain"]["median"].get<double>(), 0.0);  // the double layer's copy is not counted
    }
}

// Issue 12: a run stopped at its time or iteration limit before the volume was reached is no
// result: nothing to store or export, and the report says it did not converge and why (the
// module's error event then carries exit code 3 for planner-cli). No real run stops so early
// (the volume constraint is met from the first iteration), so the solver's answer is made here.
TEST(TissueSetup, ALimitReachedBeforeTheVolumeIsNoResultAndNotConverged) {
    const PreparedRegion region = capRegion();
    const Parameters params = applyParameters(Parameters{}, Json{{"volume_cm3", 1.0}});
    const InjectionSetup s = makeInjection(region, params);
    for (auto status : {physics::SolveStatus::IterationLimit, physics::SolveStatus::TimeLimit}) {
        physics::SolveResult stopped;
        stopped.status = status;
        stopped.x = s.problem.closed.V;  // not moved: no volume injected
        stopped.iterations = 1;
        EXPECT_FALSE(acceptable(s, stopped));
        const SimulationResult res = buildResult(region, s, stopped, params);
        EXPECT_FALSE(res.ok);
        EXPECT_NE(res.message.find(std::string("did not reach the volume (") + physics::statusName(status) + ")"), std::string::npos)
            << res.message;
        EXPECT_EQ(res.report.value("converged", true), false) << res.report.dump();
        EXPECT_EQ(res.report.value("status", std::string()), physics::statusName(status));
        EXPECT_EQ(res.report.value("state", std::string()), "RESET");
    }
}
