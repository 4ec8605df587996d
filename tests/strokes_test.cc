#include "field/strokes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <utility>

#include "field/strokes_io.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

using Vec3 = Eigen::Vector3d;

Vec3 P(const TriMesh& mesh, TriMesh::VertexHandle vh) {
  const auto& p = mesh.point(vh);
  return {p[0], p[1], p[2]};
}

// The face's vertex positions in OpenMesh's face-vertex order (the face's own order).
std::array<Vec3, 3> Corners(const TriMesh& mesh, int f) {
  std::array<Vec3, 3> c;
  int k = 0;
  for (const auto& vh : mesh.fv_range(mesh.face_handle(f))) c[k++] = P(mesh, vh);
  return c;
}

Vec3 Normal(const TriMesh& mesh, int f) {
  const auto c = Corners(mesh, f);
  return (c[1] - c[0]).cross(c[2] - c[0]).normalized();
}

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Independent of the tracer: the faces of a mesh lying in the plane z = 0 whose triangle meets
// the segment pq in a piece longer than 1e-9 (the segment clipped by the three edges' half
// planes).
std::set<int> FacesCrossedInPlane(const TriMesh& mesh, const Eigen::Vector2d& p,
                                  const Eigen::Vector2d& q) {
  std::set<int> faces;
  const Eigen::Vector2d d = q - p;
  for (const auto& fh : mesh.faces()) {
    const auto c3 = Corners(mesh, fh.idx());
    std::array<Eigen::Vector2d, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = c3[k].head<2>();
    if (Cross2(c[1] - c[0], c[2] - c[0]) < 0) std::swap(c[1], c[2]);
    double t0 = 0, t1 = 1;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d e = c[(k + 1) % 3] - c[k];
      const double g0 = Cross2(e, p - c[k]), slope = Cross2(e, d);  // inside: g0 + t slope >= 0
      if (slope == 0) {
        if (g0 < 0) t1 = -1;
      } else if (slope > 0) {
        t0 = std::max(t0, -g0 / slope);
      } else {
        t1 = std::min(t1, -g0 / slope);
      }
    }
    if ((t1 - t0) * d.norm() > 1e-9) faces.insert(fh.idx());
  }
  return faces;
}

// The face whose projection to the xy plane holds (x, y) (a height-field grid), with the
// barycentric coordinates of (x, y) in the face's vertex order.
bool FaceAt(const TriMesh& mesh, double x, double y, int* face, Vec3* bary) {
  for (const auto& fh : mesh.faces()) {
    const auto c = Corners(mesh, fh.idx());
    const Eigen::Vector2d a = c[0].head<2>(), b = c[1].head<2>(), e = c[2].head<2>();
    const Eigen::Vector2d r(x, y);
    const double area = Cross2(b - a, e - a);
    const double u = Cross2(r - a, e - a) / area, v = Cross2(b - a, r - a) / area;
    if (u >= 0 && v >= 0 && u + v <= 1) {
      *face = fh.idx();
      *bary = Vec3(1 - u - v, u, v);
      return true;
    }
  }
  return false;
}

std::string Num(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", x);
  return buffer;
}

std::string PointLine(const Vec3& p) {
  return "p " + Num(p.x()) + " " + Num(p.y()) + " " + Num(p.z()) + "\n";
}

std::string PointLine(double x, double y) { return PointLine(Vec3(x, y, 0)); }

// Angle between two vectors, in degrees.
double AngleDegrees(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / M_PI;
}

class StrokesTest : public testing::Test {
 protected:
  // One folder per test: ctest runs the tests of this fixture in parallel processes.
  std::string Write(const std::string& name, const std::string& content) {
    const std::string dir = testing::TempDir() + "/strokes_" +
                            testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/" + name;
    std::ofstream(path) << content;
    return path;
  }

  // The constraints of a strokes file on `mesh`; fails the test on any error.
  std::vector<RawConstraint> Constraints(const TriMesh& mesh, const std::string& content,
                                         std::vector<Stroke>* strokes = nullptr) {
    MeshGeometry geometry;
    std::string error;
    EXPECT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error)) << error;
    std::vector<Stroke> read;
    std::vector<RawConstraint> raw;
    EXPECT_TRUE(ReadStrokes(Write("s.strokes", content), mesh, &read, &error)) << error;
    EXPECT_TRUE(StrokeConstraints(mesh, geometry, read, &raw, &error)) << error;
    if (strokes) *strokes = read;
    return raw;
  }

  std::map<int, RawConstraint> ByFace(const std::vector<RawConstraint>& raw) {
    std::map<int, RawConstraint> by_face;
    for (const RawConstraint& c : raw) EXPECT_TRUE(by_face.emplace(c.face, c).second) << c.face;
    return by_face;
  }

  // a is a unit vector in the plane z = 0 along +d (up to `tolerance`).
  void ExpectAlong(const Vec3& a, const Vec3& d, double tolerance = 1e-12) {
    EXPECT_NEAR(a.norm(), 1.0, 1e-12);
    EXPECT_NEAR(a.z(), 0.0, 1e-12);
    EXPECT_NEAR(a.cross(d.normalized()).norm(), 0.0, tolerance) << a.transpose();
    EXPECT_GT(a.dot(d), 0.0);
  }

  TriMesh plane_ = test::MakeGridMesh(10, 10, [](double, double) { return 0.0; });
  TriMesh curved_ = test::MakeGridMesh(
      12, 12, [](double x, double y) { return 0.3 * std::sin(3 * x) * std::cos(2 * y); });
};

TEST_F(StrokesTest, StraightStrokeConstrainsExactlyTheFacesTheSegmentCrosses) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> coordinate(0.02, 0.98);
  int segments = 0, faces = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector2d p(coordinate(rng), coordinate(rng)), q(coordinate(rng), coordinate(rng));
    const std::set<int> expected = FacesCrossedInPlane(plane_, p, q);
    const std::vector<RawConstraint> raw =
        Constraints(plane_, PointLine(p.x(), p.y()) + PointLine(q.x(), q.y()));
    std::set<int> got;
    for (const RawConstraint& c : raw) {
      got.insert(c.face);
      EXPECT_FALSE(c.full);
      EXPECT_EQ(c.line, 1);
      ExpectAlong(c.a, Vec3(q.x() - p.x(), q.y() - p.y(), 0));
    }
    EXPECT_EQ(got.size(), raw.size()) << "a face constrained twice";
    EXPECT_EQ(got, expected) << "segment " << p.transpose() << " -> " << q.transpose();
    ++segments;
    faces += static_cast<int>(raw.size());
  }
  std::cout << "[ info ] " << segments << " segments, " << faces << " faces crossed\n";
}

TEST_F(StrokesTest, StraightStrokeIsExactOnAGradedMesh) {
  // Columns of width (i + 1)^4 - i^4 (in 20^-4): a sample step (half the current face's mean
  // edge) crosses several thin columns, beyond the current face's vertex 1-ring.
  TriMesh graded = test::MakeGridMesh(20, 20, [](double, double) { return 0.0; });
  for (const auto& vh : graded.vertices()) {
    auto p = graded.point(vh);
    p[0] = std::pow(p[0], 4);
    graded.set_point(vh, p);
  }
  for (const auto& [p, q] :
       {std::pair{Eigen::Vector2d(0.61, 0.07), Eigen::Vector2d(0.0005, 0.93)},
        std::pair{Eigen::Vector2d(0.0013, 0.52), Eigen::Vector2d(0.97, 0.48)}}) {
    const std::set<int> expected = FacesCrossedInPlane(graded, p, q);
    std::set<int> got;
    for (const RawConstraint& c :
         Constraints(graded, PointLine(p.x(), p.y()) + PointLine(q.x(), q.y()))) {
      got.insert(c.face);
      // Rounding in pieces 6e-6 wide.
      ExpectAlong(c.a, Vec3(q.x() - p.x(), q.y() - p.y(), 0), 1e-9);
    }
    EXPECT_EQ(got, expected);
    std::cout << "[ info ] graded mesh: " << got.size() << " faces\n";
  }
}

TEST_F(StrokesTest, StrokeAcrossANotchConstrainsTheFacesOnBothSidesOnly) {
  // A 10 x 10 grid without the cells x in [0.4, 0.6], y >= 0.3: a U. The stroke leaves the mesh
  // at x = 0.4 and comes back at x = 0.6; the walk jumps across, constraining nothing in between.
  TriMesh u;
  std::vector<TriMesh::VertexHandle> v;
  for (int j = 0; j <= 10; ++j)
    for (int i = 0; i <= 10; ++i) v.push_back(u.add_vertex(TriMesh::Point(i / 10.0, j / 10.0, 0)));
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      if (i >= 4 && i < 6 && j >= 3) continue;
      const int a = j * 11 + i;
      u.add_face(v[a], v[a + 1], v[a + 12]);
      u.add_face(v[a], v[a + 12], v[a + 11]);
    }
  const Eigen::Vector2d p(0.13, 0.81), q(0.88, 0.77);
  const std::set<int> expected = FacesCrossedInPlane(u, p, q);
  std::set<int> got;
  for (const RawConstraint& c : Constraints(u, PointLine(p.x(), p.y()) + PointLine(q.x(), q.y()))) {
    got.insert(c.face);
    // At the notch the projected chord runs along the boundary for a while (from the height
    // where the stroke leaves the mesh to where the closest point switches sides): the faces
    // there have tangents within a few degrees; the others lie on the straight segment.
    const auto corners = Corners(u, c.face);
    const double x = (corners[0].x() + corners[1].x() + corners[2].x()) / 3;
    ExpectAlong(c.a, Vec3(q.x() - p.x(), q.y() - p.y(), 0),
                std::fabs(x - 0.5) < 0.2 ? std::sin(3 * M_PI / 180) : 1e-12);
  }
  EXPECT_EQ(got, expected);
  std::cout << "[ info ] notch: " << got.size() << " faces\n";
}

TEST_F(StrokesTest, StrokeOverACubeEdgeFollowsBothFaces) {
  // From the top of the unit cube (z = 1) over the edge x = z = 1 down the side x = 1: the
  // chord runs inside the cube; its projection covers the top and the side faces, joined at
  // the edge.
  const TriMesh cube = test::MakePolycubeSlabMesh(
      1, 1, [](int, int) { return true; }, 4);
  const Vec3 a(0.3, 0.4, 1), b(1, 0.45, 0.3);
  const auto raw = Constraints(cube, PointLine(a) + PointLine(b));
  int top = 0, side = 0;
  for (size_t k = 0; k < raw.size(); ++k) {
    const RawConstraint& c = raw[k];
    EXPECT_FALSE(c.full);
    const auto corners = Corners(cube, c.face);
    const Vec3 centroid = (corners[0] + corners[1] + corners[2]) / 3;
    EXPECT_NEAR(c.a.dot(Normal(cube, c.face)), 0.0, 1e-12);
    if (std::fabs(centroid.z() - 1) < 1e-12) {
      ++top;  // the chord projected to the top: along (0.7, 0.05, 0)
      EXPECT_LT(AngleDegrees(c.a, Vec3(0.7, 0.05, 0)), 5.0) << c.face;
    } else {
      ASSERT_NEAR(centroid.x(), 1.0, 1e-12) << "face " << c.face << " off the path";
      ++side;  // and to the side: along (0, 0.05, -0.7)
      EXPECT_LT(AngleDegrees(c.a, Vec3(0, 0.05, -0.7)), 5.0) << c.face;
    }
    // The path is connected: each face after the first shares an edge with the one before.
    if (k > 0) {
      int shared = 0;
      for (const auto& va : cube.fv_range(cube.face_handle(c.face)))
        for (const auto& vb : cube.fv_range(cube.face_handle(raw[k - 1].face))) shared += va == vb;
      EXPECT_EQ(shared, 2) << "faces " << raw[k - 1].face << ", " << c.face;
    }
  }
  EXPECT_GE(top, 4);
  EXPECT_GE(side, 4);
  std::cout << "[ info ] cube edge: " << top << " top faces, " << side << " side faces\n";
}

TEST_F(StrokesTest, StrokeAlongEdgesThroughVerticesStaysOnTheDiagonalCells) {
  // The diagonal y = x runs along the diagonal edges of the cells (i, i) and through the
  // vertices between them: either triangle of a cell (or both) may take it, no other face.
  const auto raw = Constraints(plane_, PointLine(0.003, 0.003) + PointLine(0.997, 0.997));
  std::map<int, int> faces_of_cell;
  for (const RawConstraint& c : raw) {
    ExpectAlong(c.a, Vec3(1, 1, 0));
    const auto corners = Corners(plane_, c.face);
    const Vec3 centroid = (corners[0] + corners[1] + corners[2]) / 3;
    const int i = static_cast<int>(centroid.x() * 10), j = static_cast<int>(centroid.y() * 10);
    EXPECT_EQ(i, j) << "face " << c.face << " off the diagonal";
    ++faces_of_cell[i];
  }
  EXPECT_EQ(faces_of_cell.size(), 10u);
  std::cout << "[ info ] along the diagonal: " << raw.size() << " faces in 10 cells\n";
}

TEST_F(StrokesTest, CollinearPointsAndTheReversedStrokeCrossTheSameFaces) {
  const Eigen::Vector2d p(0.07, 0.19), q(0.93, 0.71);
  const Eigen::Vector2d m1 = p + 0.31 * (q - p), m2 = p + 0.77 * (q - p);
  const std::set<int> expected = FacesCrossedInPlane(plane_, p, q);
  const auto many = Constraints(plane_, PointLine(p.x(), p.y()) + PointLine(m1.x(), m1.y()) +
                                            PointLine(m2.x(), m2.y()) + PointLine(q.x(), q.y()));
  const auto reversed = Constraints(plane_, PointLine(q.x(), q.y()) + PointLine(p.x(), p.y()));
  std::set<int> got_many, got_reversed;
  for (const RawConstraint& c : many) got_many.insert(c.face);
  for (const RawConstraint& c : reversed) {
    got_reversed.insert(c.face);
    ExpectAlong(c.a, Vec3(p.x() - q.x(), p.y() - q.y(), 0));  // signed along the stroke
  }
  EXPECT_EQ(many.size(), expected.size());
  EXPECT_EQ(got_many, expected);
  EXPECT_EQ(got_reversed, expected);
}

TEST_F(StrokesTest, BarycentricIsInTheFaceVertexOrderOfTheMeshFile) {
  // MakeGridMesh's face 0 is add_face((0, 0), (0.1, 0), (0.1, 0.1)).
  std::vector<Stroke> strokes;
  Constraints(plane_, "b 0 0 0\nb 0 1 0\nb 0 0 1\n", &strokes);
  ASSERT_EQ(strokes.size(), 1u);
  ASSERT_EQ(strokes[0].points.size(), 3u);
  EXPECT_LT((SurfacePosition(plane_, strokes[0].points[0]) - Vec3(0, 0, 0)).norm(), 1e-15);
  EXPECT_LT((SurfacePosition(plane_, strokes[0].points[1]) - Vec3(0.1, 0, 0)).norm(), 1e-15);
  EXPECT_LT((SurfacePosition(plane_, strokes[0].points[2]) - Vec3(0.1, 0.1, 0)).norm(), 1e-15);
}

// Surface points along a wavy curve on the curved grid, as (face, barycentric) and as 3-D
// positions; `margin` keeps only points at least that far inside their face (barycentric).
struct CurvePoints {
  std::vector<int> face;
  std::vector<Vec3> bary, position;
};
CurvePoints WavyCurve(const TriMesh& mesh, int n, double margin) {
  CurvePoints c;
  for (int k = 0; k < n; ++k) {
    const double t = double(k) / (n - 1);
    int f;
    Vec3 b;
    if (!FaceAt(mesh, 0.1 + 0.8 * t, 0.47 + 0.3 * std::sin(5 * t + 0.1), &f, &b)) continue;
    if (b.minCoeff() < margin) continue;
    const auto corners = Corners(mesh, f);
    c.face.push_back(f);
    c.bary.push_back(b);
    c.position.push_back(b[0] * corners[0] + b[1] * corners[1] + b[2] * corners[2]);
  }
  return c;
}

void ExpectSameConstraints(const std::vector<RawConstraint>& x,
                           const std::vector<RawConstraint>& y) {
  ASSERT_EQ(x.size(), y.size());
  for (size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(x[i].face, y[i].face) << i;
    EXPECT_EQ(x[i].full, y[i].full) << i;
    EXPECT_LT((x[i].a - y[i].a).norm(), 1e-9) << i;
    EXPECT_LT((x[i].b - y[i].b).norm(), 1e-9) << i;
  }
}

TEST_F(StrokesTest, BarycentricPointsAndTheir3DPositionsGiveTheSameConstraints) {
  const CurvePoints curve = WavyCurve(curved_, 15, 0.0);
  ASSERT_EQ(curve.face.size(), 15u);
  std::string by_bary, by_point;
  for (size_t k = 0; k < curve.face.size(); ++k) {
    by_bary += "b " + std::to_string(curve.face[k]) + " " + Num(curve.bary[k][1]) + " " +
               Num(curve.bary[k][2]) + "\n";
    by_point += PointLine(curve.position[k]);
  }
  std::vector<Stroke> sb, sp;
  const auto cb = Constraints(curved_, by_bary, &sb);
  const auto cp = Constraints(curved_, by_point, &sp);
  ASSERT_EQ(sb.size(), 1u);
  ASSERT_EQ(sp.size(), 1u);
  for (size_t k = 0; k < curve.face.size(); ++k) {
    EXPECT_EQ(sp[0].points[k].face, curve.face[k]) << k;
    EXPECT_LT((sp[0].points[k].bary - curve.bary[k]).norm(), 1e-9) << k;
  }
  ExpectSameConstraints(cb, cp);
  for (const RawConstraint& c : cb) {
    EXPECT_NEAR(c.a.norm(), 1.0, 1e-12);
    EXPECT_NEAR(c.a.dot(Normal(curved_, c.face)), 0.0, 1e-12);
  }
  std::cout << "[ info ] wavy curve: " << cb.size() << " faces\n";
}

TEST_F(StrokesTest, PointsOffTheSurfaceAlongTheNormalSnapToTheSamePoints) {
  const CurvePoints curve = WavyCurve(curved_, 25, 0.1);
  ASSERT_GE(curve.face.size(), 8u);
  std::string on, off;
  for (size_t k = 0; k < curve.face.size(); ++k) {
    const double offset = (k % 2 ? 1e-3 : -1e-3);  // edge length 1/12
    on += PointLine(curve.position[k]);
    off += PointLine(curve.position[k] + offset * Normal(curved_, curve.face[k]));
  }
  std::vector<Stroke> s_on, s_off;
  const auto c_on = Constraints(curved_, on, &s_on);
  const auto c_off = Constraints(curved_, off, &s_off);
  ASSERT_EQ(s_off.size(), 1u);
  for (size_t k = 0; k < curve.face.size(); ++k) {
    EXPECT_EQ(s_off[0].points[k].face, curve.face[k]) << k;
    EXPECT_LT((s_off[0].points[k].bary - curve.bary[k]).norm(), 1e-9) << k;
  }
  ExpectSameConstraints(c_on, c_off);
  std::cout << "[ info ] " << curve.face.size() << " points off by 1e-3: " << c_off.size()
            << " faces, the same as on the surface\n";
}

TEST_F(StrokesTest, TwoCrossingStrokesGiveAFullConstraintWhereTheyCross) {
  const Eigen::Vector2d p1(0.05, 0.33), q1(0.93, 0.61), p2(0.41, 0.04), q2(0.58, 0.95);
  const Vec3 d1(q1.x() - p1.x(), q1.y() - p1.y(), 0), d2(q2.x() - p2.x(), q2.y() - p2.y(), 0);
  const std::set<int> s1 = FacesCrossedInPlane(plane_, p1, q1);
  const std::set<int> s2 = FacesCrossedInPlane(plane_, p2, q2);
  std::set<int> both;
  std::set_intersection(s1.begin(), s1.end(), s2.begin(), s2.end(),
                        std::inserter(both, both.begin()));
  ASSERT_GE(both.size(), 1u);
  const std::string first = PointLine(p1.x(), p1.y()) + PointLine(q1.x(), q1.y());
  const std::string second = PointLine(p2.x(), p2.y()) + PointLine(q2.x(), q2.y());
  for (bool swapped : {false, true}) {
    SCOPED_TRACE(swapped ? "second stroke first" : "first stroke first");
    const auto raw =
        Constraints(plane_, swapped ? second + "stroke\n" + first : first + "stroke\n" + second);
    const std::map<int, RawConstraint> by_face = ByFace(raw);
    EXPECT_EQ(raw.size(), s1.size() + s2.size() - both.size());
    int full = 0;
    for (const auto& [f, c] : by_face) {
      ASSERT_TRUE(s1.count(f) || s2.count(f)) << f;
      EXPECT_EQ(c.full, both.count(f) == 1) << f;
      if (c.full) {
        ++full;
        ExpectAlong(c.a, swapped ? d2 : d1);
        ExpectAlong(c.b, swapped ? d1 : d2);
      } else {
        ExpectAlong(c.a, s1.count(f) ? d1 : d2);
      }
    }
    EXPECT_EQ(full, static_cast<int>(both.size()));
    // The faces of the stroke given first come first.
    EXPECT_TRUE((swapped ? s2 : s1).count(raw[0].face));
    // What the pipeline does next accepts them.
    MeshGeometry geometry;
    std::string error;
    ASSERT_TRUE(ComputeMeshGeometry(plane_, &geometry, &error));
    std::vector<FaceConstraint> prepared;
    EXPECT_TRUE(PrepareConstraints(raw, geometry, "s.strokes", &prepared, &error)) << error;
    EXPECT_EQ(prepared.size(), raw.size());
    if (!swapped)
      std::cout << "[ info ] crossing: " << s1.size() << " + " << s2.size() << " faces, " << full
                << " full where they cross\n";
  }
}

TEST_F(StrokesTest, OnlyClearlyDifferentDirectionsMakeAFullConstraint) {
  // Three strokes through (0.537, 0.463) at 21 degrees, and at 10 or 30 degrees from it.
  const Eigen::Vector2d center(0.537, 0.463);
  auto stroke = [&](double degrees, Eigen::Vector2d* p, Eigen::Vector2d* q) {
    const Eigen::Vector2d d(std::cos(degrees * M_PI / 180), std::sin(degrees * M_PI / 180));
    *p = center - 0.4 * d;
    *q = center + 0.4 * d;
    return PointLine(p->x(), p->y()) + PointLine(q->x(), q->y());
  };
  Eigen::Vector2d p0, q0, p1, q1;
  const std::string base = stroke(21, &p0, &q0);
  const std::set<int> s0 = FacesCrossedInPlane(plane_, p0, q0);
  for (double other : {31.0, 51.0}) {
    const std::string second = stroke(other, &p1, &q1);
    const std::set<int> s1 = FacesCrossedInPlane(plane_, p1, q1);
    std::set<int> both;
    std::set_intersection(s0.begin(), s0.end(), s1.begin(), s1.end(),
                          std::inserter(both, both.begin()));
    ASSERT_GE(both.size(), 1u);
    const auto by_face = ByFace(Constraints(plane_, base + "stroke\n" + second));
    for (int f : both) {
      EXPECT_EQ(by_face.at(f).full, other - 21 > kCrossingAngleDegrees) << other << " " << f;
      ExpectAlong(by_face.at(f).a, Vec3(q0.x() - p0.x(), q0.y() - p0.y(), 0));
    }
  }
  // The same stroke twice: each face keeps one direction.
  ExpectSameConstraints(Constraints(plane_, base + "stroke\n" + base), Constraints(plane_, base));
}

TEST_F(StrokesTest, AStrokeCrossingItselfGetsBothDirectionsAtTheCrossing) {
  // Segments 1 and 3 cross at a point inside a face.
  const Eigen::Vector2d a(0.12, 0.13), b(0.87, 0.91), c(0.86, 0.17), d(0.11, 0.83);
  const auto by_face =
      ByFace(Constraints(plane_, PointLine(a.x(), a.y()) + PointLine(b.x(), b.y()) +
                                     PointLine(c.x(), c.y()) + PointLine(d.x(), d.y())));
  // The crossing, independently: a + s (b - a) = c + t (d - c).
  const Eigen::Vector2d u = b - a, v = d - c;
  const double s = Cross2(c - a, v) / Cross2(u, v);
  const Eigen::Vector2d x = a + s * u;
  int face;
  Vec3 bary;
  ASSERT_TRUE(FaceAt(plane_, x.x(), x.y(), &face, &bary));
  ASSERT_GT(bary.minCoeff(), 0.01);
  const RawConstraint& at = by_face.at(face);
  EXPECT_TRUE(at.full);
  ExpectAlong(at.a, Vec3(u.x(), u.y(), 0));
  ExpectAlong(at.b, Vec3(v.x(), v.y(), 0));
}

TEST_F(StrokesTest, CircleOnTorusGivesTangentsAlongTheCurveInTheFaces) {
  const int nu = 48, nv = 24;
  const double R = 1.0, r = 0.4;
  const TriMesh torus = test::MakeTorusMesh(R, r, nu, nv);
  // The closest point of the smooth torus.
  auto project = [&](const Vec3& x) {
    const double phi = std::atan2(x.y(), x.x()), rho = std::hypot(x.x(), x.y());
    const double b = std::atan2(x.z(), rho - R);
    return Vec3((R + r * std::cos(b)) * std::cos(phi), (R + r * std::cos(b)) * std::sin(phi),
                r * std::sin(b));
  };
  // Latitude circles in the middle of vertex row j: on the outer (j = 3, positive Gaussian
  // curvature) and the inner side (j = 13, negative); 96 points (one per 1.6 edges of the row),
  // or 16 (chords of 6 edges, cutting under the surface: their projection bends towards the
  // tube's axis between the points, by up to 9 degrees).
  for (int samples : {96, 16})
    for (int j : {3, 13}) {
      SCOPED_TRACE("row " + std::to_string(j) + ", " + std::to_string(samples) + " points");
      const double b0 = 2 * M_PI * (j + 0.5) / nv;
      auto point = [&](int k) {  // stroke point k (mod samples), at azimuth 2 pi (k + 1/4) / n
        const double a = 2 * M_PI * (((k % samples) + samples) % samples + 0.25) / samples;
        return Vec3((R + r * std::cos(b0)) * std::cos(a), (R + r * std::cos(b0)) * std::sin(a),
                    r * std::sin(b0));
      };
      // Direction of the projected chord at azimuth phi (the chord's point there, projected to
      // the smooth torus a little before and after).
      auto chord_direction = [&](double phi) {
        const int k = static_cast<int>(std::floor(phi / (2 * M_PI) * samples - 0.25));
        const Vec3 p = point(k), d = point(k + 1) - p;
        const Eigen::Vector2d u(std::cos(phi), std::sin(phi));
        const double s = -Cross2(p.head<2>(), u) / Cross2(d.head<2>(), u);
        return Vec3(project(p + (s + 1e-6) * d) - project(p + (s - 1e-6) * d));
      };
      std::string text;
      for (int k = 0; k <= samples; ++k) text += PointLine(point(k));  // closed: k = n is k = 0
      const auto raw = Constraints(torus, text);
      // The circle runs through both triangles of each quad (i, j) of the row.
      std::set<int> expected, got;
      for (int i = 0; i < nu; ++i) {
        expected.insert(2 * (i * nv + j));
        expected.insert(2 * (i * nv + j) + 1);
      }
      double worst_circle = 0, worst_chord = 0, worst_corner = 0, worst_normal = 0;
      int corner_faces = 0;
      for (const RawConstraint& c : raw) {
        got.insert(c.face);
        EXPECT_FALSE(c.full) << c.face;
        EXPECT_NEAR(c.a.norm(), 1.0, 1e-12);
        const auto corners = Corners(torus, c.face);
        const Vec3 n = Normal(torus, c.face);
        worst_normal = std::max(worst_normal, std::fabs(c.a.dot(n)));
        // Angles in the face plane, from the circle's tangent t (increasing azimuth).
        const Vec3 centroid = (corners[0] + corners[1] + corners[2]) / 3;
        const double phi = std::atan2(centroid.y(), centroid.x());
        Vec3 t(-std::sin(phi), std::cos(phi), 0);
        t = (t - n * n.dot(t)).normalized();
        const Vec3 m = n.cross(t);
        auto angle = [&](const Vec3& v) { return std::atan2(v.dot(m), v.dot(t)) * 180 / M_PI; };
        const double got_angle = angle(c.a);
        worst_circle = std::max(worst_circle, std::fabs(got_angle));
        // The face's azimuth range, and whether a stroke point lies in it.
        double lo = 0, hi = 0;
        for (const Vec3& p : corners) {
          const double delta = std::remainder(std::atan2(p.y(), p.x()) - phi, 2 * M_PI);
          lo = std::min(lo, delta);
          hi = std::max(hi, delta);
        }
        bool corner = false;
        for (int k = 0; k < samples; ++k) {
          const double delta = std::remainder(2 * M_PI * (k + 0.25) / samples - phi, 2 * M_PI);
          corner = corner || (delta >= lo && delta <= hi);
        }
        if (!corner) {
          // On one chord: along the projected chord at the face.
          worst_chord = std::max(worst_chord, std::fabs(got_angle - angle(chord_direction(phi))));
          continue;
        }
        // A polyline corner in the face: the visit averages the chords before and after it, so
        // its tangent lies within the directions the projected chords take across the face.
        ++corner_faces;
        double min_angle = 1e9, max_angle = -1e9;
        for (int q = 0; q <= 32; ++q) {
          const double a = angle(chord_direction(phi + lo + (hi - lo) * q / 32.0));
          min_angle = std::min(min_angle, a);
          max_angle = std::max(max_angle, a);
        }
        worst_corner =
            std::max(worst_corner, std::max(min_angle - got_angle, got_angle - max_angle));
      }
      EXPECT_EQ(got, expected);
      EXPECT_EQ(raw.size(), expected.size());
      EXPECT_LT(worst_normal, 1e-12);  // tangent to the faces
      EXPECT_LT(worst_chord, 1.0);     // along the projected chords (the mesh is not the torus)
      EXPECT_LT(worst_corner, 1.0);
      if (samples == 96) {
        EXPECT_LT(worst_circle, 2.0);  // close to the circle itself
      }
      std::cout << "[ info ] torus row " << j << ", " << samples << " points: " << raw.size()
                << " faces (" << corner_faces << " with a stroke point); largest angle to the "
                << "projected chord " << worst_chord << " deg, outside the chords' range at "
                << "the corners " << worst_corner << " deg, to the circle " << worst_circle
                << " deg\n";
    }
}

TEST_F(StrokesTest, ReadsStrokesCommentsAndBlankLines) {
  std::vector<Stroke> strokes;
  std::string error;
  const std::string path = Write("s.strokes",
                                 "# two strokes\n"
                                 "p 0.05 0.05 0\n"
                                 "b 3 0.2 0.3   # a comment\n"
                                 "\n"
                                 "stroke\n"
                                 "p 0.5 0.5 0\n"
                                 "  p 0.9 0.3 0.0001\n"
                                 "b 7 -1e-9 0.5\n");
  ASSERT_TRUE(ReadStrokes(path, plane_, &strokes, &error)) << error;
  ASSERT_EQ(strokes.size(), 2u);
  EXPECT_EQ(strokes[0].line, 2);
  EXPECT_EQ(strokes[1].line, 5);
  EXPECT_EQ(strokes[0].source, path);
  ASSERT_EQ(strokes[0].points.size(), 2u);
  ASSERT_EQ(strokes[1].points.size(), 3u);
  EXPECT_EQ(strokes[0].points[1].face, 3);
  EXPECT_EQ(strokes[0].points[1].line, 3);
  EXPECT_EQ(strokes[1].points[2].line, 8);
  EXPECT_LT((strokes[0].points[1].bary - Vec3(0.5, 0.2, 0.3)).norm(), 1e-15);
  // Within the tolerance: clamped to the triangle.
  EXPECT_GE(strokes[1].points[2].bary.minCoeff(), 0.0);
  EXPECT_NEAR(strokes[1].points[2].bary.sum(), 1.0, 1e-15);
  // Snapped to the plane.
  EXPECT_NEAR(SurfacePosition(plane_, strokes[1].points[1]).z(), 0.0, 1e-15);
  EXPECT_LT((SurfacePosition(plane_, strokes[1].points[1]) - Vec3(0.9, 0.3, 0)).norm(), 1e-15);
}

TEST_F(StrokesTest, BadFilesGiveOneLineNamingTheFileAndLine) {
  struct Case {
    std::string content;
    int line;
    std::string problem;
  };
  const std::vector<Case> cases = {
      {"p 0.1 0.2\np 0.3 0.4 0\n", 1, "expected 'p x y z', got 2 values"},
      {"p 0.1 0.2 0\nb 3 0.2\n", 2, "expected 'b face u v', got 2 values"},
      {"p 0.1 0.2 0 0\np 0.3 0.4 0\n", 1, "got 4 values"},
      {"p 0.1 0.2 0\np 0.3 zz 0\n", 2, "'zz' is not a number"},
      {"# c\np 0.1 0.2 0\np nan 0.4 0\n", 3, "NaN or Inf"},
      {"p 0.1 0.2 0\np 1e999 0.4 0\n", 2, "NaN or Inf"},
      {"b 0 0.2 0.2\nb 200 0.2 0.2\n", 2, "face id 200 is out of range (the mesh has 200 faces)"},
      {"b -1 0.2 0.2\nb 2 0.2 0.2\n", 1, "face id '-1' is not a non-negative integer"},
      {"b 1.5 0.2 0.2\nb 2 0.2 0.2\n", 1, "face id '1.5' is not a non-negative integer"},
      {"b 0 0.2 0.2\nb 2 0.7 0.5\n", 2, "lie outside face 2"},
      {"b 0 -0.001 0.2\nb 2 0.2 0.2\n", 1, "lie outside face 0"},
      {"p 0.1 0.2 0\np 0.3 0.4 0.5\n", 2, "from the surface, more than 2% of"},
      {"p 0.1 0.2 0\n\nstroke\np 0.3 0.4 0\n", 1, "stroke has 1 point; a stroke needs at least 2"},
      {"p 0.1 0.2 0\np 0.2 0.2 0\n\nstroke\np 0.3 0.4 0\n", 4, "stroke has 1 point"},
      {"p 0.1 0.2 0\np 0.3 0.4 0\nstroke\n# end\n", 3, "stroke has 0 points"},
      {"stroke\nstroke\np 0.3 0.4 0\np 0.5 0.4 0\n", 1, "stroke has 0 points"},
      {"# only\n# comments\n", 2, "no strokes in the file"},
      {"", 1, "no strokes in the file"},
      {"p 0.1 0.2 0\nstroke 2\n", 2, "expected 'stroke' alone"},
      {"p 0.1 0.2 0\nq 0.1 0.2 0\n", 2, "unknown line 'q'"},
      {"P 0.1 0.2 0\n", 1, "unknown line 'P'"},
      {"p 0.1 0.2 0\np 0.1 0.2 0.001\n", 1, "stroke has zero length"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const std::string path = Write("bad" + std::to_string(i) + ".strokes", c.content);
    std::vector<Stroke> strokes;
    std::string error;
    EXPECT_FALSE(ReadStrokes(path, plane_, &strokes, &error)) << c.content;
    const std::string where = path + ":" + std::to_string(c.line) + ": ";
    EXPECT_EQ(error.rfind(where, 0), 0u) << "case " << i << ": " << error;
    EXPECT_NE(error.find(c.problem), std::string::npos) << "case " << i << ": " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  std::vector<Stroke> strokes;
  std::string error;
  const std::string missing = testing::TempDir() + "/no_such.strokes";
  EXPECT_FALSE(ReadStrokes(missing, plane_, &strokes, &error));
  EXPECT_EQ(error, missing + ": cannot open file");
}

TEST_F(StrokesTest, StrokeConstraintsRejectsPointsOffTheMesh) {
  MeshGeometry geometry;
  std::string error;
  ASSERT_TRUE(ComputeMeshGeometry(plane_, &geometry, &error));
  Stroke stroke;
  stroke.source = "made.strokes";
  stroke.line = 4;
  stroke.points.resize(2);
  stroke.points[0].face = 0;
  stroke.points[0].line = 4;
  stroke.points[1].face = 200;
  stroke.points[1].line = 5;
  std::vector<RawConstraint> raw;
  EXPECT_FALSE(StrokeConstraints(plane_, geometry, {stroke}, &raw, &error));
  EXPECT_EQ(error.rfind("made.strokes:5: point (face 200", 0), 0u) << error;
  stroke.points[1].face = 1;
  stroke.points[1].bary = Vec3(0.5, std::nan(""), 0.5);
  EXPECT_FALSE(StrokeConstraints(plane_, geometry, {stroke}, &raw, &error));
  EXPECT_EQ(error.rfind("made.strokes:5: ", 0), 0u) << error;
}

}  // namespace
}  // namespace ipvf
