// Mesh independence (the thesis's test): the same markers and ΔV on a region and on its 1->4
// subdivision; the Hausdorff distance between the two results, with and without gravity.
#include <iostream>

#include "context.h"
#include "measure.h"
#include "planner/geometry/hausdorff.h"
#include "planner/physics/volume.h"
#include "problems.h"

namespace planner::bench {

void meshIndependenceSection(Context& ctx) {
    std::vector<Problem> bases;
    bases.push_back(withMaxStrain(phantomCheek({}), 50.0));
    if (!ctx.quick) {
        // About the thesis's 2375 region vertices, and ~8.4k after the subdivision (its 8417).
        if (auto p = headCheekOfSize(kThesisSmall, {})) bases.push_back(withMaxStrain(*p, 50.0));
    }
    bases.push_back(discPatch(ctx.quick ? 8 : 28, 2.0));
    Table t("Mesh independence: result on a region vs on its 1->4 subdivision (equilibrium, residual 1e-10)",
            {"problem", "gravity", "region V", "x4 region V", "Hausdorff max mm", "Hausdorff mean mm", "max displacement mm",
             "p Pa", "p (x4) Pa", "status", "status x4"});
    for (const Problem& base : bases) {
        for (bool gravity : {false, true}) {
            const Problem a = withGravity(base, gravity);
            const Problem b = subdivided(a);
            const physics::SolveResult ra = referenceSolution(a), rb = referenceSolution(b);
            const auto h = geometry::hausdorffDistance(regionSurfaceMm(a, ra.x), regionSurfaceMm(b, rb.x));
            double maxDisp = 0.0;
            for (Eigen::Index i = 0; i < ra.x.rows(); ++i)
                maxDisp = std::max(maxDisp, 1e3 * (ra.x.row(i) - a.injection.closed.V.row(i)).norm());
            t.add({base.name, gravity ? "on" : "off", num((long long)a.regionVertices), num((long long)b.regionVertices),
                   num(h.max), num(h.mean), num(maxDisp), num(ra.pressure), num(rb.pressure), physics::statusName(ra.status),
                   physics::statusName(rb.status)});
            std::cout << "." << std::flush;
        }
    }
    ctx.emit(t, "mesh-independence");
}

}  // namespace planner::bench
