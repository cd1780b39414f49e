#pragma once
// Pure constraint kernels of PBD and XPBD (Mueller 2006; Macklin, Mueller, Chentanez 2016).
// Inputs are const, corrections are outputs (last); the stepping loop applies them. Every kernel
// returns false and leaves its outputs zero when the gradient is degenerate (zero-length edge,
// |grad V| ~ 0) or the particles cannot move (all inverse masses 0): a guard, not an error.
//
// A constraint C(p) is met by dp_i = w_i grad_i C * dlambda with
//   PBD :  dlambda = -s C / sum_j w_j |grad_j C|^2                       (s in [0,1])
//   XPBD:  dlambda = (-C - alphaTilde lambda) / (sum_j w_j |grad_j C|^2 + alphaTilde),
//          alphaTilde = compliance / dt^2, lambda accumulated over the iterations of a step.
#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::physics {

// Distance (edge spring): C = |p1 - p2| - rest. grad1 (out) = unit(p1 - p2), grad2 = -grad1.
// Returns C; grad1 is zero for a zero-length edge.
PLANNER_API double distanceConstraint(const Vec3& p1, const Vec3& p2, double rest, Vec3& grad1);

PLANNER_API bool projectDistancePbd(const Vec3& p1, const Vec3& p2, double w1, double w2, double rest,
                                    double stiffness, Vec3& dp1, Vec3& dp2);

// lambda: the value accumulated so far in this step; dlambda (out) is to be added to it.
PLANNER_API bool projectDistanceXpbd(const Vec3& p1, const Vec3& p2, double w1, double w2, double rest,
                                     double alphaTilde, double lambda, Vec3& dp1, Vec3& dp2, double& dlambda);

// Volume: C = V(p) - target over a closed mesh. p #V x 3, F #F x 3; grad (out) #V x 3. Returns C.
PLANNER_API double volumeConstraint(const Vertices& p, const Triangles& F, double target, Vertices& grad,
                                    const Vec3& origin = Vec3::Zero());

// The multiplier step of the global volume constraint, from C and grad (as volumeConstraint gives):
// invMass #V. Corrections are dp_i = invMass_i * grad_i * dlambda. alphaTilde = 0 and lambda = 0 with
// stiffness s is plain PBD (dlambda is then scaled by s). Returns false on |grad|~0.
PLANNER_API bool volumeDeltaLambda(double C, const Vertices& grad, const Eigen::VectorXd& invMass,
                                   double alphaTilde, double lambda, double stiffness, double& dlambda);

// Clamp a correction to a maximum length (guard against one bad constraint throwing a particle away).
inline void clampCorrection(Vec3& dp, double maxLength) {
    const double n = dp.norm();
    if (n > maxLength && n > 0.0) dp *= maxLength / n;
}

}  // namespace planner::physics
