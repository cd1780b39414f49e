#pragma once
// numpy arrays in and out through the buffer protocol (any object exposing one: numpy 1 or 2,
// any strides), no numpy C API. Shapes as libigl's: V #V x 3 float64, F #F x 3 integer,
// points #M x 3 float64. A wrong dtype raises TypeError, a wrong shape or a value the planner
// cannot use ValueError, each naming the argument.
#include <vector>

#include <pybind11/pybind11.h>

#include "planner/mesh.h"

namespace planner::python {

namespace py = pybind11;

// #V x 3 float64, every coordinate finite.
Vertices verticesFrom(py::handle array, const char* name);
// #F x 3, any integer dtype, every index in [0, vertexCount).
Triangles trianglesFrom(py::handle array, const char* name, Eigen::Index vertexCount);
// #M x 3 float64, finite (markers, landmarks).
std::vector<Vec3> pointsFrom(py::handle array, const char* name);

py::object numpyFrom(const Vertices& V);                // float64, #V x 3
py::object numpyFrom(const Triangles& F);               // int32, #F x 3
py::object numpyFrom(const std::vector<double>& values);  // float64, #values

}  // namespace planner::python
