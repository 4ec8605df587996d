#include "mesh/curvature.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "test_meshes.h"

namespace ipvf {
namespace {

Eigen::Vector3d Point(const TriMesh& mesh, TriMesh::VertexHandle vh) {
  const auto& p = mesh.point(vh);
  return {p[0], p[1], p[2]};
}

void SetPoint(TriMesh* mesh, TriMesh::VertexHandle vh, const Eigen::Vector3d& p) {
  mesh->set_point(vh, TriMesh::Point(p.x(), p.y(), p.z()));
}

// Roughly square quads on a cylinder of radius 0.5 and height 2.
TriMesh MakeCylinder(int n_around) {
  return test::MakeCylinderMesh(0.5, 2.0, n_around,
                                static_cast<int>(std::lround(n_around * 2 / M_PI)));
}

// The same mesh with every vertex moved on the surface by up to 20% of the grid spacing around
// and along (boundary vertices only around): an irregular triangulation of the same cylinder.
void JitterOnCylinder(TriMesh* mesh, double R, double spacing_around, double spacing_along) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  for (const auto& vh : mesh->vertices()) {
    const Eigen::Vector3d p = Point(*mesh, vh);
    const double t = std::atan2(p.y(), p.x()) + jitter(rng) * spacing_around / R;
    const double z = p.z() + (vh.is_boundary() ? 0.0 : jitter(rng) * spacing_along);
    SetPoint(mesh, vh, {R * std::cos(t), R * std::sin(t), z});
  }
}

// The exact principal curvatures and directions at a point of the surface (signed with the
// outward normal: positive where the surface bends away from it).
struct Exact {
  double k1, k2;
  Eigen::Vector3d d1, d2;
};
using ExactFn = std::function<Exact(const Eigen::Vector3d&)>;

Exact ExactCylinder(const Eigen::Vector3d& p, double R) {
  return {1 / R, 0.0, Eigen::Vector3d(-p.y(), p.x(), 0).normalized(), Eigen::Vector3d::UnitZ()};
}

// Torus ((R + r cos b) cos a, (R + r cos b) sin a, r sin b): along the minor circles (a fixed)
// k = 1 / r, along the major ones (b fixed) k = cos b / (R + r cos b) < 1 / r.
Exact ExactTorus(const Eigen::Vector3d& p, double R, double r) {
  const double a = std::atan2(p.y(), p.x());
  const double b = std::atan2(p.z(), std::hypot(p.x(), p.y()) - R);
  return {1 / r, std::cos(b) / (R + r * std::cos(b)),
          Eigen::Vector3d(-std::sin(b) * std::cos(a), -std::sin(b) * std::sin(a), std::cos(b)),
          Eigen::Vector3d(-std::sin(a), std::cos(a), 0)};
}

// The graph z = h(x, y) = (a (x - 1/2)^2 - b (y - 1/2)^2) / 2 over the unit square, normal
// upwards: with the first and second fundamental forms I, L of the graph (L_ij = h_ij / W,
// W = sqrt(1 + |grad h|^2), the usual sign: positive where the surface bends towards the normal),
// our curvatures are the eigenvalues of I^-1 (-L), the directions the eigenvectors mapped by
// (1, 0, h_x), (0, 1, h_y).
Exact ExactSaddle(const Eigen::Vector3d& p, double a, double b) {
  const double hx = a * (p.x() - 0.5), hy = -b * (p.y() - 0.5);
  const double W = std::sqrt(1 + hx * hx + hy * hy);
  Eigen::Matrix2d I, L;
  I << 1 + hx * hx, hx * hy, hx * hy, 1 + hy * hy;
  L << a / W, 0, 0, -b / W;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> eigen(-L, I);
  const Eigen::Vector2d w1 = eigen.eigenvectors().col(1), w2 = eigen.eigenvectors().col(0);
  const Eigen::Vector3d px(1, 0, hx), py(0, 1, hy);
  return {eigen.eigenvalues()(1), eigen.eigenvalues()(0), w1.x() * px + w1.y() * py,
          w2.x() * px + w2.y() * py};
}

TriMesh MakeSaddle(int n) {
  return test::MakeGridMesh(n, n, [](double x, double y) {
    return 0.5 * (1.0 * (x - 0.5) * (x - 0.5) - 0.6 * (y - 0.5) * (y - 0.5));
  });
}

// Angle between two lines (sign-free), accurate near 0.
double LineAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b)));
}

struct Errors {
  double k_max = 0.0, k_mean = 0.0;          // max(|k1 - k1*|, |k2 - k2*|) / k_scale
  double angle_max = 0.0, angle_mean = 0.0;  // d1 against the exact d1 projected to the face
  int faces = 0;
};

enum class Faces { kAll, kInterior, kBoundary };  // faces with a boundary vertex or not

struct Estimate {
  MeshGeometry geometry;
  std::vector<FaceCurvature> curvature;
};

Estimate EstimateOn(const TriMesh& mesh, const CurvatureOptions& options = CurvatureOptions()) {
  Estimate e;
  std::string error;
  EXPECT_TRUE(ComputeMeshGeometry(mesh, &e.geometry, &error)) << error;
  EXPECT_TRUE(EstimateFaceCurvatures(mesh, e.geometry, options, &e.curvature, &error)) << error;
  EXPECT_EQ(e.curvature.size(), mesh.n_faces());
  return e;
}

// Compares against the exact values at each face's centroid (directions only when `directions`,
// i.e. the surface has no umbilics).
Errors Compare(const TriMesh& mesh, const Estimate& e, const ExactFn& exact, double k_scale,
               Faces which, bool directions = true) {
  Errors s;
  for (const auto& fh : mesh.faces()) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    bool boundary = false;
    for (const auto& vh : fh.vertices()) {
      centroid += Point(mesh, vh) / 3.0;
      boundary = boundary || vh.is_boundary();
    }
    if ((which == Faces::kInterior && boundary) || (which == Faces::kBoundary && !boundary))
      continue;
    const int f = fh.idx();
    const Exact x = exact(centroid);
    const FaceCurvature& c = e.curvature[f];
    const double dk = std::max(std::abs(c.k1 - x.k1), std::abs(c.k2 - x.k2)) / k_scale;
    const Eigen::Vector3d n = e.geometry.face_n[f];
    const double angle = directions ? LineAngle(c.d1, x.d1 - x.d1.dot(n) * n) : 0.0;
    s.k_max = std::max(s.k_max, dk);
    s.angle_max = std::max(s.angle_max, angle);
    s.k_mean += dk;
    s.angle_mean += angle;
    ++s.faces;
  }
  s.k_mean /= std::max(1, s.faces);
  s.angle_mean /= std::max(1, s.faces);
  return s;
}

// d1, d2 unit, orthogonal, in the face plane, (d1, d2, n) right-handed; k1 >= k2.
void ExpectFrames(const Estimate& e) {
  for (int f = 0; f < e.geometry.num_faces(); ++f) {
    const FaceCurvature& c = e.curvature[f];
    const Eigen::Vector3d& n = e.geometry.face_n[f];
    ASSERT_GE(c.k1, c.k2) << "face " << f;
    ASSERT_NEAR(c.d1.norm(), 1.0, 1e-12) << "face " << f;
    ASSERT_NEAR(c.d2.norm(), 1.0, 1e-12) << "face " << f;
    ASSERT_NEAR(c.d1.dot(c.d2), 0.0, 1e-12) << "face " << f;
    ASSERT_NEAR(c.d1.dot(n), 0.0, 1e-12) << "face " << f;
    ASSERT_NEAR(c.d2.dot(n), 0.0, 1e-12) << "face " << f;
    ASSERT_GT(c.d1.cross(c.d2).dot(n), 0.0) << "face " << f;
  }
}

TriMesh ScaledIcosphere(int subdivisions, double R, const Eigen::Vector3d& center) {
  TriMesh mesh = test::MakeIcosphereMesh(subdivisions);
  for (const auto& vh : mesh.vertices()) SetPoint(&mesh, vh, center + R * Point(mesh, vh));
  return mesh;
}

// The same surface with every face's orientation reversed (normals inward).
TriMesh Reversed(const TriMesh& mesh) {
  TriMesh reversed;
  std::vector<TriMesh::VertexHandle> v;
  for (const auto& vh : mesh.vertices()) v.push_back(reversed.add_vertex(mesh.point(vh)));
  for (const auto& fh : mesh.faces()) {
    std::vector<TriMesh::VertexHandle> corners;
    for (const auto& vh : fh.vertices()) corners.push_back(v[vh.idx()]);
    reversed.add_face(corners[2], corners[1], corners[0]);
  }
  return reversed;
}

// A sphere is umbilic, k1 = k2 = 1/R with outward normals. Max's vertex normals are exact for
// vertices on a sphere and Delta n = Delta p / R along every edge, so the per-face tensor is
// I / R up to rounding, as is any average of such tensors: measured 2.6e-13 relative at 5
// subdivisions (R = 2, off-centre). Angle-weighted normals are not exact, and their error does
// not shrink: max 5.6% raw and 4.2% averaged at 3, 4 and 5 subdivisions (near the valence-5
// vertices), which is why Max's weights are the default.
TEST(CurvatureTest, SphereIsUmbilicWithCurvatureOneOverR) {
  const double R = 2.0;
  const Eigen::Vector3d center(0.3, -1.2, 0.7);
  const ExactFn sphere = [&](const Eigen::Vector3d&) {
    return Exact{1 / R, 1 / R, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  };
  for (int subdivisions : {3, 5}) {
    SCOPED_TRACE("subdivisions " + std::to_string(subdivisions));
    const TriMesh mesh = ScaledIcosphere(subdivisions, R, center);
    for (double radius : {0.0, 1.0, 3.0}) {
      CurvatureOptions options;
      options.averaging_radius = radius;
      const Estimate e = EstimateOn(mesh, options);
      ExpectFrames(e);
      EXPECT_LT(Compare(mesh, e, sphere, 1 / R, Faces::kAll, false).k_max, 1e-11)
          << "radius " << radius;
    }
    CurvatureOptions angle;
    angle.normal_weights = VertexNormalWeights::kAngle;
    const Errors angle_errors =
        Compare(mesh, EstimateOn(mesh, angle), sphere, 1 / R, Faces::kAll, false);
    EXPECT_GT(angle_errors.k_max, 1e-2);
    EXPECT_LT(angle_errors.k_max, 0.07);
  }
}

// Reversing the faces reverses the normals: the curvatures change sign, k1 = k2 = -1/R.
TEST(CurvatureTest, InwardNormalsFlipTheSign) {
  const double R = 0.5;
  const TriMesh mesh = Reversed(ScaledIcosphere(3, R, Eigen::Vector3d::Zero()));
  const Estimate e = EstimateOn(mesh);
  ExpectFrames(e);
  for (const FaceCurvature& c : e.curvature) {
    EXPECT_NEAR(c.k1, -1 / R, 1e-11 / R);
    EXPECT_NEAR(c.k2, -1 / R, 1e-11 / R);
  }
}

// Max's normals on the unit sphere are the radial directions.
TEST(CurvatureTest, MaxVertexNormalsAreExactOnASphere) {
  const TriMesh mesh = test::MakeIcosphereMesh(3);
  const std::vector<Eigen::Vector3d> normals = VertexNormals(mesh, VertexNormalWeights::kMax);
  ASSERT_EQ(normals.size(), mesh.n_vertices());
  for (const auto& vh : mesh.vertices())
    EXPECT_LT((normals[vh.idx()] - Point(mesh, vh).normalized()).norm(), 1e-13);
}

// On the regular cylinder every vertex normal is radial (the one-ring is mirror-symmetric) and
// every face's chords are horizontal, so Delta n is Delta p's horizontal part over R: the
// tensor is exact, k1 = 1/R around, k2 = 0 along the axis, d1 along the circles, boundary faces
// included. Measured: 3e-14 relative, angles 3e-15 at 32 to 128 faces around.
TEST(CurvatureTest, RegularCylinderIsExact) {
  const double R = 0.5;
  for (int n_around : {32, 128}) {
    const TriMesh mesh = MakeCylinder(n_around);
    for (double radius : {0.0, 1.0}) {
      CurvatureOptions options;
      options.averaging_radius = radius;
      const Estimate e = EstimateOn(mesh, options);
      ExpectFrames(e);
      const auto exact = [&](const Eigen::Vector3d& p) { return ExactCylinder(p, R); };
      for (Faces which : {Faces::kInterior, Faces::kBoundary}) {
        const Errors s = Compare(mesh, e, exact, 1 / R, which);
        EXPECT_GT(s.faces, 0);
        EXPECT_LT(s.k_max, 1e-12) << n_around << " around, radius " << radius;
        EXPECT_LT(s.angle_max, 1e-12) << n_around << " around, radius " << radius;
      }
    }
  }
}

// An irregular triangulation of the cylinder (vertices jittered on the surface). As usual for a
// pointwise estimator from a one-ring, the per-face error does not vanish under refinement when
// the mesh stays as irregular: it depends on the triangle shapes, not on h. Measured on interior
// faces, at 32 / 64 / 128 faces around:
//   raw (radius 0):      mean k error 2.2% of 1/R, mean angle 0.011 rad (max 14%, 0.07 rad)
//   default (radius 1):  mean 0.89%, 0.0043 rad (max 3-5%, 0.02 rad)
//   radius 2:            mean 0.29%, 0.0014 rad
// Boundary faces (from the interior, see ReplaceBoundaryTensors): default 1.2%, 0.0069 rad.
TEST(CurvatureTest, IrregularCylinderErrorsAreBoundedAndAveragingReducesThem) {
  const double R = 0.5;
  const auto exact = [&](const Eigen::Vector3d& p) { return ExactCylinder(p, R); };
  for (int n_around : {32, 128}) {
    SCOPED_TRACE(std::to_string(n_around) + " around");
    TriMesh mesh = MakeCylinder(n_around);
    JitterOnCylinder(&mesh, R, 2 * M_PI * R / n_around, 2.0 / std::lround(n_around * 2 / M_PI));
    CurvatureOptions raw;
    raw.averaging_radius = 0.0;
    const Errors s0 = Compare(mesh, EstimateOn(mesh, raw), exact, 1 / R, Faces::kInterior);
    const Estimate e = EstimateOn(mesh);
    ExpectFrames(e);
    const Errors s1 = Compare(mesh, e, exact, 1 / R, Faces::kInterior);
    const Errors boundary = Compare(mesh, e, exact, 1 / R, Faces::kBoundary);
    EXPECT_LT(s0.k_mean, 0.03);
    EXPECT_LT(s0.angle_mean, 0.015);
    EXPECT_LT(s1.k_mean, 0.012);
    EXPECT_LT(s1.angle_mean, 0.006);
    EXPECT_LT(s1.k_max, 0.07);
    EXPECT_LT(s1.angle_max, 0.04);
    EXPECT_LT(s1.k_mean, 0.5 * s0.k_mean);
    EXPECT_LT(s1.angle_mean, 0.5 * s0.angle_mean);
    EXPECT_LT(boundary.k_mean, 0.02);
    EXPECT_LT(boundary.angle_mean, 0.01);
  }
}

// Torus R = 1, r = 0.4 (no umbilics: k1 = 1/r along the minor circles, k2 = cos b / (R + r cos b)
// along the major ones, negative on the inner half). The errors are first order: measured
// (default options; k error relative to 1/r, angle of d1 in rad), max over faces:
//   minor circle of 20 / 40 / 80 edges:  k 2.8e-2 / 1.1e-2 / 4.8e-3,  angle 1.5e-2 / 7.4e-3
//   / 4.1e-3 raw (radius 0):                      k 4.6e-2 / 2.2e-2 / 1.1e-2,  angle 1.5e-2
//   / 7.7e-3 / 3.8e-3
// The test takes 20 and 40, checks each against the measured value with 30% margin and that the
// error at least nearly halves (ratio below 0.6; measured 0.39 for k, 0.49 for the angle).
TEST(CurvatureTest, TorusConvergesToTheClosedForm) {
  const double R = 1.0, r = 0.4;
  const auto exact = [&](const Eigen::Vector3d& p) { return ExactTorus(p, R, r); };
  Errors s[2];
  double d2_angle[2] = {0.0, 0.0};
  const int n_minor[2] = {20, 40};
  for (int i = 0; i < 2; ++i) {
    const TriMesh mesh = test::MakeTorusMesh(R, r, n_minor[i] * 5 / 2, n_minor[i]);
    const Estimate e = EstimateOn(mesh);
    ExpectFrames(e);
    s[i] = Compare(mesh, e, exact, 1 / r, Faces::kAll);
    // d2 follows the major circles; signs agree where k2 is not near 0.
    for (const auto& fh : mesh.faces()) {
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const auto& vh : fh.vertices()) centroid += Point(mesh, vh) / 3.0;
      const Exact x = exact(centroid);
      const FaceCurvature& c = e.curvature[fh.idx()];
      const Eigen::Vector3d& n = e.geometry.face_n[fh.idx()];
      d2_angle[i] = std::max(d2_angle[i], LineAngle(c.d2, x.d2 - x.d2.dot(n) * n));
      if (std::abs(x.k2) > 0.1) {
        EXPECT_EQ(c.k2 > 0, x.k2 > 0) << "face " << fh.idx();
      }
    }
  }
  EXPECT_LT(d2_angle[0], 1.3 * 1.5e-2);
  EXPECT_LT(d2_angle[1], 0.6 * d2_angle[0]);
  EXPECT_LT(s[0].k_max, 1.3 * 2.8e-2);
  EXPECT_LT(s[1].k_max, 1.3 * 1.1e-2);
  EXPECT_LT(s[0].angle_max, 1.3 * 1.5e-2);
  EXPECT_LT(s[1].angle_max, 1.3 * 7.4e-3);
  EXPECT_LT(s[1].k_max, 0.6 * s[0].k_max);
  EXPECT_LT(s[1].angle_max, 0.6 * s[0].angle_max);
}

// A saddle with boundary (k1 > 0 > k2, anisotropy 1 at the centre): interior and boundary faces
// both converge, first order. Without the boundary faces' own treatment (one-sided vertex normals
// only) the boundary faces were off by 36% of the largest curvature at 16, 32 and 64 edges a
// side. Measured, default options, k error (absolute, |k| <= 1) and d1 angle, max over faces:
//   16 / 32 / 64 edges a side, interior: k 1.3e-2 / 7.3e-3 / 3.8e-3,  angle 2.1e-3 / 1.2e-3
//   / 6.9e-4
//                              boundary: k 6.2e-2 / 3.1e-2 / 1.6e-2,  angle 7.3e-3 / 4.0e-3
//                              / 2.1e-3
TEST(CurvatureTest, SaddleWithBoundaryConverges) {
  const auto exact = [](const Eigen::Vector3d& p) { return ExactSaddle(p, 1.0, 0.6); };
  Errors interior[2], boundary[2];
  const int n[2] = {16, 32};
  for (int i = 0; i < 2; ++i) {
    const TriMesh mesh = MakeSaddle(n[i]);
    const Estimate e = EstimateOn(mesh);
    ExpectFrames(e);
    interior[i] = Compare(mesh, e, exact, 1.0, Faces::kInterior);
    boundary[i] = Compare(mesh, e, exact, 1.0, Faces::kBoundary);
    for (const FaceCurvature& c : e.curvature) {
      EXPECT_GT(c.k1, 0.0);
      EXPECT_LT(c.k2, 0.0);
    }
  }
  EXPECT_LT(interior[0].k_max, 1.3 * 1.3e-2);
  EXPECT_LT(interior[0].angle_max, 1.3 * 2.1e-3);
  EXPECT_LT(boundary[0].k_max, 1.3 * 6.2e-2);
  EXPECT_LT(boundary[0].angle_max, 1.3 * 7.3e-3);
  EXPECT_LT(interior[1].k_max, 0.6 * interior[0].k_max);
  EXPECT_LT(boundary[1].k_max, 0.6 * boundary[0].k_max);
  EXPECT_LT(interior[1].angle_max, 0.6 * interior[0].angle_max);
  EXPECT_LT(boundary[1].angle_max, 0.6 * boundary[0].angle_max);
}

// Geometric noise (paper Fig. 8 bottom): the torus with 100 x 40 quads, every vertex moved along
// the normal by up to 5% of an edge. The raw per-face directions scatter (mean 0.10 rad, max
// 0.48); averaging over a radius removes most of it: measured mean 0.034 rad at radius 1 (the
// default), 0.0115 at radius 2. On the clean torus the average costs nothing at radius 1 (k max
// 2.2e-2 raw, 1.1e-2 averaged; angle 7.7e-3 / 7.4e-3 at 40 edges a minor circle).
TEST(CurvatureTest, AveragingRadiusTamesNoise) {
  const double R = 1.0, r = 0.4;
  const auto exact = [&](const Eigen::Vector3d& p) { return ExactTorus(p, R, r); };
  const TriMesh clean = test::MakeTorusMesh(R, r, 100, 40);
  TriMesh noisy = clean;
  const double h = 2 * M_PI * r / 40;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> offset(-0.05 * h, 0.05 * h);
  for (const auto& vh : noisy.vertices()) {
    const Eigen::Vector3d p = Point(noisy, vh);
    const Eigen::Vector3d core = R * Eigen::Vector3d(p.x(), p.y(), 0).normalized();
    SetPoint(&noisy, vh, p + offset(rng) * (p - core).normalized());
  }
  Errors clean_errors[3], noisy_errors[3];
  const double radii[3] = {0.0, 1.0, 2.0};
  for (int i = 0; i < 3; ++i) {
    CurvatureOptions options;
    options.averaging_radius = radii[i];
    const Estimate e = EstimateOn(noisy, options);
    ExpectFrames(e);
    noisy_errors[i] = Compare(noisy, e, exact, 1 / r, Faces::kAll);
    clean_errors[i] = Compare(clean, EstimateOn(clean, options), exact, 1 / r, Faces::kAll);
  }
  EXPECT_GT(noisy_errors[0].angle_mean, 0.05);  // the noise matters
  EXPECT_LT(noisy_errors[1].angle_mean, 0.5 * noisy_errors[0].angle_mean);
  EXPECT_LT(noisy_errors[2].angle_mean, 0.5 * noisy_errors[1].angle_mean);
  EXPECT_LT(noisy_errors[1].k_mean, 0.5 * noisy_errors[0].k_mean);
  EXPECT_LE(clean_errors[1].k_max, clean_errors[0].k_max);
  EXPECT_LT(clean_errors[1].angle_max, 1.1 * clean_errors[0].angle_max);
}

// A plane has II = 0 (up to rounding), tilted or not; the directions are still a frame.
TEST(CurvatureTest, PlaneIsFlat) {
  for (double tilt : {0.0, 0.7}) {
    const TriMesh mesh =
        test::MakeGridMesh(6, 5, [&](double x, double y) { return tilt * (x - 0.4 * y); });
    const Estimate e = EstimateOn(mesh);
    ExpectFrames(e);
    for (const FaceCurvature& c : e.curvature) {
      EXPECT_LT(std::abs(c.k1), 1e-12);
      EXPECT_LT(std::abs(c.k2), 1e-12);
    }
  }
}

TEST(CurvatureTest, InvalidRadiusIsAnError) {
  const TriMesh mesh = test::MakeIcosphereMesh(1);
  MeshGeometry geometry;
  std::string error;
  ASSERT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error)) << error;
  for (double radius :
       {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    CurvatureOptions options;
    options.averaging_radius = radius;
    std::vector<FaceCurvature> curvature;
    error.clear();
    EXPECT_FALSE(EstimateFaceCurvatures(mesh, geometry, options, &curvature, &error));
    EXPECT_NE(error.find("averaging radius"), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace ipvf
