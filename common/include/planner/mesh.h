#pragma once
// The one mesh type every tier shares. Shapes follow libigl's convention:
//   V  #V x 3 double, one vertex per row (row-major so a row is contiguous xyz and the
//      whole block can cross the module ABI as a flat array);
//   F  #F x 3 int, one counter-clockwise (outward) triangle per row, 0-based indices into V.
#include <Eigen/Core>
#include <Eigen/Geometry>  // Vec3::cross, used by nearly every geometry function

namespace planner {

using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Vec3 = Eigen::Vector3d;

struct TriMesh {
    Vertices V;
    Triangles F;

    Eigen::Index vertexCount() const { return V.rows(); }
    Eigen::Index triangleCount() const { return F.rows(); }
    bool empty() const { return V.rows() == 0 || F.rows() == 0; }
};

}  // namespace planner
