// Binary STL: 80-byte header, triangle count, then per triangle a normal, three corners
// (32-bit floats) and a 16-bit attribute. The header names the unit, since STL has no field for
// it; it must not begin with "solid", which readers take for ASCII STL.
#include <cmath>
#include <cstdint>

#include "byte_order.h"
#include "mesh_io_detail.h"

namespace planner::io::detail {

std::string encodeStl(const std::string& name, const TriMesh& m, const WriteOptions& o) {
    std::string header = std::string("binary STL by surgery-planner; unit: ") + unitName(o.unit);
    if (o.scale != 1.0) header += " x " + formatExact(o.scale);
    if (!o.frame.empty()) header += "; SPACE=" + o.frame;  // 3D Slicer's (and Mimics') header tag
    header.resize(80, ' ');
    std::string out = header;
    appendLittleEndian(out, static_cast<std::uint32_t>(m.F.rows()));
    out.reserve(out.size() + static_cast<std::size_t>(m.F.rows()) * 50);
    for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
        const Vec3 a = m.V.row(m.F(t, 0)).transpose();
        const Vec3 b = m.V.row(m.F(t, 1)).transpose();
        const Vec3 c = m.V.row(m.F(t, 2)).transpose();
        Vec3 normal = (b - a).cross(c - a);
        const double length = normal.norm();
        normal = length > 0 ? Vec3(normal / length) : Vec3::Zero();
        for (int k = 0; k < 3; ++k) appendLittleEndian(out, static_cast<float>(normal(k)));
        const Vec3* corners[3] = {&a, &b, &c};
        for (int corner = 0; corner < 3; ++corner)
            for (int k = 0; k < 3; ++k) {
                const auto value = static_cast<float>((*corners[corner])(k));
                if (!std::isfinite(value))
                    throw MeshFileError(name + ": vertex " + std::to_string(m.F(t, corner)) +
                                        " does not fit the 32-bit floats STL stores");
                appendLittleEndian(out, value);
            }
        appendLittleEndian(out, static_cast<std::uint16_t>(0));
    }
    return out;
}

}  // namespace planner::io::detail
