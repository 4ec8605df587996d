// Tests of the geometric-order barrier, Eq. 15 and 22 (cost_functions/barrier_term.h), in
// three layers: hand-coded Jacobian == autodiff; ceres::GradientChecker; the cubic-spline
// barrier itself (infeasible for x <= 0, 1/b_s(x) - 1 on (0, s), zero from s on, C^1 at s).
#include "cost_functions/barrier_term.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ceres/gradient_checker.h"
#include "cost_function_test_util.h"

namespace ipvf {
namespace {

using test::Complex;
using test::Face;
using namespace test;  // NOLINT: the shared term-test helpers

constexpr double kS = 0.5;            // the paper's s (§5, "Parameters")
constexpr double kScale = 0.3;        // sqrt(w_b) for some w_b; != 1 so that a lost scale shows
constexpr double kTolerance = 1e-10;  // hand-coded vs autodiff, relative
constexpr int kNumRandomPoints = 50;

// ---- Points -------------------------------------------------------------------------

// A frame with orientation x = Im(beta conj(alpha)) (Eq. 15): beta = c alpha + i (x / |alpha|^2)
// alpha, c real.
Face FrameWithOrientation(Complex alpha, double c, double x) {
  return MakeFace(alpha, c * alpha + Complex(0.0, x / std::norm(alpha)) * alpha);
}

double Orientation(const Face& z) { return FrameOrientation(z.data()); }

Complex RandomAlpha(std::mt19937* rng, double magnitude = 1.0) {
  std::uniform_real_distribution<double> length(0.3, 2.0), angle(-M_PI, M_PI);
  return std::polar(magnitude * length(*rng), angle(*rng));
}

// x uniform in [x_min, x_max], alpha and the tangential part of beta random.
Face RandomFrame(std::mt19937* rng, double x_min, double x_max) {
  std::uniform_real_distribution<double> x(x_min, x_max), c(-1.0, 1.0);
  const Complex alpha = RandomAlpha(rng);
  const double c_value = c(*rng);
  return FrameWithOrientation(alpha, c_value, x(*rng));
}

struct FacePoint {
  std::string name;
  Face z;
  bool near_s = false;  // 1 - x/s <= 1e-3: see ExpectHandCodedMatchesAutodiff
};

std::vector<FacePoint> TargetedPoints() {
  std::mt19937 rng(7);
  std::vector<FacePoint> points;
  const auto add = [&](const std::string& name, double x, double magnitude = 1.0) {
    const Complex alpha = RandomAlpha(&rng, magnitude);
    points.push_back({name, FrameWithOrientation(alpha, 0.4, x), x < kS && x >= kS * (1 - 1e-3)});
  };
  add("x just below s (s (1 - 1e-3))", kS * (1.0 - 1e-3));
  add("x just below s (s (1 - 1e-6))", kS * (1.0 - 1e-6));
  add("x just above s (s (1 + 1e-8))", kS * (1.0 + 1e-8));
  add("x far above s", 40.0 * kS);
  add("x = s / 2", 0.5 * kS);
  add("small x (1e-3 s)", 1e-3 * kS);
  add("tiny positive x (1e-8 s)", 1e-8 * kS);
  add("x = s / 2, |alpha| ~ 1e-3", 0.5 * kS, 1e-3);
  add("x = s / 2, |alpha| ~ 1e3", 0.5 * kS, 1e3);
  points.push_back({"x = s exactly", {1.0, 0.0, 0.3, kS}});
  points.push_back({"axis-aligned, x = s / 4", {0.0, 2.0, -kS / 8.0, 0.0}});
  points.push_back({"x = 0", {1.0, 0.0, 2.0, 0.0}});
  points.push_back({"x < 0", {1.0, 0.0, 0.0, -1.0}});
  points.push_back({"zero field", {0.0, 0.0, 0.0, 0.0}});
  return points;
}

// Just below s, autodiff is the less accurate of the two: it differentiates the Horner form
// b = u (u^2 - 3u + 3) into (u^2 - 3u + 3) + u (2u - 3), two terms near +1 and -1 whose sum
// b'(x) s = 3 (1 - u)^2 is tiny, so its Jacobian carries an absolute error of a few ulps of
// scale |z| / s (measured: relative 1.1e-10 at 1 - x/s = 1e-3, 1e-4 at 1e-6), while the
// hand-coded 3 (u - 1)^2 / s is exact to rounding (ContinuousWithContinuousDerivativeAtS
// checks it to 1e-11 against the closed form). There the entries are compared relative to
// max(|a|, |b|, 1e-4 scale max|z| / s), i.e. to an absolute 1e-14 scale max|z| / s.
void ExpectHandCodedMatchesAutodiff(const Face& z, bool near_s = false) {
  const std::unique_ptr<ceres::CostFunction> autodiff(BarrierFunctor::Create(kS, kScale));
  const BarrierCost hand_coded(kS, kScale);
  const std::vector<const double*> params = {z.data()};
  const Evaluation expected = EvaluateCost(*autodiff, params, {true});
  const Evaluation actual = EvaluateCost(hand_coded, params, {true});
  EXPECT_EQ(expected.ok, Orientation(z) > 0.0);
  double max_z = 0.0;
  for (double v : z) max_z = std::max(max_z, std::abs(v));
  ExpectEvaluationsAgree(expected, actual, kTolerance, near_s ? 1e-4 * kScale * max_z / kS : 1e-12);
}

// ---- Layer 1: hand-coded == autodiff ---------------------------------------------------

TEST(BarrierTermTest, HandCodedMatchesAutodiffAtRandomPoints) {
  std::mt19937 rng(20150704);
  int feasible = 0, active = 0;
  for (int k = 0; k < kNumRandomPoints; ++k) {
    SCOPED_TRACE("random point " + std::to_string(k));
    // x in [-s/2, 3s/2]: infeasible, active (0 < x < s) and inactive points.
    const Face z = RandomFrame(&rng, -0.5 * kS, 1.5 * kS);
    const double x = Orientation(z);
    feasible += x > 0.0;
    active += x > 0.0 && x < kS;
    ExpectHandCodedMatchesAutodiff(z);
  }
  EXPECT_GT(active, 10);
  EXPECT_GT(feasible - active, 5);
  EXPECT_GT(kNumRandomPoints - feasible, 5);
}

TEST(BarrierTermTest, HandCodedMatchesAutodiffAtTargetedPoints) {
  for (const FacePoint& p : TargetedPoints()) {
    SCOPED_TRACE(p.name + ", x = " + std::to_string(Orientation(p.z)));
    ExpectHandCodedMatchesAutodiff(p.z, p.near_s);
  }
}

TEST(BarrierTermTest, PartialJacobianRequestsGiveSameResidualsAndJacobian) {
  std::mt19937 rng(18);
  const BarrierCost cost(kS, kScale);
  for (int k = 0; k < 10; ++k) {
    const Face z = RandomFrame(&rng, 0.05 * kS, 1.2 * kS);
    SCOPED_TRACE("point " + std::to_string(k));
    ExpectPartialRequestsAgree(cost, {z.data()});
  }
}

// ---- Layer 2: finite differences ----------------------------------------------------

// GradientChecker uses Ridders' method, whose first step is 2^5 ridders_relative_initial_step_size
// max(1, |z_i|) = 0.32 max(1, |z_i|) by default: wider than the smooth branch (0, s) = (0, 0.5),
// so probes would leave it (Evaluate fails at x <= 0, and phi'' jumps at s). A 1e-4 start
// (first step ~3e-3) keeps every probe on the branch of the point.
TEST(BarrierTermTest, GradientCheckerAcceptsHandCodedJacobian) {
  std::mt19937 rng(19);
  const BarrierCost cost(kS, kScale);
  ceres::NumericDiffOptions options;
  options.ridders_relative_initial_step_size = 1e-4;
  for (int k = 0; k < 10; ++k) {
    SCOPED_TRACE("point " + std::to_string(k));
    // Active points, away from 0 and s.
    const Face z = RandomFrame(&rng, 0.1 * kS, 0.9 * kS);
    ExpectGradientCheckerPasses(cost, {z.data()}, options);
  }
  const Face small_x = FrameWithOrientation({0.8, -0.6}, 0.2, 0.05 * kS);
  ExpectGradientCheckerPasses(cost, {small_x.data()}, options);
  const Face inactive = FrameWithOrientation({0.8, -0.6}, 0.2, 1.5 * kS);
  ExpectGradientCheckerPasses(cost, {inactive.data()}, options);
}

// ---- Layer 3: the barrier function -------------------------------------------------

// The printed form of §5: b_s(x) = x^3/s^3 - 3x^2/s^2 + 3x/s, phi_s = 1/b_s - 1 on (0, s).
double PrintedB(double x) {
  return x * x * x / (kS * kS * kS) - 3.0 * x * x / (kS * kS) + 3.0 * x / kS;
}
double PrintedDbDx(double x) {
  return 3.0 * x * x / (kS * kS * kS) - 6.0 * x / (kS * kS) + 3.0 / kS;
}

struct BarrierValue {
  bool ok;
  double residual;
  std::array<double, 4> jacobian;
};

BarrierValue EvaluateBarrier(const Face& z) {
  const BarrierCost cost(kS, kScale);
  BarrierValue value;
  value.residual = std::numeric_limits<double>::quiet_NaN();
  value.jacobian.fill(std::numeric_limits<double>::quiet_NaN());
  const double* params[] = {z.data()};
  double* jacobians[] = {value.jacobian.data()};
  value.ok = cost.Evaluate(params, &value.residual, jacobians);
  return value;
}

// dx/dz for x = z3 z0 - z2 z1.
std::array<double, 4> OrientationGradient(const Face& z) { return {z[3], -z[2], -z[1], z[0]}; }

// Eq. 22: phi_s = inf for x <= 0. Both cost functions report the point as infeasible, with
// and without Jacobians, so that Ceres rejects the step.
TEST(BarrierTermTest, EvaluateFailsWhereOrderIsNotCounterClockwise) {
  std::mt19937 rng(20);
  std::vector<Face> infeasible = {
      {1.0, 0.0, 2.0, 0.0},   // beta parallel to alpha: x = 0 exactly
      {0.0, 0.0, 0.0, 0.0},   // zero field: x = 0
      {0.0, 0.0, 0.3, -1.0},  // alpha = 0: x = 0
      {1.0, 0.0, 0.0, -1.0},  // clockwise: x = -1
      FrameWithOrientation({0.3, 1.2}, 0.5, -1e-12),
  };
  for (int k = 0; k < 10; ++k) infeasible.push_back(RandomFrame(&rng, -2.0, -1e-6));
  const BarrierCost hand_coded(kS, kScale);
  const std::unique_ptr<ceres::CostFunction> autodiff(BarrierFunctor::Create(kS, kScale));
  for (const Face& z : infeasible) {
    SCOPED_TRACE("x = " + std::to_string(Orientation(z)));
    ASSERT_LE(Orientation(z), 0.0);
    EXPECT_FALSE(EvaluateCost(hand_coded, {z.data()}, {true}).ok);
    EXPECT_FALSE(EvaluateCost(hand_coded, {z.data()}, {}).ok);
    EXPECT_FALSE(EvaluateCost(hand_coded, {z.data()}, {false}).ok);
    EXPECT_FALSE(EvaluateCost(*autodiff, {z.data()}, {true}).ok);
    EXPECT_FALSE(EvaluateCost(*autodiff, {z.data()}, {}).ok);
  }
}

TEST(BarrierTermTest, ResidualAndJacobianAreExactlyZeroAtAndAboveS) {
  const std::vector<Face> points = {
      {1.0, 0.0, 0.3, kS},  // x = s exactly
      FrameWithOrientation({0.6, 0.8}, -0.7, kS * (1.0 + 1e-12)),
      FrameWithOrientation({-1.1, 0.2}, 0.1, 2.0 * kS),
      FrameWithOrientation({5.0, 3.0}, 0.0, 1e6),
  };
  for (const Face& z : points) {
    SCOPED_TRACE("x = " + std::to_string(Orientation(z)));
    ASSERT_GE(Orientation(z), kS);
    const BarrierValue value = EvaluateBarrier(z);
    ASSERT_TRUE(value.ok);
    EXPECT_EQ(value.residual, 0.0);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(value.jacobian[i], 0.0) << "entry " << i;
  }
}

TEST(BarrierTermTest, MatchesCubicSplineFormulaBelowS) {
  for (int k = 1; k < 20; ++k) {
    const double x_target = kS * k / 20.0;
    const Face z = FrameWithOrientation(std::polar(1.3, 0.1 * k), 0.25, x_target);
    const double x = Orientation(z);
    SCOPED_TRACE("x = " + std::to_string(x));
    const BarrierValue value = EvaluateBarrier(z);
    ASSERT_TRUE(value.ok);
    const double expected = kScale * (1.0 / PrintedB(x) - 1.0);
    EXPECT_GT(value.residual, 0.0);
    EXPECT_NEAR(value.residual, expected, 1e-10 * expected);
    // d phi / dx = -b'(x) / b(x)^2, times dx/dz.
    const double dphi_dx = -kScale * PrintedDbDx(x) / (PrintedB(x) * PrintedB(x));
    const std::array<double, 4> dx_dz = OrientationGradient(z);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(value.jacobian[i], dphi_dx * dx_dz[i], 1e-9 * std::abs(dphi_dx * dx_dz[i]))
          << "entry " << i;
    }
  }
  // The residual decreases monotonically from infinity at 0+ to 0 at s.
  double previous = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= 20; ++k) {
    const double r = EvaluateBarrier(FrameWithOrientation({1.0, 0.0}, 0.0, kS * k / 20.0)).residual;
    EXPECT_LT(r, previous) << "k = " << k;
    previous = r;
  }
}

// Near 0+: b_s(x) = 3u - 3u^2 + u^3 with u = x/s, so phi_s(x) = 1/(3u) - 2/3 + O(u) grows
// without bound like s / (3x).
TEST(BarrierTermTest, GrowsLikeSOverThreeXNearZero) {
  for (double x : {1e-6, 1e-8, 1e-10}) {
    const Face z = FrameWithOrientation({0.0, 1.0}, 0.0, x);  // alpha = i: x exact
    const BarrierValue value = EvaluateBarrier(z);
    ASSERT_TRUE(value.ok);
    EXPECT_NEAR(value.residual * 3.0 * x / (kScale * kS), 1.0, 3.0 * x / kS + 1e-12) << x;
  }
}

// b_s(s) = 1 and b_s'(s) = 0: with d = 1 - x/s, phi_s = 1/(1 - d^3) - 1 and
// phi_s' = -3 d^2 / (s (1 - d^3)^2), both -> 0 as x -> s-, matching the zero branch above s.
TEST(BarrierTermTest, ContinuousWithContinuousDerivativeAtS) {
  const Face above = FrameWithOrientation({1.0, 0.0}, 0.3, kS * (1.0 + 1e-9));
  const BarrierValue at_above = EvaluateBarrier(above);
  ASSERT_TRUE(at_above.ok);
  EXPECT_EQ(at_above.residual, 0.0);
  for (double d : {1e-2, 1e-3, 1e-4, 1e-6}) {
    SCOPED_TRACE("d = " + std::to_string(d));
    // alpha = 1, beta = 0.3 + i x: x = s (1 - d) to within one rounding.
    const Face z = {1.0, 0.0, 0.3, kS * (1.0 - d)};
    const BarrierValue value = EvaluateBarrier(z);
    ASSERT_TRUE(value.ok);
    const double d_exact = 1.0 - Orientation(z) / kS;
    const double d3 = d_exact * d_exact * d_exact;
    const double expected = kScale * (1.0 / (1.0 - d3) - 1.0);
    EXPECT_NEAR(value.residual, expected, 1e-6 * expected + 4e-16 * kScale);
    EXPECT_LT(value.residual, 2.0 * kScale * d * d * d + 4e-16 * kScale);
    const double expected_dphi = -kScale * 3.0 * d_exact * d_exact / (kS * (1.0 - d3) * (1.0 - d3));
    // dx/dz = (z3, -z2, -z1, z0) = (x, -0.3, 0, 1): check the entries with dx/dz = 1 and x.
    EXPECT_NEAR(value.jacobian[3], expected_dphi, 1e-11 * std::abs(expected_dphi));
    EXPECT_NEAR(value.jacobian[0], expected_dphi * z[3], 1e-11 * std::abs(expected_dphi));
    EXPECT_LT(std::abs(value.jacobian[3]), 4.0 * kScale * d * d / kS);
    // Versus the other side: within the slope change of phi' over the gap d.
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(value.jacobian[i], at_above.jacobian[i], 4.0 * kScale * d * d / kS);
  }
}

}  // namespace
}  // namespace ipvf
