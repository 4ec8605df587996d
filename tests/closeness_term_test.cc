// Tests of the constraint / regularization term, Eq. 23 (cost_functions/closeness_term.h),
// in three layers: hand-coded Jacobian == autodiff; ceres::GradientChecker; the residual
// scale (z[offset + i] - target[i]) for the three block shapes (alpha only, beta only, both)
// and the target read through its pointer (how the staged solver moves its anchor).
#include "cost_functions/closeness_term.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "ceres/gradient_checker.h"
#include "cost_function_test_util.h"

namespace ipvf {
namespace {

using test::Face;
using namespace test;  // NOLINT: the shared term-test helpers

constexpr double kScale =
    10.0;  // sqrt(w_cn) for the code's w_cn = 100 (docs/paper_notes.md item 10)
constexpr double kTolerance = 1e-10;  // hand-coded vs autodiff, relative
constexpr int kNumRandomPoints = 50;

// ---- Points -------------------------------------------------------------------------

Face RandomEntries(std::mt19937* rng, double magnitude = 1.0) {
  std::uniform_real_distribution<double> u(-2.0 * magnitude, 2.0 * magnitude);
  Face z;
  for (double& v : z) v = u(*rng);
  return z;
}

template <int kCount>
void ExpectHandCodedMatchesAutodiff(const double* target, int offset, const Face& z) {
  const std::unique_ptr<ceres::CostFunction> autodiff(
      ClosenessFunctor<kCount>::Create(target, offset, kScale));
  const ClosenessCost<kCount> hand_coded(target, offset, kScale);
  const std::vector<const double*> params = {z.data()};
  const Evaluation expected = EvaluateCost(*autodiff, params, {true});
  const Evaluation actual = EvaluateCost(hand_coded, params, {true});
  ASSERT_TRUE(expected.ok);
  ExpectEvaluationsAgree(expected, actual, kTolerance);
}

// Runs `check(std::integral_constant<int, kCount>, offset, name)` for the three block shapes
// of closeness_term.h.
template <typename Check>
void ForEachShape(Check check) {
  check(std::integral_constant<int, 2>(), 0, "alpha only (kCount 2, offset 0)");
  check(std::integral_constant<int, 2>(), 2, "beta only (kCount 2, offset 2)");
  check(std::integral_constant<int, 4>(), 0, "both (kCount 4, offset 0)");
}

// ---- Layer 1: hand-coded == autodiff ---------------------------------------------------

TEST(ClosenessTermTest, HandCodedMatchesAutodiffAtRandomPoints) {
  std::mt19937 rng(20150705);
  ForEachShape([&](auto count, int offset, const std::string& name) {
    constexpr int kCount = decltype(count)::value;
    for (int k = 0; k < kNumRandomPoints; ++k) {
      SCOPED_TRACE(name + ", random point " + std::to_string(k));
      const Face target = RandomEntries(&rng), z = RandomEntries(&rng);
      ExpectHandCodedMatchesAutodiff<kCount>(target.data(), offset, z);
    }
  });
}

TEST(ClosenessTermTest, HandCodedMatchesAutodiffAtTargetedPoints) {
  std::mt19937 rng(7);
  ForEachShape([&](auto count, int offset, const std::string& name) {
    constexpr int kCount = decltype(count)::value;
    const Face target = RandomEntries(&rng);
    std::vector<std::pair<std::string, Face>> points = {
        {"zero field", Face{0.0, 0.0, 0.0, 0.0}},
        {"small magnitudes (1e-3)", RandomEntries(&rng, 1e-3)},
        {"large magnitudes (1e3)", RandomEntries(&rng, 1e3)},
    };
    // z equal to the target on the constrained entries: zero residual.
    Face on_target = RandomEntries(&rng);
    for (int i = 0; i < kCount; ++i) on_target[offset + i] = target[i];
    points.push_back({"on target", on_target});
    for (const auto& [point_name, z] : points) {
      SCOPED_TRACE(name + ", " + point_name);
      ExpectHandCodedMatchesAutodiff<kCount>(target.data(), offset, z);
    }
  });
}

TEST(ClosenessTermTest, PartialJacobianRequestsGiveSameResidualsAndJacobian) {
  std::mt19937 rng(21);
  ForEachShape([&](auto count, int offset, const std::string& name) {
    constexpr int kCount = decltype(count)::value;
    const Face target = RandomEntries(&rng), z = RandomEntries(&rng);
    const ClosenessCost<kCount> cost(target.data(), offset, kScale);
    SCOPED_TRACE(name);
    ExpectPartialRequestsAgree(cost, {z.data()});
  });
}

// ---- Layer 2: finite differences ----------------------------------------------------

TEST(ClosenessTermTest, GradientCheckerAcceptsHandCodedJacobian) {
  std::mt19937 rng(22);
  ForEachShape([&](auto count, int offset, const std::string& name) {
    constexpr int kCount = decltype(count)::value;
    for (int k = 0; k < 5; ++k) {
      SCOPED_TRACE(name + ", point " + std::to_string(k));
      const Face target = RandomEntries(&rng), z = RandomEntries(&rng);
      const ClosenessCost<kCount> cost(target.data(), offset, kScale);
      ExpectGradientCheckerPasses(cost, {z.data()});
    }
  });
}

// ---- Layer 3: residual and Jacobian values -------------------------------------------

// Eq. 23: r_i = scale (z[offset + i] - target[i]); the Jacobian selects the constrained
// entries: scale at (i, offset + i), 0 elsewhere (so a partial constraint leaves beta free).
TEST(ClosenessTermTest, ResidualIsScaledDifferenceOnTheConstrainedEntries) {
  const Face z = {1.0, -2.0, 3.5, 0.25};
  const double target[4] = {0.5, 0.5, -1.0, 2.0};
  ForEachShape([&](auto count, int offset, const std::string& name) {
    constexpr int kCount = decltype(count)::value;
    SCOPED_TRACE(name);
    const ClosenessCost<kCount> cost(target, offset, kScale);
    const Evaluation eval = EvaluateCost(cost, {z.data()}, {true});
    ASSERT_TRUE(eval.ok);
    ASSERT_EQ(static_cast<int>(eval.residuals.size()), kCount);
    for (int i = 0; i < kCount; ++i) {
      EXPECT_DOUBLE_EQ(eval.residuals[i], kScale * (z[offset + i] - target[i])) << "residual " << i;
      for (int j = 0; j < kFaceBlockSize; ++j) {
        EXPECT_EQ(eval.jacobians[0][i * kFaceBlockSize + j], j == offset + i ? kScale : 0.0)
            << "jacobian (" << i << ", " << j << ")";
      }
    }
  });
  // Golden values: alpha only gives 10 (1 - 0.5, -2 - 0.5); beta only 10 (3.5 - 0.5, 0.25 - 0.5).
  double r[2];
  const double* params[] = {z.data()};
  ASSERT_TRUE(ClosenessCost<2>(target, 0, kScale).Evaluate(params, r, nullptr));
  EXPECT_DOUBLE_EQ(r[0], 5.0);
  EXPECT_DOUBLE_EQ(r[1], -25.0);
  ASSERT_TRUE(ClosenessCost<2>(target, 2, kScale).Evaluate(params, r, nullptr));
  EXPECT_DOUBLE_EQ(r[0], 30.0);
  EXPECT_DOUBLE_EQ(r[1], -2.5);
}

// The target is read through the pointer at every Evaluate, not copied at construction: the
// staged solver moves the anchor z_prev between stages by writing the array.
TEST(ClosenessTermTest, TargetIsReadThroughThePointer) {
  const Face z = {1.0, 2.0, 3.0, 4.0};
  ForEachShape([&](auto count, int offset, const std::string& name) {
    constexpr int kCount = decltype(count)::value;
    SCOPED_TRACE(name);
    std::array<double, kCount> target;
    target.fill(0.0);
    const ClosenessCost<kCount> hand_coded(target.data(), offset, kScale);
    const std::unique_ptr<ceres::CostFunction> autodiff(
        ClosenessFunctor<kCount>::Create(target.data(), offset, kScale));
    const std::vector<const double*> params = {z.data()};
    const Evaluation before = EvaluateCost(hand_coded, params, {true});
    for (int i = 0; i < kCount; ++i) EXPECT_DOUBLE_EQ(before.residuals[i], kScale * z[offset + i]);
    // Move the anchor onto z: both cost functions now see a zero residual.
    for (int i = 0; i < kCount; ++i) target[i] = z[offset + i];
    const Evaluation after = EvaluateCost(hand_coded, params, {true});
    const Evaluation after_autodiff = EvaluateCost(*autodiff, params, {true});
    for (int i = 0; i < kCount; ++i) {
      EXPECT_EQ(after.residuals[i], 0.0) << "residual " << i;
      EXPECT_EQ(after_autodiff.residuals[i], 0.0) << "residual " << i;
    }
    // And once more to a different anchor.
    for (int i = 0; i < kCount; ++i) target[i] = -1.0 - i;
    const Evaluation moved = EvaluateCost(hand_coded, params, {});
    for (int i = 0; i < kCount; ++i)
      EXPECT_DOUBLE_EQ(moved.residuals[i], kScale * (z[offset + i] + 1.0 + i)) << "residual " << i;
  });
}

// ---- The direction-only partial constraint (DirectionCost) ----------------------------

TEST(DirectionTermTest, HandCodedMatchesAutodiffAndTheGradientChecker) {
  std::mt19937 rng(23);
  for (int k = 0; k < kNumRandomPoints; ++k) {
    SCOPED_TRACE("random point " + std::to_string(k));
    const Complex d = RandomUnit(&rng);
    const Face z = RandomEntries(&rng);
    const std::unique_ptr<ceres::CostFunction> autodiff(
        DirectionFunctor::Create(d.real(), d.imag(), kScale));
    const DirectionCost hand_coded(d.real(), d.imag(), kScale);
    const std::vector<const double*> params = {z.data()};
    const Evaluation expected = EvaluateCost(*autodiff, params, {true});
    ASSERT_TRUE(expected.ok);
    ExpectEvaluationsAgree(expected, EvaluateCost(hand_coded, params, {true}), kTolerance);
    ExpectGradientCheckerPasses(hand_coded, params);
  }
}

// Zero for alpha along the direction at any length and either sign, whatever beta is; the
// length of alpha across it (times the scale) otherwise.
TEST(DirectionTermTest, HoldsTheDirectionOnly) {
  std::mt19937 rng(5);
  for (int k = 0; k < 20; ++k) {
    const Complex d = RandomUnit(&rng), beta = RandomUnit(&rng);
    const DirectionCost cost(d.real(), d.imag(), kScale);
    for (double length : {-3.0, -0.5, 0.1, 1.0, 7.0}) {
      const Face along = MakeFace(length * d, 2.0 * beta);
      EXPECT_NEAR(EvaluateCost(cost, {along.data()}, {}).residuals[0], 0.0, 1e-12);
      const Face across = MakeFace(length * d * Complex(0.0, 1.0), beta);
      EXPECT_NEAR(std::abs(EvaluateCost(cost, {across.data()}, {}).residuals[0]),
                  kScale * std::abs(length), 1e-12);
    }
  }
}

}  // namespace
}  // namespace ipvf
