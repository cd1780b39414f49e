#include "planner/geometry/mirror_plane.h"

#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace planner::geometry {

Vertices reflectPoints(const Vertices& V, const Plane& plane) {
    Vertices out = V;
    for (Eigen::Index i = 0; i < V.rows(); ++i) out.row(i) = plane.reflect(V.row(i).transpose()).transpose();
    return out;
}

TriMesh reflectMesh(const TriMesh& mesh, const Plane& plane) {
    TriMesh out{reflectPoints(mesh.V, plane), mesh.F};
    out.F.col(1).swap(out.F.col(2));
    return out;
}

Plane mirrorPlaneFromLandmarks(const Vertices& left, const Vertices& right) {
    if (left.rows() != right.rows() || left.rows() == 0)
        throw std::invalid_argument("the mirror plane needs pairs of symmetric landmarks, as many on each side");
    Vec3 direction = Vec3::Zero(), middle = Vec3::Zero();
    for (Eigen::Index i = 0; i < left.rows(); ++i) {
        const Vec3 d = (left.row(i) - right.row(i)).transpose();
        if (d.norm() > 0) direction += d.normalized();
        middle += 0.5 * (left.row(i) + right.row(i)).transpose();
    }
    if (!(direction.norm() > 1e-9))
        throw std::invalid_argument("the symmetric landmark pairs give no left-right direction");
    Plane plane;
    plane.normal = direction.normalized();
    plane.offset = plane.normal.dot(middle / static_cast<double>(left.rows()));
    return plane;
}

MirrorPlaneFit mirrorPlaneAutomatic(const TriMesh& mesh, const Vec3& axis, IcpOptions options) {
    if (mesh.empty()) throw std::invalid_argument("the mirror plane needs a model with triangles");
    const Vec3 centroid = mesh.V.colwise().mean().transpose();
    Vec3 n = axis;
    if (!(n.norm() > 0)) {
        const Eigen::MatrixXd centred = mesh.V.rowwise() - centroid.transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(centred.transpose() * centred);
        n = pca.eigenvectors().col(0);  // smallest eigenvalue first
    }
    Plane first;
    first.normal = n.normalized();
    first.offset = first.normal.dot(centroid);
    const TriMesh reflected = reflectMesh(mesh, first);
    // Vertex i of the reflection is the mirror image of vertex i: exclude both where asked.
    MirrorPlaneFit fit;
    fit.icp = rigidAlignIcp(reflected, mesh, options);
    // x -> R (S0 x) + t with S0 x = H x + 2 offset n0, H = I - 2 n0 n0ᵀ.
    const Eigen::Matrix3d h = Eigen::Matrix3d::Identity() - 2.0 * first.normal * first.normal.transpose();
    const Eigen::Matrix3d linear = fit.icp.transform.rotation * h;
    const Vec3 shift = fit.icp.transform.rotation * (2.0 * first.offset * first.normal) + fit.icp.transform.translation;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (linear + linear.transpose()));
    Vec3 normal = eig.eigenvectors().col(0);  // most negative eigenvalue (≈ -1)
    if (normal.dot(first.normal) < 0) normal = -normal;
    fit.plane.normal = normal;
    fit.plane.offset = 0.5 * normal.dot(shift);
    return fit;
}

}  // namespace planner::geometry
