// The reusable integration: fixed values solved against the kept factor
// of a SeamlessSystem must give the map a from-scratch IntegrateField gives with the same
// fixed values, and dependent values must be recognized as implied or contradicting.
#include "integrate/fixed_value_solver.h"

#include <gtest/gtest.h>

#include <cmath>

#include "field/initial_field.h"
#include "noisy_torus_problem.h"
#include "solve/staged_solver.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;
using Quantity = FixedValueSolver::Quantity;

Complex Round(Complex z) { return {std::round(z.real()), std::round(z.imag())}; }

// A solved torus field with singularities (the solver tests' noisy torus, 150 iterations).
struct SolvedTorus {
  SolvedTorus() {
    SolverOptions options;
    options.max_iterations = 150;
    const SolveReport report = StagedSolver(options).Solve(problem.geometry, {}, &problem.field);
    EXPECT_TRUE(report.ok) << report.error;
  }
  test::NoisyTorusProblem problem;
};

double MaxDifference(const std::vector<Complex>& a, const std::vector<Complex>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

TEST(FixedValueSolverTest, WithoutFixedValuesItIsTheIntegration) {
  SolvedTorus t;
  const SeamlessSystem system(t.problem.mesh, t.problem.geometry, t.problem.field);
  ASSERT_TRUE(system.ok()) << system.result().error;
  FixedValueSolver solver(system, 1.0);
  std::vector<Complex> uv;
  solver.Solve(&uv);
  EXPECT_LT(MaxDifference(uv, system.result().param.uv), 1e-12);
  // The same numbers as IntegrateField, which is built on the same system.
  const IntegrationResult r = IntegrateField(t.problem.mesh, t.problem.geometry, t.problem.field);
  EXPECT_EQ(MaxDifference(r.param.uv, system.result().param.uv), 0.0);
}

// The L of three cubes with its smoothest cross field: 12 singularities at the cube corners
// (the field need not be curl-free for the least-squares map).
struct LSlabField {
  LSlabField() : mesh(test::MakeLSlabMesh(3)) {
    std::string error;
    EXPECT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error)) << error;
    std::vector<int> components;
    const int n = FaceComponents(mesh, &components);
    InitialFieldInfo info;
    std::vector<FaceConstraint> none;
    EXPECT_TRUE(ComputeInitialField(geometry, components, n, none, /*partial_holds_length=*/false,
                                    &field, &info, &error));
  }
  TriMesh mesh;
  MeshGeometry geometry;
  FrameField field;
};

TEST(FixedValueSolverTest, SameMapAsAFromScratchSolve) {
  LSlabField t;
  const double scale = 3.0;
  const SeamlessSystem system(t.mesh, t.geometry, t.field);
  ASSERT_TRUE(system.ok()) << system.result().error;
  const Parameterization& p = system.result().param;
  ASSERT_FALSE(system.result().singularities.vertex.empty());
  ASSERT_FALSE(p.seams.empty());
  // Fix every copy of the first two singular vertices and two seam translations near their
  // scaled values (integers), first the copies, as the rounding does.
  std::vector<bool> singular(t.mesh.n_vertices(), false);
  for (size_t k = 0; k < 2 && k < system.result().singularities.vertex.size(); ++k)
    singular[system.result().singularities.vertex[k]] = true;
  FixedValueSolver solver(system, scale);
  IntegrationOptions options;
  options.scale = scale;
  for (size_t c = 0; c < p.uv.size(); ++c) {
    if (!singular[p.vertex_of[c]]) continue;
    const Complex value = Round(scale * p.uv[c]);
    const auto added = solver.Fix({false, static_cast<int>(c)}, value);
    ASSERT_NE(added, FixedValueSolver::Added::kContradicts) << "copy " << c;
    options.fixed_vertices.emplace_back(static_cast<int>(c), value);
  }
  std::vector<Complex> uv;
  solver.Solve(&uv);
  int translations = 0;
  for (size_t i = 0; i < p.seams.size() && translations < 2; i += p.seams.size() / 2 + 1) {
    const Quantity q{true, static_cast<int>(i)};
    const Complex value = Round(FixedValueSolver::Value(p, uv, q));
    if (solver.Fix(q, value) == FixedValueSolver::Added::kContradicts) continue;
    options.fixed_translations.emplace_back(static_cast<int>(i), value);
    ++translations;
  }
  ASSERT_GT(translations, 0);
  solver.Solve(&uv);
  const IntegrationResult scratch = IntegrateField(t.mesh, t.geometry, t.field, options);
  ASSERT_TRUE(scratch.ok) << scratch.error;
  EXPECT_LT(MaxDifference(uv, scratch.param.uv), 1e-8);
  // The fixed values hold.
  for (const auto& [c, value] : options.fixed_vertices) EXPECT_LT(std::abs(uv[c] - value), 1e-9);
  for (const auto& [i, value] : options.fixed_translations)
    EXPECT_LT(std::abs(FixedValueSolver::Value(p, uv, {true, i}) - value), 1e-9);
}

TEST(FixedValueSolverTest, ImpliedContradictingAndTruncated) {
  SolvedTorus t;
  const SeamlessSystem system(t.problem.mesh, t.problem.geometry, t.problem.field);
  ASSERT_TRUE(system.ok());
  const Parameterization& p = system.result().param;
  FixedValueSolver solver(system, 2.0);
  std::vector<Complex> before, uv;
  solver.Solve(&before);
  // Two copies of ordinary vertices, away from the gauge.
  const Quantity a{false, static_cast<int>(p.uv.size() / 3)},
      b{false, static_cast<int>(p.uv.size() / 2)};
  ASSERT_EQ(solver.Fix(a, Round(before[a.index])), FixedValueSolver::Added::kAdded);
  const int mark = solver.num_fixed();
  solver.Solve(&uv);
  const Complex va = uv[a.index];
  ASSERT_EQ(solver.Fix(b, Round(uv[b.index]) + Complex(0.5, 0.0)), FixedValueSolver::Added::kAdded);
  // Fixing a again: the same value is implied, another contradicts.
  EXPECT_EQ(solver.Fix(a, va), FixedValueSolver::Added::kImplied);
  EXPECT_EQ(solver.Fix(a, va + Complex(1.0, 0.0)), FixedValueSolver::Added::kContradicts);
  // A new value for b, then forgetting b: back to the map with a alone.
  const Complex vb = Round(uv[b.index]);
  solver.SetValue(mark, vb);
  solver.Solve(&uv);
  EXPECT_LT(std::abs(uv[b.index] - vb), 1e-9);
  EXPECT_LT(std::abs(uv[a.index] - va), 1e-9);
  solver.Truncate(mark);
  std::vector<Complex> again;
  solver.Solve(&again);
  FixedValueSolver fresh(system, 2.0);
  ASSERT_EQ(fresh.Fix(a, Round(before[a.index])), FixedValueSolver::Added::kAdded);
  fresh.Solve(&uv);
  EXPECT_LT(MaxDifference(again, uv), 1e-10);
}

TEST(FixedValueSolverTest, WatchedTranslationIsDeterminedByTheFixedOnes) {
  // A seam translation is determined once both copies at one of its endpoints are fixed
  // (t = psi_g - i^k psi_f); watching reports that, with the value, before it is fixed.
  SolvedTorus t;
  const SeamlessSystem system(t.problem.mesh, t.problem.geometry, t.problem.field);
  ASSERT_TRUE(system.ok());
  const Parameterization& p = system.result().param;
  ASSERT_FALSE(p.seams.empty());
  const SeamEdge& s = p.seams[p.seams.size() / 2];
  FixedValueSolver solver(system, 1.0);
  const int watch = solver.Watch({true, static_cast<int>(p.seams.size() / 2)});
  Complex value;
  EXPECT_FALSE(solver.Determined(watch, &value));
  const Complex f = Complex(3.0, 1.0), g = Complex(-2.0, 5.0);
  solver.Fix({false, s.f_side[0]}, f);
  EXPECT_FALSE(solver.Determined(watch, &value));
  solver.Fix({false, s.g_side[0]}, g);
  ASSERT_TRUE(solver.Determined(watch, &value));
  EXPECT_LT(std::abs(value - (g - PowI(s.shift) * f)), 1e-9);
}

}  // namespace
}  // namespace ipvf
