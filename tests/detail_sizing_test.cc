#include "quad/detail_sizing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_meshes.h"

namespace ipvf {
namespace {

MeshGeometry GeometryOf(const TriMesh& mesh) {
  MeshGeometry geometry;
  std::string error;
  EXPECT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error)) << error;
  return geometry;
}

Eigen::Vector3d Centroid(const TriMesh& mesh, int f) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& vh : mesh.fv_range(mesh.face_handle(f))) {
    const auto& p = mesh.point(vh);
    c += Eigen::Vector3d(p[0], p[1], p[2]) / 3.0;
  }
  return c;
}

const std::vector<Eigen::Vector3d> kNoPoint;

// A plane has no detail: without points nothing is finer, exactly (the field is left as it is);
// around a point the quads are min_factor finer within `radius` quad edges along the dual graph
// (whose paths on this grid are at most 1.5 times the straight distance), and back to the asked
// size by spread * L * ln(min_factor) farther (give or take a face: the point's closest face).
TEST(DetailSizingTest, PlaneIsFinerOnlyAroundThePoints) {
  const TriMesh mesh = test::MakeGridMesh(40, 40, [](double, double) { return 0.0; });
  const MeshGeometry geometry = GeometryOf(mesh);
  const DetailSizingOptions options;  // radius 2, x2, spread 2
  const double quad_edge = 0.1;
  const DetailSizing none = ComputeDetailSizing(mesh, geometry, quad_edge, kNoPoint, options);
  EXPECT_EQ(none.refined_faces, 0);
  EXPECT_EQ(none.max_factor, 1.0);
  for (double s : none.factor) EXPECT_EQ(s, 1.0);

  const Eigen::Vector3d point(0.5, 0.5, 0.0);
  const DetailSizing sizing = ComputeDetailSizing(mesh, geometry, quad_edge, {point}, options);
  EXPECT_NEAR(sizing.max_factor, options.min_factor, 1e-12);
  for (int f = 0; f < geometry.num_faces(); ++f) {
    const double d = (Centroid(mesh, f) - point).norm();
    if (d <= options.radius * quad_edge / 1.5 - 0.02) {
      EXPECT_NEAR(sizing.factor[f], options.min_factor, 1e-12) << d;
    }
    if (d > options.radius * quad_edge + options.spread * quad_edge * std::log(options.min_factor) +
                0.05) {
      EXPECT_EQ(sizing.factor[f], 1.0) << d;
    }
  }
}

// A fin: z = 0.5 max(0, 1 - |x - 0.5| / 0.1), flanks of slope 5 (0.51 long), whose normals are
// 157 degrees apart across the ridge x = 0.5. With quad edge 0.1, the faces within a quad edge
// of the ridge get 157 / 60 = 2.62, and the factor falls back to 1 away from the fin, by at
// most e per `spread` quad edges along the surface.
TEST(DetailSizingTest, FinThinnerThanAQuadIsRefinedAndSpreadSlowly) {
  // Fine enough that the flanks' triangles (about 0.025 long) do not cap the factor.
  const TriMesh mesh = test::MakeGridMesh(200, 100, [](double x, double) {
    return 0.5 * std::max(0.0, 1.0 - std::abs(x - 0.5) / 0.1);
  });
  const MeshGeometry geometry = GeometryOf(mesh);
  const DetailSizingOptions options;  // 60 degrees, x3, spread 2
  const double quad_edge = 0.1;
  const double turn = 2.0 * std::atan(5.0) * 180.0 / M_PI;
  const DetailSizing sizing = ComputeDetailSizing(mesh, geometry, quad_edge, kNoPoint, options);
  EXPECT_GT(sizing.refined_faces, 0);
  EXPECT_NEAR(sizing.max_factor, turn / options.max_turn_deg, 1e-6);
  for (int f = 0; f < geometry.num_faces(); ++f) {
    const double x = std::abs(Centroid(mesh, f).x() - 0.5);
    EXPECT_GE(sizing.factor[f], 1.0);
    // On the flanks within 0.015 * 5.1 = 0.077 of the ridge along the surface.
    if (x < 0.015) {
      EXPECT_GT(sizing.factor[f], 0.95 * turn / options.max_turn_deg) << "x " << x;
    }
    // Farther than a quad edge and spread * L * ln 2.62 from the flanks: as asked.
    if (x > 0.1 + quad_edge + options.spread * quad_edge * std::log(turn / options.max_turn_deg)) {
      EXPECT_EQ(sizing.factor[f], 1.0) << "x " << x;
    }
  }
  for (const InteriorEdge& e : geometry.interior_edges) {
    const double d = (Centroid(mesh, e.f) - Centroid(mesh, e.g)).norm();
    EXPECT_LE(std::abs(std::log(sizing.factor[e.f]) - std::log(sizing.factor[e.g])),
              d / (options.spread * quad_edge) + 1e-12);
  }
}

// On the unit sphere the normal turns by the geodesic distance: within a quad edge L = 1 it turns
// by up to 1 rad (the dual graph's zig-zag paths are up to ~20% longer than geodesics, so a
// little less), so with 30 degrees allowed the quads are up to 1.9 times finer everywhere, and
// alike.
TEST(DetailSizingTest, SphereRefinedByItsTurnPerQuadEdge) {
  const TriMesh mesh = test::MakeIcosphereMesh(4);
  DetailSizingOptions options;
  options.max_turn_deg = 30.0;
  const DetailSizing sizing = ComputeDetailSizing(mesh, GeometryOf(mesh), 1.0, kNoPoint, options);
  const double expected = (180.0 / M_PI) / 30.0;
  const auto [lo, hi] = std::minmax_element(sizing.factor.begin(), sizing.factor.end());
  EXPECT_GT(*lo, 0.8 * expected);
  EXPECT_LE(*hi, expected + 1e-9);
  EXPECT_LT(*hi / *lo, 1.1);
  EXPECT_EQ(sizing.refined_faces, static_cast<int>(mesh.n_faces()));
}

// Never finer than the mesh's own edges: with the quad edge at 1.5 of the triangles', the fin
// gets at most x1.5 (noise on triangles of a quad's size is not followed).
TEST(DetailSizingTest, NeverFinerThanTheMeshEdges) {
  const TriMesh mesh = test::MakeGridMesh(
      40, 40, [](double x, double) { return 0.5 * std::max(0.0, 1.0 - std::abs(x - 0.5) / 0.05); });
  const MeshGeometry geometry = GeometryOf(mesh);
  double edge_sum = 0.0;
  int edges = 0;
  for (const auto& eh : mesh.edges()) edge_sum += mesh.calc_edge_length(eh), ++edges;
  const double quad_edge = 1.5 * edge_sum / edges;
  const DetailSizing sizing = ComputeDetailSizing(mesh, geometry, quad_edge, kNoPoint, {});
  EXPECT_GT(sizing.refined_faces, 0);
  EXPECT_LT(sizing.max_factor, 1.5) << sizing.max_factor;
}

// Without a turn limit and without points every factor is exactly 1, and ScaleField then gives
// the field's own bytes.
TEST(DetailSizingTest, NoTurnLimitAndNoPointLeavesTheFieldAlone) {
  const TriMesh mesh = test::MakeIcosphereMesh(2);
  DetailSizingOptions options;
  options.max_turn_deg = 0.0;
  const DetailSizing sizing = ComputeDetailSizing(mesh, GeometryOf(mesh), 1.0, kNoPoint, options);
  EXPECT_EQ(sizing.refined_faces, 0);
  FrameField field(static_cast<int>(mesh.n_faces()));
  for (int f = 0; f < field.num_faces(); ++f) field.set(f, {1.0, 0.5}, {-0.25, 2.0});
  const FrameField scaled = ScaleField(field, sizing.factor);
  EXPECT_EQ(scaled.data(), field.data());
  std::vector<double> twice(field.num_faces(), 2.0);
  EXPECT_EQ(ScaleField(field, twice).alpha(3), std::complex<double>(2.0, 1.0));
  EXPECT_EQ(ScaleField(field, twice).beta(3), std::complex<double>(-0.5, 4.0));
}

}  // namespace
}  // namespace ipvf
