// The problems, their sizes, the reference solve, and the analytic checks of the disc and balloon.
#include <cmath>
#include <iostream>

#include "context.h"
#include "measure.h"
#include "problems.h"

namespace planner::bench {

void problemsSection(Context& ctx) {
    std::vector<Problem> problems;
    for (int s : ctx.quick ? std::vector<int>{0} : std::vector<int>{0, 1, 2}) {
        CheekOptions c;
        c.subdivisions = s;
        if (auto p = headCheek(c)) problems.push_back(*p);
    }
    for (long long n : ctx.quick ? std::vector<long long>{} : std::vector<long long>{kThesisSmall, kThesisLarge})
        if (auto p = headCheekOfSize(n, {})) problems.push_back(*p);
    if (problems.empty()) ctx.note("The shared head scan is absent: the cheek problems are skipped.");
    problems.push_back(phantomCheek({}));
    problems.push_back(discPatch(28, 2.0));
    problems.push_back(balloon(4, 5.0));
    Table t("Problems (fan closure; springs 50 N/m; 10 kg/m2 tissue; no gravity unless -g) and their reference solve",
            {"problem", "description", "region V", "free V", "closed V", "dV cm3", "ref status", "Newton it", "ref s",
             "residual", "p Pa", "max strain", "median strain"});
    for (const Problem& p : problems) {
        const auto ref = referenceSolution(p);
        std::vector<double> strains;
        const auto& P = p.injection;
        for (Eigen::Index t0 = 0; t0 < p.patchTriangles; ++t0)
            for (int k = 0; k < 3; ++k) {
                const int a = P.closed.F(t0, k), b = P.closed.F(t0, (k + 1) % 3);
                const double L = (P.closed.V.row(a) - P.closed.V.row(b)).norm();
                if (L > 0) strains.push_back(((ref.x.row(a) - ref.x.row(b)).norm() - L) / L);
            }
        std::nth_element(strains.begin(), strains.begin() + long(strains.size() / 2), strains.end());
        t.add({p.name, p.description, num(p.regionVertices), num(p.freeVertices), num((long long)P.closed.V.rows()),
               num(p.deltaV * 1e6), physics::statusName(ref.status), num((long long)ref.iterations), num(ref.seconds),
               num(ref.residual), num(ref.pressure), num(ref.maxStrain), num(strains[strains.size() / 2])});
    }
    ctx.emit(t, "problems");

    // Analytic checks.
    Table a("Analytic checks (reference solve)", {"check", "expected", "measured", "relative difference"});
    for (int s : {3, 4}) {
        const Problem b = balloon(s, 5.0);
        const auto ref = referenceSolution(b);
        const double expected = balloonLaplacePressure(b);
        a.add({b.name + " pressure (uniform inflation / Laplace)", num(expected), num(ref.pressure),
               num(std::abs(ref.pressure - expected) / expected)});
    }
    {
        // A membrane without pre-tension (Hencky): deflection ~ p^(1/3), so p ~ ΔV^3 at small strain.
        const Problem d1 = discPatch(28, 0.25), d2 = discPatch(28, 0.5);
        const double p1 = referenceSolution(d1).pressure, p2 = referenceSolution(d2).pressure;
        const double exponent = std::log(p2 / p1) / std::log(2.0);
        a.add({"disc-r28 Hencky scaling: exponent of p against dV (0.25 -> 0.5 cm3)", "3", num(exponent),
               num(std::abs(exponent - 3.0) / 3.0)});
        const auto r1 = referenceSolution(d1);
        const double vError = std::abs(r1.volume - d1.injection.targetVolume) / d1.deltaV;
        a.add({"disc-r28 volume reached (e_V)", "0", num(vError), num(vError)});
    }
    ctx.emit(a, "analytic-checks");
}

}  // namespace planner::bench
