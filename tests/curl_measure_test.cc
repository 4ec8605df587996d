#include "field/curl_measure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_meshes.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;

class CurlMeasureTest : public testing::Test {
 protected:
  void SetUp() override {
    mesh_ = test::MakeTorusMesh(2.0, 0.7, 20, 10);
    std::string error;
    ASSERT_TRUE(ComputeMeshGeometry(mesh_, &geometry_, &error));
    // u, v: arbitrary smooth functions of the position (a field with zero curl on every edge).
    gradient_ = test::GradientField(
        mesh_, geometry_, [](const Eigen::Vector3d& p) { return p.x() + 0.3 * p.y() * p.z(); },
        [](const Eigen::Vector3d& p) { return std::sin(p.y()) + 0.2 * p.z(); });
  }
  TriMesh mesh_;
  MeshGeometry geometry_;
  FrameField gradient_;
};

TEST_F(CurlMeasureTest, ZeroForGradientsUnderRandomCyclicShifts) {
  std::mt19937 rng(5);
  FrameField shifted = gradient_;
  for (int f = 0; f < shifted.num_faces(); ++f) {
    const Complex a = shifted.alpha(f), b = shifted.beta(f);
    const Complex cyc[4][2] = {{a, b}, {b, -a}, {-a, -b}, {-b, a}};
    const int k = static_cast<int>(rng() % 4);
    shifted.set(f, cyc[k][0], cyc[k][1]);
  }
  const auto curl = OrderPreservingCurl(mesh_, geometry_, shifted);
  for (double c : curl) EXPECT_LT(c, 1e-12);
}

TEST_F(CurlMeasureTest, ReflectedFramesAreNotCurlFreeUnderOrderPreservingMatchings) {
  // Swapping alpha and beta on one face is a matching that reverses the frame: PolyCurl alone
  // accepts it, the order-preserving measure must not.
  FrameField swapped = gradient_;
  swapped.set(7, gradient_.beta(7), gradient_.alpha(7));
  const auto curl = OrderPreservingCurl(mesh_, geometry_, swapped);
  double worst = 0.0;
  for (size_t i = 0; i < curl.size(); ++i) {
    const InteriorEdge& e = geometry_.interior_edges[i];
    if (e.f == 7 || e.g == 7)
      worst = std::max(worst, curl[i]);
    else
      EXPECT_LT(curl[i], 1e-12);
  }
  EXPECT_GT(worst, 1e-3);
}

TEST_F(CurlMeasureTest, MatchesTheDefinitionOnOneEdge) {
  FrameField field = gradient_;
  const InteriorEdge& e = geometry_.interior_edges[3];
  field.set(e.g, field.alpha(e.g) + Complex(0.01, 0.0), field.beta(e.g));
  const auto curl = OrderPreservingCurl(mesh_, geometry_, field);
  // Only alpha_g moved: the curl is |<0.01 x_g, e>| / mean length (where the identity
  // matching stays the best one).
  const Eigen::Vector3d shift = geometry_.ToWorld(e.g, Complex(0.01, 0.0));
  const auto p0 = mesh_.point(mesh_.vertex_handle(e.v0)),
             p1 = mesh_.point(mesh_.vertex_handle(e.v1));
  const Eigen::Vector3d d =
      Eigen::Vector3d(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]).normalized();
  EXPECT_NEAR(curl[3], std::fabs(shift.dot(d)) / field.MeanLength(), 1e-12);
  const CurlStats stats = SummarizeCurl(geometry_, curl, {});
  EXPECT_GE(stats.max, curl[3]);
  EXPECT_EQ(stats.num_edges, static_cast<int>(curl.size()));
}

TEST_F(CurlMeasureTest, ExcludesEdgesBetweenTwoConstrainedFaces) {
  std::vector<double> curl(geometry_.interior_edges.size(), 0.0);
  curl[0] = 1.0;
  curl[1] = 0.5;
  std::vector<bool> constrained(geometry_.num_faces(), false);
  constrained[geometry_.interior_edges[0].f] = constrained[geometry_.interior_edges[0].g] = true;
  const CurlStats s = SummarizeCurl(geometry_, curl, constrained);
  EXPECT_EQ(s.max, 1.0);
  EXPECT_EQ(s.max_unconstrained_pairs, 0.5);  // two edges never share both faces
}

}  // namespace
}  // namespace ipvf
