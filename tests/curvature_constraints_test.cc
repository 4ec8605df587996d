#include "field/curvature_constraints.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "mesh/curvature.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

Eigen::Vector3d Centroid(const TriMesh& mesh, int f) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& vh : OpenMesh::make_smart(mesh.face_handle(f), mesh).vertices()) {
    const auto& p = mesh.point(vh);
    c += Eigen::Vector3d(p[0], p[1], p[2]) / 3.0;
  }
  return c;
}

Eigen::Vector3d InPlane(const MeshGeometry& geometry, int f, const Eigen::Vector3d& v) {
  const Eigen::Vector3d& n = geometry.face_n[f];
  return v - v.dot(n) * n;
}

double LineAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b)));
}

// An open cylinder of radius R around the z axis, z in [-1, 1].
TriMesh MakeCylinderMesh(double R, int n_around, int n_along) {
  return test::MakeCylinderMesh(R, 2.0, n_around, n_along);
}

struct Outcome {
  MeshGeometry geometry;
  std::vector<RawConstraint> constraints;
  int eligible = -1;
  bool ok = false;
  std::string error;
};

Outcome Constrain(const TriMesh& mesh, double fraction, double min_anisotropy) {
  Outcome run;
  EXPECT_TRUE(ComputeMeshGeometry(mesh, &run.geometry, &run.error)) << run.error;
  run.ok = CurvatureConstraints(mesh, run.geometry, fraction, min_anisotropy, &run.constraints,
                                &run.error, &run.eligible);
  return run;
}

// Anisotropy as the header defines it, from the estimator's curvatures.
double Anisotropy(const FaceCurvature& c) {
  return std::abs(c.k1 - c.k2) / (std::abs(c.k1) + std::abs(c.k2));
}

// The cylinder (64 x 20 quads, 2560 faces, all with anisotropy 1): fraction 0.1 gives
// round(256.0) = 256 faces; every a runs around the circle (horizontal and tangent), b along the
// axis; distinct faces, unit orthogonal vectors, full constraints.
TEST(CurvatureConstraintsTest, CylinderConstraintsFollowCirclesAndAxis) {
  const double R = 0.5;
  const TriMesh mesh = MakeCylinderMesh(R, 64, 20);
  ASSERT_EQ(mesh.n_faces(), 2560u);
  const Outcome run = Constrain(mesh, 0.1, 0.5);
  ASSERT_TRUE(run.ok) << run.error;
  EXPECT_EQ(run.eligible, 2560);
  ASSERT_EQ(run.constraints.size(), 256u);
  std::set<int> faces;
  for (const RawConstraint& c : run.constraints) {
    SCOPED_TRACE("face " + std::to_string(c.face));
    ASSERT_GE(c.face, 0);
    ASSERT_LT(c.face, 2560);
    faces.insert(c.face);
    EXPECT_TRUE(c.full);
    EXPECT_NEAR(c.a.norm(), 1.0, 1e-12);
    EXPECT_NEAR(c.b.norm(), 1.0, 1e-12);
    EXPECT_NEAR(c.a.dot(c.b), 0.0, 1e-12);
    // The face plane holds the axis and one horizontal direction, the circles' there: a is
    // horizontal and, in the face plane, the circle tangent at the centroid projected.
    const Eigen::Vector3d p = Centroid(mesh, c.face);
    const Eigen::Vector3d around = Eigen::Vector3d(-p.y(), p.x(), 0.0).normalized();
    EXPECT_LT(std::abs(c.a.z()), 1e-12);
    EXPECT_LT(LineAngle(c.a, InPlane(run.geometry, c.face, around)), 1e-12);
    EXPECT_LT(LineAngle(c.b, Eigen::Vector3d::UnitZ()), 1e-12);
  }
  EXPECT_EQ(faces.size(), run.constraints.size());
  // All 2560 tie at anisotropy 1 (k2 is rounding noise, below the ranking's resolution): the
  // lowest face ids are taken, in order.
  for (int i = 0; i < 256; ++i) EXPECT_EQ(run.constraints[i].face, i);
}

// N = max(1, round half up(fraction * #F)), capped by the eligible faces.
TEST(CurvatureConstraintsTest, CountIsTheRoundedFractionOfAllFaces) {
  const TriMesh mesh = MakeCylinderMesh(0.5, 64, 20);  // 2560 faces
  const struct {
    double fraction;
    size_t expected;
  } cases[] = {{1.0, 2560},
               {0.5, 1280},
               {0.1003, 257} /* 256.77 */,
               {0.10019, 256} /* 256.49 */,
               {1e-6, 1} /* 0.0026, at least 1 */,
               {0.5 / 2560, 1} /* 0.5 rounds up */,
               {2.5 / 2560, 3}};
  for (const auto& c : cases) {
    const Outcome run = Constrain(mesh, c.fraction, 0.5);
    ASSERT_TRUE(run.ok) << run.error;
    EXPECT_EQ(run.constraints.size(), c.expected) << "fraction " << c.fraction;
  }
}

// A sphere is umbilic (anisotropy ~1e-13 here): nothing passes the threshold, not an error.
TEST(CurvatureConstraintsTest, SphereGetsNoConstraint) {
  TriMesh mesh = test::MakeIcosphereMesh(3);
  for (const auto& vh : mesh.vertices()) mesh.set_point(vh, 3.0 * mesh.point(vh));
  for (double min_anisotropy : {0.5, 0.01}) {
    const Outcome run = Constrain(mesh, 1.0, min_anisotropy);
    ASSERT_TRUE(run.ok) << run.error;
    EXPECT_EQ(run.eligible, 0);
    EXPECT_TRUE(run.constraints.empty());
  }
}

// A plane has rounding-noise curvature of any anisotropy: negligible, so no face is eligible even
// with threshold 0. A bend of 2e-3 rad per mean edge length is not negligible (the threshold is
// 1e-3 / mean edge length on |k1| + |k2|): a shallow cylinder gets its constraints.
TEST(CurvatureConstraintsTest, FlatFacesAreNeverConstrained) {
  const TriMesh plane =
      test::MakeGridMesh(10, 10, [](double x, double y) { return 0.3 * x + 0.1 * y; });
  const Outcome flat = Constrain(plane, 1.0, 0.0);
  ASSERT_TRUE(flat.ok) << flat.error;
  EXPECT_EQ(flat.eligible, 0);
  EXPECT_TRUE(flat.constraints.empty());

  // z = kappa x^2 / 2 with kappa h = 2e-3, normal up: k1 = 0 along y, k2 = -kappa along x (the
  // surface bends towards its normal), so a (for the signed maximum k1) runs along y.
  const double h = 0.1, kappa = 2e-3 / h;
  const TriMesh bent =
      test::MakeGridMesh(10, 10, [&](double x, double) { return 0.5 * kappa * x * x; });
  const Outcome curved = Constrain(bent, 1.0, 0.5);
  ASSERT_TRUE(curved.ok) << curved.error;
  EXPECT_EQ(curved.constraints.size(), bent.n_faces());
  for (const RawConstraint& c : curved.constraints)
    EXPECT_LT(LineAngle(c.a, Eigen::Vector3d::UnitY()), 1e-6) << "face " << c.face;
}

// On a torus (R = 1, r = 0.4) the anisotropy runs from 0.556 on the outer equator to 1: with
// threshold 0.6 the eligible faces are a band around the inner half. The taken faces are the
// most anisotropic (by the estimator's own curvatures), in order, ties by face id; a is the
// minor circles' direction (the larger curvature, 1/r); the exact anisotropy of every taken face
// is above the threshold (less a margin for the estimator's error, 1e-2 here).
TEST(CurvatureConstraintsTest, TorusTakesTheMostAnisotropicFacesInOrder) {
  const double R = 1.0, r = 0.4;
  const TriMesh mesh = test::MakeTorusMesh(R, r, 100, 40);
  for (double fraction : {0.1, 0.4, 1.0}) {
    SCOPED_TRACE("fraction " + std::to_string(fraction));
    const Outcome run = Constrain(mesh, fraction, 0.6);
    ASSERT_TRUE(run.ok) << run.error;
    std::vector<FaceCurvature> curvature;
    std::string error;
    ASSERT_TRUE(EstimateFaceCurvatures(mesh, run.geometry, CurvatureOptions(), &curvature, &error))
        << error;
    int eligible = 0;
    for (const FaceCurvature& c : curvature) eligible += Anisotropy(c) > 0.6;
    EXPECT_EQ(run.eligible, eligible);
    const size_t expected =
        std::min<size_t>(eligible, static_cast<size_t>(std::lround(fraction * 8000)));
    ASSERT_EQ(run.constraints.size(), expected);

    std::vector<bool> taken(mesh.n_faces(), false);
    double least_taken = 2.0;
    for (size_t i = 0; i < run.constraints.size(); ++i) {
      const RawConstraint& c = run.constraints[i];
      taken[c.face] = true;
      const double a = Anisotropy(curvature[c.face]);
      least_taken = std::min(least_taken, a);
      if (i > 0) {
        const RawConstraint& prev = run.constraints[i - 1];
        const double a_prev = Anisotropy(curvature[prev.face]);
        EXPECT_TRUE(a_prev > a - 1e-12 && (a_prev > a + 1e-12 || prev.face < c.face))
            << "rank " << i;
      }
      // Closed form at the centroid: minor-circle direction, anisotropy (1/r - k2)/(1/r + |k2|).
      const Eigen::Vector3d p = Centroid(mesh, c.face);
      const double ta = std::atan2(p.y(), p.x());
      const double tb = std::atan2(p.z(), std::hypot(p.x(), p.y()) - R);
      const Eigen::Vector3d minor(-std::sin(tb) * std::cos(ta), -std::sin(tb) * std::sin(ta),
                                  std::cos(tb));
      EXPECT_LT(LineAngle(c.a, InPlane(run.geometry, c.face, minor)), 0.02) << "face " << c.face;
      const double k2 = std::cos(tb) / (R + r * std::cos(tb));
      EXPECT_GT((1 / r - k2) / (1 / r + std::abs(k2)), 0.6 - 1e-2) << "face " << c.face;
    }
    for (int f = 0; f < static_cast<int>(mesh.n_faces()); ++f)
      if (!taken[f] && Anisotropy(curvature[f]) > 0.6) {
        EXPECT_LE(Anisotropy(curvature[f]), least_taken + 1e-12) << "face " << f;
      }
  }
}

// Caveat the header states: on a hyperbolic face (k1 > 0 > k2) |k1 - k2| = |k1| + |k2| exactly,
// so the whole inner half of a torus ties at anisotropy 1 and a small fraction takes the lowest
// face ids there (no spreading), deterministically.
TEST(CurvatureConstraintsTest, HyperbolicFacesTieAtOneAndGoByFaceId) {
  const TriMesh mesh = test::MakeTorusMesh(1.0, 0.4, 50, 20);
  const Outcome run = Constrain(mesh, 0.05, 0.5);
  ASSERT_TRUE(run.ok) << run.error;
  std::vector<FaceCurvature> curvature;
  std::string error;
  ASSERT_TRUE(EstimateFaceCurvatures(mesh, run.geometry, CurvatureOptions(), &curvature, &error));
  std::vector<int> hyperbolic;
  for (int f = 0; f < static_cast<int>(curvature.size()); ++f)
    if (curvature[f].k1 > 0 && curvature[f].k2 < 0) hyperbolic.push_back(f);
  ASSERT_GT(hyperbolic.size(), 100u);
  ASSERT_EQ(run.constraints.size(), 100u);  // 5% of 2000
  for (size_t i = 0; i < run.constraints.size(); ++i)
    EXPECT_EQ(run.constraints[i].face, hyperbolic[i]) << "rank " << i;
  const Outcome again = Constrain(mesh, 0.05, 0.5);
  ASSERT_EQ(again.constraints.size(), run.constraints.size());
  for (size_t i = 0; i < run.constraints.size(); ++i) {
    EXPECT_EQ(again.constraints[i].face, run.constraints[i].face);
    EXPECT_EQ(again.constraints[i].a, run.constraints[i].a);
    EXPECT_EQ(again.constraints[i].b, run.constraints[i].b);
  }
}

TEST(CurvatureConstraintsTest, BadFractionOrThresholdIsAnError) {
  const TriMesh mesh = MakeCylinderMesh(0.5, 16, 4);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double fraction : {0.0, -0.1, 1.0000001, 2.0, nan, inf, -inf}) {
    Outcome run = Constrain(mesh, fraction, 0.5);
    EXPECT_FALSE(run.ok) << "fraction " << fraction;
    EXPECT_NE(run.error.find("fraction"), std::string::npos) << run.error;
  }
  for (double min_anisotropy : {-0.1, 1.0, 1.5, nan}) {
    Outcome run = Constrain(mesh, 0.5, min_anisotropy);
    EXPECT_FALSE(run.ok) << "min_anisotropy " << min_anisotropy;
    EXPECT_NE(run.error.find("anisotropy"), std::string::npos) << run.error;
  }
}

}  // namespace
}  // namespace ipvf
