#include "quad/quad_projection.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_meshes.h"

namespace ipvf {
namespace {

// A 3 x 3 grid of quads over [0, 1]^2, lifted off the plane: interior vertices by +0.05 in z and
// shifted in x, boundary vertices pushed out of the square by 0.02.
QuadMesh LiftedQuads() {
  QuadMesh q;
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 3; ++i) {
      const bool boundary = i == 0 || j == 0 || i == 3 || j == 3;
      Eigen::Vector3d p(i / 3.0, j / 3.0, boundary ? 0.0 : 0.05);
      if (boundary) p += 0.02 * (p - Eigen::Vector3d(0.5, 0.5, 0.0)).normalized();
      q.vertices.push_back(p);
      q.on_boundary.push_back(boundary);
    }
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      q.faces.push_back({j * 4 + i, j * 4 + i + 1, (j + 1) * 4 + i + 1, (j + 1) * 4 + i});
  q.mesh_face.assign(q.vertices.size(), -1);
  q.mesh_vertex.assign(q.vertices.size(), 7);
  return q;
}

TEST(QuadProjectionTest, VerticesLandOnTheSurfaceAndBoundaryVerticesOnItsBoundary) {
  const TriMesh plane = test::MakeGridMesh(10, 10, [](double, double) { return 0.0; });
  QuadMesh q = LiftedQuads();
  const QuadProjectionReport r = ProjectQuadsOnto(plane, plane, &q);
  EXPECT_EQ(r.vertices, 16);
  EXPECT_EQ(r.boundary_vertices, 12);
  EXPECT_EQ(r.inverted_by_projection, 0);
  EXPECT_NEAR(r.max_distance, 0.05, 1e-12);  // the interior ones moved straight down
  for (size_t v = 0; v < q.vertices.size(); ++v) {
    const Eigen::Vector3d& p = q.vertices[v];
    EXPECT_NEAR(p.z(), 0.0, 1e-12);
    EXPECT_GE(q.mesh_face[v], 0);
    EXPECT_EQ(q.mesh_vertex[v], -1);
    if (q.on_boundary[v]) {  // on the square's boundary
      const double to_edge = std::min({p.x(), 1.0 - p.x(), p.y(), 1.0 - p.y()});
      EXPECT_NEAR(to_edge, 0.0, 1e-12) << v;
    }
  }
  EXPECT_EQ(q.faces.size(), 9u);  // the connectivity is kept
}

// Through a design mesh with the same faces (a copy shrunk towards z = 0 by half, as smoothing
// would): each vertex goes to the same barycentric place on the input.
TEST(QuadProjectionTest, ThroughTheDesignCopyVerticesGoToTheSamePlaceOfTheSameFace) {
  const auto bump = [](double x, double y) { return 0.2 * std::sin(3.0 * x) * std::cos(2.0 * y); };
  const TriMesh input = test::MakeGridMesh(12, 12, bump);
  const TriMesh copy =
      test::MakeGridMesh(12, 12, [&](double x, double y) { return 0.5 * bump(x, y); });
  QuadMesh q = LiftedQuads();
  for (Eigen::Vector3d& p : q.vertices) p.z() = 0.5 * bump(p.x(), p.y());  // on the copy
  const QuadProjectionReport r = ProjectQuadsOnto(copy, input, &q);
  EXPECT_EQ(r.vertices, 16);
  for (size_t v = 0; v < q.vertices.size(); ++v) {
    const Eigen::Vector3d& p = q.vertices[v];
    // On the input, over the same (x, y) up to the grid's linear interpolation.
    EXPECT_NEAR(p.z(), bump(p.x(), p.y()), 0.02) << v;
  }
}

TEST(QuadProjectionTest, APlacementThatFoldsAQuadIsCounted) {
  // A quad whose corners all lie over one sheet except one, over a fold: a plane and a far
  // point that lands across the quad's diagonal.
  const TriMesh plane = test::MakeGridMesh(4, 4, [](double, double) { return 0.0; });
  QuadMesh q;
  q.vertices = {{0.1, 0.1, 0.0}, {0.9, 0.1, 0.0}, {0.2, 0.2, 1.0}, {0.1, 0.9, 0.0}};
  q.faces = {{0, 1, 2, 3}};
  q.on_boundary.assign(4, false);
  // Above the plane the third corner makes a convex (tilted) quad; on the plane it is reflex.
  const QuadProjectionReport r = ProjectQuadsOnto(plane, plane, &q);
  EXPECT_EQ(r.inverted_by_projection, 1);
}

}  // namespace
}  // namespace ipvf
