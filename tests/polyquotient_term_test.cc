// Tests of the PolyQuotient term, Eq. 12-14 and 20-21 (cost_functions/polyquotient_term.h),
// in three layers: hand-coded Jacobian == autodiff; ceres::GradientChecker; math invariants
// (Lemma 4.2: with the curl at zero, the residual vanishes exactly for the four
// order-preserving matchings, and the sign of the quotient coefficient is 1/q - q,
// docs/paper_notes.md item 1).
#include "cost_functions/polyquotient_term.h"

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
#include "cost_functions/polycurl_term.h"
#include "field/frame_field.h"
#include "mesh/mesh_geometry.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

using test::Complex;
using test::Face;
using namespace test;  // NOLINT: the shared term-test helpers

constexpr double kScale = 3.0;        // sqrt(w_q) for some w_q; != 1 so that a lost scale shows
constexpr double kTolerance = 1e-10;  // hand-coded vs autodiff, relative
constexpr int kNumRandomPoints = 50;

// ---- Points -------------------------------------------------------------------------

void ExpectHandCodedMatchesAutodiff(const EdgeConstants& edge, const Face& z_f, const Face& z_g) {
  const std::unique_ptr<ceres::CostFunction> autodiff(PolyQuotientFunctor::Create(edge, kScale));
  const PolyQuotientCost hand_coded(edge, kScale);
  ExpectCostsAgree(*autodiff, hand_coded, {z_f.data(), z_g.data()}, kTolerance);
}

// ---- Layer 1: hand-coded == autodiff ---------------------------------------------------

TEST(PolyQuotientTermTest, HandCodedMatchesAutodiffAtRandomPoints) {
  std::mt19937 rng(20150702);
  for (int k = 0; k < kNumRandomPoints; ++k) {
    SCOPED_TRACE("random point " + std::to_string(k));
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    ExpectHandCodedMatchesAutodiff(edge, z_f, z_g);
  }
}

TEST(PolyQuotientTermTest, HandCodedMatchesAutodiffAtTargetedPoints) {
  for (const EdgePoint& p : TargetedEdgePoints()) {
    SCOPED_TRACE(p.name);
    ExpectHandCodedMatchesAutodiff(p.edge, p.z_f, p.z_g);
  }
}

TEST(PolyQuotientTermTest, PartialJacobianRequestsGiveSameResidualsAndBlocks) {
  std::mt19937 rng(12);
  for (int k = 0; k < 10; ++k) {
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    const PolyQuotientCost cost(edge, kScale);
    SCOPED_TRACE("point " + std::to_string(k));
    ExpectPartialRequestsAgree(cost, {z_f.data(), z_g.data()});
  }
}

// ---- Layer 2: finite differences ----------------------------------------------------

TEST(PolyQuotientTermTest, GradientCheckerAcceptsHandCodedJacobian) {
  std::mt19937 rng(4);
  for (int k = 0; k < 10; ++k) {
    SCOPED_TRACE("point " + std::to_string(k));
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    const PolyQuotientCost cost(edge, kScale);
    ExpectGradientCheckerPasses(cost, {z_f.data(), z_g.data()});
  }
}

// ---- Layer 3: math invariants and golden values -------------------------------------

double PolyQuotientAt(const EdgeConstants& edge, const Face& z_f, const Face& z_g) {
  double r;
  PolyQuotientResidual(z_f.data(), z_g.data(), edge, kScale, &r);
  return r;
}

double PolyCurlAt(const EdgeConstants& edge, const Face& z_f, const Face& z_g, int k) {
  double r[2];
  PolyCurlResidual(z_f.data(), z_g.data(), edge, 1.0, 1.0, r);
  return r[k];
}

// The residual as PRINTED in Eq. 20-21 (coefficient q + 1/q): kept only to show that it is
// wrong (docs/paper_notes.md item 1).
double PrintedPlusQuotient(double x_f, double y_f, double x_g, double y_g) {
  return kScale * ((x_f * x_f + y_f * y_f) * x_g * y_g - (x_g * x_g + y_g * y_g) * x_f * y_f);
}

struct Projections {
  double x_f, y_f, x_g, y_g;
};

Projections ProjectAll(const EdgeConstants& edge, const Face& z_f, const Face& z_g) {
  return {Project(Alpha(z_f), edge.e_f), Project(Beta(z_f), edge.e_f),
          Project(Alpha(z_g), edge.e_g), Project(Beta(z_g), edge.e_g)};
}

TEST(PolyQuotientTermTest, GoldenValueUsesMinusSign) {
  // x_f = 2.2, y_f = 0.2, x_g = 3, y_g = -1:
  //   (x_f^2 - y_f^2) x_g y_g - (x_g^2 - y_g^2) x_f y_f = 4.8 (-3) - 8 (0.44) = -17.92,
  // while the printed "+" form would give 4.88 (-3) - 10 (0.44) = -19.04.
  const EdgeConstants edge = MakeEdge({0.6, 0.8}, {0.0, 1.0});
  const Face z_f = {1.0, 2.0, -1.0, 1.0}, z_g = {5.0, 3.0, 7.0, -1.0};
  EXPECT_NEAR(PolyQuotientAt(edge, z_f, z_g), kScale * -17.92, 1e-12);
  EXPECT_NEAR(PrintedPlusQuotient(2.2, 0.2, 3.0, -1.0), kScale * -19.04, 1e-12);
}

// Eq. 13 with the corrected sign: Q(r) = (r - q)(r + 1/q) = r^2 + (1/q - q) r - 1. The
// residual is the difference of the non-constant coefficients times the common denominator
// x_f y_f x_g y_g (Eq. 20-21): r = s x_f y_f x_g y_g [(1/q_g - q_g) - (1/q_f - q_f)].
TEST(PolyQuotientTermTest, EqualsCoefficientDifferenceTimesCommonDenominator) {
  std::mt19937 rng(9);
  for (int k = 0; k < 20; ++k) {
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    const Projections p = ProjectAll(edge, z_f, z_g);
    const double q_f = p.x_f / p.y_f, q_g = p.x_g / p.y_g;
    const double expected =
        kScale * p.x_f * p.y_f * p.x_g * p.y_g * ((1.0 / q_g - q_g) - (1.0 / q_f - q_f));
    EXPECT_NEAR(PolyQuotientAt(edge, z_f, z_g), expected, 1e-10 * (1.0 + std::abs(expected)))
        << "point " << k;
  }
}

// The eight matchings of {alpha, beta, -alpha, -beta}: the first four keep the cyclic
// order (Fig. 6), the last four reverse it.
struct Matching {
  std::string name;
  bool order_preserving;
  Face (*apply)(const Face&);
};

std::vector<Matching> AllMatchings() {
  return {
      {"identity", true, [](const Face& z) { return MakeFace(Alpha(z), Beta(z)); }},
      {"(beta, -alpha)", true, [](const Face& z) { return MakeFace(Beta(z), -Alpha(z)); }},
      {"(-alpha, -beta)", true, [](const Face& z) { return MakeFace(-Alpha(z), -Beta(z)); }},
      {"(-beta, alpha)", true, [](const Face& z) { return MakeFace(-Beta(z), Alpha(z)); }},
      {"(beta, alpha)", false, [](const Face& z) { return MakeFace(Beta(z), Alpha(z)); }},
      {"(alpha, -beta)", false, [](const Face& z) { return MakeFace(Alpha(z), -Beta(z)); }},
      {"(-alpha, beta)", false, [](const Face& z) { return MakeFace(-Alpha(z), Beta(z)); }},
      {"(-beta, -alpha)", false, [](const Face& z) { return MakeFace(-Beta(z), -Alpha(z)); }},
  };
}

// Lemma 4.2 at random curl-free pairs (equal projections, arbitrary normal components):
// PolyCurl vanishes under all eight matchings of g, PolyQuotient exactly under the four
// order-preserving ones. For the reversing ones it equals +-2 x y (x^2 - y^2) != 0.
TEST(PolyQuotientTermTest, VanishesExactlyForOrderPreservingMatchingsOfCurlFreePairs) {
  std::mt19937 rng(10);
  for (int k = 0; k < kNumRandomPoints; ++k) {
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng);
    const double x = Project(Alpha(z_f), edge.e_f), y = Project(Beta(z_f), edge.e_f);
    const Complex i(0.0, 1.0);
    std::uniform_real_distribution<double> normal(-2.0, 2.0);
    const double n_a = normal(rng), n_b = normal(rng);
    const Face z_g = MakeFace((x + n_a * i) * edge.e_g, (y + n_b * i) * edge.e_g);
    const double generic = 2.0 * std::abs(x * y * (x * x - y * y));
    ASSERT_GT(generic, 1e-4) << "point " << k << " is not generic";
    for (const Matching& matching : AllMatchings()) {
      SCOPED_TRACE("point " + std::to_string(k) + ", matching " + matching.name);
      const Face z_g_matched = matching.apply(z_g);
      EXPECT_LT(std::abs(PolyCurlAt(edge, z_f, z_g_matched, 0)), 1e-12 * 16.0);
      EXPECT_LT(std::abs(PolyCurlAt(edge, z_f, z_g_matched, 1)), 1e-12 * 16.0);
      const double q = PolyQuotientAt(edge, z_f, z_g_matched);
      if (matching.order_preserving) {
        EXPECT_LT(std::abs(q), kScale * 1e-12 * 256.0);
      } else {
        EXPECT_NEAR(std::abs(q), kScale * generic, 1e-10 * kScale * generic);
      }
    }
  }
}

// docs/paper_notes.md item 1: the valid cyclic shift (alpha_g, beta_g) -> (beta_g, -alpha_g) maps
// q -> -1/q, which keeps 1/q - q and flips q + 1/q. The printed "+" form therefore penalizes
// this order-preserving matching by -2 (x^2 + y^2) x y, while the minus form vanishes.
TEST(PolyQuotientTermTest, PrintedPlusSignWouldPenalizeValidCyclicShift) {
  std::mt19937 rng(13);
  for (int k = 0; k < 20; ++k) {
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng);
    const double x = Project(Alpha(z_f), edge.e_f), y = Project(Beta(z_f), edge.e_f);
    const Face z_g =
        MakeFace((x + 0.5 * Complex(0, 1)) * edge.e_g, (y - 1.5 * Complex(0, 1)) * edge.e_g);
    const Face shifted = MakeFace(Beta(z_g), -Alpha(z_g));
    const Projections p = ProjectAll(edge, z_f, shifted);
    EXPECT_LT(std::abs(PolyQuotientAt(edge, z_f, shifted)), kScale * 1e-12 * 256.0);
    const double plus = PrintedPlusQuotient(p.x_f, p.y_f, p.x_g, p.y_g);
    const double expected_plus = -2.0 * kScale * (x * x + y * y) * x * y;
    EXPECT_NEAR(plus, expected_plus, 1e-10 * std::abs(expected_plus));
    EXPECT_GT(std::abs(plus), 1e-3) << "point " << k;
  }
}

// alpha = grad u, beta = grad v of piecewise-linear u, v on curved meshes: the quotient
// residual vanishes under the identity and the cyclic shift (alpha_g, beta_g) ->
// (beta_g, -alpha_g), where the printed "+" form does not; under the order-reversing swap
// (alpha_g, beta_g) -> (beta_g, alpha_g) PolyCurl still vanishes but PolyQuotient does not.
TEST(PolyQuotientTermTest, GradientsOfPiecewiseLinearFunctionsOnCurvedMeshes) {
  for (const test::NamedMesh& m : test::CurvedMeshes()) {
    SCOPED_TRACE(m.name);
    MeshGeometry geometry;
    std::string error;
    ASSERT_TRUE(ComputeMeshGeometry(m.mesh, &geometry, &error)) << error;
    ASSERT_FALSE(geometry.interior_edges.empty());
    const FrameField field = test::GradientField(m.mesh, geometry, test::SmoothU, test::SmoothV);
    const double mean_length = field.MeanLength();
    ASSERT_GT(mean_length, 0.1);
    int curved_edges = 0, plus_penalized = 0, swap_penalized = 0;
    for (const InteriorEdge& e : geometry.interior_edges) {
      if (std::abs(e.constants.t_fg - 1.0) > 1e-3) ++curved_edges;
      Face z_f, z_g;
      std::copy_n(field.face(e.f), 4, z_f.begin());
      std::copy_n(field.face(e.g), 4, z_g.begin());
      const double m_edge = std::max({std::abs(Alpha(z_f)), std::abs(Beta(z_f)),
                                      std::abs(Alpha(z_g)), std::abs(Beta(z_g)), mean_length});
      const double tolerance = kScale * 1e-10 * std::pow(m_edge, 4);
      const std::string where = "edge " + std::to_string(e.edge_index);
      EXPECT_LT(std::abs(PolyQuotientAt(e.constants, z_f, z_g)), tolerance) << where;

      const Face shifted = MakeFace(Beta(z_g), -Alpha(z_g));  // order-preserving
      EXPECT_LT(std::abs(PolyQuotientAt(e.constants, z_f, shifted)), tolerance) << where;
      const Projections p = ProjectAll(e.constants, z_f, shifted);
      const double plus = PrintedPlusQuotient(p.x_f, p.y_f, p.x_g, p.y_g);
      EXPECT_NEAR(plus, -2.0 * kScale * (p.x_f * p.x_f + p.y_f * p.y_f) * p.x_f * p.y_f, tolerance)
          << where;
      if (std::abs(plus) > 1e3 * tolerance) ++plus_penalized;

      const Face swapped = MakeFace(Beta(z_g), Alpha(z_g));  // reverses the order
      EXPECT_LT(std::abs(PolyCurlAt(e.constants, z_f, swapped, 0)), 1e-10 * std::pow(m_edge, 4))
          << where;
      EXPECT_LT(std::abs(PolyCurlAt(e.constants, z_f, swapped, 1)), 1e-10 * m_edge * m_edge)
          << where;
      const double q_swapped = PolyQuotientAt(e.constants, z_f, swapped);
      const double x = p.x_f, y = p.y_f;
      EXPECT_NEAR(q_swapped, 2.0 * kScale * x * y * (x * x - y * y), tolerance) << where;
      if (std::abs(q_swapped) > 1e3 * tolerance) ++swap_penalized;
    }
    const int num_edges = static_cast<int>(geometry.interior_edges.size());
    EXPECT_GT(curved_edges, 0) << "the mesh is not curved";
    // Generic edges: all but the few where x y (x^2 - y^2) happens to be tiny.
    EXPECT_GT(plus_penalized, 0.9 * num_edges);
    EXPECT_GT(swap_penalized, 0.9 * num_edges);
  }
}

// docs/paper_notes.md item 4: the residual is even in e on each face, so edge orientation is
// irrelevant.
TEST(PolyQuotientTermTest, InvariantUnderEdgeOrientation) {
  std::mt19937 rng(6);
  for (int k = 0; k < 10; ++k) {
    const EdgeConstants edge = RandomEdge(&rng);
    const EdgeConstants reversed = MakeEdge(-edge.e_f, -edge.e_g);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    const double expected = PolyQuotientAt(edge, z_f, z_g);
    ASSERT_GT(std::abs(expected), 1e-6);
    EXPECT_NEAR(PolyQuotientAt(reversed, z_f, z_g), expected, 1e-13 * std::abs(expected));
  }
}

}  // namespace
}  // namespace ipvf
