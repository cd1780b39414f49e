#include "planner/physics/bending_constraint.h"

#include <cmath>

namespace planner::physics {
namespace {

// C and sum_j w_j |grad_j C|^2 / |I3| (the scalar of the diagonal system).
bool hingeTerms(const BendingHinge& h, const std::array<Vec3, 4>& x, const std::array<Vec3, 4>& X,
                const std::array<double, 4>& w, Vec3& C, double& wg) {
    const double s = std::sqrt(h.weight);
    C.setZero();
    wg = 0.0;
    for (size_t j = 0; j < 4; ++j) {
        C += (s * h.k[j]) * (x[j] - X[j]);
        wg += w[j] * h.weight * h.k[j] * h.k[j];
    }
    return wg > 0.0 && std::isfinite(wg) && C.allFinite();
}

void corrections(const BendingHinge& h, const std::array<double, 4>& w, const Vec3& dlambda, std::array<Vec3, 4>& dp) {
    const double s = std::sqrt(h.weight);
    for (size_t j = 0; j < 4; ++j) dp[j] = (w[j] * s * h.k[j]) * dlambda;
}

}  // namespace

bool projectBendingXpbd(const BendingHinge& hinge, const std::array<Vec3, 4>& x, const std::array<Vec3, 4>& X,
                        const std::array<double, 4>& w, double alphaTilde, const Vec3& lambda,
                        std::array<Vec3, 4>& dp, Vec3& dlambda) {
    for (auto& d : dp) d.setZero();
    dlambda.setZero();
    Vec3 C;
    double wg;
    if (!hingeTerms(hinge, x, X, w, C, wg) || !(wg + alphaTilde > 0.0)) return false;
    dlambda = (-C - alphaTilde * lambda) / (wg + alphaTilde);
    corrections(hinge, w, dlambda, dp);
    return true;
}

bool projectBendingPbd(const BendingHinge& hinge, const std::array<Vec3, 4>& x, const std::array<Vec3, 4>& X,
                       const std::array<double, 4>& w, double stiffness, std::array<Vec3, 4>& dp) {
    for (auto& d : dp) d.setZero();
    Vec3 C;
    double wg;
    if (!hingeTerms(hinge, x, X, w, C, wg)) return false;
    corrections(hinge, w, (-stiffness / wg) * C, dp);
    return true;
}

}  // namespace planner::physics
