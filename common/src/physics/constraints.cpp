#include "planner/physics/constraints.h"

#include <cmath>

#include "planner/physics/volume.h"

namespace planner::physics {

namespace {
// Below this the edge direction is noise: no correction rather than a random push.
constexpr double kTinyLength = 1e-14;
}  // namespace

double distanceConstraint(const Vec3& p1, const Vec3& p2, double rest, Vec3& grad1) {
    const Vec3 d = p1 - p2;
    const double len = d.norm();
    grad1 = len > kTinyLength ? Vec3(d / len) : Vec3::Zero();
    return len - rest;
}

bool projectDistancePbd(const Vec3& p1, const Vec3& p2, double w1, double w2, double rest, double stiffness,
                        Vec3& dp1, Vec3& dp2) {
    dp1.setZero();
    dp2.setZero();
    const double wsum = w1 + w2;
    Vec3 n;
    const double C = distanceConstraint(p1, p2, rest, n);
    if (wsum <= 0.0 || n.isZero(0.0)) return false;
    const double s = -stiffness * C / wsum;
    dp1 = (s * w1) * n;
    dp2 = (-s * w2) * n;
    return true;
}

bool projectDistanceXpbd(const Vec3& p1, const Vec3& p2, double w1, double w2, double rest, double alphaTilde,
                         double lambda, Vec3& dp1, Vec3& dp2, double& dlambda) {
    dp1.setZero();
    dp2.setZero();
    dlambda = 0.0;
    const double denom = w1 + w2 + alphaTilde;
    Vec3 n;
    const double C = distanceConstraint(p1, p2, rest, n);
    if (w1 + w2 <= 0.0 || n.isZero(0.0) || !(denom > 0.0)) return false;
    dlambda = (-C - alphaTilde * lambda) / denom;
    dp1 = (w1 * dlambda) * n;
    dp2 = (-w2 * dlambda) * n;
    return true;
}

double volumeConstraint(const Vertices& p, const Triangles& F, double target, Vertices& grad, const Vec3& origin) {
    return closedVolumeGradient(p, F, grad, origin) - target;
}

bool volumeDeltaLambda(double C, const Vertices& grad, const Eigen::VectorXd& invMass, double alphaTilde,
                       double lambda, double stiffness, double& dlambda) {
    dlambda = 0.0;
    double wg = 0.0;
    for (Eigen::Index i = 0; i < grad.rows(); ++i) wg += invMass(i) * grad.row(i).squaredNorm();
    // |grad V|^2 has units m^4: compare against the scale of the constraint itself.
    if (!(wg > 0.0) || !std::isfinite(wg)) return false;
    const double denom = wg + alphaTilde;
    dlambda = stiffness * (-C - alphaTilde * lambda) / denom;
    return std::isfinite(dlambda);
}

}  // namespace planner::physics
