#include "planner/physics/integrators.h"

#include "planner/physics/mesh_edges.h"
#include "planner/physics/test_shapes.h"

namespace planner::physics {

const char* integratorName(Integrator i) {
    switch (i) {
        case Integrator::ExplicitEuler: return "explicit-euler";
        case Integrator::Midpoint: return "midpoint";
        case Integrator::RungeKutta4: return "rk4";
        case Integrator::Verlet: return "verlet";
        case Integrator::VelocityVerlet: return "velocity-verlet";
        case Integrator::SymplecticEuler: return "symplectic-euler";
    }
    return "?";
}

void massSpringForces(const MassSpringSystem& s, const Vertices& x, const Vertices& v, Vertices& f) {
    const Eigen::Index n = x.rows();
    f.resize(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) f.row(i) = s.mass(i) * s.gravity.transpose();
    for (size_t e = 0; e < s.springs.size(); ++e) {
        const int i = s.springs[e][0], j = s.springs[e][1];
        const Vec3 d = x.row(j) - x.row(i);
        const double l = d.norm();
        if (l < 1e-14) continue;
        const Vec3 u = d / l;
        const double relSpeed = (v.row(j) - v.row(i)).dot(u.transpose());
        const Vec3 fi = (s.stiffness * (l - s.restLength(Eigen::Index(e))) + s.springDamping * relSpeed) * u;
        f.row(i) += fi.transpose();
        f.row(j) -= fi.transpose();
    }
    if (!s.fixed.empty())
        for (Eigen::Index i = 0; i < n; ++i)
            if (s.fixed[size_t(i)]) f.row(i).setZero();
}

namespace {
Vertices accel(const MassSpringSystem& s, const Vertices& x, const Vertices& v) {
    Vertices f;
    massSpringForces(s, x, v, f);
    for (Eigen::Index i = 0; i < f.rows(); ++i) f.row(i) /= s.mass(i);
    return f;
}
}  // namespace

void integrate(MassSpringSystem& s, Integrator it, double dt) {
    Vertices& x = s.x;
    Vertices& v = s.v;
    switch (it) {
        case Integrator::ExplicitEuler: {
            const Vertices a = accel(s, x, v);
            x += dt * v;
            v += dt * a;
            break;
        }
        case Integrator::SymplecticEuler: {
            v += dt * accel(s, x, v);
            x += dt * v;
            break;
        }
        case Integrator::Midpoint: {
            const Vertices a1 = accel(s, x, v);
            const Vertices xm = x + 0.5 * dt * v, vm = v + 0.5 * dt * a1;
            const Vertices a2 = accel(s, xm, vm);
            x += dt * vm;
            v += dt * a2;
            break;
        }
        case Integrator::RungeKutta4: {
            const Vertices k1v = accel(s, x, v), k1x = v;
            const Vertices k2v = accel(s, x + 0.5 * dt * k1x, v + 0.5 * dt * k1v), k2x = v + 0.5 * dt * k1v;
            const Vertices k3v = accel(s, x + 0.5 * dt * k2x, v + 0.5 * dt * k2v), k3x = v + 0.5 * dt * k2v;
            const Vertices k4v = accel(s, x + dt * k3x, v + dt * k3v), k4x = v + dt * k3v;
            x += dt / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
            v += dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
            break;
        }
        case Integrator::Verlet: {  // Stoermer: x+ = 2x - x- + a dt^2, v from central difference
            if (s.xPrevious.rows() != x.rows()) s.xPrevious = x - dt * v;
            const Vertices a = accel(s, x, v);
            const Vertices next = 2.0 * x - s.xPrevious + dt * dt * a;
            v = (next - s.xPrevious) / (2.0 * dt);
            s.xPrevious = x;
            x = next;
            break;
        }
        case Integrator::VelocityVerlet: {
            const Vertices a = accel(s, x, v);
            x += dt * v + 0.5 * dt * dt * a;
            const Vertices vHalf = v + 0.5 * dt * a;
            v = vHalf + 0.5 * dt * accel(s, x, vHalf);
            break;
        }
    }
    if (!s.fixed.empty())  // fixed vertices keep their place whatever the scheme's rounding
        for (Eigen::Index i = 0; i < x.rows(); ++i)
            if (s.fixed[size_t(i)]) v.row(i).setZero();
}

double totalEnergy(const MassSpringSystem& s) {
    double e = 0.0;
    for (Eigen::Index i = 0; i < s.x.rows(); ++i)
        e += 0.5 * s.mass(i) * s.v.row(i).squaredNorm() - s.mass(i) * s.gravity.dot(s.x.row(i).transpose());
    for (size_t k = 0; k < s.springs.size(); ++k) {
        const double d = (s.x.row(s.springs[k][0]) - s.x.row(s.springs[k][1])).norm() - s.restLength(Eigen::Index(k));
        e += 0.5 * s.stiffness * d * d;
    }
    return e;
}

MassSpringSystem makeHangingGrid(int n, double side, double mass, double stiffness) {
    const TriMesh g = makeClothGrid(n, side, 0.0);
    MassSpringSystem s;
    s.x = g.V;
    s.v.setZero(g.V.rows(), 3);
    s.mass = Eigen::VectorXd::Constant(g.V.rows(), mass / double(g.V.rows()));
    s.fixed.assign(size_t(g.V.rows()), false);
    s.fixed[0] = s.fixed[size_t(n - 1)] = true;
    s.springs = uniqueEdges(g.F);
    s.restLength.resize(Eigen::Index(s.springs.size()));
    for (size_t e = 0; e < s.springs.size(); ++e)
        s.restLength(Eigen::Index(e)) = (g.V.row(s.springs[e][0]) - g.V.row(s.springs[e][1])).norm();
    s.stiffness = stiffness;
    return s;
}

}  // namespace planner::physics
