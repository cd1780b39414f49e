// make-phantom: generates the project's own default model, a face-like phantom head, and a
// closed-curve marker loop around its left cheek, so the planner runs its main job on a machine
// without any patient scan.
//
// The head is a star-shaped radial graph: every vertex of a subdivided icosphere is pushed out
// along its own direction to r(direction) > 0. A radial graph over a closed sphere mesh cannot fold
// or self-intersect, so the result is a watertight, consistently oriented 2-manifold whatever the
// bumps do. Frame: face looks along +z, up is +y, +x is the patient's left (Slicer's L); mm.
//
//   make-phantom OUTPUT_FOLDER   writes phantom-head.ply and phantom-left-cheek.mrk.json there
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "planner/io/mesh_io.h"
#include "planner/json.h"
#include "planner/mesh.h"

namespace {

using planner::TriMesh;
using planner::Vec3;

constexpr double kPi = 3.14159265358979323846;

// Outward-oriented unit icosphere: 10 * 4^levels + 2 vertices.
TriMesh makeIcosphere(int levels) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Vec3> points = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    for (auto& p : points) p.normalize();
    std::vector<std::array<int, 3>> faces = {
        {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
        {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<int, int>, int> midpointOf;
        auto midpoint = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            auto it = midpointOf.find(key);
            if (it != midpointOf.end()) return it->second;
            points.push_back((points[a] + points[b]).normalized());
            const int index = static_cast<int>(points.size()) - 1;
            midpointOf.emplace(key, index);
            return index;
        };
        std::vector<std::array<int, 3>> finer;
        finer.reserve(faces.size() * 4);
        for (const auto& f : faces) {
            const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
            finer.push_back({f[0], ab, ca});
            finer.push_back({f[1], bc, ab});
            finer.push_back({f[2], ca, bc});
            finer.push_back({ab, bc, ca});
        }
        faces = std::move(finer);
    }
    TriMesh sphere;
    sphere.V.resize(static_cast<Eigen::Index>(points.size()), 3);
    for (std::size_t i = 0; i < points.size(); ++i) sphere.V.row(static_cast<Eigen::Index>(i)) = points[i];
    sphere.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
    for (std::size_t i = 0; i < faces.size(); ++i)
        for (int c = 0; c < 3; ++c) sphere.F(static_cast<Eigen::Index>(i), c) = faces[i][c];
    return sphere;
}

// A smooth bump (or dent, height < 0) on the head, placed by azimuth (0 = straight ahead,
// + toward the patient's left) and elevation (0 = level, + up), in radians.
struct Bump {
    double azimuth, elevation, widthAzimuth, widthElevation, heightMm;
};

const std::vector<Bump>& faceFeatures() {
    static const std::vector<Bump> features = {
        {0.0, -0.10, 0.085, 0.14, 19.0},    // nose ridge
        {0.0, -0.21, 0.07, 0.05, 5.0},      // nose tip
        {0.0, 0.20, 0.55, 0.07, 4.0},       // brow ridge
        {0.36, 0.07, 0.15, 0.08, -7.0},     // left eye socket
        {-0.36, 0.07, 0.15, 0.08, -7.0},    // right eye socket
        {0.58, -0.22, 0.20, 0.14, 8.0},     // left cheek
        {-0.58, -0.22, 0.20, 0.14, 8.0},    // right cheek
        {0.0, -0.43, 0.18, 0.04, -2.5},     // mouth line
        {0.0, -0.68, 0.22, 0.11, 10.0},     // chin
        {1.5, 0.0, 0.10, 0.16, 5.0},        // left ear
        {-1.5, 0.0, 0.10, 0.16, 5.0},       // right ear
    };
    return features;
}

// Head half-extents before the features: 150 wide, 200 tall, ~190 deep with the nose.
constexpr double kHalfWidth = 71.0, kHalfHeight = 100.0, kHalfDepth = 85.0;

double wrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

// Distance from the centre to the surface along unit direction d.
double surfaceRadius(const Vec3& d) {
    const double ellipsoid = 1.0 / std::sqrt(std::pow(d.x() / kHalfWidth, 2) + std::pow(d.y() / kHalfHeight, 2) +
                                             std::pow(d.z() / kHalfDepth, 2));
    const double azimuth = std::atan2(d.x(), d.z());
    const double elevation = std::asin(std::clamp(d.y(), -1.0, 1.0));
    double radius = ellipsoid;
    for (const Bump& b : faceFeatures()) {
        const double u = wrapAngle(azimuth - b.azimuth) / b.widthAzimuth;
        const double v = (elevation - b.elevation) / b.widthElevation;
        radius += b.heightMm * std::exp(-0.5 * (u * u + v * v));
    }
    return radius;
}

Vec3 directionOf(double azimuth, double elevation) {
    return {std::cos(elevation) * std::sin(azimuth), std::sin(elevation), std::cos(elevation) * std::cos(azimuth)};
}

// Where the ray from the centre along d meets the mesh (a radial graph: exactly one triangle).
std::optional<Vec3> hitFromCentre(const TriMesh& m, const Vec3& d) {
    for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
        const Vec3 a = m.V.row(m.F(t, 0)).transpose(), b = m.V.row(m.F(t, 1)).transpose(),
                   c = m.V.row(m.F(t, 2)).transpose();
        // Möller–Trumbore with the ray origin at 0.
        const Vec3 e1 = b - a, e2 = c - a, p = d.cross(e2);
        const double det = e1.dot(p);
        if (std::abs(det) < 1e-12) continue;
        const Vec3 s = -a;
        const double u = s.dot(p) / det;
        if (u < 0 || u > 1) continue;
        const Vec3 q = s.cross(e1);
        const double v = d.dot(q) / det;
        if (v < 0 || u + v > 1) continue;
        const double distance = e2.dot(q) / det;
        if (distance > 0) return Vec3(distance * d);
    }
    return std::nullopt;
}

planner::Json cheekLoop(const TriMesh& head) {
    // An elliptical loop of 8 markers around the left cheek's bump, roughly 4 cm across and
    // 5 cm tall on the surface, listed counter-clockwise as seen from the front.
    const Bump& cheek = faceFeatures()[5];
    const double halfAzimuth = 0.31, halfElevation = 0.28;
    planner::Json points = planner::Json::array();
    for (int i = 0; i < 8; ++i) {
        const double angle = 2.0 * kPi * i / 8.0;
        const Vec3 d = directionOf(cheek.azimuth - halfAzimuth * std::cos(angle),
                                   cheek.elevation + halfElevation * std::sin(angle));
        const auto hit = hitFromCentre(head, d);
        if (!hit) throw std::runtime_error("cheek marker ray missed the head");
        const std::string number = std::to_string(i + 1);
        points.push_back({{"id", number},
                          {"label", "C-" + number},
                          {"position", {(*hit).x(), (*hit).y(), (*hit).z()}},
                          {"selected", true},
                          {"locked", false},
                          {"visibility", true},
                          {"positionStatus", "defined"}});
    }
    planner::Json markup = {{"type", "ClosedCurve"},
                            {"coordinateSystem", "LPS"},
                            {"coordinateUnits", "mm"},
                            {"locked", false},
                            {"labelFormat", "C-%d"},
                            {"controlPoints", points}};
    return {{"@schema",
             "https://raw.githubusercontent.com/slicer/slicer/main/Modules/Loadable/Markups/Resources/"
             "Schema/markups-schema-v1.0.3.json#"},
            {"markups", planner::Json::array({markup})}};
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: make-phantom OUTPUT_FOLDER\n"
                     "writes OUTPUT_FOLDER/phantom-head.ply (mm) and phantom-left-cheek.mrk.json\n";
        return 2;
    }
    const std::string folder = argv[1];
    try {
        TriMesh head = makeIcosphere(5);
        for (Eigen::Index v = 0; v < head.V.rows(); ++v) {
            const Vec3 d = head.V.row(v).transpose();
            head.V.row(v) = (surfaceRadius(d) * d).transpose();
        }
        // The mesh is in mm; writeMesh takes decimetres and writes in the unit asked for.
        TriMesh inDecimetres = head;
        inDecimetres.V *= planner::lengthFactor(planner::LengthUnit::Millimetre, planner::LengthUnit::Decimetre);
        const std::string plyPath = folder + "/phantom-head.ply";
        planner::io::writeMesh(plyPath, inDecimetres, planner::io::MeshFormat::Ply,
                               planner::LengthUnit::Millimetre);

        // Markers are placed on the mesh as it reads back from the file, so they lie on it exactly.
        // (Read as "decimetres" so the numbers stay the file's own millimetres.)
        const TriMesh written = planner::io::readMesh(plyPath).mesh;
        const std::string markupsPath = folder + "/phantom-left-cheek.mrk.json";
        std::ofstream(markupsPath) << cheekLoop(written).dump(2) << "\n";

        const Eigen::RowVector3d lo = written.V.colwise().minCoeff(), hi = written.V.colwise().maxCoeff();
        std::printf("%s: %ld vertices, %ld triangles, extent %.1f x %.1f x %.1f mm\n", plyPath.c_str(),
                    static_cast<long>(written.V.rows()), static_cast<long>(written.F.rows()), hi.x() - lo.x(),
                    hi.y() - lo.y(), hi.z() - lo.z());
        std::printf("%s: 8 markers around the left cheek\n", markupsPath.c_str());
    } catch (const std::exception& e) {
        std::cerr << "make-phantom: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
