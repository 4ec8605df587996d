#include "quad/quad_defects.h"

#include <gtest/gtest.h>

#include <vector>

namespace ipvf {
namespace {

using Kind = QuadDefect::Kind;

// The unit cube as 6 quads, outward (counter-clockwise seen from outside): closed, chi = 2.
QuadMesh Cube() {
  QuadMesh q;
  for (int i = 0; i < 8; ++i) q.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  q.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  q.on_boundary.assign(8, false);
  return q;
}

int Kinds(const QuadDefects& d, Kind kind) {
  int n = 0;
  for (const QuadDefect& w : d.where) n += w.kind == kind;
  return n;
}

TEST(QuadDefectsTest, AClosedCubeHasNone) {
  const QuadDefects d = MeasureQuadDefects(Cube(), 2);
  EXPECT_EQ(d.Count(), 0);
  EXPECT_TRUE(d.TopologyMatches());
  EXPECT_EQ(d.euler_characteristic, 2);
  EXPECT_NEAR(d.min_scaled_jacobian, 1.0, 1e-12);
  EXPECT_TRUE(d.where.empty());
}

TEST(QuadDefectsTest, AMissingFaceIsAHoleOfFourEdges) {
  QuadMesh q = Cube();
  q.faces.pop_back();
  const QuadDefects d = MeasureQuadDefects(q, 2);
  EXPECT_EQ(d.hole_edges, 4);
  EXPECT_EQ(Kinds(d, Kind::kHoleEdge), 4);
  EXPECT_EQ(d.euler_characteristic, 1);
  EXPECT_FALSE(d.TopologyMatches());
  EXPECT_EQ(d.Count(), 5);
  // The same edges on the input's boundary (an open box) are no hole, and a box has chi 1.
  q.on_boundary = {false, true, false, true, false, true, false, true};
  const QuadDefects open = MeasureQuadDefects(q, 1);
  EXPECT_EQ(open.hole_edges, 0);
  EXPECT_EQ(open.Count(), 0);
}

TEST(QuadDefectsTest, AFoldedQuadIsInvertedAndAPolygonAwayFromTheBoundaryIsADefect) {
  QuadMesh q = Cube();
  // Move one corner of the bottom face across its diagonal: a reflex corner.
  q.vertices[3] = {0.2, 0.2, 0.0};
  const QuadDefects folded = MeasureQuadDefects(q, 2);
  EXPECT_GE(folded.inverted_quads, 1);
  EXPECT_LE(folded.min_scaled_jacobian, 0.0);
  EXPECT_EQ(Kinds(folded, Kind::kInvertedQuad), folded.inverted_quads);
  for (const QuadDefect& w : folded.where) EXPECT_LE(w.scaled_jacobian, 0.0);

  // A pentagon in the middle of a closed mesh: the top face split at a new vertex on one edge
  // between it and its neighbour would be a T-junction; here simply a top face of 5 corners with
  // a vertex that the side faces share too (still closed).
  QuadMesh penta = Cube();
  penta.vertices.emplace_back(0.5, 1.0, 1.0);  // 8: on the edge 6-7
  penta.faces[1] = {4, 5, 7, 8, 6};            // top: 5 corners
  penta.faces[3] = {2, 6, 8, 7, 3};            // the side y = 1: 5 corners too
  penta.on_boundary.push_back(false);
  const QuadDefects d = MeasureQuadDefects(penta, 2);
  EXPECT_EQ(d.interior_polygons, 2);
  EXPECT_EQ(d.boundary_polygons, 0);
  EXPECT_TRUE(d.TopologyMatches());
  EXPECT_EQ(d.Count(), 2);
}

TEST(QuadDefectsTest, AnEmptyMeshIsADefect) {
  const QuadDefects d = MeasureQuadDefects(QuadMesh(), 0);
  EXPECT_TRUE(d.empty);
  EXPECT_FALSE(d.TopologyMatches());
  EXPECT_EQ(d.Count(), 1);
}

TEST(QuadDefectsTest, ScaledJacobianOfASquareAndOfAReflexCorner) {
  EXPECT_NEAR(MinScaledJacobian({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}), 1.0, 1e-12);
  // A dart: one corner pushed inside.
  EXPECT_LT(MinScaledJacobian({{0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}}), 0.0);
  // A zero-length edge counts 0.
  EXPECT_EQ(MinScaledJacobian({{0, 0, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}}), 0.0);
}

}  // namespace
}  // namespace ipvf
