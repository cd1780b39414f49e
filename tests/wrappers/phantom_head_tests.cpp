// The project's own default model: it must load and be a closed, consistently oriented
// 2-manifold with positive volume, since region closing and volume measurement rely on that.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "planner/io/mesh_io.h"
#include "planner/json.h"
#include "test_paths.h"

namespace planner::io {
namespace {

TriMesh phantomInMillimetres() {
    // Read as decimetres so the numbers stay the file's own millimetres.
    return readMesh(test::phantomHead()).mesh;
}

TEST(PhantomHead, LoadsStatesMillimetresAndHasTheAdvertisedSize) {
    const ImportedMesh phantom = readMesh(test::phantomHead());
    ASSERT_TRUE(phantom.statedUnit.has_value());
    EXPECT_EQ(*phantom.statedUnit, LengthUnit::Millimetre);
    EXPECT_GE(phantom.mesh.vertexCount(), 10000);
    EXPECT_LE(phantom.mesh.vertexCount(), 20000);
    const Eigen::RowVector3d extent = phantom.mesh.V.colwise().maxCoeff() - phantom.mesh.V.colwise().minCoeff();
    EXPECT_NEAR(extent.x(), 150.0, 15.0);  // width
    EXPECT_NEAR(extent.y(), 200.0, 15.0);  // height
    EXPECT_NEAR(extent.z(), 190.0, 15.0);  // depth, with the nose
    // The face (nose tip) looks along +z.
    Eigen::Index front = 0;
    phantom.mesh.V.col(2).maxCoeff(&front);
    EXPECT_LT(std::abs(phantom.mesh.V(front, 0)), 5.0);
}

TEST(PhantomHead, IsWatertightConsistentlyOrientedManifold) {
    const TriMesh m = phantomInMillimetres();
    // Each directed edge once; its reverse exactly once: every edge has two triangles that
    // traverse it in opposite directions.
    std::map<std::pair<int, int>, int> directed;
    for (Eigen::Index t = 0; t < m.F.rows(); ++t)
        for (int c = 0; c < 3; ++c) ++directed[{m.F(t, c), m.F(t, (c + 1) % 3)}];
    std::size_t problems = 0;
    for (const auto& [edge, count] : directed) {
        const auto reverse = directed.find({edge.second, edge.first});
        if (count != 1 || reverse == directed.end() || reverse->second != 1) ++problems;
    }
    EXPECT_EQ(problems, 0u);
    // Closed genus-0 surface: V - E + F = 2, and every vertex is used.
    const auto edges = static_cast<Eigen::Index>(directed.size() / 2);
    EXPECT_EQ(m.V.rows() - edges + m.F.rows(), 2);
    std::vector<bool> used(static_cast<std::size_t>(m.V.rows()), false);
    for (Eigen::Index t = 0; t < m.F.rows(); ++t)
        for (int c = 0; c < 3; ++c) used[static_cast<std::size_t>(m.F(t, c))] = true;
    EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
}

TEST(PhantomHead, HasPositiveVolumeOfAHead) {
    const TriMesh m = phantomInMillimetres();
    double sixVolume = 0;
    for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
        const Vec3 a = m.V.row(m.F(t, 0)), b = m.V.row(m.F(t, 1)), c = m.V.row(m.F(t, 2));
        sixVolume += a.dot(b.cross(c));
    }
    const double litres = sixVolume / 6.0 * 1e-6;
    EXPECT_GT(litres, 2.0);  // an ellipsoid 150 x 200 x 170 mm holds 2.7 L
    EXPECT_LT(litres, 4.0);
}

// Distance from p to triangle abc's plane when p projects inside it, else infinity.
double distanceIfOver(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 n = (b - a).cross(c - a).normalized();
    const Vec3 q = p - n * n.dot(p - a);
    const auto inside = [&](const Vec3& u, const Vec3& v) { return (v - u).cross(q - u).dot(n) >= -1e-9; };
    if (!inside(a, b) || !inside(b, c) || !inside(c, a)) return std::numeric_limits<double>::infinity();
    return std::abs(n.dot(p - a));
}

TEST(PhantomHead, CheekMarkersLieOnTheLeftCheekInALoop) {
    const TriMesh m = phantomInMillimetres();
    std::ifstream in(test::sourceDir() + "/resources/models/phantom-left-cheek.mrk.json");
    ASSERT_TRUE(in) << "phantom-left-cheek.mrk.json missing";
    const Json doc = Json::parse(in);
    const Json& markup = doc.at("markups").at(0);
    EXPECT_EQ(markup.at("type"), "ClosedCurve");
    EXPECT_EQ(markup.at("coordinateUnits"), "mm");
    const Json& points = markup.at("controlPoints");
    ASSERT_EQ(points.size(), 8u);
    Vec3 centre = Vec3::Zero();
    std::vector<Vec3> positions;
    for (const Json& point : points) {
        const Vec3 p(point.at("position")[0].get<double>(), point.at("position")[1].get<double>(),
                     point.at("position")[2].get<double>());
        double nearest = std::numeric_limits<double>::infinity();
        for (Eigen::Index t = 0; t < m.F.rows(); ++t)
            nearest = std::min(nearest, distanceIfOver(p, m.V.row(m.F(t, 0)), m.V.row(m.F(t, 1)), m.V.row(m.F(t, 2))));
        EXPECT_LT(nearest, 1e-6) << point.at("label") << " is off the surface";
        positions.push_back(p);
        centre += p / 8.0;
    }
    EXPECT_GT(centre.x(), 20.0);  // the patient's left is +x
    EXPECT_GT(centre.z(), 40.0);  // on the face side
    // Consecutive markers are neighbours: the loop does not cross itself.
    for (std::size_t i = 0; i < 8; ++i) {
        const double next = (positions[i] - positions[(i + 1) % 8]).norm();
        EXPECT_GT(next, 8.0);
        EXPECT_LT(next, 25.0);
    }
}

}  // namespace
}  // namespace planner::io
