// The paper's Gauss-Newton minimizer (src/solve/gauss_newton.h) against Ceres: the normal
// equations it assembles from the cost functions equal J^T J and J^T r of Ceres' own Jacobian;
// with exact steps it takes the dogleg iterates; with factorization reuse it keeps the stage
// structure and reaches the same energy with fewer factorizations.
#include "solve/gauss_newton.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ceres/crs_matrix.h"
#include "ceres/sized_cost_function.h"
#include "noisy_torus_problem.h"
#include "solve/problem_builder.h"
#include "solve/staged_solver.h"

namespace ipvf {
namespace {

using test::NoisyTorusProblem;

TEST(GaussNewtonTest, NormalEquationsEqualThoseOfCeresJacobian) {
  NoisyTorusProblem p;
  // Constrain a few faces so that every term (constraint and regularization included) is present,
  // and take w_s != 1 so that the smoothness blocks' scaled loss matters.
  std::vector<FaceConstraint> constraints;
  for (int f : {0, 17, 101}) {
    FaceConstraint c;
    c.face = f;
    c.full = true;
    c.alpha = p.field.alpha(f) * 1.1;
    c.beta = p.field.beta(f) * std::polar(1.0, 0.1);
    constraints.push_back(c);
  }
  SolverOptions options;
  IntegrableFieldProblem problem(p.geometry, constraints, options, &p.field);
  problem.SetSmoothnessWeight(0.3);
  GaussNewtonMinimizer gn(&problem.problem(), &p.field, options);
  std::string error;
  ASSERT_TRUE(gn.Initialize(&error)) << error;
  Eigen::SparseMatrix<double> upper;
  Eigen::VectorXd gradient;
  double cost = 0.0;
  ASSERT_TRUE(gn.Linearize(&upper, &gradient, &cost));

  double ceres_cost = 0.0;
  std::vector<double> r;
  ceres::CRSMatrix crs;
  ceres::Problem::EvaluateOptions eval;
  for (int f = 0; f < p.field.num_faces(); ++f) eval.parameter_blocks.push_back(p.field.face(f));
  ASSERT_TRUE(problem.problem().Evaluate(eval, &ceres_cost, &r, nullptr, &crs));
  Eigen::SparseMatrix<double> J(crs.num_rows, crs.num_cols);
  std::vector<Eigen::Triplet<double>> entries;
  for (int row = 0; row < crs.num_rows; ++row)
    for (int e = crs.rows[row]; e < crs.rows[row + 1]; ++e)
      entries.emplace_back(row, crs.cols[e], crs.values[e]);
  J.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SparseMatrix<double> expected =
      Eigen::SparseMatrix<double>(J.transpose() * J).triangularView<Eigen::Upper>();
  const Eigen::VectorXd expected_gradient =
      J.transpose() * Eigen::Map<const Eigen::VectorXd>(r.data(), r.size());

  EXPECT_NEAR(cost, ceres_cost, 1e-12 * ceres_cost);
  ASSERT_EQ(upper.rows(), expected.rows());
  const double scale = Eigen::MatrixXd(expected).cwiseAbs().maxCoeff();
  EXPECT_LT(Eigen::MatrixXd(upper - expected).cwiseAbs().maxCoeff(), 1e-12 * scale);
  EXPECT_LT((gradient - expected_gradient).cwiseAbs().maxCoeff(),
            1e-12 * expected_gradient.cwiseAbs().maxCoeff());
}

TEST(GaussNewtonTest, ExactStepsTakeTheDoglegIterates) {
  // Dogleg with a radius of 1e8 takes full Gauss-Newton steps, and so does the line search
  // when t = 1 is accepted: the two runs must agree, up to the 1e-8 relative diagonal damping
  // that Ceres' dogleg adds to J^T J (DoglegStrategy's minimum mu): measured 1.5e-6 relative in the
  // energy and 2.5e-7 in the field here.
  NoisyTorusProblem a, b;
  SolverOptions options;
  options.max_iterations = 10;
  options.minimizer = Minimizer::kDogleg;
  const SolveReport ra = StagedSolver(options).Solve(a.geometry, {}, &a.field);
  options.minimizer = Minimizer::kGaussNewton;
  options.reuse_factorization = false;
  const SolveReport rb = StagedSolver(options).Solve(b.geometry, {}, &b.field);
  ASSERT_TRUE(ra.ok && rb.ok) << rb.error;
  ASSERT_EQ(ra.stages.size(), rb.stages.size());
  for (size_t k = 0; k < ra.stages.size(); ++k) {
    EXPECT_NEAR(ra.stages[k].end.Total(), rb.stages[k].end.Total(),
                1e-5 * ra.stages[k].end.Total());
    EXPECT_EQ(rb.stages[k].ceres_termination, "stage budget reached");
    EXPECT_EQ(rb.stages[k].factorizations, rb.stages[k].accepted_steps);
  }
  for (size_t i = 0; i < a.field.data().size(); ++i)
    EXPECT_NEAR(a.field.data()[i], b.field.data()[i], 1e-6);
}

TEST(GaussNewtonTest, FactorizationReuseKeepsTheStagesAndTheEnergy) {
  NoisyTorusProblem a, b;
  SolverOptions options;
  options.max_iterations = 23;
  options.minimizer = Minimizer::kGaussNewton;
  options.reuse_factorization = false;
  const SolveReport exact = StagedSolver(options).Solve(a.geometry, {}, &a.field);
  options.reuse_factorization = true;
  options.cg_tolerance = 1e-6;
  options.max_cg_iterations = 20;
  const SolveReport reuse = StagedSolver(options).Solve(b.geometry, {}, &b.field);
  ASSERT_TRUE(exact.ok && reuse.ok) << reuse.error;
  ASSERT_EQ(reuse.stages.size(), 5u);
  int factorizations = 0, cg = 0;
  for (const StageReport& s : reuse.stages) {
    // The minimizer's own cost is the objective evaluated with the stage's weights at both
    // ends: nothing changed it inside the stage.
    EXPECT_NEAR(2.0 * s.ceres_initial_cost, s.start.Total(), 1e-10 * s.start.Total());
    EXPECT_NEAR(2.0 * s.ceres_final_cost, s.end.Total(), 1e-10 * s.end.Total());
    EXPECT_LT(s.end.Total(), s.start.Total());
    EXPECT_GT(s.min_orientation, 0.0);
    factorizations += s.factorizations;
    cg += s.cg_iterations;
  }
  EXPECT_EQ(reuse.total_accepted_steps, 23);
  EXPECT_LT(factorizations, 23);
  EXPECT_GT(cg, 0);
  // Inexact steps (CG to 1e-6) end within 1e-4 of the exact run's energy.
  EXPECT_NEAR(reuse.stages.back().end.Total(), exact.stages.back().end.Total(),
              1e-4 * exact.stages.back().end.Total());
}

// A residual on one face whose Jacobian is NaN (a numerical fault inside an iteration).
class NanJacobianCost final : public ceres::SizedCostFunction<1, kFaceBlockSize> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    residuals[0] = parameters[0][0] - 2.0;
    if (jacobians && jacobians[0])
      for (int k = 0; k < kFaceBlockSize; ++k) jacobians[0][k] = std::nan("");
    return true;
  }
};

TEST(GaussNewtonTest, ReleasedFactorIsFactorizedAgainInsteadOfReused) {
  NoisyTorusProblem a, b;
  SolverOptions options;
  options.num_threads = 1;
  options.max_cg_iterations = 200;  // the kept factor always preconditions CG to convergence
  IntegrableFieldProblem pa(a.geometry, {}, options, &a.field),
      pb(b.geometry, {}, options, &b.field);
  GaussNewtonMinimizer ga(&pa.problem(), &a.field, options), gb(&pb.problem(), &b.field, options);
  std::string error;
  ASSERT_TRUE(ga.Initialize(&error) && gb.Initialize(&error)) << error;
  ASSERT_GE(ga.RunStage(5).factorizations, 1);
  ASSERT_GE(gb.RunStage(5).factorizations, 1);
  gb.ReleaseFactor();
  const MinimizerStage kept = ga.RunStage(1), released = gb.RunStage(1);
  ASSERT_FALSE(kept.failed || released.failed) << released.termination;
  EXPECT_EQ(kept.factorizations, 0);  // CG with the factor of the last exact step
  EXPECT_EQ(released.factorizations, 1);
  EXPECT_LT(released.final_cost, released.initial_cost);
}

TEST(GaussNewtonTest, NanInTheJacobianStopsWithAMessageAndKeepsTheField) {
  NoisyTorusProblem p;
  const std::vector<double> before = p.field.data();
  ceres::Problem problem;
  for (int f = 0; f < p.field.num_faces(); ++f) problem.AddParameterBlock(p.field.face(f), 4);
  problem.AddResidualBlock(new NanJacobianCost, nullptr, p.field.face(3));
  SolverOptions options;
  GaussNewtonMinimizer gn(&problem, &p.field, options);
  std::string error;
  ASSERT_TRUE(gn.Initialize(&error)) << error;
  const MinimizerStage stage = gn.RunStage(5);
  EXPECT_TRUE(stage.failed);
  EXPECT_EQ(stage.accepted_steps, 0);
  EXPECT_NE(stage.termination.find("not finite"), std::string::npos) << stage.termination;
  EXPECT_EQ(p.field.data(), before);
}

}  // namespace
}  // namespace ipvf
