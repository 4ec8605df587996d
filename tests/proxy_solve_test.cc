// The proxy solve (src/pipeline/proxy_solve.h) and its parts: the closest-triangle grid, the
// decimated copy, the field resampled between two meshes of one surface, and the pipeline with
// a proxy on a mesh much finer than the quads asked for.
#include "pipeline/proxy_solve.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include "field/field_resample.h"
#include "mesh/mesh_decimation.h"
#include "mesh/triangle_grid.h"
#include "quad_test_util.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

Eigen::Vector3d Point(const TriMesh& mesh, OpenMesh::VertexHandle v) {
  const auto& p = mesh.point(v);
  return {p[0], p[1], p[2]};
}

int EulerCharacteristic(const TriMesh& mesh) {
  return static_cast<int>(mesh.n_vertices()) - static_cast<int>(mesh.n_edges()) +
         static_cast<int>(mesh.n_faces());
}

TEST(TriangleGridTest, ClosestFaceIsTheBruteForceOne) {
  // Points inside the torus' bounding box and up to its size outside it.
  const TriMesh torus = test::MakeTorusMesh(1.0, 0.3, 40, 16);
  const TriangleGrid grid(torus);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d p(coordinate(rng), coordinate(rng), 0.4 * coordinate(rng));
    int face = -1;
    const double best = (test::NearestPointOnMesh(torus, p, &face) - p).squaredNorm();
    const TriangleGrid::Hit hit = grid.Closest(p);
    ASSERT_GE(hit.face, 0);
    EXPECT_NEAR(hit.squared_distance, best, 1e-12) << p.transpose();
    EXPECT_NEAR((hit.point - p).squaredNorm(), best, 1e-12);
  }
  // A point on the surface: distance 0.
  const auto v = torus.vertex_handle(5);
  EXPECT_NEAR(grid.Closest(Point(torus, v)).squared_distance, 0.0, 1e-24);
}

TEST(MeshDecimationTest, CopyHasTheTargetFacesAndTheSameTopology) {
  const TriMesh torus = test::MakeTorusMesh(1.0, 0.3, 60, 24);  // 2880 faces, genus 1
  TriMesh coarse;
  std::string error;
  ASSERT_TRUE(DecimateMesh(torus, 720, &coarse, &error)) << error;
  EXPECT_LE(coarse.n_faces(), 722u);
  EXPECT_GE(coarse.n_faces(), 700u);
  EXPECT_EQ(EulerCharacteristic(coarse), 0);
  MeshGeometry geometry;
  EXPECT_TRUE(ComputeMeshGeometry(coarse, &geometry, &error)) << error;
  // Every vertex of the copy is one of the torus' (collapses keep one end).
  const TriangleGrid grid(torus);
  for (const auto& vh : coarse.vertices())
    EXPECT_LT(grid.Closest(Point(coarse, vh)).squared_distance, 1e-20);
}

TEST(FieldResampleTest, ConstantFieldOnAPlaneIsKept) {
  // On a plane the projection changes nothing: a constant field resampled to a decimated copy
  // and back is the same field, face for face.
  const TriMesh plane = test::MakeGridMesh(24, 24, [](double, double) { return 0.0; });
  TriMesh coarse;
  std::string error;
  ASSERT_TRUE(DecimateMesh(plane, 200, &coarse, &error)) << error;
  MeshGeometry g_plane, g_coarse;
  ASSERT_TRUE(ComputeMeshGeometry(plane, &g_plane, &error));
  ASSERT_TRUE(ComputeMeshGeometry(coarse, &g_coarse, &error));
  const Eigen::Vector3d a(1.0, 0.5, 0.0), b(-0.2, 1.0, 0.0);
  FrameField field(g_plane.num_faces());
  for (int f = 0; f < g_plane.num_faces(); ++f)
    field.set(f, g_plane.ToLocal(f, a), g_plane.ToLocal(f, b));
  int repaired = -1;
  const FrameField there =
      ResampleField(g_plane, field, g_coarse, ClosestFaces(TriangleGrid(plane), coarse), &repaired);
  EXPECT_EQ(repaired, 0);
  const FrameField back =
      ResampleField(g_coarse, there, g_plane, ClosestFaces(TriangleGrid(coarse), plane), &repaired);
  EXPECT_EQ(repaired, 0);
  for (int f = 0; f < g_plane.num_faces(); ++f) {
    EXPECT_LT((g_plane.ToWorld(f, back.alpha(f)) - a).norm(), 1e-12);
    EXPECT_LT((g_plane.ToWorld(f, back.beta(f)) - b).norm(), 1e-12);
  }
}

// The pipeline as `ipvf --target_quads=N --proxy_faces_per_quad=F --proxy_min_faces=100
// [--quads_on_proxy=false]` runs it (F = 0: no proxy); the test meshes are small, hence the
// smaller proxy floor.
void RunWithProxy(const std::string& path, long target_quads, double faces_per_quad, FieldRun* run,
                  bool quads_on_proxy = true) {
  test::RunAsTheTool(path, target_quads, run, [&](PipelineOptions* options) {
    options->proxy.faces_per_quad = faces_per_quad;
    options->proxy.min_faces = 100;
    options->quads_on_proxy = quads_on_proxy;
  });
}

std::string WriteMesh(const TriMesh& mesh, const std::string& name) {
  const std::string path = ::testing::TempDir() + "/" + name + ".obj";
  EXPECT_TRUE(OpenMesh::IO::write_mesh(mesh, path, OpenMesh::IO::Options::Default, 17));
  return path;
}

// A bumpy sphere of 5120 faces asked for 100 quads: 51 faces a quad, so a proxy of about 400.
TEST(ProxySolveTest, QuadsAreMadeOnTheProxyAndPlacedOnTheMesh) {
  const std::string path =
      WriteMesh(test::MakeBumpySphereMesh(4, 0.08, 20.0), "ipvf_proxy_bumpy_sphere");
  FieldRun run;
  ASSERT_NO_FATAL_FAILURE(RunWithProxy(path, 100, 4.0, &run));
  const ProxyResult& p = run.proxy;
  ASSERT_TRUE(p.used) << p.skipped;
  EXPECT_TRUE(run.quads_on_proxy);
  EXPECT_NEAR(static_cast<double>(p.mesh.n_faces()), static_cast<double>(p.target_faces), 4.0);
  EXPECT_NEAR(static_cast<double>(p.target_faces), 400.0, 60.0);
  EXPECT_TRUE(p.solve.stopping_test_met);
  // No solve on the mesh: the run's field and map are the proxy's.
  EXPECT_EQ(run.solve.report.total_accepted_steps, p.solve.report.total_accepted_steps);
  EXPECT_EQ(&ResultsMesh(run), &run.proxy.mesh);
  EXPECT_EQ(run.on_mesh.field.num_faces(), static_cast<int>(p.mesh.n_faces()));
  EXPECT_EQ(run.on_mesh.integration.singularities.index_sum, 8);  // Poincare-Hopf on a sphere
  EXPECT_EQ(run.on_mesh.measures.flipped_faces, 0);
  // The quads: about as many as asked, closed, and every vertex on the input's surface.
  EXPECT_TRUE(run.quad.report.IsPureQuadMesh());
  EXPECT_EQ(run.quad.defects.Count(), 0);
  EXPECT_EQ(test::EulerCharacteristic(run.quad.quads), 2);
  EXPECT_NEAR(run.quad.report.quads, 100, 30);
  for (const Eigen::Vector3d& q : run.quad.quads.vertices)
    EXPECT_LT((test::NearestPointOnMesh(run.input.mesh, q) - q).norm(), 1e-9);
  EXPECT_EQ(run.quad.projection.vertices, static_cast<int>(run.quad.quads.vertices.size()));
}

TEST(ProxySolveTest, WithTheQuadsOnTheMeshItsSolveStartsFromTheProxyAndEndsCurlFree) {
  const std::string path =
      WriteMesh(test::MakeBumpySphereMesh(4, 0.08, 20.0), "ipvf_proxy_bumpy_sphere_mesh");
  FieldRun run;
  ASSERT_NO_FATAL_FAILURE(RunWithProxy(path, 100, 4.0, &run, /*quads_on_proxy=*/false));
  const ProxyResult& p = run.proxy;
  ASSERT_TRUE(p.used) << p.skipped;
  EXPECT_FALSE(run.quads_on_proxy);
  EXPECT_EQ(p.solve.integration.singularities.index_sum, 8);
  EXPECT_LT(p.w_smooth_next, SolverOptions().w_smooth);
  // The mesh's own test, on the mesh: no flip, Poisson error below the paper's threshold, and
  // a pure quad mesh with the sphere's index sum.
  EXPECT_EQ(run.on_mesh.measures.flipped_faces, 0);
  EXPECT_LT(run.on_mesh.measures.poisson_mean, 1e-3);
  EXPECT_EQ(run.on_mesh.integration.singularities.index_sum, 8);
  EXPECT_TRUE(run.quad.report.IsPureQuadMesh());
  EXPECT_NEAR(run.quad.report.quads, 100, 30);
  // The proxy saves iterations on the mesh: the same run without it needs more.
  FieldRun direct;
  ASSERT_NO_FATAL_FAILURE(RunWithProxy(path, 100, 0.0, &direct, /*quads_on_proxy=*/false));
  EXPECT_FALSE(direct.proxy.used);
  EXPECT_TRUE(direct.proxy.skipped.empty());
  std::printf("bumpy sphere: %d iterations on the mesh after %d on the proxy, %d without it\n",
              run.solve.report.total_accepted_steps, p.solve.report.total_accepted_steps,
              direct.solve.report.total_accepted_steps);
  EXPECT_LT(run.solve.report.total_accepted_steps, direct.solve.report.total_accepted_steps);
}

FieldInputs QuadInputs(const std::string& path, int target_quads) {
  FieldInputs inputs;
  inputs.mesh_path = path;
  inputs.target_quads = target_quads;
  return inputs;
}

// PrepareField on `inputs`, then the proxy stage with 4 faces per quad and at least 100 faces.
ProxyResult ProxyFor(const FieldInputs& inputs, FieldRun* run) {
  std::string error;
  EXPECT_TRUE(PrepareField(inputs, run, &error)) << error;
  ProxyOptions proxy;
  proxy.faces_per_quad = 4.0;
  proxy.min_faces = 100;
  return SolveOnProxy(proxy, SolverOptions(), StoppingTest(), inputs, run->input, run->constraints,
                      DomainOf(run->input, run->constraints, run->initial), run->initial, nullptr);
}

// The whole quad run on the cube with its edges followed: made on the proxy, the quads' vertices
// on the proxy's chains are placed on the cube's edges, so every edge of the cube is covered by
// quad edges.
TEST(ProxySolveTest, QuadsFollowTheKeptSharpEdges) {
  const std::string path = WriteMesh(test::MakeCubeMesh(20), "ipvf_proxy_cube_quads");
  FieldRun run;
  ASSERT_NO_FATAL_FAILURE(test::RunAsTheTool(path, 96, &run, [](PipelineOptions* options) {
    options->inputs.features.sharp_angle_deg = 30.0;
    options->proxy.faces_per_quad = 4.0;
    options->proxy.min_faces = 100;
  }));
  ASSERT_TRUE(run.proxy.used) << run.proxy.skipped;
  EXPECT_TRUE(run.quads_on_proxy);
  EXPECT_EQ(run.proxy.features.chains.size(), 12u);
  EXPECT_GT(run.quad.projection.feature_vertices, 0);
  // The mesh's initial field is exact on the cube, and so is the proxy's start once its labels
  // match the proxy's constraints: no singularity beyond the cube's 8 corners.
  EXPECT_EQ(run.proxy.singularities_proxy, 8);
  EXPECT_LE(run.proxy.solve.report.total_accepted_steps, 10);
  EXPECT_EQ(test::EulerCharacteristic(run.quad.quads), 2);
  // Points along the 12 edges of [0, 1]^3, each near a quad edge.
  const QuadMesh& q = run.quad.quads;
  auto distance_to_quad_edges = [&](const Eigen::Vector3d& p) {
    double best = INFINITY;
    for (const auto& f : q.faces)
      for (size_t k = 0; k < f.size(); ++k) {
        const Eigen::Vector3d a = q.vertices[f[k]], b = q.vertices[f[(k + 1) % f.size()]];
        const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        best = std::min(best, (a + t * (b - a) - p).norm());
      }
    return best;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int corner = 0; corner < 4; ++corner)
      for (double t : {0.13, 0.5, 0.81}) {
        Eigen::Vector3d p;
        p[axis] = t;
        p[(axis + 1) % 3] = corner & 1;
        p[(axis + 2) % 3] = (corner >> 1) & 1;
        EXPECT_LT(distance_to_quad_edges(p), 1e-6) << p.transpose();
      }
}

TEST(ProxySolveTest, NoProxyWithTheUsersConstraints) {
  // The user's constraints do not carry over to a decimated copy: the run says so.
  const std::string path = WriteMesh(test::MakeCubeMesh(10), "ipvf_proxy_cube_constrained");
  const std::string constraints = ::testing::TempDir() + "/ipvf_proxy_cube.constraints";
  {
    std::ofstream out(constraints);
    out << "0 1 1 1\n";  // not along any face's normal
  }
  FieldInputs inputs = QuadInputs(path, 10);
  inputs.constraints_path = constraints;
  FieldRun run;
  const ProxyResult p = ProxyFor(inputs, &run);
  EXPECT_FALSE(p.used);
  EXPECT_NE(p.skipped.find("from a file"), std::string::npos) << p.skipped;
}

TEST(ProxySolveTest, NoProxyWhenTheMeshIsAlreadyCoarse) {
  // 1152 faces for 3000 quads: fewer faces than the proxy would have.
  const std::string path = WriteMesh(test::MakeTorusMesh(1.0, 0.3, 48, 12), "ipvf_proxy_torus");
  FieldRun run;
  const ProxyResult p = ProxyFor(QuadInputs(path, 3000), &run);
  EXPECT_FALSE(p.used);
  EXPECT_NE(p.skipped.find("fewer than twice"), std::string::npos) << p.skipped;
}

TEST(ProxySolveTest, FollowedSharpEdgesAreKeptOnTheProxy) {
  // A cube of 1200 faces asked for 10 quads has a proxy of 100 faces; its 12 edges are followed
  // (constraints on the faces along them), and the decimation keeps them: the proxy's chains
  // are the cube's edges, its constraints are made along them, and no proxy edge is longer
  // than a quad edge.
  const std::string path = WriteMesh(test::MakeCubeMesh(10), "ipvf_proxy_cube");
  FieldInputs inputs;
  inputs.mesh_path = path;
  inputs.target_quads = 10;
  inputs.features.sharp_angle_deg = 30.0;
  FieldRun run;
  const ProxyResult p = ProxyFor(inputs, &run);
  ASSERT_GT(run.constraints.features.sharp_edges, 0);
  EXPECT_TRUE(run.constraints.warnings.empty());  // 12 chains of 10 edges, none ignored
  ASSERT_TRUE(p.used) << p.skipped;
  EXPECT_LT(p.mesh.n_faces(), run.input.mesh.n_faces() / 2);
  EXPECT_EQ(p.features.chains.size(), 12u);
  EXPECT_NEAR(p.features.length, 12.0, 1e-9);
  EXPECT_EQ(p.features.corners, 8);
  EXPECT_FALSE(p.constraints.empty());
  int constrained = 0;
  for (bool c : p.constrained) constrained += c;
  EXPECT_EQ(constrained, static_cast<int>(p.constraints.size()));
  for (const auto& eh : p.mesh.edges()) {
    const auto& a = p.mesh.point(eh.v0());
    const auto& b = p.mesh.point(eh.v1());
    EXPECT_LE((a - b).norm(), run.initial.design.length * (1.0 + 1e-9));
    if (!p.features.feature_edge[eh.idx()]) continue;
    // On a cube edge: two of the three coordinates are 0 or 1 at both ends, the same ones.
    int on = 0;
    for (int k = 0; k < 3; ++k) {
      const bool face_a = a[k] == 0.0 || a[k] == 1.0, face_b = b[k] == 0.0 || b[k] == 1.0;
      on += face_a && face_b && a[k] == b[k];
    }
    EXPECT_EQ(on, 2) << a << " - " << b;
  }
  EXPECT_TRUE(p.solve.stopping_test_met);

  // Above the cube's 90 degrees nothing is sharp, and the run says so (FeatureWarnings).
  inputs.features.sharp_angle_deg = 100.0;
  FieldRun flat;
  std::string error;
  ASSERT_TRUE(PrepareField(inputs, &flat, &error)) << error;
  EXPECT_EQ(flat.constraints.features.sharp_edges, 0);
  ASSERT_EQ(flat.constraints.warnings.size(), 1u);
  EXPECT_NE(flat.constraints.warnings[0].find("no edge has a dihedral angle above 100"),
            std::string::npos)
      << flat.constraints.warnings[0];
  EXPECT_EQ(PrepareWarnings(flat), flat.constraints.warnings);  // what stderr and the report get
}

}  // namespace
}  // namespace ipvf
