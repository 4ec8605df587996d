// The integer-grid map: seam translations and singular vertices become
// integer, checked from the written UVs (not from the rounding's own bookkeeping).
#include "quad/integer_grid_map.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/features.h"
#include "noisy_torus_problem.h"
#include "pipeline/field_pipeline.h"
#include "solve/staged_solver.h"
#include "test_meshes.h"
#include "util/blas_threads.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;

double Fraction(Complex z) {
  return std::abs(z - Complex(std::round(z.real()), std::round(z.imag())));
}

// The largest distance from Z[i] of every seam edge's translation, at both endpoints.
double WorstTranslation(const Parameterization& p) {
  double worst = 0.0;
  for (const SeamEdge& s : p.seams)
    for (int j = 0; j < 2; ++j)
      worst = std::max(worst, Fraction(p.uv[s.g_side[j]] - PowI(s.shift) * p.uv[s.f_side[j]]));
  return worst;
}

// The unit square as an n x n grid, with the field grad (x, y).
struct PlanarGrid {
  TriMesh mesh;
  MeshGeometry geometry;
  FrameField field;
};
PlanarGrid MakePlanarGrid(int n) {
  PlanarGrid g;
  g.mesh = test::MakeGridMesh(n, n, [](double, double) { return 0.0; });
  std::string error;
  EXPECT_TRUE(ComputeMeshGeometry(g.mesh, &g.geometry, &error)) << error;
  g.field = test::GradientField(
      g.mesh, g.geometry, [](const Eigen::Vector3d& q) { return q.x(); },
      [](const Eigen::Vector3d& q) { return q.y(); });
  return g;
}

TEST(IntegerGridMapTest, PlanarPatchIsAnExactScaledGrid) {
  const PlanarGrid grid = MakePlanarGrid(8);
  const TriMesh& mesh = grid.mesh;
  const MeshGeometry& geometry = grid.geometry;
  const FrameField& field = grid.field;
  IntegerGridOptions options;
  options.quad_size = 2.0;  // two mean edge lengths per quad
  const IntegerGridMap igm = ComputeIntegerGridMap(mesh, geometry, field, options);
  ASSERT_TRUE(igm.ok) << igm.error;
  EXPECT_EQ(igm.integer_translations, 0);
  EXPECT_EQ(igm.integer_vertices, 0);
  EXPECT_NEAR(igm.scale, 1.0 / (2.0 * geometry.mean_edge_length), 1e-12);
  EXPECT_NEAR(igm.quads_per_length, igm.scale, 1e-12);  // |grad u| = |grad v| = 1
  // uv = scale * (x, y) up to the translation of the gauge vertex, which sits at 0.
  const Parameterization& p = igm.rounded.param;
  const Complex t =
      p.uv[0] - igm.scale * Complex(mesh.point(mesh.vertex_handle(p.vertex_of[0]))[0],
                                    mesh.point(mesh.vertex_handle(p.vertex_of[0]))[1]);
  for (size_t c = 0; c < p.uv.size(); ++c) {
    const auto& q = mesh.point(mesh.vertex_handle(p.vertex_of[c]));
    EXPECT_NEAR(std::abs(p.uv[c] - igm.scale * Complex(q[0], q[1]) - t), 0.0, 1e-12);
  }
  EXPECT_EQ(igm.rounded_measures.flipped_faces, 0);
  EXPECT_LT(igm.corner_change_max, 1e-12);
}

TEST(IntegerGridMapTest, TorusTranslationsBecomeIntegers) {
  test::NoisyTorusProblem problem;
  SolverOptions options;
  options.max_iterations = 150;
  const SolveReport report = StagedSolver(options).Solve(problem.geometry, {}, &problem.field);
  ASSERT_TRUE(report.ok) << report.error;
  IntegerGridOptions grid;
  grid.target_quads = 300;
  const IntegerGridMap igm =
      ComputeIntegerGridMap(problem.mesh, problem.geometry, problem.field, grid);
  ASSERT_TRUE(igm.ok) << igm.error;
  ASSERT_GT(igm.seamless.param.seams.size(), 0u);
  // Before rounding the translations are generic; after, every one is in Z[i].
  EXPECT_GT(WorstTranslation(igm.seamless.param), 1e-3);
  EXPECT_LT(WorstTranslation(igm.rounded.param), 1e-9);
  EXPECT_LT(igm.max_integer_residual, 1e-9);
  // Still seamless (seam mismatch up to translation), and the UV area is about 300 quads.
  EXPECT_LT(igm.rounded_measures.seam_mismatch, 1e-9);
  double uv_area = 0.0;
  const Parameterization& p = igm.seamless.param;
  for (const auto& c : p.corner) {
    const Complex a = p.uv[c[1]] - p.uv[c[0]], b = p.uv[c[2]] - p.uv[c[0]];
    uv_area += 0.5 * std::abs(a.real() * b.imag() - a.imag() * b.real());
  }
  EXPECT_NEAR(uv_area, 300.0, 1e-6 * 300.0);
  EXPECT_GT(igm.solves, 2);
  // Rounding moves the corners by less than a quad on a smooth torus.
  EXPECT_LT(igm.corner_change_mean, 0.5);
  EXPECT_GT(igm.corner_change_mean, 0.0);
}

TEST(IntegerGridMapTest, SingularVerticesLandOnIntegerPoints) {
  // The bundled sample, solved as ipvf does (it has one singularity and a boundary).
  FieldInputs inputs;
  inputs.mesh_path = std::string(IPVF_SOURCE_DIR) + "/data/inspired_mesh.obj";
  inputs.constraints_path = std::string(IPVF_SOURCE_DIR) + "/data/inspired_mesh.constraints";
  FieldRun run;
  std::string error;
  ASSERT_TRUE(PrepareField(inputs, &run, &error)) << error;
  run.solve = SolveField(SolverOptions(), StoppingTest(),
                         DomainOf(run.input, run.constraints, run.initial), run.initial, nullptr);
  ASSERT_TRUE(run.solve.report.ok) << run.solve.report.error;
  IntegerGridOptions grid;
  grid.quad_size = 3.0;
  const IntegerGridMap igm =
      ComputeIntegerGridMap(run.input.mesh, run.input.geometry, run.solve.field, grid);
  ASSERT_TRUE(igm.ok) << igm.error;
  ASSERT_FALSE(igm.seamless.singularities.vertex.empty());
  EXPECT_GT(igm.integer_vertices, 0);
  const Parameterization& p = igm.rounded.param;
  std::vector<bool> singular(run.input.mesh.n_vertices(), false);
  for (int v : igm.rounded.singularities.vertex) singular[v] = true;
  int checked = 0;
  for (size_t c = 0; c < p.uv.size(); ++c)
    if (singular[p.vertex_of[c]]) {
      EXPECT_LT(Fraction(p.uv[c]), 1e-9) << "copy " << c;
      ++checked;
    }
  EXPECT_EQ(checked, igm.integer_vertices);
  EXPECT_LT(WorstTranslation(p), 1e-9);
  EXPECT_LT(igm.rounded_measures.seam_mismatch, 1e-9);
}

// Feature alignment: the closed boundary of a square followed as one
// chain without corners has its aligned coordinate change along it (v, u, v, u, as the field
// turns at the square's corners), and every piece's iso-value is rounded, not only the first's:
// all four sides end on integer iso-lines, checked from the written UVs.
TEST(IntegerGridMapTest, EveryPieceOfAnAlignedChainIsRoundedToAnInteger) {
  const PlanarGrid grid = MakePlanarGrid(12);
  FeatureOptions features_options;
  features_options.boundary = true;
  features_options.corner_angle_deg = 100.0;  // the square's 90-degree turns are no corners
  const Features features = DetectFeatures(grid.mesh, grid.geometry, features_options);
  ASSERT_EQ(features.chains.size(), 1u);
  ASSERT_TRUE(features.chains[0].closed);
  IntegerGridOptions options;
  options.quad_size = 2.3;  // mean edge lengths per quad: the sides are not at integers unrounded
  options.aligned_chains.push_back(features.chains[0].edges);
  const IntegerGridMap igm = ComputeIntegerGridMap(grid.mesh, grid.geometry, grid.field, options);
  ASSERT_TRUE(igm.ok) << igm.error;
  EXPECT_EQ(igm.integer_chains, 1);
  EXPECT_GE(igm.integer_chain_pieces, 4);
  EXPECT_EQ(igm.unaligned_edges, 0);
  const Parameterization& unrounded = igm.seamless.param;
  const Parameterization& p = igm.rounded.param;
  double worst_before = 0.0;
  int on_u = 0, on_v = 0;
  for (size_t c = 0; c < p.uv.size(); ++c) {
    const auto& q = grid.mesh.point(grid.mesh.vertex_handle(p.vertex_of[c]));
    for (int axis = 0; axis < 2; ++axis) {
      if (std::abs(q[axis]) > 1e-12 && std::abs(q[axis] - 1.0) > 1e-12) continue;
      const double rounded = axis == 0 ? p.uv[c].real() : p.uv[c].imag();
      const double before = axis == 0 ? unrounded.uv[c].real() : unrounded.uv[c].imag();
      EXPECT_LT(std::abs(rounded - std::round(rounded)), 1e-9) << "copy " << c << " axis " << axis;
      worst_before = std::max(worst_before, std::abs(before - std::round(before)));
      ++(axis == 0 ? on_u : on_v);
    }
  }
  EXPECT_EQ(on_u, 2 * 13);
  EXPECT_EQ(on_v, 2 * 13);
  EXPECT_GT(worst_before, 0.05);  // the premise: rounding had something to do
  EXPECT_EQ(igm.rounded_measures.flipped_faces, 0);
}

TEST(IntegerGridMapTest, RoundingAvoidsFlipsWhereItCan) {
  // horsers.off at quad size 1.25: rounding every quantity to its nearest integer gives 2
  // flipped faces; the flip check rounds 7 to another of their four integer neighbours and ends
  // without a flip. One OpenBLAS thread, as ipvf runs by default (--blas_threads=1): the field
  // depends on the BLAS thread count in its last bits, and which roundings flip with it (at
  // quad size 1 the nearest rounding flipped 4 faces with two threads and none with one).
  IPVF_TEST_MESH(path, "horsers.off");
  SetBlasThreads(1);
  FieldInputs inputs;
  inputs.mesh_path = path;
  FieldRun run;
  std::string error;
  ASSERT_TRUE(PrepareField(inputs, &run, &error)) << error;
  run.solve = SolveField(SolverOptions(), StoppingTest(),
                         DomainOf(run.input, run.constraints, run.initial), run.initial, nullptr);
  ASSERT_TRUE(run.solve.stopping_test_met);
  IntegerGridOptions grid;
  grid.quad_size = 1.25;
  const IntegerGridMap igm =
      ComputeIntegerGridMap(run.input.mesh, run.input.geometry, run.solve.field, grid);
  ASSERT_TRUE(igm.ok) << igm.error;
  EXPECT_EQ(igm.seamless_measures.flipped_faces, 0);
  EXPECT_EQ(igm.rounded_measures.flipped_faces, 0);
  EXPECT_GT(igm.alternative_roundings, 0);
  EXPECT_LT(igm.rounded_measures.seam_mismatch, 1e-9);
  // Without the check, every quantity goes to its nearest integer, and flips remain.
  grid.avoid_flips = false;
  const IntegerGridMap nearest =
      ComputeIntegerGridMap(run.input.mesh, run.input.geometry, run.solve.field, grid);
  ASSERT_TRUE(nearest.ok) << nearest.error;
  EXPECT_FALSE(nearest.avoid_flips);
  EXPECT_EQ(nearest.alternative_roundings, 0);
  EXPECT_GT(nearest.rounded_measures.flipped_faces, 0);
}

}  // namespace
}  // namespace ipvf
