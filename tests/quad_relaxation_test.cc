#include "quad/quad_relaxation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "mesh/closest_point.h"
#include "tests/quad_test_util.h"
#include "tests/test_meshes.h"

namespace ipvf {
namespace {

double DistanceToMesh(const TriMesh& mesh, const Eigen::Vector3d& p) {
  return (test::NearestPointOnMesh(mesh, p) - p).norm();
}

// An n x n grid of quads whose vertices are position(i, j), with mesh_face from the mesh and
// the outer ring on the boundary (fixed).
QuadMesh GridQuads(const TriMesh& mesh, int n,
                   const std::function<Eigen::Vector3d(int, int)>& position) {
  QuadMesh q;
  auto index = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      q.vertices.push_back(position(i, j));
      int face = -1;
      test::NearestPointOnMesh(mesh, q.vertices.back(), &face);
      q.mesh_face.push_back(face);
      q.mesh_vertex.push_back(-1);
      q.on_boundary.push_back(i == 0 || j == 0 || i == n || j == n);
      q.valence.push_back(4);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      q.faces.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)});
  return q;
}

// Mean |corner angle - 90 deg| and the smallest scaled Jacobian against +z of a planar quad
// mesh (positive at every corner when nothing is folded).
void PlanarQuality(const QuadMesh& q, double* angle_mean, double* min_cross) {
  double sum = 0.0;
  *min_cross = std::numeric_limits<double>::infinity();
  for (const auto& f : q.faces)
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d e1 = q.vertices[f[(k + 1) % 4]] - q.vertices[f[k]];
      const Eigen::Vector3d e2 = q.vertices[f[(k + 3) % 4]] - q.vertices[f[k]];
      sum += std::abs(std::atan2(e1.cross(e2).norm(), e1.dot(e2)) * 180.0 / M_PI - 90.0);
      *min_cross = std::min(*min_cross, e1.cross(e2).z() / (e1.norm() * e2.norm()));
    }
  *angle_mean = sum / (4.0 * q.faces.size());
}

// A square grid with its interior vertices jittered by up to 0.3 of the spacing: the square
// grid is the minimum of the corner-angle cost with this boundary, and the relaxation gets close
// to it, in the plane, without folding, with the boundary where it was.
TEST(QuadRelaxationTest, SquaresAJitteredGridInThePlane) {
  const TriMesh mesh = test::MakeGridMesh(24, 24, [](double, double) { return 0.0; });
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const int n = 8;
  const double h = 0.8 / n;
  QuadMesh quads = GridQuads(mesh, n, [&](int i, int j) {
    const bool inner = i > 0 && j > 0 && i < n && j < n;
    return Eigen::Vector3d(0.1 + h * (i + (inner ? jitter(rng) : 0.0)),
                           0.1 + h * (j + (inner ? jitter(rng) : 0.0)), 0.0);
  });
  const QuadMesh before = quads;
  double angle_before, cross_before;
  PlanarQuality(before, &angle_before, &cross_before);
  ASSERT_GT(angle_before, 8.0);
  ASSERT_GT(cross_before, 0.0);

  const QuadRelaxReport report = RelaxQuads(mesh, {}, QuadRelaxOptions(), &quads);
  double angle_after, cross_after;
  PlanarQuality(quads, &angle_after, &cross_after);
  EXPECT_LT(angle_after, 1.0) << "from " << angle_before;
  EXPECT_GT(cross_after, 0.9);
  EXPECT_NEAR(report.angle_deviation_before, angle_before, 1e-9);
  EXPECT_NEAR(report.angle_deviation_after, angle_after, 1e-9);
  EXPECT_EQ(report.fixed_vertices, 4 * n);
  EXPECT_EQ(report.free_vertices, (n - 1) * (n - 1));
  for (size_t v = 0; v < quads.vertices.size(); ++v) {
    EXPECT_NEAR(quads.vertices[v].z(), 0.0, 1e-12);
    if (quads.on_boundary[v]) {
      EXPECT_EQ(quads.vertices[v], before.vertices[v]);
    }
    // The kept triangle holds the point (ties on shared edges allowed).
    EXPECT_LT((ClosestPoint(quads.vertices[v], FaceTriangle(mesh, quads.mesh_face[v])) -
               quads.vertices[v])
                  .norm(),
              1e-12);
  }
  EXPECT_EQ(quads.faces, before.faces);

  // No sweeps: nothing moves.
  QuadMesh same = before;
  QuadRelaxOptions none;
  none.sweeps = 0;
  RelaxQuads(mesh, {}, none, &same);
  EXPECT_EQ(same.vertices, before.vertices);
}

// Vertices on a followed feature curve stay where they are; the others still move.
TEST(QuadRelaxationTest, KeepsVerticesOnFeatureEdges) {
  const TriMesh mesh = test::MakeGridMesh(24, 24, [](double, double) { return 0.0; });
  // The mesh edges on the line x = 0.5.
  std::vector<bool> feature(mesh.n_edges(), false);
  for (const auto& eh : mesh.edges()) {
    const auto a = mesh.point(eh.v0()), b = mesh.point(eh.v1());
    feature[eh.idx()] = std::abs(a[0] - 0.5) < 1e-12 && std::abs(b[0] - 0.5) < 1e-12;
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  const int n = 8;
  // Column 4 at x = 0.5 exactly (spaced along the line, jittered along it only).
  QuadMesh quads = GridQuads(mesh, n, [&](int i, int j) {
    const bool inner = i > 0 && j > 0 && i < n && j < n;
    const double x = i == 4 ? 0.5 : 0.1 + 0.1 * (i + (inner ? jitter(rng) : 0.0));
    return Eigen::Vector3d(x, 0.1 + 0.1 * (j + (inner ? jitter(rng) : 0.0)), 0.0);
  });
  // Vertex (4, 4) extracted at the input vertex (0.5, 0.5), its triangle one that touches the
  // line x = 0.5 at that corner only: it is on the feature all the same.
  const int corner = 4 * (n + 1) + 4;
  for (const auto& vh : mesh.vertices()) {
    const auto p = mesh.point(vh);
    if (std::abs(p[0] - 0.5) > 1e-12 || std::abs(p[1] - 0.5) > 1e-12) continue;
    quads.vertices[corner] = Eigen::Vector3d(0.5, 0.5, 0.0);
    quads.mesh_vertex[corner] = vh.idx();
    for (const auto& fh : vh.faces()) {
      bool touches = false;
      for (const auto& eh : fh.edges()) touches |= feature[eh.idx()];
      if (!touches) quads.mesh_face[corner] = fh.idx();
    }
  }
  ASSERT_EQ(quads.vertices[corner], Eigen::Vector3d(0.5, 0.5, 0.0));
  for (const auto& eh :
       OpenMesh::make_smart(mesh.face_handle(quads.mesh_face[corner]), mesh).edges())
    ASSERT_FALSE(feature[eh.idx()]) << "the case needs a triangle without a feature edge";
  const QuadMesh before = quads;
  const QuadRelaxReport report = RelaxQuads(mesh, feature, QuadRelaxOptions(), &quads);
  EXPECT_EQ(report.fixed_vertices, 4 * n + (n - 1));
  int moved = 0;
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) {
      const int v = j * (n + 1) + i;
      if (i == 4) {
        EXPECT_EQ(quads.vertices[v], before.vertices[v]) << "vertex on the feature moved";
      } else {
        moved += quads.vertices[v] != before.vertices[v];
      }
    }
  EXPECT_GT(moved, (n - 1) * (n - 2) / 2);
  EXPECT_LT(report.angle_deviation_after, report.angle_deviation_before);
}

// On a curved surface every vertex stays on the triangle mesh, and the corners get squarer.
TEST(QuadRelaxationTest, StaysOnACurvedSurface) {
  const double R = 1.0;
  const TriMesh mesh = test::MakeCylinderMesh(R, 2.0, 48, 24);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  const int n = 10;
  // A patch of the cylinder: angle in [-1, 1] rad, z in [-0.8, 0.8], sheared.
  QuadMesh quads = GridQuads(mesh, n, [&](int i, int j) {
    const bool inner = i > 0 && j > 0 && i < n && j < n;
    const double s = -1.0 + 0.2 * (i + (inner ? jitter(rng) : 0.0));
    const double z = -0.8 + 0.16 * (j + (inner ? jitter(rng) : 0.0));
    // The point of the triangle mesh nearest to the cylinder point.
    return test::NearestPointOnMesh(mesh, Eigen::Vector3d(R * std::cos(s), R * std::sin(s), z));
  });
  const QuadRelaxReport report = RelaxQuads(mesh, {}, QuadRelaxOptions(), &quads);
  EXPECT_LT(report.angle_deviation_after, 0.5 * report.angle_deviation_before);
  EXPECT_GT(report.min_scaled_jacobian_after, 0.5);
  for (const Eigen::Vector3d& p : quads.vertices) EXPECT_LT(DistanceToMesh(mesh, p), 1e-12);
}

}  // namespace
}  // namespace ipvf
