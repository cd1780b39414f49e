#include "logic/transfer_vertex_attributes.h"

#include <algorithm>
#include <cmath>

#include "planner/geometry/bvh.h"

namespace planner::fat_grafting {

VertexAttributes transferVertexAttributes(const TriMesh& input, const VertexAttributes& attributes, const Vertices& madeV) {
    VertexAttributes out;
    out.textureImage = attributes.textureImage;
    const Eigen::Index nIn = input.V.rows();
    const Eigen::Index nOut = madeV.rows();
    const bool colours = attributes.colours.rows() == nIn && nIn > 0;
    const bool uv = attributes.uv.rows() == nIn && nIn > 0;
    if (!colours && !uv) return out;
    if (colours) out.colours.setConstant(nOut, 4, 255);
    if (uv) out.uv.setZero(nOut, 2);

    geometry::TriangleBvh bvh;  // built on the first vertex that needs it: an untouched model needs none
    for (Eigen::Index v = 0; v < nOut; ++v) {
        if (v < nIn && (madeV.row(v).array() == input.V.row(v).array()).all()) {
            if (colours) out.colours.row(v) = attributes.colours.row(v);
            if (uv) out.uv.row(v) = attributes.uv.row(v);
            continue;
        }
        if (bvh.empty()) bvh = geometry::TriangleBvh(input);
        const geometry::ClosestPoint c = bvh.closestPoint(madeV.row(v).transpose());
        const int t = c.point.triangle;
        if (t < 0) continue;
        const Vec3& w = c.point.barycentric;
        if (colours)
            for (int k = 0; k < 4; ++k) {
                double blend = 0;
                for (int corner = 0; corner < 3; ++corner) blend += w[corner] * attributes.colours(input.F(t, corner), k);
                out.colours(v, k) = static_cast<unsigned char>(std::clamp(std::round(blend), 0.0, 255.0));
            }
        if (uv) {
            out.uv.row(v).setZero();
            for (int corner = 0; corner < 3; ++corner) out.uv.row(v) += w[corner] * attributes.uv.row(input.F(t, corner));
        }
    }
    return out;
}

}  // namespace planner::fat_grafting
