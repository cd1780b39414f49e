#include <gtest/gtest.h>

#include <cmath>

#include "numbers.h"
#include "planner/geometry/area.h"
#include "planner/geometry/hausdorff.h"
#include "planner/geometry/primitives.h"
#include "planner/geometry/subdivide_midpoint.h"
#include "planner/geometry/volume.h"
#include "planner/geometry/volume_between.h"

namespace planner::geometry {
namespace {

using planner::test::kPi;

TEST(Icosphere, CountsFollowTheFormula) {
    for (int level = 0; level <= 5; ++level) {
        const TriMesh m = icosphere(level, 1.0);
        const long f = 20L << (2 * level);
        EXPECT_EQ(m.F.rows(), f);
        EXPECT_EQ(m.V.rows(), f / 2 + 2);
        for (Eigen::Index v = 0; v < m.V.rows(); ++v) EXPECT_NEAR(m.V.row(v).norm(), 1.0, 1e-14);
    }
    EXPECT_EQ(icosphere(3, 1.0).V.rows(), 642);  // the thesis's ball
}

TEST(Icosphere, AreaAndVolumeConvergeAtSecondOrder) {
    const double r = 1.7;
    double prevArea = 0, prevVolume = 0;
    for (int level = 1; level <= 5; ++level) {
        const TriMesh m = icosphere(level, r);
        const double areaError = 4 * kPi * r * r - surfaceArea(m);
        const double volumeError = 4.0 / 3.0 * kPi * r * r * r - signedVolume(m);
        EXPECT_GT(areaError, 0);  // inscribed: always below
        EXPECT_GT(volumeError, 0);
        if (level > 1) {
            // Halving the edge quarters the error.
            EXPECT_NEAR(prevArea / areaError, 4.0, 0.35) << "level " << level;
            EXPECT_NEAR(prevVolume / volumeError, 4.0, 0.35) << "level " << level;
        }
        prevArea = areaError;
        prevVolume = volumeError;
    }
    EXPECT_LT(prevArea / (4 * kPi * r * r), 1e-3);
}

TEST(Volume, InvariantUnderTranslationAndPositiveOutward) {
    TriMesh m = icosphere(3, 1.0);
    const double v0 = signedVolume(m);
    EXPECT_GT(v0, 0);
    m.V.rowwise() += Eigen::RowVector3d(1e4, -3e4, 2e4);
    EXPECT_NEAR(signedVolume(m), v0, 1e-9 * v0);
    m.F.col(1).swap(m.F.col(2));
    EXPECT_NEAR(signedVolume(m), -v0, 1e-9 * v0);
}

TEST(FlatDisc, AreaIsExactAndNormalIsUp) {
    for (int rings : {1, 2, 5, 12}) {
        const TriMesh m = flatDisc(2.0, rings);
        const int n = 6 * rings;
        EXPECT_NEAR(surfaceArea(m), 0.5 * n * 4.0 * std::sin(2 * kPi / n), 1e-12);
        for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
            const Vec3 a = m.V.row(m.F(t, 0)), b = m.V.row(m.F(t, 1)), c = m.V.row(m.F(t, 2));
            EXPECT_GT((b - a).cross(c - a).z(), 0) << "triangle " << t;
        }
    }
}

TEST(VertexAreas, SumToTheAreaAndMassesToTheMass) {
    const TriMesh m = icosphere(2, 1.0);
    const Eigen::VectorXd a = vertexAreas(m);
    EXPECT_NEAR(a.sum(), surfaceArea(m), 1e-12);
    const Eigen::VectorXd w = vertexMasses(m, 0.286);
    EXPECT_NEAR(w.sum(), 0.286, 1e-14);
    EXPECT_TRUE((w.array() > 0).all());
    EXPECT_THROW(vertexMasses(m, -1.0), std::invalid_argument);
    EXPECT_THROW(vertexMasses(TriMesh{}, 1.0), std::invalid_argument);
}

TEST(SubdivideMidpoint, KeepsTheSurface) {
    for (const TriMesh& m : {icosphere(1, 1.0), flatDisc(1.0, 4)}) {
        const TriMesh s = subdivideMidpoint(m);
        EXPECT_EQ(s.F.rows(), 4 * m.F.rows());
        EXPECT_TRUE(s.V.topRows(m.V.rows()) == m.V);
        EXPECT_NEAR(surfaceArea(s), surfaceArea(m), 1e-12);
        EXPECT_NEAR(signedVolume(s), signedVolume(m), 1e-12);
    }
    // Euler: a closed mesh's #E = 3F/2 new vertices.
    const TriMesh ico = icosphere(0, 1.0);
    EXPECT_EQ(subdivideMidpoint(ico).V.rows(), 12 + 30);
}

TEST(Hausdorff, MeshToItsSubdivisionIsZero) {
    const TriMesh disc = flatDisc(1.0, 6);
    const HausdorffDistance h = hausdorffDistance(disc, subdivideMidpoint(disc));
    EXPECT_LT(h.max, 1e-12);
    EXPECT_LT(h.mean, 1e-12);
    const TriMesh ball = icosphere(2, 1.0);
    EXPECT_LT(hausdorffDistance(ball, subdivideMidpoint(ball)).max, 1e-12);
}

TEST(Hausdorff, OffsetSpheresMeasureTheGap) {
    const TriMesh a = icosphere(4, 1.0);
    TriMesh b = a;
    b.V *= 1.1;
    const HausdorffDistance h = hausdorffDistance(a, b);
    // The samples of the big sphere are ~0.1 from the small one (less the chordal sag).
    EXPECT_NEAR(h.max, 0.1, 0.005);
    EXPECT_NEAR(h.mean, 0.1, 0.005);
    EXPECT_THROW(hausdorffDistance(a, TriMesh{}), std::invalid_argument);
}

TEST(VolumeBetween, ScaledPatchMatchesTheDifference) {
    const TriMesh before = icosphere(3, 1.0);
    TriMesh after = before;
    after.V *= 1.2;
    EXPECT_NEAR(volumeBetween(before, after), signedVolume(after) - signedVolume(before), 1e-12);
    EXPECT_NEAR(volumeBetween(before, before), 0.0, 1e-15);
    // A flat disc lifted by a bump in the middle: the volume under the bump.
    const TriMesh disc = flatDisc(1.0, 8);
    TriMesh bump = disc;
    for (Eigen::Index v = 0; v < bump.V.rows(); ++v) bump.V(v, 2) = 1.0 - bump.V.row(v).squaredNorm();
    double expected = 0;  // the paraboloid over the polygon, by triangles (exact for the piecewise-linear bump)
    for (Eigen::Index t = 0; t < disc.F.rows(); ++t) {
        const Vec3 a = bump.V.row(bump.F(t, 0)), b = bump.V.row(bump.F(t, 1)), c = bump.V.row(bump.F(t, 2));
        expected += 0.5 * (b - a).cross(c - a).z() * (a.z() + b.z() + c.z()) / 3.0;
    }
    EXPECT_NEAR(volumeBetween(disc, bump), expected, 1e-12);
    EXPECT_NEAR(volumeBetween(disc, bump), kPi / 2, 0.03);
    TriMesh other = disc;
    other.F.row(0).reverseInPlace();
    EXPECT_THROW(volumeBetween(disc, other), std::invalid_argument);
}

}  // namespace
}  // namespace planner::geometry
