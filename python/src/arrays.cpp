#include "arrays.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace planner::python {
namespace {

// The buffer of `array` with its format and strides; TypeError when it has none.
py::buffer_info bufferOf(py::handle array, const char* name, const char* what) {
    if (!PyObject_CheckBuffer(array.ptr()))
        throw py::type_error(std::string(name) + " must be a numpy array (" + what + "), not " +
                             std::string(py::str(py::type::handle_of(array).attr("__name__"))));
    return py::reinterpret_borrow<py::buffer>(array).request();
}

std::string shapeText(const py::buffer_info& info) {
    std::string s = "(";
    for (std::size_t k = 0; k < info.shape.size(); ++k) s += (k ? ", " : "") + std::to_string(info.shape[k]);
    return s + (info.shape.size() == 1 ? ",)" : ")");
}

void requireRowsOf3(const py::buffer_info& info, const char* name, const char* rows) {
    if (info.ndim != 2 || info.shape[1] != 3)
        throw py::value_error(std::string(name) + " must have shape (" + rows + ", 3), not " + shapeText(info));
}

// The type character of a native-order buffer format ("d", "<d", "=d", "@l"); 0 for others.
char typeChar(const py::buffer_info& info) {
    std::string f = info.format;
    if (!f.empty() && (f[0] == '@' || f[0] == '=' || f[0] == '<')) f = f.substr(1);  // native, little-endian
    return f.size() == 1 ? f[0] : 0;
}

const char* byteAt(const py::buffer_info& info, py::ssize_t row, py::ssize_t col) {
    return static_cast<const char*>(info.ptr) + row * info.strides[0] + col * info.strides[1];
}

std::string dtypeOf(py::handle array) {
    if (py::hasattr(array, "dtype")) return std::string(py::str(array.attr("dtype")));
    return "format '" + py::reinterpret_borrow<py::buffer>(array).request().format + "'";
}

Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> float64Rows(py::handle array, const char* name, const char* rows) {
    const py::buffer_info info = bufferOf(array, name, (std::string(rows) + " x 3 float64").c_str());
    if (typeChar(info) != 'd' || info.itemsize != 8)
        throw py::type_error(std::string(name) + " must have dtype float64, not " + dtypeOf(array) + " (use " + name +
                             ".astype(numpy.float64))");
    requireRowsOf3(info, name, rows);
    Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> out(info.shape[0], 3);
    for (py::ssize_t r = 0; r < info.shape[0]; ++r)
        for (py::ssize_t c = 0; c < 3; ++c) {
            double v;
            std::memcpy(&v, byteAt(info, r, c), sizeof v);
            if (!std::isfinite(v))
                throw py::value_error(std::string(name) + "[" + std::to_string(r) + "] has a " + (std::isnan(v) ? "NaN" : "infinite") +
                                      " coordinate");
            out(r, c) = v;
        }
    return out;
}

py::object emptyArray(py::ssize_t rows, py::ssize_t cols, const char* dtype) {
    py::object shape = cols > 0 ? py::object(py::make_tuple(rows, cols)) : py::object(py::make_tuple(rows));
    return py::module_::import("numpy").attr("empty")(shape, py::arg("dtype") = dtype);
}

void fill(py::object& array, const void* data, std::size_t bytes) {
    py::buffer_info info = py::reinterpret_borrow<py::buffer>(array).request(true);
    if (bytes) std::memcpy(info.ptr, data, bytes);
}

}  // namespace

Vertices verticesFrom(py::handle array, const char* name) {
    Vertices V = float64Rows(array, name, "#V");
    if (V.rows() < 3) throw py::value_error(std::string(name) + " has " + std::to_string(V.rows()) + " vertices: a mesh needs at least 3");
    return V;
}

std::vector<Vec3> pointsFrom(py::handle array, const char* name) {
    const auto rows = float64Rows(array, name, "#M");
    std::vector<Vec3> out;
    for (Eigen::Index r = 0; r < rows.rows(); ++r) out.push_back(rows.row(r).transpose());
    return out;
}

Triangles trianglesFrom(py::handle array, const char* name, Eigen::Index vertexCount) {
    const py::buffer_info info = bufferOf(array, name, "#F x 3 integer");
    const char t = typeChar(info);
    const std::string signedTypes = "bhilq", unsignedTypes = "BHILQ";
    const bool isSigned = t && signedTypes.find(t) != std::string::npos;
    const bool isUnsigned = t && unsignedTypes.find(t) != std::string::npos;
    if ((!isSigned && !isUnsigned) || info.itemsize < 1 || info.itemsize > 8)
        throw py::type_error(std::string(name) + " must have an integer dtype, not " + dtypeOf(array) + " (use " + name +
                             ".astype(numpy.int64))");
    requireRowsOf3(info, name, "#F");
    if (info.shape[0] == 0) throw py::value_error(std::string(name) + " has no triangles");
    Triangles F(info.shape[0], 3);
    for (py::ssize_t r = 0; r < info.shape[0]; ++r)
        for (py::ssize_t c = 0; c < 3; ++c) {
            const char* at = byteAt(info, r, c);
            long double index = 0;  // wide enough for any 64-bit value, signed or not
            if (isSigned) {
                std::int64_t v = 0;
                switch (info.itemsize) {
                case 1: { std::int8_t x; std::memcpy(&x, at, 1); v = x; break; }
                case 2: { std::int16_t x; std::memcpy(&x, at, 2); v = x; break; }
                case 4: { std::int32_t x; std::memcpy(&x, at, 4); v = x; break; }
                default: std::memcpy(&v, at, 8);
                }
                index = static_cast<long double>(v);
            } else {
                std::uint64_t v = 0;
                std::memcpy(&v, at, static_cast<std::size_t>(info.itemsize));  // little-endian: the low bytes
                index = static_cast<long double>(v);
            }
            if (index < 0 || index >= static_cast<long double>(vertexCount))
                throw py::value_error(std::string(name) + "[" + std::to_string(r) + "] refers to vertex " +
                                      std::to_string(static_cast<long long>(index)) + ", but there are " +
                                      std::to_string(vertexCount) + " vertices");
            F(r, c) = static_cast<int>(index);
        }
    return F;
}

py::object numpyFrom(const Vertices& V) {
    py::object a = emptyArray(V.rows(), 3, "float64");
    fill(a, V.data(), static_cast<std::size_t>(V.size()) * sizeof(double));
    return a;
}

py::object numpyFrom(const Triangles& F) {
    py::object a = emptyArray(F.rows(), 3, "int32");
    fill(a, F.data(), static_cast<std::size_t>(F.size()) * sizeof(int));
    return a;
}

py::object numpyFrom(const std::vector<double>& values) {
    py::object a = emptyArray(static_cast<py::ssize_t>(values.size()), 0, "float64");
    fill(a, values.data(), values.size() * sizeof(double));
    return a;
}

}  // namespace planner::python
