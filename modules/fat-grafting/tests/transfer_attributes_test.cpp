// The input's colours and texture coordinates carried to the surface a run was made from
// (issue 15): kept where a vertex stayed, blended where the refinement added or slid one.
#include <gtest/gtest.h>

#include "logic/transfer_vertex_attributes.h"

using namespace planner;

TEST(TransferVertexAttributes, MadeVerticesTakeTheBlendOfTheInputTriangleTheyLieOn) {
    // A unit square of two triangles; the made surface: the input's four vertices (vertex 3
    // slid along the surface), the diagonal's midpoint and a point a quarter across triangle 0.
    TriMesh square;
    square.V.resize(4, 3);
    square.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
    square.F.resize(2, 3);
    square.F << 0, 1, 2, 0, 2, 3;
    VertexAttributes a;
    a.colours.resize(4, 4);
    a.colours << 0, 0, 0, 255, 200, 0, 0, 255, 200, 100, 0, 255, 0, 100, 0, 255;  // r = 200 x, g = 100 y
    a.uv.resize(4, 2);
    a.uv << 0, 0, 1, 0, 1, 1, 0, 1;
    Vertices made(6, 3);
    made << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0.9, 0, 0.5, 0.5, 0, 0.75, 0.25, 0;
    const VertexAttributes out = fat_grafting::transferVertexAttributes(square, a, made);
    ASSERT_EQ(out.colours.rows(), 6);
    for (int v = 0; v < 3; ++v) EXPECT_EQ(out.colours.row(v), a.colours.row(v)) << v;  // kept, byte for byte
    EXPECT_EQ(out.colours.row(3).cast<int>(), Eigen::RowVector4i(0, 90, 0, 255));       // slid: 100 x 0.9
    EXPECT_EQ(out.colours.row(4).cast<int>(), Eigen::RowVector4i(100, 50, 0, 255));
    EXPECT_EQ(out.colours.row(5).cast<int>(), Eigen::RowVector4i(150, 25, 0, 255));
    EXPECT_NEAR(out.uv(5, 0), 0.75, 1e-12);
    EXPECT_NEAR(out.uv(5, 1), 0.25, 1e-12);
    EXPECT_EQ(out.textureImage, a.textureImage);
}

