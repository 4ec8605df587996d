#include "integrate/seamless_integration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "integrate/param_measures.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;

struct MeshSetup {
  explicit MeshSetup(TriMesh m) : mesh(std::move(m)) {
    std::string error;
    EXPECT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error)) << error;
  }
  TriMesh mesh;
  MeshGeometry geometry;
};

Eigen::Vector3d Point(const TriMesh& mesh, int v) {
  const auto& p = mesh.point(mesh.vertex_handle(v));
  return {p[0], p[1], p[2]};
}

TEST(SeamlessIntegrationTest, PlanarPatchIsIntegratedExactly) {
  MeshSetup s(test::MakeGridMesh(7, 6, [](double, double) { return 0.0; }));
  auto u = [](const Eigen::Vector3d& p) { return 2.0 * p.x() + 0.1 * p.y(); };
  auto v = [](const Eigen::Vector3d& p) { return 3.0 * p.y(); };
  const FrameField field = test::GradientField(s.mesh, s.geometry, u, v);
  const IntegrationResult r = IntegrateField(s.mesh, s.geometry, field);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.singularities.vertex.empty());
  EXPECT_EQ(r.cut.num_seam_edges, 0);
  const ParamMeasures m = MeasureParameterization(s.mesh, s.geometry, r.param);
  EXPECT_EQ(m.flipped_faces, 0);
  EXPECT_LT(m.poisson_max, 1e-12);
  // u, v themselves, up to the one translation.
  const Complex t = r.param.uv[r.param.corner[0][0]] -
                    Complex(u(Point(s.mesh, r.param.vertex_of[r.param.corner[0][0]])),
                            v(Point(s.mesh, r.param.vertex_of[r.param.corner[0][0]])));
  for (size_t c = 0; c < r.param.uv.size(); ++c) {
    const Eigen::Vector3d p = Point(s.mesh, r.param.vertex_of[c]);
    EXPECT_NEAR(std::abs(r.param.uv[c] - Complex(u(p), v(p)) - t), 0.0, 1e-12);
  }
}

// An open cylinder of radius R and height H: v = arc length around it is not single-valued,
// so the cut joins the two boundary loops and the seam carries a translation of one
// (discrete) circumference with no rotation.
TEST(SeamlessIntegrationTest, CylinderIsSeamlessWithATranslationAndNoRotation) {
  const int n = 16, m = 5;
  const double R = 1.3, H = 2.0;
  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> vh((m + 1) * n);
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      vh[j * n + i] = mesh.add_vertex(TriMesh::Point(R * std::cos(a), R * std::sin(a), H * j / m));
    }
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const auto p = vh[j * n + i], q = vh[j * n + (i + 1) % n];
      const auto r = vh[(j + 1) * n + (i + 1) % n], t = vh[(j + 1) * n + i];
      mesh.add_face(p, q, r);
      mesh.add_face(p, r, t);
    }
  MeshSetup s(std::move(mesh));
  // alpha = the unit chord direction of the face's strip segment (= grad of the piecewise-linear
  // arc length), beta = grad z: counter-clockwise about the outward normal.
  FrameField field(s.geometry.num_faces());
  const double chord = 2 * R * std::sin(M_PI / n);
  for (const auto& fh : s.mesh.faces()) {
    const int f = fh.idx();
    const int i = (f / 2) % n;
    const double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n;
    const Eigen::Vector3d d =
        Eigen::Vector3d(std::cos(a1) - std::cos(a0), std::sin(a1) - std::sin(a0), 0).normalized();
    field.set(f, s.geometry.ToLocal(f, d), s.geometry.ToLocal(f, Eigen::Vector3d(0, 0, 1)));
  }
  const IntegrationResult r = IntegrateField(s.mesh, s.geometry, field);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_GT(r.cut.num_seam_edges, 0);
  const ParamMeasures pm = MeasureParameterization(s.mesh, s.geometry, r.param);
  EXPECT_EQ(pm.flipped_faces, 0);
  EXPECT_LT(pm.poisson_max, 1e-10);
  EXPECT_LT(pm.seam_mismatch, 1e-10);
  for (const SeamEdge& e : r.param.seams) {
    EXPECT_EQ(e.shift, 0);
    for (int j = 0; j < 2; ++j) {
      const Complex jump = r.param.uv[e.g_side[j]] - r.param.uv[e.f_side[j]];
      // The translation is one circumference along the combed v or u (whichever the comb chose).
      EXPECT_NEAR(std::abs(jump), n * chord, 1e-9);
    }
  }
}

// A curved closed mesh and known piecewise-linear u, v: their gradients, shuffled per face by
// random cyclic shifts of (alpha, beta, -alpha, -beta), integrate back to u, v up to one
// rotation by a multiple of pi/2 and one translation.
TEST(SeamlessIntegrationTest, RecoversKnownFunctionsFromShuffledGradients) {
  MeshSetup s(test::MakeTorusMesh(2.0, 0.8, 28, 12));
  auto u = [](const Eigen::Vector3d& p) { return p.x() + 0.2 * p.y() * p.z(); };
  auto v = [](const Eigen::Vector3d& p) { return p.y() + 0.3 * std::sin(p.z()); };
  FrameField field = test::GradientField(s.mesh, s.geometry, u, v);
  std::mt19937 rng(9);
  for (int f = 0; f < field.num_faces(); ++f) {
    const int k = static_cast<int>(rng() % 4);
    field.set(f, FrameVector(field, f, k), FrameVector(field, f, k + 1));
  }
  const IntegrationResult r = IntegrateField(s.mesh, s.geometry, field);
  ASSERT_TRUE(r.ok) << r.error;
  const ParamMeasures pm = MeasureParameterization(s.mesh, s.geometry, r.param);
  EXPECT_LT(pm.poisson_max, 1e-9);
  EXPECT_EQ(r.param.comb_mismatches, 0);
  EXPECT_EQ(r.param.cut_mesh_euler, 1);
  // Fit the rotation i^q and translation on corner 0 of face 0 and a neighbour, then check all.
  const int c0 = r.param.corner[0][0], c1 = r.param.corner[0][1];
  auto truth = [&](int c) {
    const Eigen::Vector3d p = Point(s.mesh, r.param.vertex_of[c]);
    return Complex(u(p), v(p));
  };
  const Complex rot = (r.param.uv[c1] - r.param.uv[c0]) / (truth(c1) - truth(c0));
  EXPECT_NEAR(std::abs(rot), 1.0, 1e-9);
  const int quarter = static_cast<int>(std::lround(std::arg(rot) / (M_PI / 2)));
  EXPECT_NEAR(std::abs(rot - std::polar(1.0, quarter * M_PI / 2)), 0.0, 1e-9);
  const Complex t = r.param.uv[c0] - rot * truth(c0);
  double worst = 0.0;
  for (size_t c = 0; c < r.param.uv.size(); ++c)
    worst = std::max(worst, std::abs(r.param.uv[c] - (rot * truth(c) + t)));
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace ipvf
