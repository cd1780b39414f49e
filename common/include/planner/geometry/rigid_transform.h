#pragma once
// A rigid motion x -> R x + t (R a proper rotation), the result of every alignment.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "planner/mesh.h"

namespace planner::geometry {

struct RigidTransform {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Vec3 translation = Vec3::Zero();

    Vec3 apply(const Vec3& x) const { return rotation * x + translation; }
    // Rows of V (#V x 3) moved.
    Vertices apply(const Vertices& V) const {
        Vertices out = (V * rotation.transpose()).rowwise() + translation.transpose();
        return out;
    }
    TriMesh apply(const TriMesh& mesh) const { return TriMesh{apply(mesh.V), mesh.F}; }
    // (this ∘ first): first, then this.
    RigidTransform after(const RigidTransform& first) const {
        return RigidTransform{rotation * first.rotation, rotation * first.translation + translation};
    }
    RigidTransform inverse() const {
        return RigidTransform{rotation.transpose(), -(rotation.transpose() * translation)};
    }
    double angleRadians() const { return Eigen::AngleAxisd(rotation).angle(); }
};

}  // namespace planner::geometry
