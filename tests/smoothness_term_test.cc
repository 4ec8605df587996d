// Tests of the smoothness term, Eq. 17-18 (cost_functions/smoothness_term.h), in three
// layers: hand-coded Jacobian == autodiff; ceres::GradientChecker; math invariants (the
// residual vanishes for a parallel-transported frame and for any relabeling of it, since
// C0 and C2 are symmetric in {alpha, beta, -alpha, -beta}; C0 is transported by t^4, C2 by t^2).
#include "cost_functions/smoothness_term.h"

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
#include "mesh/mesh_geometry.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

using test::Complex;
using test::Face;
using namespace test;  // NOLINT: the shared term-test helpers

constexpr double kScale = 1.7;        // sqrt(w_s) for some w_s; != 1 so that a lost scale shows
constexpr double kTolerance = 1e-10;  // hand-coded vs autodiff, relative
constexpr int kNumRandomPoints = 50;

// ---- Points -------------------------------------------------------------------------

// Transports a frame from f to g, Eq. 6/18: v_g = v_f t_fg.
Face Transport(const Face& z_f, Complex t_fg) {
  return MakeFace(Alpha(z_f) * t_fg, Beta(z_f) * t_fg);
}

struct EdgePoint {
  std::string name;
  EdgeConstants edge;
  Face z_f, z_g;
};

// Special configurations where a sign, a conjugate or a wrong power of t would show.
std::vector<EdgePoint> TargetedPoints() {
  std::mt19937 rng(7);
  std::vector<EdgePoint> points;
  const auto add = [&](const std::string& name, const EdgeConstants& edge, const Face& z_f,
                       const Face& z_g) {
    points.push_back({name, edge, z_f, z_g});
  };
  const Complex i(0.0, 1.0);
  add("t = 1", MakeEdge(1.0, 1.0), RandomFace(&rng), RandomFace(&rng));
  add("t = i", MakeEdge(1.0, i), RandomFace(&rng), RandomFace(&rng));
  add("t = -1", MakeEdge(i, -i), RandomFace(&rng), RandomFace(&rng));
  add("t = exp(i pi/4)", MakeEdge(1.0, std::polar(1.0, M_PI / 4)), RandomFace(&rng),
      RandomFace(&rng));
  {
    const Complex a_f = RandomComplex(&rng), a_g = RandomComplex(&rng);
    // A cross: C2 = -(alpha^2 + beta^2) = 0 exactly.
    add("beta = i alpha on both faces", RandomEdge(&rng), MakeFace(a_f, i * a_f),
        MakeFace(a_g, i * a_g));
    add("alpha == beta on f", RandomEdge(&rng), MakeFace(a_f, a_f), RandomFace(&rng));
  }
  add("real alpha, imaginary beta", RandomEdge(&rng), Face{1.5, 0.0, 0.0, -0.5},
      Face{0.0, 2.0, 1.0, 0.0});
  add("alpha = 0 on f", RandomEdge(&rng), MakeFace(0.0, RandomComplex(&rng)), RandomFace(&rng));
  add("zero field on g", RandomEdge(&rng), RandomFace(&rng), Face{0.0, 0.0, 0.0, 0.0});
  add("small magnitudes (1e-3)", RandomEdge(&rng), RandomFace(&rng, 1e-3), RandomFace(&rng, 1e-3));
  add("large magnitudes (1e3)", RandomEdge(&rng), RandomFace(&rng, 1e3), RandomFace(&rng, 1e3));
  add("mixed magnitudes (1e-2 on f, 1e2 on g)", RandomEdge(&rng), RandomFace(&rng, 1e-2),
      RandomFace(&rng, 1e2));
  {
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng);
    add("parallel-transported field", edge, z_f, Transport(z_f, edge.t_fg));
  }
  return points;
}

void ExpectHandCodedMatchesAutodiff(const EdgeConstants& edge, const Face& z_f, const Face& z_g) {
  const std::unique_ptr<ceres::CostFunction> autodiff(SmoothnessFunctor::Create(edge, kScale));
  const SmoothnessCost hand_coded(edge, kScale);
  ExpectCostsAgree(*autodiff, hand_coded, {z_f.data(), z_g.data()}, kTolerance);
}

// ---- Layer 1: hand-coded == autodiff ---------------------------------------------------

TEST(SmoothnessTermTest, HandCodedMatchesAutodiffAtRandomPoints) {
  std::mt19937 rng(20150703);
  for (int k = 0; k < kNumRandomPoints; ++k) {
    SCOPED_TRACE("random point " + std::to_string(k));
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    ExpectHandCodedMatchesAutodiff(edge, z_f, z_g);
  }
}

TEST(SmoothnessTermTest, HandCodedMatchesAutodiffAtTargetedPoints) {
  for (const EdgePoint& p : TargetedPoints()) {
    SCOPED_TRACE(p.name);
    ExpectHandCodedMatchesAutodiff(p.edge, p.z_f, p.z_g);
  }
}

TEST(SmoothnessTermTest, PartialJacobianRequestsGiveSameResidualsAndBlocks) {
  std::mt19937 rng(14);
  for (int k = 0; k < 10; ++k) {
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    const SmoothnessCost cost(edge, kScale);
    SCOPED_TRACE("point " + std::to_string(k));
    ExpectPartialRequestsAgree(cost, {z_f.data(), z_g.data()});
  }
}

// ---- Layer 2: finite differences ----------------------------------------------------

TEST(SmoothnessTermTest, GradientCheckerAcceptsHandCodedJacobian) {
  std::mt19937 rng(2);
  for (int k = 0; k < 10; ++k) {
    SCOPED_TRACE("point " + std::to_string(k));
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
    const SmoothnessCost cost(edge, kScale);
    ExpectGradientCheckerPasses(cost, {z_f.data(), z_g.data()});
  }
}

// ---- Layer 3: math invariants and golden values -------------------------------------

std::array<double, 4> SmoothnessAt(const EdgeConstants& edge, const Face& z_f, const Face& z_g) {
  std::array<double, 4> r;
  SmoothnessResidual(z_f.data(), z_g.data(), edge, kScale, r.data());
  return r;
}

TEST(SmoothnessTermTest, GoldenValueTransportsC0ByT4AndC2ByT2) {
  // t = exp(i pi/4): t^2 = i, t^4 = -1. alpha_f = 1, beta_f = 2i: C0_f = -4, C2_f = 3
  // (Eq. 17), so C0_f t^4 = 4 and C2_f t^2 = 3i.
  const EdgeConstants edge = MakeEdge(1.0, std::polar(1.0, M_PI / 4));
  const Face z_f = {1.0, 0.0, 0.0, 2.0};
  const std::array<double, 4> against_zero = SmoothnessAt(edge, z_f, Face{0.0, 0.0, 0.0, 0.0});
  const std::array<double, 4> expected_zero = {4.0, 0.0, 0.0, 3.0};
  // alpha_g = 2, beta_g = i: C0_g = -4, C2_g = -3.
  const std::array<double, 4> against_g = SmoothnessAt(edge, z_f, Face{2.0, 0.0, 0.0, 1.0});
  const std::array<double, 4> expected_g = {8.0, 0.0, 3.0, 3.0};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(against_zero[k], kScale * expected_zero[k], 1e-12) << "residual " << k;
    EXPECT_NEAR(against_g[k], kScale * expected_g[k], 1e-12) << "residual " << k;
  }
}

// The eight relabelings of {alpha, beta, -alpha, -beta}. C0 = alpha^2 beta^2 and
// C2 = -(alpha^2 + beta^2) are symmetric under all of them.
struct Relabeling {
  std::string name;
  Face (*apply)(const Face&);
};

std::vector<Relabeling> AllRelabelings() {
  return {
      {"identity", [](const Face& z) { return MakeFace(Alpha(z), Beta(z)); }},
      {"(beta, -alpha)", [](const Face& z) { return MakeFace(Beta(z), -Alpha(z)); }},
      {"(-alpha, -beta)", [](const Face& z) { return MakeFace(-Alpha(z), -Beta(z)); }},
      {"(-beta, alpha)", [](const Face& z) { return MakeFace(-Beta(z), Alpha(z)); }},
      {"(beta, alpha)", [](const Face& z) { return MakeFace(Beta(z), Alpha(z)); }},
      {"(alpha, -beta)", [](const Face& z) { return MakeFace(Alpha(z), -Beta(z)); }},
      {"(-alpha, beta)", [](const Face& z) { return MakeFace(-Alpha(z), Beta(z)); }},
      {"(-beta, -alpha)", [](const Face& z) { return MakeFace(-Beta(z), -Alpha(z)); }},
  };
}

double MaxAbs(const std::array<double, 4>& r) {
  double m = 0.0;
  for (double v : r) m = std::max(m, std::abs(v));
  return m;
}

// Eq. 18: a frame parallel-transported across the edge (alpha_g = alpha_f t_fg,
// beta_g = beta_f t_fg) has zero smoothness energy, whatever labels g gives its vectors.
TEST(SmoothnessTermTest, VanishesForParallelTransportedFrameUnderAnyRelabeling) {
  std::mt19937 rng(15);
  for (int k = 0; k < kNumRandomPoints; ++k) {
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng);
    const double m = std::max(std::abs(Alpha(z_f)), std::abs(Beta(z_f)));
    const Face z_g = Transport(z_f, edge.t_fg);
    for (const Relabeling& relabeling : AllRelabelings()) {
      const std::array<double, 4> r = SmoothnessAt(edge, z_f, relabeling.apply(z_g));
      EXPECT_LT(MaxAbs(r), kScale * 1e-13 * (std::pow(m, 4) + m * m))
          << "point " << k << ", relabeling " << relabeling.name;
    }
    // Control: transporting by conj(t) instead is penalized unless t is real.
    if (std::abs(edge.t_fg.imag()) > 0.1) {
      const std::array<double, 4> wrong =
          SmoothnessAt(edge, z_f, Transport(z_f, std::conj(edge.t_fg)));
      EXPECT_GT(MaxAbs(wrong), 1e-3 * kScale * m * m) << "point " << k;
    }
  }
}

// The same on the interior edges of curved meshes, with the transport of mesh_geometry.cc.
TEST(SmoothnessTermTest, VanishesForParallelTransportAcrossCurvedMeshEdges) {
  std::mt19937 rng(16);
  const TriMesh meshes[] = {
      test::MakeGridMesh(
          8, 8, [](double x, double y) { return 0.3 * std::sin(3 * x) * std::cos(2 * y); }),
      test::MakeTorusMesh(1.0, 0.4, 16, 10)};
  for (const TriMesh& mesh : meshes) {
    MeshGeometry geometry;
    std::string error;
    ASSERT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error)) << error;
    int curved_edges = 0;
    for (const InteriorEdge& e : geometry.interior_edges) {
      if (std::abs(e.constants.t_fg - 1.0) > 1e-3) ++curved_edges;
      const Face z_f = RandomFace(&rng);
      const double m = std::max(std::abs(Alpha(z_f)), std::abs(Beta(z_f)));
      const std::array<double, 4> r =
          SmoothnessAt(e.constants, z_f, Transport(z_f, e.constants.t_fg));
      EXPECT_LT(MaxAbs(r), kScale * 1e-13 * (std::pow(m, 4) + m * m)) << "edge " << e.edge_index;
    }
    EXPECT_GT(curved_edges, 0);
  }
}

// A quarter turn of the whole frame on g (alpha, beta -> i alpha, i beta) multiplies C0 by
// i^4 = 1 and C2 by i^2 = -1: only the C2 residual changes, to -2 C2_f t^2. A cross
// (beta = i alpha) is invariant under it, and indeed has C2 = 0.
TEST(SmoothnessTermTest, QuarterTurnOfFrameChangesOnlyTheC2Residual) {
  std::mt19937 rng(17);
  const Complex i(0.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    const EdgeConstants edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng);
    const Face z_g = Transport(z_f, edge.t_fg * i);
    const std::array<double, 4> r = SmoothnessAt(edge, z_f, z_g);
    const Complex c2_f = -(Alpha(z_f) * Alpha(z_f) + Beta(z_f) * Beta(z_f));
    const Complex expected_c2 = 2.0 * kScale * c2_f * edge.t_fg * edge.t_fg;
    const double m = std::max(std::abs(Alpha(z_f)), std::abs(Beta(z_f)));
    const double tolerance = kScale * 1e-12 * (std::pow(m, 4) + m * m);
    EXPECT_NEAR(r[0], 0.0, tolerance);
    EXPECT_NEAR(r[1], 0.0, tolerance);
    EXPECT_NEAR(r[2], expected_c2.real(), tolerance);
    EXPECT_NEAR(r[3], expected_c2.imag(), tolerance);
    EXPECT_GT(std::abs(expected_c2), 1e-3);

    const Face cross_f = MakeFace(Alpha(z_f), i * Alpha(z_f));
    EXPECT_LT(MaxAbs(SmoothnessAt(edge, cross_f, Transport(cross_f, edge.t_fg * i))), tolerance);
  }
}

}  // namespace
}  // namespace ipvf
