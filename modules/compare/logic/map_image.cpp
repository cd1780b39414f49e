#include "logic/map_image.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "planner/geometry/pseudo_normals.h"
#include "planner/units.h"

namespace planner::compare {
namespace {

const Vec3 kBackground(82.0 / 255.0, 87.0 / 255.0, 110.0 / 255.0);  // the desktop's blue-grey
const Vec3 kUncovered(0.55, 0.55, 0.55);
const Vec3 kInk(1.0, 1.0, 1.0);

// 5 x 7 glyphs, a row of 5 bits each (the high bit on the left): enough for "-2.5 mm".
struct Glyph {
    char c;
    std::array<unsigned char, 7> rows;
};
constexpr Glyph kFont[] = {
    {'0', {0x0e, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0e}}, {'1', {0x04, 0x0c, 0x04, 0x04, 0x04, 0x04, 0x0e}},
    {'2', {0x0e, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1f}}, {'3', {0x1f, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0e}},
    {'4', {0x02, 0x06, 0x0a, 0x12, 0x1f, 0x02, 0x02}}, {'5', {0x1f, 0x10, 0x1e, 0x01, 0x01, 0x11, 0x0e}},
    {'6', {0x06, 0x08, 0x10, 0x1e, 0x11, 0x11, 0x0e}}, {'7', {0x1f, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0e, 0x11, 0x11, 0x0e, 0x11, 0x11, 0x0e}}, {'9', {0x0e, 0x11, 0x11, 0x0f, 0x01, 0x02, 0x0c}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0c, 0x0c}}, {'-', {0x00, 0x00, 0x00, 0x1f, 0x00, 0x00, 0x00}},
    {'+', {0x00, 0x04, 0x04, 0x1f, 0x04, 0x04, 0x00}}, {'m', {0x00, 0x00, 0x1a, 0x15, 0x15, 0x11, 0x11}},
    {' ', {0, 0, 0, 0, 0, 0, 0}},
};
constexpr int kGlyphScale = 3;  // 15 x 21 pixels a character
constexpr int kAdvance = 6 * kGlyphScale;

class Canvas {
public:
    Canvas(int w, int h) : image_{w, h, std::vector<std::uint8_t>(static_cast<size_t>(w) * static_cast<size_t>(h) * 3)} {
        fill(0, 0, w, h, kBackground);
    }
    void set(int x, int y, const Vec3& c) {
        if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) return;
        const size_t at = (static_cast<size_t>(y) * static_cast<size_t>(image_.width) + static_cast<size_t>(x)) * 3;
        for (int k = 0; k < 3; ++k) image_.rgb[at + static_cast<size_t>(k)] = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(c[k], 0.0, 1.0)));
    }
    void fill(int x0, int y0, int x1, int y1, const Vec3& c) {
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) set(x, y, c);
    }
    // `text` with its centre at x, its top at y.
    void text(const std::string& text, int x, int y) {
        int left = x - static_cast<int>(text.size()) * kAdvance / 2;
        for (const char ch : text) {
            for (const Glyph& g : kFont)
                if (g.c == ch)
                    for (int r = 0; r < 7; ++r)
                        for (int col = 0; col < 5; ++col)
                            if (g.rows[static_cast<size_t>(r)] & (0x10 >> col))
                                fill(left + col * kGlyphScale, y + r * kGlyphScale, left + (col + 1) * kGlyphScale,
                                     y + (r + 1) * kGlyphScale, kInk);
            left += kAdvance;
        }
    }
    io::RgbImage take() { return std::move(image_); }

private:
    io::RgbImage image_;
};

std::string label(double mm) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%+.1f mm", mm);
    return buffer;
}

Vec3 viewDirection(const TriMesh& mesh, const Vertices& normals, const std::vector<double>& d, const std::vector<char>& covered,
                   const std::vector<char>& inside, double range) {
    Vec3 outline = Vec3::Zero(), changed = Vec3::Zero();
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
        const size_t i = static_cast<size_t>(v);
        if (!covered[i]) continue;
        if (inside[i]) outline += normals.row(v).transpose();
        if (std::abs(d[i]) >= 0.1 * range) changed += std::abs(d[i]) * normals.row(v).transpose();
    }
    if (outline.norm() > 1e-9) return outline.normalized();
    if (changed.norm() > 1e-9) return changed.normalized();
    return Vec3::UnitZ();
}

}  // namespace

Vec3 divergingColour(double distanceMm, double rangeMm) {
    const double t = std::clamp(std::abs(distanceMm) / std::max(rangeMm, 1e-12), 0.0, 1.0);
    const double w = 1.0 - t;
    if (distanceMm < 0) return Vec3(0.13 + 0.87 * w, 0.35 + 0.65 * w, 0.85 + 0.15 * w);
    return Vec3(0.85 + 0.15 * w, 0.16 + 0.84 * w, 0.12 + 0.88 * w);
}

io::RgbImage renderDistanceMap(const TriMesh& meshDm, const std::vector<double>& d, const std::vector<char>& covered,
                               const std::vector<char>& inside, double range, const MapPicture& picture) {
    const size_t n = static_cast<size_t>(meshDm.V.rows());
    if (d.size() != n || covered.size() != n || inside.size() != n)
        throw std::invalid_argument("the map picture needs one distance, covered and inside flag per vertex");
    if (!(range > 0) || !std::isfinite(range)) throw std::invalid_argument("the map picture needs a positive colour range");
    const int W = picture.width, H = picture.viewHeight + picture.legendHeight;
    Canvas canvas(W, H);
    const TriMesh mesh{meshDm.V * kMmPerDm, meshDm.F};
    const geometry::PseudoNormals normals = geometry::pseudoNormals(mesh);

    // The camera: looking along -view, right x up on the screen.
    const Vec3 view = viewDirection(mesh, normals.vertex, d, covered, inside, range);
    Vec3 up = std::abs(view.y()) < 0.9 ? Vec3::UnitY() : Vec3::UnitZ();
    up = (up - up.dot(view) * view).normalized();
    const Vec3 right = up.cross(view);
    Eigen::MatrixX3d screen(meshDm.V.rows(), 3);  // x right, y up, z towards the viewer (mm)
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
        const Vec3 p = mesh.V.row(v).transpose();
        screen.row(v) << p.dot(right), p.dot(up), p.dot(view);
    }
    Eigen::RowVector2d lo(std::numeric_limits<double>::max(), std::numeric_limits<double>::max()), hi = -lo;
    for (Eigen::Index v = 0; v < screen.rows(); ++v)
        if (covered[static_cast<size_t>(v)]) {
            lo = lo.cwiseMin(screen.row(v).head<2>());
            hi = hi.cwiseMax(screen.row(v).head<2>());
        }
    if (!(hi.x() > lo.x())) {  // nothing covered: frame every vertex
        lo = screen.leftCols<2>().colwise().minCoeff();
        hi = screen.leftCols<2>().colwise().maxCoeff();
    }
    const double margin = 0.05;
    const double scale = (1.0 - 2.0 * margin) * std::min(W / std::max(hi.x() - lo.x(), 1e-9),
                                                         picture.viewHeight / std::max(hi.y() - lo.y(), 1e-9));
    const Eigen::RowVector2d mid = 0.5 * (lo + hi);
    auto px = [&](Eigen::Index v) {
        return Eigen::Vector2d(0.5 * W + (screen(v, 0) - mid.x()) * scale, 0.5 * picture.viewHeight - (screen(v, 1) - mid.y()) * scale);
    };

    std::vector<double> depth(static_cast<size_t>(W) * static_cast<size_t>(picture.viewHeight), -std::numeric_limits<double>::max());
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
        const int i0 = mesh.F(t, 0), i1 = mesh.F(t, 1), i2 = mesh.F(t, 2);
        const Eigen::Vector2d a = px(i0), b = px(i1), c = px(i2);
        const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
        if (std::abs(area) < 1e-12) continue;
        const bool grey = !covered[static_cast<size_t>(i0)] || !covered[static_cast<size_t>(i1)] || !covered[static_cast<size_t>(i2)];
        const double shade = 0.3 + 0.7 * std::abs(normals.face.row(t).dot(view));
        const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()})))),
                  x1 = std::min(W - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()})))),
                  y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()})))),
                  y1 = std::min(picture.viewHeight - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const Eigen::Vector2d p(x + 0.5, y + 0.5);
                const double w1 = ((p - a).x() * (c - a).y() - (p - a).y() * (c - a).x()) / area;
                const double w2 = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / area;
                const double w0 = 1.0 - w1 - w2;
                if (w0 < 0 || w1 < 0 || w2 < 0) continue;
                const double z = w0 * screen(i0, 2) + w1 * screen(i1, 2) + w2 * screen(i2, 2);
                double& there = depth[static_cast<size_t>(y) * static_cast<size_t>(W) + static_cast<size_t>(x)];
                if (z <= there) continue;
                there = z;
                const double dist = w0 * d[static_cast<size_t>(i0)] + w1 * d[static_cast<size_t>(i1)] + w2 * d[static_cast<size_t>(i2)];
                canvas.set(x, y, shade * (grey ? kUncovered : divergingColour(dist, range)));
            }
    }

    // The legend: the colour bar from -range to +range, its ends and middle labelled.
    const int barLeft = W / 10, barRight = W - W / 10, barTop = picture.viewHeight + 12, barBottom = barTop + 34;
    for (int x = barLeft; x < barRight; ++x) {
        const double value = -range + 2.0 * range * (x - barLeft + 0.5) / (barRight - barLeft);
        canvas.fill(x, barTop, x + 1, barBottom, divergingColour(value, range));
    }
    for (int x : {barLeft, (barLeft + barRight) / 2, barRight - 1}) canvas.fill(x - 1, barBottom, x + 2, barBottom + 8, kInk);
    const int textTop = barBottom + 14;
    canvas.text(label(-range), barLeft, textTop);
    canvas.text("0 mm", (barLeft + barRight) / 2, textTop);
    canvas.text(label(range), barRight, textTop);
    return canvas.take();
}

}  // namespace planner::compare
