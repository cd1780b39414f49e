#include "planner/geometry/rigid_align_icp.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "planner/geometry/bvh.h"
#include "planner/geometry/pseudo_normals.h"
#include "planner/geometry/signed_distance_to_surface.h"

namespace planner::geometry {

namespace {
struct Pair {
    Vec3 a, b, n;
    double distance;
};

Eigen::Matrix3d rotationOf(const Vec3& omega) {
    const double angle = omega.norm();
    if (angle < 1e-300) return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix();
}
}  // namespace

IcpResult rigidAlignIcp(const TriMesh& a, const TriMesh& b, const IcpOptions& options) {
    if (a.V.rows() == 0 || b.empty()) throw std::invalid_argument("ICP needs two surfaces with triangles");
    const TriangleBvh tree(b);
    const PseudoNormals normals = pseudoNormals(b);
    const Vertices normalsA = pseudoNormals(a).vertex;
    const double diagonal = (a.V.colwise().maxCoeff() - a.V.colwise().minCoeff()).norm();
    const double tolerance = options.tolerance > 0 ? options.tolerance : 1e-6 * std::max(diagonal, 1e-300);

    std::vector<int> samples;
    for (Eigen::Index v = 0; v < a.V.rows(); ++v)
        if (options.excluded.empty() || !options.excluded[static_cast<size_t>(v)]) samples.push_back(static_cast<int>(v));
    if (options.maxSamples > 0 && static_cast<int>(samples.size()) > options.maxSamples) {
        std::vector<int> strided;
        const double step = static_cast<double>(samples.size()) / options.maxSamples;
        for (int k = 0; k < options.maxSamples; ++k) strided.push_back(samples[static_cast<size_t>(k * step)]);
        samples.swap(strided);
    }
    // Radius for turning a rotation into a displacement (the convergence test).
    const Eigen::RowVector3d centroid = a.V.colwise().mean();
    const double radius = std::max(1e-300, (a.V.rowwise() - centroid).rowwise().norm().maxCoeff());

    IcpResult result;
    result.transform = options.initial;
    std::vector<Pair> pairs;
    std::vector<double> history;  // RMS per iteration
    const double keep = std::clamp(options.keepFraction, 0.05, 1.0);
    for (int it = 0; it < options.maxIterations; ++it) {
        if (options.cancel && options.cancel->load()) {
            result.cancelled = true;
            return result;
        }
        // Rotations are linearised about A's centroid where A is now: after a landmark start that
        // may be far from A's own frame, and about a far centre every small rotation comes with a
        // large translation (its lever arm), which slows the steps and the convergence test down.
        const Vec3 centre = result.transform.apply(Vec3(centroid.transpose()));
        pairs.clear();
        for (const int v : samples) {
            const Vec3 p = result.transform.apply(Vec3(a.V.row(v).transpose()));
            const ClosestPoint cp = tree.closestPoint(p);
            bool onBoundary = false;
            const Vec3 n = pseudoNormalAt(b, normals, cp.point.triangle, cp.point.barycentric, &onBoundary);
            const Vec3 offset = p - cp.point.position;
            if (onBoundary && cp.distance > 0 && std::abs(offset.dot(n)) < 0.999 * cp.distance) continue;
            if (n.squaredNorm() == 0) continue;
            // Symmetric point-to-plane (Rusinkiewicz 2019): the mean of both surfaces' normals. With
            // B's normal alone, noise on B tilts the normals and biases the rotation (0.4° on the
            // phantom with 0.2 mm noise on B, against 0.02° with the normals of a clean surface).
            const Vec3 na = result.transform.rotation * normalsA.row(v).transpose();
            const Vec3 sum = n + na;
            const Vec3 normal = n.dot(na) > 0 && sum.squaredNorm() > 0 ? Vec3(sum.normalized()) : n;
            pairs.push_back({p, cp.point.position, normal, cp.distance});
        }
        if (pairs.size() < 6) throw std::invalid_argument("ICP: fewer than 6 point pairs overlap the other surface");
        const size_t kept = std::max<size_t>(6, static_cast<size_t>(std::ceil(keep * static_cast<double>(pairs.size()))));
        if (kept < pairs.size())
            std::nth_element(pairs.begin(), pairs.begin() + static_cast<long>(kept) - 1, pairs.end(),
                             [](const Pair& x, const Pair& y) { return x.distance < y.distance; });
        // Linearised point-to-plane: x = (omega, dt); residual r = (p - q)·n + (p x n)·omega + n·dt.
        Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
        Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero();
        double sum = 0.0;
        for (size_t k = 0; k < kept; ++k) {
            const Pair& pr = pairs[k];
            Eigen::Matrix<double, 6, 1> row;
            row << (pr.a - centre).cross(pr.n), pr.n;  // rotation about the centre: better conditioned
            const double r = (pr.a - pr.b).dot(pr.n);
            ata += row * row.transpose();
            atb -= row * r;
            sum += pr.distance * pr.distance;
        }
        result.rmsResidual = std::sqrt(sum / static_cast<double>(kept));
        result.pairsUsed = static_cast<int>(kept);
        result.iterations = it + 1;
        if (options.onIteration) options.onIteration(it + 1, result.rmsResidual);
        // A tiny ridge keeps a surface with a sliding symmetry (a plane, a cylinder) solvable.
        ata.diagonal().array() += 1e-12 * ata.trace() / 6.0;
        const Eigen::Matrix<double, 6, 1> x = ata.ldlt().solve(atb);
        const Vec3 omega = x.head<3>(), dt = x.tail<3>();
        const Eigen::Matrix3d dr = rotationOf(omega);
        // Step about the centre c: p -> dR (p - c) + c + dt.
        const RigidTransform step{dr, centre - dr * centre + dt};
        result.transform = step.after(result.transform);
        if (omega.norm() * radius + dt.norm() < tolerance) {
            result.converged = true;
            break;
        }
        // Trimmed ICP can settle into swapping a few pairs in and out, moving by a hair each
        // time: no gain in the RMS over 5 iterations is convergence too.
        history.push_back(result.rmsResidual);
        const size_t k = history.size();
        if (k > 5 && std::abs(history[k - 6] - history[k - 1]) <= 1e-6 * history[k - 6] + 1e-12 * diagonal) {
            result.converged = true;
            break;
        }
    }
    return result;
}

}  // namespace planner::geometry
