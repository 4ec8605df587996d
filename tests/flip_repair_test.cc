// The flip repair after rounding: folded faces are unfolded by moving the
// free vertices around them; fixed (singular) vertices and seam transitions stay.
#include "quad/flip_repair.h"

#include <gtest/gtest.h>

#include <cmath>

#include "integrate/param_measures.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;

struct GridMap {
  GridMap() : mesh(test::MakeGridMesh(10, 10, [](double x, double y) { return 0.2 * x * y; })) {
    std::string error;
    EXPECT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error)) << error;
    const FrameField field = test::GradientField(
        mesh, geometry, [](const Eigen::Vector3d& q) { return 10.0 * q.x(); },
        [](const Eigen::Vector3d& q) { return 10.0 * q.y(); });
    integration = IntegrateField(mesh, geometry, field);
    EXPECT_TRUE(integration.ok) << integration.error;
  }
  // The vertex nearest (x, y).
  int VertexAt(double x, double y) const {
    int best = 0;
    double d = HUGE_VAL;
    for (const auto& vh : mesh.vertices()) {
      const auto& p = mesh.point(vh);
      const double e = std::hypot(p[0] - x, p[1] - y);
      if (e < d) d = e, best = vh.idx();
    }
    return best;
  }
  TriMesh mesh;
  MeshGeometry geometry;
  IntegrationResult integration;
};

int Flips(const TriMesh& mesh, const MeshGeometry& geometry, const Parameterization& p) {
  return MeasureParameterization(mesh, geometry, p).flipped_faces;
}

TEST(FlipRepairTest, ADraggedVertexIsPutBack) {
  GridMap g;
  Parameterization p = g.integration.param;
  ASSERT_EQ(Flips(g.mesh, g.geometry, p), 0);
  // Drag an interior vertex across its neighbours: its ring folds over.
  const int v = g.VertexAt(0.5, 0.5);
  for (size_t c = 0; c < p.uv.size(); ++c)
    if (p.vertex_of[c] == v) p.uv[c] += Complex(2.5, 1.5);
  const int folded = Flips(g.mesh, g.geometry, p);
  ASSERT_GT(folded, 0);
  const std::vector<bool> fixed(g.mesh.n_vertices(), false);
  const FlipRepairReport r = RepairFlips(g.mesh, g.geometry, fixed, FlipRepairOptions(), &p);
  EXPECT_EQ(r.flips_before, folded);
  EXPECT_EQ(r.flips_after, 0);
  EXPECT_EQ(Flips(g.mesh, g.geometry, p), 0);
  // Nothing to fix: the same map, untouched.
  const Parameterization before = p;
  const FlipRepairReport again = RepairFlips(g.mesh, g.geometry, fixed, FlipRepairOptions(), &p);
  EXPECT_EQ(again.rounds, 0);
  for (size_t c = 0; c < p.uv.size(); ++c) EXPECT_EQ(p.uv[c], before.uv[c]);
}

TEST(FlipRepairTest, FixedVerticesStayAndTheOthersMoveAroundThem) {
  // A fixed vertex dragged one and a half quads away (as rounding moves a singular vertex): its
  // neighbours follow it, and it stays exactly where it was put.
  GridMap g;
  Parameterization p = g.integration.param;
  const int v = g.VertexAt(0.4, 0.6);
  std::vector<bool> fixed(g.mesh.n_vertices(), false);
  fixed[v] = true;
  std::vector<Complex> target;
  for (size_t c = 0; c < p.uv.size(); ++c)
    if (p.vertex_of[c] == v) p.uv[c] += Complex(1.2, -0.9);
  for (size_t c = 0; c < p.uv.size(); ++c) target.push_back(p.uv[c]);
  ASSERT_GT(Flips(g.mesh, g.geometry, p), 0);
  const FlipRepairReport r = RepairFlips(g.mesh, g.geometry, fixed, FlipRepairOptions(), &p);
  EXPECT_EQ(r.flips_after, 0);
  EXPECT_GT(r.moved_vertices, 0);
  for (size_t c = 0; c < p.uv.size(); ++c)
    if (p.vertex_of[c] == v) {
      EXPECT_EQ(p.uv[c], target[c]);
    }
}

TEST(FlipRepairTest, WhatCannotBeUnfoldedIsCounted) {
  // Two fixed neighbours on the same point: the faces on their edge have zero area whatever
  // the third vertex does.
  GridMap g;
  Parameterization p = g.integration.param;
  const int a = g.VertexAt(0.5, 0.5), b = g.VertexAt(0.6, 0.5);
  ASSERT_NE(a, b);
  Complex at_a;
  for (size_t c = 0; c < p.uv.size(); ++c)
    if (p.vertex_of[c] == a) at_a = p.uv[c];
  for (size_t c = 0; c < p.uv.size(); ++c)
    if (p.vertex_of[c] == b) p.uv[c] = at_a;
  std::vector<bool> fixed(g.mesh.n_vertices(), false);
  fixed[a] = fixed[b] = true;
  const FlipRepairReport r = RepairFlips(g.mesh, g.geometry, fixed, FlipRepairOptions(), &p);
  EXPECT_GE(r.flips_before, 2);
  EXPECT_EQ(r.flips_after, 2);
  EXPECT_EQ(Flips(g.mesh, g.geometry, p), 2);
}

}  // namespace
}  // namespace ipvf
