#pragma once
// What a model file may carry per vertex beside its geometry, kept apart from TriMesh so that the
// geometry kernels (which append, move and drop vertices) never hold attributes of another size.
// Each matrix has #V rows or none (0 rows = the file has no such attribute).
//   colours  #V x 4 RGBA, 0..255 (alpha 255 when the file has none)
//   uv       #V x 2 texture coordinates (u right, v up: OBJ's and OpenGL's convention)
#include <Eigen/Core>
#include <string>

namespace planner {

struct VertexAttributes {
    Eigen::Matrix<unsigned char, Eigen::Dynamic, 4, Eigen::RowMajor> colours;
    Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> uv;
    std::string textureImage;  // the image the uv index: a path as the writer should name it ("" = none)

    bool empty() const { return colours.rows() == 0 && uv.rows() == 0; }
};

}  // namespace planner
