// Tests of the PolyCurl term, Eq. 9-11 and 19 (cost_functions/polycurl_term.h), in three
// layers: hand-coded Jacobian == autodiff; ceres::GradientChecker; math invariants (the
// residual vanishes for the gradients of piecewise-linear functions on curved meshes, under
// all eight matchings of the frame, and is even in each vector).
#include "cost_functions/polycurl_term.h"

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
#include "field/frame_field.h"
#include "mesh/mesh_geometry.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

using test::Complex;
using test::Face;
using namespace test;  // NOLINT: the shared term-test helpers

// Eq. 19 weights Delta c0 by w_p^2 and Delta c2 by w_p: residual scales w_p and sqrt(w_p)
// with the paper's w_p = 10. Distinct values catch a swapped scale in either cost.
constexpr double kScale0 = 10.0;
const double kScale2 = std::sqrt(10.0);
constexpr double kTolerance = 1e-10;  // hand-coded vs autodiff, relative
constexpr int kNumRandomPoints = 50;

// ---- Points -------------------------------------------------------------------------

void ExpectHandCodedMatchesAutodiff(const EdgeConstants& edge, const Face& z_f, const Face& z_g) {
  const std::unique_ptr<ceres::CostFunction> autodiff(
      PolyCurlFunctor::Create(edge, kScale0, kScale2));
  const PolyCurlCost hand_coded(edge, kScale0, kScale2);
  ExpectCostsAgree(*autodiff, hand_coded, {z_f.data(), z_g.data()}, kTolerance);
}

// ---- Layer 1: hand-coded == autodiff ---------------------------------------------------

TEST(PolyCurlTermTest, HandCodedMatchesAutodiffAtRandomPoints) {
  std::mt19937 rng(20150701);
  for (int k = 0; k < kNumRandomPoints; ++k) {
    SCOPED_TRACE("random point " + std::to_string(k));
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    ExpectHandCodedMatchesAutodiff(edge, z_f, z_g);
  }
}

TEST(PolyCurlTermTest, HandCodedMatchesAutodiffAtTargetedPoints) {
  for (const EdgePoint& p : TargetedEdgePoints()) {
    SCOPED_TRACE(p.name);
    ExpectHandCodedMatchesAutodiff(p.edge, p.z_f, p.z_g);
  }
}

TEST(PolyCurlTermTest, PartialJacobianRequestsGiveSameResidualsAndBlocks) {
  std::mt19937 rng(11);
  for (int k = 0; k < 10; ++k) {
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    const PolyCurlCost cost(edge, kScale0, kScale2);
    SCOPED_TRACE("point " + std::to_string(k));
    ExpectPartialRequestsAgree(cost, {z_f.data(), z_g.data()});
  }
}

// ---- Layer 2: finite differences ----------------------------------------------------

TEST(PolyCurlTermTest, GradientCheckerAcceptsHandCodedJacobian) {
  std::mt19937 rng(3);
  for (int k = 0; k < 10; ++k) {
    SCOPED_TRACE("point " + std::to_string(k));
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    const PolyCurlCost cost(edge, kScale0, kScale2);
    ExpectGradientCheckerPasses(cost, {z_f.data(), z_g.data()});
  }
}

// ---- Layer 3: math invariants and golden values -------------------------------------

double PolyCurlAt(const EdgeConstants& edge, const Face& z_f, const Face& z_g, int k) {
  double r[2];
  PolyCurlResidual(z_f.data(), z_g.data(), edge, kScale0, kScale2, r);
  return r[k];
}

TEST(PolyCurlTermTest, GoldenValue) {
  // x_f = <(1,2), (0.6,0.8)> = 2.2, y_f = <(-1,1), (0.6,0.8)> = 0.2, x_g = 3, y_g = -1:
  // c0_f = 0.1936, c0_g = 9, c2_f = -4.88, c2_g = -10 (Eq. 11).
  const EdgeConstants edge = MakeEdge({0.6, 0.8}, {0.0, 1.0});
  const Face z_f = {1.0, 2.0, -1.0, 1.0}, z_g = {5.0, 3.0, 7.0, -1.0};
  EXPECT_NEAR(PolyCurlAt(edge, z_f, z_g, 0), kScale0 * (0.1936 - 9.0), 1e-12);
  EXPECT_NEAR(PolyCurlAt(edge, z_f, z_g, 1), kScale2 * (-4.88 + 10.0), 1e-12);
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

// Lemma 4.1: alpha = grad u, beta = grad v of piecewise-linear u, v have equal projections
// on every interior edge, so both curl coefficients match under every matching of g's frame.
TEST(PolyCurlTermTest, VanishesForGradientsOfPiecewiseLinearFunctionsOnCurvedMeshes) {
  for (const test::NamedMesh& m : test::CurvedMeshes()) {
    SCOPED_TRACE(m.name);
    MeshGeometry geometry;
    std::string error;
    ASSERT_TRUE(ComputeMeshGeometry(m.mesh, &geometry, &error)) << error;
    ASSERT_FALSE(geometry.interior_edges.empty());
    const FrameField field = test::GradientField(m.mesh, geometry, test::SmoothU, test::SmoothV);
    const double mean_length = field.MeanLength();
    ASSERT_GT(mean_length, 0.1);
    int curved_edges = 0;  // edges whose transport is not the identity
    double max_rotated = 0.0;
    for (const InteriorEdge& e : geometry.interior_edges) {
      if (std::abs(e.constants.t_fg - 1.0) > 1e-3) ++curved_edges;
      Face z_f, z_g;
      std::copy_n(field.face(e.f), 4, z_f.begin());
      std::copy_n(field.face(e.g), 4, z_g.begin());
      const double m_edge = std::max({std::abs(Alpha(z_f)), std::abs(Beta(z_f)),
                                      std::abs(Alpha(z_g)), std::abs(Beta(z_g)), mean_length});
      for (const Matching& matching : AllMatchings()) {
        const Face z_g_matched = matching.apply(z_g);
        EXPECT_LT(std::abs(PolyCurlAt(e.constants, z_f, z_g_matched, 0)),
                  kScale0 * 1e-10 * std::pow(m_edge, 4))
            << "edge " << e.edge_index << ", matching " << matching.name;
        EXPECT_LT(std::abs(PolyCurlAt(e.constants, z_f, z_g_matched, 1)),
                  kScale2 * 1e-10 * m_edge * m_edge)
            << "edge " << e.edge_index << ", matching " << matching.name;
      }
      // Control: the field rotated by 90 degrees on g only is not curl-free.
      const Face z_g_rotated = MakeFace(Complex(0, 1) * Alpha(z_g), Complex(0, 1) * Beta(z_g));
      max_rotated = std::max(max_rotated, std::abs(PolyCurlAt(e.constants, z_f, z_g_rotated, 1)) /
                                              (kScale2 * m_edge * m_edge));
    }
    EXPECT_GT(curved_edges, 0) << "the mesh is not curved";
    EXPECT_GT(max_rotated, 0.1) << "the control field should have curl";
  }
}

// Eq. 11 is even in each of x, y and symmetric in (x, y): swapping alpha and beta or
// flipping the sign of either, on either face, leaves both residuals unchanged.
TEST(PolyCurlTermTest, InvariantUnderSwapAndSignFlipsOnEitherFace) {
  std::mt19937 rng(5);
  for (int k = 0; k < 20; ++k) {
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    const double r0 = PolyCurlAt(edge, z_f, z_g, 0), r1 = PolyCurlAt(edge, z_f, z_g, 1);
    ASSERT_GT(std::abs(r0) + std::abs(r1), 1e-3);  // a generic, non-vanishing point
    for (const Matching& matching : AllMatchings()) {
      SCOPED_TRACE("point " + std::to_string(k) + ", matching " + matching.name);
      const Face f_changed = matching.apply(z_f), g_changed = matching.apply(z_g);
      EXPECT_NEAR(PolyCurlAt(edge, f_changed, z_g, 0), r0, 1e-13 * std::abs(r0) + 1e-15);
      EXPECT_NEAR(PolyCurlAt(edge, f_changed, z_g, 1), r1, 1e-13 * std::abs(r1) + 1e-15);
      EXPECT_NEAR(PolyCurlAt(edge, z_f, g_changed, 0), r0, 1e-13 * std::abs(r0) + 1e-15);
      EXPECT_NEAR(PolyCurlAt(edge, z_f, g_changed, 1), r1, 1e-13 * std::abs(r1) + 1e-15);
      EXPECT_NEAR(PolyCurlAt(edge, f_changed, g_changed, 0), r0, 1e-13 * std::abs(r0) + 1e-15);
    }
  }
}

// docs/paper_notes.md item 4: the curl polynomials are even in e, so the edge orientation is
// irrelevant.
TEST(PolyCurlTermTest, InvariantUnderEdgeOrientation) {
  std::mt19937 rng(6);
  for (int k = 0; k < 10; ++k) {
    const EdgeConstants edge = RandomEdge(&rng);
    const EdgeConstants reversed = MakeEdge(-edge.e_f, -edge.e_g);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    for (int r = 0; r < 2; ++r) {
      const double expected = PolyCurlAt(edge, z_f, z_g, r);
      EXPECT_NEAR(PolyCurlAt(reversed, z_f, z_g, r), expected, 1e-13 * std::abs(expected));
    }
  }
}

// The control for the invariants above: a rotation of alpha on one face is not a matching,
// and the residual changes.
TEST(PolyCurlTermTest, ChangesWhenAlphaRotates) {
  std::mt19937 rng(8);
  for (int k = 0; k < 10; ++k) {
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    const Face z_f_rotated = MakeFace(Alpha(z_f) * std::polar(1.0, 0.3), Beta(z_f));
    EXPECT_GT(std::abs(PolyCurlAt(edge, z_f_rotated, z_g, 1) - PolyCurlAt(edge, z_f, z_g, 1)),
              1e-6);
  }
}

}  // namespace
}  // namespace ipvf
