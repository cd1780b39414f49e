#include "planner/geometry/rigid_align_landmarks.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>

namespace planner::geometry {

namespace {
// Relative size of the second-largest spread below which the points count as on one line.
constexpr double kCollinear = 1e-6;

void requireSpread(const Vertices& P, const char* which) {
    const Eigen::RowVector3d mean = P.colwise().mean();
    const Eigen::MatrixXd centred = P.rowwise() - mean;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred);
    const Eigen::Vector3d s = svd.singularValues();
    const double scale = std::max(1.0, P.cwiseAbs().maxCoeff());
    if (!(s(0) > 1e-12 * scale))
        throw std::invalid_argument(std::string("the ") + which + " landmarks are all at one place");
    if (!(s(1) > kCollinear * s(0)))
        throw std::invalid_argument(std::string("the ") + which +
                                    " landmarks lie on one line: the rotation about it is undetermined "
                                    "(place at least 3 landmarks that are not in a row)");
}
}  // namespace

LandmarkAlignment rigidAlignLandmarks(const Vertices& from, const Vertices& to) {
    if (from.rows() != to.rows())
        throw std::invalid_argument("landmark alignment needs pairs: " + std::to_string(from.rows()) + " landmarks on one model, " +
                                    std::to_string(to.rows()) + " on the other");
    if (from.rows() < 3)
        throw std::invalid_argument("landmark alignment needs at least 3 pairs (got " + std::to_string(from.rows()) + ")");
    if (!from.allFinite() || !to.allFinite()) throw std::invalid_argument("a landmark position is not a finite number");
    requireSpread(from, "first model's");
    requireSpread(to, "second model's");
    const Eigen::RowVector3d mf = from.colwise().mean(), mt = to.colwise().mean();
    const Eigen::MatrixXd a = from.rowwise() - mf, b = to.rowwise() - mt;
    const Eigen::Matrix3d h = a.transpose() * b;  // cross-covariance, 3 x 3
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) d(2, 2) = -1;  // no reflection
    LandmarkAlignment out;
    out.transform.rotation = svd.matrixV() * d * svd.matrixU().transpose();
    out.transform.translation = mt.transpose() - out.transform.rotation * mf.transpose();
    double sum = 0.0;
    for (Eigen::Index i = 0; i < from.rows(); ++i) {
        const double r = (out.transform.apply(Vec3(from.row(i).transpose())) - to.row(i).transpose()).norm();
        sum += r * r;
        out.maxResidual = std::max(out.maxResidual, r);
    }
    out.rmsResidual = std::sqrt(sum / static_cast<double>(from.rows()));
    return out;
}

}  // namespace planner::geometry
