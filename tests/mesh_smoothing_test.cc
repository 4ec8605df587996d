#include "mesh/mesh_smoothing.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "test_meshes.h"

namespace ipvf {
namespace {

Eigen::Vector3d Point(const TriMesh& mesh, int v) {
  const auto& p = mesh.point(mesh.vertex_handle(v));
  return {p[0], p[1], p[2]};
}

// A planar grid on [0,1]^2 with its interior vertices moved in the plane (so that only the
// cotangent weights, not uniform ones, annihilate affine functions there). The cotangent
// Laplacian of the affine coordinates vanishes at every interior vertex, so (M + t L) X = M X0
// moves only what the boundary rows drive. At the boundary the flow is not pinned: an affine
// function's Laplacian at a boundary vertex is its flux through the boundary, so the boundary
// vertices move inward, in the plane, and that displacement decays into the interior on the
// length scale sqrt(t).
TEST(MeshSmoothingTest, PlanarGridStaysPlanarAndItsInteriorBarelyMoves) {
  const int n = 30;
  const double h = 1.0 / n, t = h * h;
  TriMesh mesh = test::MakeGridMesh(n, n, [](double, double) { return 0.0; });
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.25 * h, 0.25 * h);
  for (const auto& vh : mesh.vertices()) {
    if (vh.is_boundary()) continue;
    const Eigen::Vector3d p = Point(mesh, vh.idx());
    mesh.set_point(vh, TriMesh::Point(p.x() + jitter(rng), p.y() + jitter(rng), 0.0));
  }
  TriMesh smoothed;
  std::string error;
  ASSERT_TRUE(ImplicitSmoothing(mesh, t, &smoothed, &error)) << error;
  std::vector<double> max_move(n / 2 + 1, 0.0);  // by grid distance to the boundary
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const int v = j * (n + 1) + i;
      const Eigen::Vector3d p = Point(mesh, v), q = Point(smoothed, v), d = q - p;
      EXPECT_EQ(q.z(), 0.0) << "vertex " << v;
      const int ring = std::min(std::min(i, n - i), std::min(j, n - j));
      max_move[ring] = std::max(max_move[ring], d.norm());
      if (ring != 0) continue;
      // Inward: toward the square's inside across every side the vertex lies on.
      const double inward_x = i == 0 ? d.x() : i == n ? -d.x() : 1.0;
      const double inward_y = j == 0 ? d.y() : j == n ? -d.y() : 1.0;
      EXPECT_GT(inward_x, 0.0) << "vertex " << v;
      EXPECT_GT(inward_y, 0.0) << "vertex " << v;
    }
  // Observed: 1.24 h at the boundary, then 2.4 to 3 times less per ring (about exp(-h / sqrt(t))),
  // 8.5e-5 h at ring 10; 0 exactly for z.
  EXPECT_GT(max_move[0], 0.1 * h);
  for (int r = 1; r < n / 2; ++r) EXPECT_LT(max_move[r], 0.5 * max_move[r - 1]) << "ring " << r;
  for (int r = 10; r <= n / 2; ++r) EXPECT_LT(max_move[r], 1e-3 * h) << "ring " << r;
}

// Radius r_i = |x_i| per vertex: the mean and the root-mean-square deviation from it.
void RadialStats(const TriMesh& mesh, double* mean, double* rms) {
  const int n = static_cast<int>(mesh.n_vertices());
  *mean = *rms = 0.0;
  for (int v = 0; v < n; ++v) *mean += Point(mesh, v).norm() / n;
  for (int v = 0; v < n; ++v) *rms += std::pow(Point(mesh, v).norm() - *mean, 2) / n;
  *rms = std::sqrt(*rms);
}

// The unit sphere (level-5 icosphere, mean edge h ~ 0.038) with radial bumps
// r = 1 + 0.02 cos(k theta) of wavelength lambda = 2 pi / k = 6 h, smoothed with t = 10 / k^2
// (t ~ (lambda / 2)^2). The filter 1 / (1 + t k^2) predicts the bumps drop to 1/11; the
// sphere itself, Delta X = -2 X, goes to radius 1 / (1 + 2 t) = 0.975.
TEST(MeshSmoothingTest, SphereBumpsAreDampedAsTheFilterSays) {
  const TriMesh sphere = test::MakeIcosphereMesh(5);
  double edge_sum = 0.0;
  for (const auto& eh : sphere.edges()) edge_sum += sphere.calc_edge_length(eh);
  const double h = edge_sum / sphere.n_edges();
  const double lambda = 6.0 * h, k = 2.0 * M_PI / lambda, t = 10.0 / (k * k);
  TriMesh bumpy = sphere;
  for (const auto& vh : bumpy.vertices()) {
    const Eigen::Vector3d p = Point(sphere, vh.idx());
    const Eigen::Vector3d q =
        (1.0 + 0.02 * std::cos(k * std::acos(std::clamp(p.z(), -1.0, 1.0)))) * p;
    bumpy.set_point(vh, TriMesh::Point(q.x(), q.y(), q.z()));
  }
  TriMesh smoothed, smoothed_sphere;
  std::string error;
  ASSERT_TRUE(ImplicitSmoothing(bumpy, t, &smoothed, &error)) << error;
  ASSERT_TRUE(ImplicitSmoothing(sphere, t, &smoothed_sphere, &error)) << error;
  double mean_before, bumps_before, mean_after, bumps_after, mean_sphere, floor_sphere;
  RadialStats(bumpy, &mean_before, &bumps_before);
  RadialStats(smoothed, &mean_after, &bumps_after);
  RadialStats(smoothed_sphere, &mean_sphere, &floor_sphere);
  const double filter = 1.0 / (1.0 + t * k * k);
  // Observed: bumps 1.41e-2 -> 1.63e-3 (0.116, filter 0.091: the discrete Laplacian's
  // eigenvalue at 6 edges per wavelength is a little below k^2); mean radius 0.9764
  // (1 / (1 + 2 t) = 0.9747); the smoothed plain icosphere stays round to 8e-6.
  EXPECT_LT(bumps_after, bumps_before / 5.0);
  EXPECT_GT(bumps_after / bumps_before, 0.5 * filter);
  EXPECT_LT(bumps_after / bumps_before, 2.0 * filter);
  EXPECT_GT(mean_after / mean_before, 0.97);
  EXPECT_NEAR(mean_after / mean_before, 1.0 / (1.0 + 2.0 * t), 5e-3);
  EXPECT_NEAR(mean_sphere, 1.0 / (1.0 + 2.0 * t), 1e-3);
  EXPECT_LT(floor_sphere, 0.02 * bumps_after);
}

// Only the points move: the same vertices, faces (in order, with their vertex order) and
// halfedge structure. t = 0 is the identity.
TEST(MeshSmoothingTest, KeepsConnectivityAndTZeroIsTheIdentity) {
  for (const auto& [name, mesh] : test::CurvedMeshes()) {
    SCOPED_TRACE(name);
    TriMesh smoothed;
    std::string error;
    ASSERT_TRUE(ImplicitSmoothing(mesh, 0.01, &smoothed, &error)) << error;
    ASSERT_EQ(smoothed.n_vertices(), mesh.n_vertices());
    ASSERT_EQ(smoothed.n_edges(), mesh.n_edges());
    ASSERT_EQ(smoothed.n_faces(), mesh.n_faces());
    for (const auto& fh : mesh.faces()) {
      std::vector<int> a, b;
      for (const auto& vh : fh.vertices()) a.push_back(vh.idx());
      for (const auto& vh : smoothed.fv_range(smoothed.face_handle(fh.idx())))
        b.push_back(vh.idx());
      EXPECT_EQ(a, b) << "face " << fh.idx();
    }
    for (const auto& heh : mesh.halfedges()) {
      const auto other = OpenMesh::make_smart(smoothed.halfedge_handle(heh.idx()), smoothed);
      EXPECT_EQ(other.from().idx(), heh.from().idx());
      EXPECT_EQ(other.to().idx(), heh.to().idx());
      EXPECT_EQ(other.face().idx(), heh.face().idx());
    }
    double moved = 0.0;
    for (const auto& vh : mesh.vertices())
      moved = std::max(moved, (Point(smoothed, vh.idx()) - Point(mesh, vh.idx())).norm());
    EXPECT_GT(moved, 1e-4);  // t = 0.01 does move a curved mesh

    TriMesh same;
    ASSERT_TRUE(ImplicitSmoothing(mesh, 0.0, &same, &error)) << error;
    ASSERT_EQ(same.n_vertices(), mesh.n_vertices());
    ASSERT_EQ(same.n_faces(), mesh.n_faces());
    for (const auto& vh : mesh.vertices())
      EXPECT_EQ(Point(same, vh.idx()), Point(mesh, vh.idx())) << "vertex " << vh.idx();
  }
}

}  // namespace
}  // namespace ipvf
