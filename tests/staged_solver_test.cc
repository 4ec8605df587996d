#include "solve/staged_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "field/curl_measure.h"
#include "field/initial_field.h"
#include "noisy_torus_problem.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;

using Problem = test::NoisyTorusProblem;

TEST(StagedSolverTest, StagesOfFiveStepsWithHalvedSmoothnessAndAConstantObjectivePerSolve) {
  Problem p;
  SolverOptions options;
  options.max_iterations = 23;
  options.num_threads = 1;
  StagedSolver solver(options);
  const SolveReport report = solver.Solve(p.geometry, {}, &p.field);
  ASSERT_TRUE(report.ok) << report.error;
  ASSERT_EQ(report.stages.size(), 5u);  // 5 + 5 + 5 + 5 + 3
  EXPECT_EQ(report.total_accepted_steps, 23);
  for (size_t k = 0; k < report.stages.size(); ++k) {
    const StageReport& s = report.stages[k];
    EXPECT_EQ(s.accepted_steps, k + 1 < report.stages.size() ? 5 : 3);
    EXPECT_DOUBLE_EQ(s.w_smooth, std::pow(0.5, static_cast<double>(k)));
    // Ceres saw exactly the objective we evaluate with this stage's weights, at both ends of
    // the Solve: nothing changed it inside (ceres cost = E / 2).
    EXPECT_NEAR(2.0 * s.ceres_initial_cost, s.start.Total(), 1e-10 * s.start.Total());
    EXPECT_NEAR(2.0 * s.ceres_final_cost, s.end.Total(), 1e-10 * s.end.Total());
    EXPECT_LT(s.end.Total(), s.start.Total());
    // Gain ratios of accepted steps stay in the range of a consistent model (the measured
    // pathology of changing w_s inside a Solve gave 9.0 and 4994).
    EXPECT_LT(s.max_step_ratio, 3.0);
    if (k > 0) {
      // Between stages: w_s halves and the anchor moves to the current field, so the next
      // stage starts no higher than the previous one ended.
      EXPECT_LE(s.start.Total(), report.stages[k - 1].end.Total() * (1 + 1e-12));
      EXPECT_DOUBLE_EQ(s.start.energy[static_cast<int>(Term::kRegularization)], 0.0);
    }
    EXPECT_GT(s.min_orientation, 0.0);
  }
}

TEST(StagedSolverTest, ReducesTheOrderPreservingCurl) {
  Problem p;
  const double before =
      SummarizeCurl(p.geometry, OrderPreservingCurl(p.mesh, p.geometry, p.field), {}).max;
  SolverOptions options;
  options.max_iterations = 100;
  StagedSolver solver(options);
  const SolveReport report = solver.Solve(p.geometry, {}, &p.field);
  ASSERT_TRUE(report.ok) << report.error;
  const double after =
      SummarizeCurl(p.geometry, OrderPreservingCurl(p.mesh, p.geometry, p.field), {}).max;
  EXPECT_LT(after, before / 100.0) << before << " -> " << after;
  for (int f = 0; f < p.field.num_faces(); ++f) EXPECT_GT(p.field.orientation(f), 0.0);
}

TEST(StagedSolverTest, HandCodedAndAutodiffJacobiansGiveTheSameRun) {
  Problem a, b;
  SolverOptions options;
  options.max_iterations = 5;
  options.num_threads = 1;
  const SolveReport ra = StagedSolver(options).Solve(a.geometry, {}, &a.field);
  options.hand_coded_jacobians = false;
  const SolveReport rb = StagedSolver(options).Solve(b.geometry, {}, &b.field);
  ASSERT_TRUE(ra.ok && rb.ok);
  EXPECT_NEAR(ra.stages[0].end.Total(), rb.stages[0].end.Total(), 1e-8 * ra.stages[0].end.Total());
  for (size_t i = 0; i < a.field.data().size(); ++i)
    EXPECT_NEAR(a.field.data()[i], b.field.data()[i], 1e-7);
}

TEST(StagedSolverTest, MetisOrderingGivesTheSameSteps) {
  Problem a, b;
  SolverOptions options;
  options.max_iterations = 5;
  const SolveReport ra = StagedSolver(options).Solve(a.geometry, {}, &a.field);
  options.ordering = Ordering::kMetis;
  const SolveReport rb = StagedSolver(options).Solve(b.geometry, {}, &b.field);
  ASSERT_TRUE(ra.ok && rb.ok) << rb.error;
  EXPECT_NEAR(ra.stages[0].end.Total(), rb.stages[0].end.Total(), 1e-8 * ra.stages[0].end.Total());
  for (size_t i = 0; i < a.field.data().size(); ++i)
    EXPECT_NEAR(a.field.data()[i], b.field.data()[i], 1e-7);
}

TEST(StagedSolverTest, ReleasingTheFactorBetweenStagesStartsEachStageWithAnExactStep) {
  Problem a, b;
  SolverOptions options;
  options.max_iterations = 15;      // 3 stages
  options.max_cg_iterations = 200;  // a kept factor always preconditions CG to convergence
  options.num_threads = 1;
  const SolveReport kept = StagedSolver(options).Solve(a.geometry, {}, &a.field);
  options.release_factor_between_stages = true;
  const SolveReport released = StagedSolver(options).Solve(b.geometry, {}, &b.field);
  ASSERT_TRUE(kept.ok && released.ok) << released.error;
  ASSERT_EQ(released.stages.size(), 3u);
  ASSERT_EQ(kept.stages.size(), 3u);
  // After the first stage, the kept factor is reused (CG) and the released one is not.
  for (size_t k = 1; k < 3; ++k) {
    EXPECT_EQ(kept.stages[k].factorizations, 0) << k;
    EXPECT_GE(released.stages[k].factorizations, 1) << k;
  }
  // Same objective and schedule: the energies agree to the inexactness of the CG steps.
  EXPECT_NEAR(released.stages.back().end.Total(), kept.stages.back().end.Total(),
              0.05 * kept.stages.back().end.Total());
}

TEST(StagedSolverTest, ObserverCanStopTheRun) {
  Problem p;
  SolverOptions options;
  options.max_iterations = 100;
  int calls = 0;
  const SolveReport report = StagedSolver(options).Solve(
      p.geometry, {}, &p.field, [&](const StageReport&, const FrameField&) { return ++calls < 2; });
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(report.stages.size(), 2u);
  EXPECT_EQ(report.termination, "stopping test met");
}

TEST(StagedSolverTest, StopsWhenNothingIsLeftToGain) {
  // Start from an integrable field (gradients of u = x + 0.3 x^2, v = y on a curved patch):
  // the run must end by the convergence rule long before the iteration cap.
  const TriMesh mesh = test::MakeGridMesh(
      8, 8, [](double x, double y) { return 0.2 * std::sin(2 * x) * std::cos(y); });
  MeshGeometry geometry;
  std::string error;
  ASSERT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error));
  FrameField field = test::GradientField(
      mesh, geometry, [](const Eigen::Vector3d& q) { return q.x() + 0.3 * q.x() * q.x(); },
      [](const Eigen::Vector3d& q) { return q.y(); });
  SolverOptions options;
  options.max_iterations = 2000;
  const SolveReport report = StagedSolver(options).Solve(geometry, {}, &field);
  ASSERT_TRUE(report.ok) << report.error;
  EXPECT_LT(report.total_accepted_steps, 2000);
  EXPECT_EQ(report.termination.rfind("converged", 0), 0u) << report.termination;
  const StageReport& last = report.stages.back();
  EXPECT_LE(last.start.Total() - last.end.Total(),
            std::max(1e-9 * last.start.Total(), 1e-12 * report.stages.front().start.Total()));
}

// A numerical fault in the middle of the energy (a NaN edge transport, as a corrupted geometry
// would give) must stop every minimizer with a message, keep the field it started from and
// never abort.
class NumericalFaultTest : public ::testing::TestWithParam<Minimizer> {};

TEST_P(NumericalFaultTest, StopsWithAMessageAndKeepsTheField) {
  Problem p;
  p.geometry.interior_edges[7].constants.t_fg = {std::nan(""), 0.0};
  const std::vector<double> before = p.field.data();
  SolverOptions options;
  options.minimizer = GetParam();
  options.max_iterations = 20;
  options.num_threads = 1;
  const SolveReport report = StagedSolver(options).Solve(p.geometry, {}, &p.field);
  EXPECT_FALSE(report.ok);
  EXPECT_EQ(report.termination, "numerical failure");
  EXPECT_FALSE(report.error.empty());
  EXPECT_EQ(report.error.find('\n'), std::string::npos) << report.error;
  EXPECT_EQ(report.total_accepted_steps, 0);
  EXPECT_EQ(p.field.data(), before);
}

INSTANTIATE_TEST_SUITE_P(EveryMinimizer, NumericalFaultTest,
                         ::testing::Values(Minimizer::kGaussNewton, Minimizer::kDogleg,
                                           Minimizer::kLevenbergMarquardt));

TEST(SolverOptionsTest, IsValidNamesTheOptionAndRange) {
  SolverOptions o;
  std::string error;
  EXPECT_TRUE(o.IsValid(&error)) << error;
  o.w_polycurl = -1;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("w_polycurl must be > 0"), std::string::npos);
  o = SolverOptions();
  o.smoothness_decay = 1.5;
  EXPECT_FALSE(o.IsValid(&error));
  o = SolverOptions();
  o.minimizer = Minimizer::kDogleg;
  o.linear_solver = LinearSolver::kCgnr;
  EXPECT_FALSE(o.IsValid(&error));  // dogleg needs a factorization
  EXPECT_NE(error.find("cgnr needs minimizer=levenberg_marquardt"), std::string::npos);
  o.minimizer = Minimizer::kLevenbergMarquardt;
  EXPECT_TRUE(o.IsValid(&error)) << error;
  o = SolverOptions();
  o.sparse_linear_algebra_library = SparseLibrary::kEigenSparse;
  EXPECT_FALSE(o.IsValid(&error));  // gauss_newton factorizes with CHOLMOD itself
  EXPECT_NE(error.find("minimizer=gauss_newton factorizes with CHOLMOD"), std::string::npos);
  o = SolverOptions();
  o.max_cg_iterations = -1;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("max_cg_iterations must be >= 0"), std::string::npos);
  o = SolverOptions();
  o.max_step_growth = 0.5;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("max_step_growth must be in [1, 1024]"), std::string::npos);
}

TEST(SolverOptionsTest, ChoicesParseFromTheirFlagSpellingOnly) {
  std::string error;
  Minimizer m = Minimizer::kGaussNewton;
  for (Minimizer value :
       {Minimizer::kGaussNewton, Minimizer::kDogleg, Minimizer::kLevenbergMarquardt}) {
    ASSERT_TRUE(Parse(Name(value), &m, &error)) << error;
    EXPECT_EQ(m, value);
  }
  EXPECT_FALSE(Parse("newton", &m, &error));
  EXPECT_EQ(error, "minimizer must be dogleg, levenberg_marquardt or gauss_newton (got 'newton')");
  LinearSolver s = LinearSolver::kSparseNormalCholesky;
  EXPECT_TRUE(Parse("dense_qr", &s, &error));
  EXPECT_EQ(s, LinearSolver::kDenseQr);
  EXPECT_FALSE(Parse("iterative_schur", &s, &error));  // a Ceres solver ipvf does not offer
  EXPECT_FALSE(Parse("qr", &s, &error));
  EXPECT_EQ(error,
            "linear_solver must be sparse_normal_cholesky, cgnr, dense_qr or "
            "dense_normal_cholesky (got 'qr')");
  EXPECT_FALSE(Parse("DENSE_QR", &s, &error));  // the flag spelling only
  SparseLibrary l = SparseLibrary::kSuiteSparse;
  EXPECT_TRUE(Parse("cx_sparse", &l, &error));
  EXPECT_EQ(l, SparseLibrary::kCxSparse);
  EXPECT_FALSE(Parse("mkl", &l, &error));
  EXPECT_EQ(error,
            "sparse_linear_algebra_library must be suite_sparse, eigen_sparse or cx_sparse (got "
            "'mkl')");
  Ordering o = Ordering::kAmd;
  EXPECT_TRUE(Parse("metis", &o, &error));
  EXPECT_EQ(o, Ordering::kMetis);
  EXPECT_FALSE(Parse("nope", &o, &error));
  EXPECT_EQ(error, "ordering must be amd or metis (got 'nope')");
  EXPECT_EQ(CeresType(LinearSolver::kCgnr), ceres::CGNR);
  EXPECT_EQ(CeresType(SparseLibrary::kEigenSparse), ceres::EIGEN_SPARSE);
}

}  // namespace
}  // namespace ipvf
