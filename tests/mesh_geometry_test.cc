#include "mesh/mesh_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "test_meshes.h"

namespace ipvf {
namespace {

TEST(MeshGeometryTest, FramesAreOrthonormalAndTransportIsUnit) {
  const TriMesh mesh = test::MakeTorusMesh(2.0, 0.7, 16, 9);
  MeshGeometry g;
  std::string error;
  ASSERT_TRUE(ComputeMeshGeometry(mesh, &g, &error)) << error;
  ASSERT_EQ(g.num_faces(), 16 * 9 * 2);
  EXPECT_EQ(g.interior_edges.size(), mesh.n_edges());  // closed: every edge interior
  for (int f = 0; f < g.num_faces(); ++f) {
    EXPECT_NEAR(g.face_x[f].norm(), 1.0, 1e-12);
    EXPECT_NEAR(g.face_y[f].norm(), 1.0, 1e-12);
    EXPECT_NEAR(g.face_x[f].dot(g.face_y[f]), 0.0, 1e-12);
    EXPECT_NEAR(g.face_x[f].cross(g.face_y[f]).dot(g.face_n[f]), 1.0, 1e-12);
    EXPECT_GT(g.face_area[f], 0.0);
  }
  for (const InteriorEdge& e : g.interior_edges) {
    EXPECT_NEAR(std::abs(e.constants.e_f), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(e.constants.t_fg), 1.0, 1e-12);
    // Eq. 6: the edge vector itself is transported onto itself: e_f t_fg = e_g.
    EXPECT_NEAR(std::abs(e.constants.e_f * e.constants.t_fg - e.constants.e_g), 0.0, 1e-12);
    // e_f is the 3-D edge direction in f's frame.
    const auto p0 = mesh.point(mesh.vertex_handle(e.v0)), p1 = mesh.point(mesh.vertex_handle(e.v1));
    const Eigen::Vector3d d =
        Eigen::Vector3d(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]).normalized();
    EXPECT_NEAR((g.ToWorld(e.f, e.constants.e_f) - d).norm(), 0.0, 1e-12);
    EXPECT_NEAR((g.ToWorld(e.g, e.constants.e_g) - d).norm(), 0.0, 1e-12);
  }
}

TEST(MeshGeometryTest, BoundaryEdgesCarryNoEdgeTerms) {
  const TriMesh mesh = test::MakeGridMesh(4, 3, [](double, double) { return 0.0; });
  MeshGeometry g;
  std::string error;
  ASSERT_TRUE(ComputeMeshGeometry(mesh, &g, &error));
  const int boundary = 2 * (4 + 3);
  EXPECT_EQ(static_cast<int>(g.interior_edges.size()), static_cast<int>(mesh.n_edges()) - boundary);
}

TEST(MeshGeometryTest, LocalWorldRoundTrip) {
  const TriMesh mesh = test::MakeGridMesh(3, 3, [](double x, double y) { return x * y; });
  MeshGeometry g;
  std::string error;
  ASSERT_TRUE(ComputeMeshGeometry(mesh, &g, &error));
  const std::complex<double> c(0.3, -1.7);
  for (int f = 0; f < g.num_faces(); ++f)
    EXPECT_NEAR(std::abs(g.ToLocal(f, g.ToWorld(f, c)) - c), 0.0, 1e-14);
}

TEST(ReadTriMeshTest, MissingFileAndUnknownExtensionAreErrors) {
  TriMesh mesh;
  std::string error;
  EXPECT_FALSE(ReadTriMesh("/nonexistent/bunny.obj", &mesh, &error));
  EXPECT_NE(error.find("/nonexistent/bunny.obj"), std::string::npos);
  const std::string path = testing::TempDir() + "/mesh.xyz";
  std::ofstream(path) << "1 2 3\n";
  EXPECT_FALSE(ReadTriMesh(path, &mesh, &error));
  EXPECT_NE(error.find("unknown mesh extension"), std::string::npos);
}

TEST(ReadTriMeshTest, ReadsBundledSampleInFileOrder) {
  TriMesh mesh;
  std::string error;
  ASSERT_TRUE(ReadTriMesh(std::string(IPVF_SOURCE_DIR) + "/data/inspired_mesh.obj", &mesh, &error))
      << error;
  EXPECT_EQ(mesh.n_faces(), 4288u);
  EXPECT_EQ(mesh.n_vertices(), 2244u);
}

}  // namespace
}  // namespace ipvf
