// Tests of the matched-curl term (cost_functions/matched_curl_term.h): hand-coded Jacobian ==
// autodiff for all four shifts, Ceres' gradient checker, and the geometric facts: zero for the
// gradients of piecewise-linear functions under the identity matching, zero under shift k when
// g's frame is f's cyclically shifted by k, and the chosen shift finds a matching that the curl
// measure (field/curl_measure.h, which works in world coordinates) also finds curl-free.
#include "cost_functions/matched_curl_term.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "cost_function_test_util.h"
#include "field/curl_measure.h"
#include "field/frame_field.h"
#include "mesh/mesh_geometry.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

using namespace test;  // NOLINT: the shared term-test helpers

constexpr double kScale = 3.0;

// V = (alpha, beta, -alpha, -beta) shifted by k: the frame whose V[j] is z's V[j + k].
Face Shifted(const Face& z, int k) {
  const Complex v[4] = {Alpha(z), Beta(z), -Alpha(z), -Beta(z)};
  return MakeFace(v[k & 3], v[(k + 1) & 3]);
}

TEST(MatchedCurlTermTest, HandCodedMatchesAutodiffForEveryShift) {
  std::mt19937 rng(2015);
  for (int shift = 0; shift < 4; ++shift) {
    for (int k = 0; k < 20; ++k) {
      SCOPED_TRACE("shift " + std::to_string(shift) + ", point " + std::to_string(k));
      const EdgeConstants edge = RandomEdge(&rng);
      const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
      const std::unique_ptr<ceres::CostFunction> autodiff(
          MatchedCurlFunctor::Create(edge, &shift, kScale));
      const MatchedCurlCost hand_coded(edge, &shift, kScale);
      ExpectCostsAgree(*autodiff, hand_coded, {z_f.data(), z_g.data()}, 1e-12);
      ExpectPartialRequestsAgree(hand_coded, {z_f.data(), z_g.data()});
      ExpectGradientCheckerPasses(hand_coded, {z_f.data(), z_g.data()});
    }
  }
}

// The shift is read at every evaluation (the problem changes it between Solves); switching the
// term off is its loss's business (ProblemBuilderTest.MatchedCurlIsZeroUntilSwitchedOn...).
TEST(MatchedCurlTermTest, ReadsTheShiftAtEveryEvaluation) {
  std::mt19937 rng(7);
  const EdgeConstants edge = RandomEdge(&rng);
  const Face z_f = RandomFace(&rng), z_g = RandomFace(&rng);
  int shift = 0;
  const MatchedCurlCost cost(edge, &shift, kScale);
  double expected[2];
  for (shift = 0; shift < 4; ++shift) {
    MatchedCurlResidual(z_f.data(), z_g.data(), edge, shift, kScale, expected);
    const Evaluation on = EvaluateCost(cost, {z_f.data(), z_g.data()}, {});
    ASSERT_TRUE(on.ok);
    EXPECT_DOUBLE_EQ(on.residuals[0], expected[0]) << "shift " << shift;
    EXPECT_DOUBLE_EQ(on.residuals[1], expected[1]) << "shift " << shift;
  }
}

// g's frame is f's (same edge projections: e_f = e_g) with V_g[j + k] = V_f[j]: exactly
// curl-free under shift k, not under the other three (generic frames).
TEST(MatchedCurlTermTest, ZeroExactlyUnderTheMatchingThatRelatesTheFrames) {
  std::mt19937 rng(8);
  for (int k = 0; k < 4; ++k) {
    for (int trial = 0; trial < 10; ++trial) {
      const Complex e = RandomUnit(&rng);
      const EdgeConstants edge = MakeEdge(e, e);
      const Face z_f = RandomFace(&rng);
      // V_g[j + k] = V_f[j]: V_g = V_f shifted back by k.
      const Face z_g = Shifted(z_f, (4 - k) & 3);
      for (int shift = 0; shift < 4; ++shift) {
        double r[2];
        MatchedCurlResidual(z_f.data(), z_g.data(), edge, shift, 1.0, r);
        const double curl = std::max(std::fabs(r[0]), std::fabs(r[1]));
        if (shift == k)
          EXPECT_LT(curl, 1e-14) << "k " << k;
        else
          EXPECT_GT(curl, 1e-6) << "k " << k << ", shift " << shift;
      }
      EXPECT_EQ(MatchedCurlShift(z_f.data(), z_g.data(), edge), k);
    }
  }
}

// Lemma 4.1 on curved meshes: alpha = grad u, beta = grad v have equal projections on every
// interior edge, so the identity matching has zero matched curl and the shift chosen is 0. With
// each face's frame cyclically shifted at random, the field is still curl-free with some
// order-preserving matching: the world-coordinate measure says 0 on every edge, and the shift
// chosen here (in the faces' local frames) finds that matching on every edge.
TEST(MatchedCurlTermTest, GradientFieldsAreCurlFreeAndShiftsAgreeWithTheCurlMeasure) {
  for (const NamedMesh& m : CurvedMeshes()) {
    SCOPED_TRACE(m.name);
    MeshGeometry geometry;
    std::string error;
    ASSERT_TRUE(ComputeMeshGeometry(m.mesh, &geometry, &error)) << error;
    FrameField field = GradientField(m.mesh, geometry, SmoothU, SmoothV);
    for (const InteriorEdge& e : geometry.interior_edges) {
      double r[2];
      MatchedCurlResidual(field.face(e.f), field.face(e.g), e.constants, 0, 1.0, r);
      EXPECT_LT(std::max(std::fabs(r[0]), std::fabs(r[1])), 1e-10) << "edge " << e.edge_index;
      EXPECT_EQ(MatchedCurlShift(field.face(e.f), field.face(e.g), e.constants), 0);
    }
    std::mt19937 rng(9);
    for (int f = 0; f < field.num_faces(); ++f) {
      Face z;
      std::copy_n(field.face(f), 4, z.begin());
      const Face r = Shifted(z, static_cast<int>(rng() % 4));
      std::copy(r.begin(), r.end(), field.face(f));
    }
    const std::vector<double> measure = OrderPreservingCurl(m.mesh, geometry, field);
    for (size_t i = 0; i < geometry.interior_edges.size(); ++i) {
      const InteriorEdge& e = geometry.interior_edges[i];
      const int k = MatchedCurlShift(field.face(e.f), field.face(e.g), e.constants);
      double r[2];
      MatchedCurlResidual(field.face(e.f), field.face(e.g), e.constants, k, 1.0, r);
      EXPECT_LT(std::max(std::fabs(r[0]), std::fabs(r[1])), 1e-10) << "edge " << e.edge_index;
      EXPECT_LT(measure[i], 1e-10) << "edge " << e.edge_index;
    }
  }
}

}  // namespace
}  // namespace ipvf
