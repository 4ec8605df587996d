// Tests of the 6-field terms (cost_functions/six_polycurl_term.h, six_order_term.h;
// docs/n_polyvectors.md sections 2-3), in the three layers of the frame terms' tests:
// hand-coded Jacobian == autodiff; ceres::GradientChecker; the math: on hand-made matchings,
// PolyCurl vanishes for all 12 symmetries of the hexagon and the order term exactly for the 6
// rotations (Lemma 6), with |R| = 2 |Delta_f e3_f| for the reflections.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "cost_function_test_util.h"
#include "cost_functions/six_order_term.h"
#include "cost_functions/six_polycurl_term.h"
#include "cost_functions/six_smoothness_term.h"

namespace ipvf {
namespace {

using test::Complex;
using test::Face;
using namespace test;  // NOLINT: the shared term-test helpers

constexpr double kScale4 = 1.7, kScale0 = 2.9;  // != 1 and != each other, so a lost scale shows
constexpr double kOrderScale = 3.0;
constexpr double kTolerance = 1e-10;

void ExpectTermsMatchAutodiff(const EdgeConstants& edge, const Face& z_f, const Face& z_g) {
  const std::unique_ptr<ceres::CostFunction> smooth(
      SixSmoothnessFunctor::Create(edge, kScale4, kScale0));
  ExpectCostsAgree(*smooth, SixSmoothnessCost(edge, kScale4, kScale0), {z_f.data(), z_g.data()},
                   kTolerance);
  const std::unique_ptr<ceres::CostFunction> curl(
      SixPolyCurlFunctor::Create(edge, kScale4, kScale0));
  ExpectCostsAgree(*curl, SixPolyCurlCost(edge, kScale4, kScale0), {z_f.data(), z_g.data()},
                   kTolerance);
  const std::unique_ptr<ceres::CostFunction> order(SixOrderFunctor::Create(edge, kOrderScale));
  ExpectCostsAgree(*order, SixOrderCost(edge, kOrderScale), {z_f.data(), z_g.data()}, kTolerance);
}

TEST(SixFieldTermsTest, HandCodedMatchesAutodiffAtRandomAndTargetedPoints) {
  std::mt19937 rng(20261222);
  for (int k = 0; k < 50; ++k) {
    SCOPED_TRACE("random point " + std::to_string(k));
    ExpectTermsMatchAutodiff(RandomEdge(&rng), RandomFace(&rng), RandomFace(&rng));
  }
  for (const EdgePoint& p : TargetedEdgePoints()) {
    SCOPED_TRACE(p.name);
    ExpectTermsMatchAutodiff(p.edge, p.z_f, p.z_g);
  }
}

TEST(SixFieldTermsTest, PartialJacobianRequestsAndTheGradientChecker) {
  std::mt19937 rng(5);
  for (int k = 0; k < 10; ++k) {
    SCOPED_TRACE("point " + std::to_string(k));
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    const SixPolyCurlCost curl(edge, kScale4, kScale0);
    const SixOrderCost order(edge, kOrderScale);
    const SixSmoothnessCost smooth(edge, kScale4, kScale0);
    ExpectPartialRequestsAgree(smooth, {z_f.data(), z_g.data()});
    ExpectGradientCheckerPasses(smooth, {z_f.data(), z_g.data()});
    ExpectPartialRequestsAgree(curl, {z_f.data(), z_g.data()});
    ExpectPartialRequestsAgree(order, {z_f.data(), z_g.data()});
    ExpectGradientCheckerPasses(curl, {z_f.data(), z_g.data()});
    ExpectGradientCheckerPasses(order, {z_f.data(), z_g.data()});
  }
}

// The 6-set in counter-clockwise order when Im(beta conj(alpha)) > 0 (docs/n_polyvectors.md,
// Lemma 2): V = (alpha, -gamma, beta, -alpha, gamma, -beta), gamma = -alpha - beta.
std::array<Complex, 6> Cyclic(const Face& z) {
  const Complex a = Alpha(z), b = Beta(z), g = -a - b;
  return {a, -g, b, -a, g, -b};
}

// A face g whose vectors have, on e_g, the projections that f's vectors V_f[j] have on e_f, for
// alpha_g <- V_f[ka], beta_g <- V_f[kb] (gamma_g follows, as its projection does), with random
// components along the edge's normal: g is matched to f by that symmetry and curl-free across
// the edge. Rotation by k steps: (ka, kb) = (k, k + 2); reflection j -> k - j: (k, k - 2).
Face Matched(const Face& z_f, const EdgeConstants& edge, int ka, int kb, std::mt19937* rng) {
  const std::array<Complex, 6> v = Cyclic(z_f);
  std::uniform_real_distribution<double> normal(-1.5, 1.5);
  const Complex i(0.0, 1.0);
  const auto with = [&](const Complex& u) {
    return edge.e_g * (Project(u, edge.e_f) + i * normal(*rng));
  };
  return MakeFace(with(v[((ka % 6) + 6) % 6]), with(v[((kb % 6) + 6) % 6]));
}

double Delta(const Face& z, const Complex& e) {
  const double a = Project(Alpha(z), e), b = Project(Beta(z), e), c = -a - b;
  return (a - b) * (b - c) * (c - a);
}

double E3(const Face& z, const Complex& e) {
  const double a = Project(Alpha(z), e), b = Project(Beta(z), e);
  return a * b * (-a - b);
}

TEST(SixFieldTermsTest, OnHandMadeMatchingsTheOrderTermVanishesExactlyForRotations) {
  std::mt19937 rng(60);
  int told_apart = 0;  // points whose reflections give |R| > 1e-6
  for (int point = 0; point < 40; ++point) {
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng);
    const double reflection_residual =
        2.0 * kOrderScale * std::abs(Delta(z_f, edge.e_f) * E3(z_f, edge.e_f));
    for (int k = 0; k < 6; ++k) {
      for (bool rotation : {true, false}) {
        SCOPED_TRACE("point " + std::to_string(point) +
                     (rotation ? ", rotation " : ", reflection ") + std::to_string(k));
        const Face z_g = Matched(z_f, edge, k, rotation ? k + 2 : k - 2, &rng);
        double curl[2], order;
        const double* params[2] = {z_f.data(), z_g.data()};
        ASSERT_TRUE(SixPolyCurlCost(edge, kScale4, kScale0).Evaluate(params, curl, nullptr));
        ASSERT_TRUE(SixOrderCost(edge, kOrderScale).Evaluate(params, &order, nullptr));
        // Curl-free for every symmetry (Lemma 5).
        EXPECT_NEAR(curl[0], 0.0, 1e-12);
        EXPECT_NEAR(curl[1], 0.0, 1e-12);
        if (rotation) {
          EXPECT_NEAR(order, 0.0, 1e-12);
        } else {
          EXPECT_NEAR(std::abs(order), reflection_residual, 1e-9 * (1.0 + reflection_residual));
        }
      }
    }
    if (reflection_residual > 1e-6) ++told_apart;
  }
  // The reflections are told apart except near the mirror lines Delta_f e3_f = 0 (a vector
  // parallel or perpendicular to the edge, or two equal projections).
  EXPECT_GE(told_apart, 36);
}

// An unrelated g: not curl-free; and the curl residuals are the coefficient differences of the
// degree-6 curl polynomial prod (r^2 - x_i^2) (c4, c0, with c2 = c4^2 / 4), checked by
// expanding the polynomial at a few r.
TEST(SixFieldTermsTest, TheCurlResidualsAreTheCurlPolynomialsCoefficients) {
  std::mt19937 rng(9);
  for (int k = 0; k < 20; ++k) {
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    double curl[2];
    const double* params[2] = {z_f.data(), z_g.data()};
    ASSERT_TRUE(SixPolyCurlCost(edge, 1.0, 1.0).Evaluate(params, curl, nullptr));
    // P_f(r) - P_g(r) = (c4_f - c4_g) r^4 + (c2_f - c2_g) r^2 + (c0_f - c0_g).
    auto poly = [](const Face& z, const Complex& e, double r) {
      const double a = Project(Alpha(z), e), b = Project(Beta(z), e), c = -a - b;
      return (r * r - a * a) * (r * r - b * b) * (r * r - c * c);
    };
    auto c4 = [&](const Face& z, const Complex& e) {
      const double a = Project(Alpha(z), e), b = Project(Beta(z), e), c = -a - b;
      return -(a * a + b * b + c * c);
    };
    const double d4 = c4(z_f, edge.e_f) - c4(z_g, edge.e_g);
    const double d2 =
        (c4(z_f, edge.e_f) * c4(z_f, edge.e_f) - c4(z_g, edge.e_g) * c4(z_g, edge.e_g)) / 4.0;
    EXPECT_NEAR(curl[0], d4, 1e-12);
    for (double r : {0.0, 0.5, 1.3, 2.0}) {
      const double expected = poly(z_f, edge.e_f, r) - poly(z_g, edge.e_g, r);
      EXPECT_NEAR(curl[0] * std::pow(r, 4) + d2 * r * r + curl[1], expected,
                  1e-10 * (1.0 + std::abs(expected)));
    }
    EXPECT_GT(std::abs(curl[0]) + std::abs(curl[1]), 1e-6);  // random faces are not matched
  }
}

// The smoothness term's coefficients are those of (z^2 - alpha^2)(z^2 - beta^2)(z^2 - gamma^2)
// (expanded at a few z), they do not depend on the labels (any of the 6 labelings of the same
// 6-set), and the residual vanishes across an edge when g's 6-set is f's transported (as
// t_fg moves a vector of f into g's frame), whatever the labels, and not otherwise.
TEST(SixFieldTermsTest, SmoothnessVanishesExactlyForTheTransportedSixSet) {
  std::mt19937 rng(17);
  for (int k = 0; k < 20; ++k) {
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng);
    double c4[2], c0[2];
    SixCoefficients(z_f.data(), c4, c0);
    const Complex a = Alpha(z_f), b = Beta(z_f), g = -a - b, C4(c4[0], c4[1]), C0(c0[0], c0[1]);
    for (const Complex z : {Complex(0.3, -0.2), Complex(1.1, 0.7), Complex(-0.5, 1.4)}) {
      const Complex expected = (z * z - a * a) * (z * z - b * b) * (z * z - g * g);
      const Complex got = std::pow(z, 6) + C4 * std::pow(z, 4) + 0.25 * C4 * C4 * z * z + C0;
      EXPECT_LT(std::abs(got - expected), 1e-12 * (1.0 + std::abs(expected)));
    }
    const std::array<Complex, 6> v = Cyclic(z_f);
    for (int shift = 0; shift < 6; ++shift) {
      SCOPED_TRACE("labels shifted by " + std::to_string(shift));
      const Face z_g = MakeFace(v[shift] * edge.t_fg, v[(shift + 2) % 6] * edge.t_fg);
      double r[4];
      const double* params[2] = {z_f.data(), z_g.data()};
      ASSERT_TRUE(SixSmoothnessCost(edge, kScale4, kScale0).Evaluate(params, r, nullptr));
      for (double x : r) EXPECT_NEAR(x, 0.0, 1e-12);
    }
    const Face other = RandomFace(&rng);
    double r[4];
    const double* params[2] = {z_f.data(), other.data()};
    ASSERT_TRUE(SixSmoothnessCost(edge, kScale4, kScale0).Evaluate(params, r, nullptr));
    EXPECT_GT(std::abs(r[0]) + std::abs(r[1]) + std::abs(r[2]) + std::abs(r[3]), 1e-6);
  }
}

}  // namespace
}  // namespace ipvf
