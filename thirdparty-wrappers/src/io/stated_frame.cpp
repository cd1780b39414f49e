// The frame 3D Slicer states in a model file (vtkMRMLModelStorageNode): "SPACE=RAS" or
// "SPACE=LPS" in a PLY comment, an OBJ comment, the STL header (binary: its 80 bytes; ASCII: the
// "solid" line) or a legacy VTK file's header line. (A VTP's is field data: vtk_io.cpp.)
#include <algorithm>

#include "mesh_io_detail.h"

namespace planner::io::detail {
namespace {

std::string frameIn(const std::string& text) {
    for (std::size_t at = text.find("SPACE="); at != std::string::npos; at = text.find("SPACE=", at + 6)) {
        const std::string value = text.substr(at + 6, 3);
        if (value == "RAS" || value == "LPS") return value;
    }
    return "";
}

std::string line(const std::string& bytes, std::size_t from) {
    const std::size_t end = bytes.find('\n', from);
    return bytes.substr(from, end == std::string::npos ? std::string::npos : end - from);
}

}  // namespace

std::string statedFrame(const std::string& bytes, const std::string& format) {
    if (format == "stl") {
        if (bytes.compare(0, 5, "solid") == 0) return frameIn(line(bytes, 0));
        return frameIn(bytes.substr(0, std::min<std::size_t>(80, bytes.size())));
    }
    if (format == "vtk") {  // line 1: "# vtk DataFile Version x.y"; line 2: the header
        const std::size_t second = bytes.find('\n');
        return second == std::string::npos ? "" : frameIn(line(bytes, second + 1));
    }
    if (format == "ply") {
        const std::size_t end = bytes.find("end_header");
        const std::string header = bytes.substr(0, end);
        for (std::size_t at = header.find("\ncomment"); at != std::string::npos; at = header.find("\ncomment", at + 1))
            if (std::string f = frameIn(line(header, at + 1)); !f.empty()) return f;
        return "";
    }
    if (format == "obj") {  // comment lines before the first vertex
        for (std::size_t at = 0; at < bytes.size();) {
            const std::string l = line(bytes, at);
            if (!l.empty() && l[0] == 'v') break;
            if (!l.empty() && l[0] == '#')
                if (std::string f = frameIn(l); !f.empty()) return f;
            at += l.size() + 1;
        }
    }
    return "";
}

Eigen::MatrixXd vertexNormalsOf(const TriMesh& m) {
    Eigen::MatrixXd n = Eigen::MatrixXd::Zero(m.V.rows(), 3);
    for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
        const Vec3 a = m.V.row(m.F(t, 0)).transpose(), b = m.V.row(m.F(t, 1)).transpose(), c = m.V.row(m.F(t, 2)).transpose();
        const Vec3 w = (b - a).cross(c - a);  // twice the area, along the normal
        for (int k = 0; k < 3; ++k) n.row(m.F(t, k)) += w.transpose();
    }
    for (Eigen::Index v = 0; v < n.rows(); ++v) {
        const double length = n.row(v).norm();
        if (length > 0) n.row(v) /= length;
    }
    return n;
}

}  // namespace planner::io::detail
