#include "field/feature_constraints.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "test_meshes.h"

namespace ipvf {
namespace {

using Vec3 = Eigen::Vector3d;

Vec3 P(const TriMesh& mesh, TriMesh::VertexHandle vh) {
  const auto& p = mesh.point(vh);
  return {p[0], p[1], p[2]};
}

// The edge vector (halfedge 0's direction) of OpenMesh edge e.
Vec3 EdgeVector(const TriMesh& mesh, int e) {
  const auto h = mesh.halfedge_handle(mesh.edge_handle(e), 0);
  return P(mesh, mesh.to_vertex_handle(h)) - P(mesh, mesh.from_vertex_handle(h));
}

// |cos| of the angle between two directions (lines).
double AbsCos(const Vec3& a, const Vec3& b) { return std::abs(a.normalized().dot(b.normalized())); }

Features Detect(const TriMesh& mesh, const FeatureOptions& options) {
  MeshGeometry geometry;
  std::string error;
  EXPECT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error)) << error;
  return DetectFeatures(mesh, geometry, options);
}

// The constraint of each face (fails on a face constrained twice).
std::map<int, RawConstraint> ByFace(const std::vector<RawConstraint>& constraints) {
  std::map<int, RawConstraint> out;
  for (const RawConstraint& c : constraints)
    EXPECT_TRUE(out.emplace(c.face, c).second) << "face " << c.face << " constrained twice";
  return out;
}

// Per face, the edge vectors of its edges on a cube edge (both endpoints with the same two
// coordinates in {0, 1}): computed from the geometry alone, not from the features.
std::vector<std::vector<Vec3>> CubeEdgesOfFaces(const TriMesh& mesh) {
  auto on01 = [](double x) { return std::abs(x) < 1e-12 || std::abs(x - 1) < 1e-12; };
  std::vector<std::vector<Vec3>> out(mesh.n_faces());
  for (const auto& fh : mesh.faces())
    for (const auto& heh : fh.halfedges()) {
      const Vec3 a = P(mesh, heh.from()), b = P(mesh, heh.to());
      int fixed = 0;
      for (int k = 0; k < 3; ++k)
        fixed += on01(a[k]) && on01(b[k]) && std::abs(a[k] - b[k]) < 1e-12;
      if (fixed == 2) out[fh.idx()].push_back(b - a);
    }
  return out;
}

// A cube (n = 4) at 30 degrees: a face with one edge on a cube edge gets a partial constraint
// along it; a face with two (at 2 of each cube face's 4 corners: 12 faces) a full one whose two
// vectors are those two perpendicular cube edges; the others none. 24 (n - 1) partial.
TEST(FeatureConstraintsTest, CubeFacesNextToSharpEdgesFollowThem) {
  const int n = 4;
  const TriMesh mesh = test::MakeCubeMesh(n);
  FeatureOptions options;
  options.sharp_angle_deg = 30.0;
  const Features features = Detect(mesh, options);
  ASSERT_EQ(features.chains.size(), 12u);
  std::vector<RawConstraint> constraints;
  const FeatureConstraintCounts counts = AddFeatureConstraints(mesh, features, &constraints);
  EXPECT_EQ(counts.full, 12);
  EXPECT_EQ(counts.partial, 24 * (n - 1));
  EXPECT_EQ(counts.user_kept, 0);
  EXPECT_EQ(static_cast<int>(constraints.size()), counts.full + counts.partial);
  const auto by_face = ByFace(constraints);
  const auto cube_edges = CubeEdgesOfFaces(mesh);
  int full = 0, partial = 0;
  for (const auto& fh : mesh.faces()) {
    const int f = fh.idx();
    SCOPED_TRACE("face " + std::to_string(f));
    const auto& edges = cube_edges[f];
    const auto it = by_face.find(f);
    if (edges.empty()) {
      EXPECT_EQ(it, by_face.end()) << "a face away from the features is constrained";
      continue;
    }
    ASSERT_NE(it, by_face.end()) << "a face next to a sharp edge is unconstrained";
    const RawConstraint& c = it->second;
    ASSERT_LE(edges.size(), 2u);
    EXPECT_NEAR(c.a.norm(), 1.0, 1e-12);
    if (edges.size() == 1) {
      ++partial;
      EXPECT_FALSE(c.full);
      EXPECT_GT(AbsCos(c.a, edges[0]), 0.999);
    } else {
      ++full;
      ASSERT_TRUE(c.full);
      EXPECT_NEAR(c.b.norm(), 1.0, 1e-12);
      const bool ab = AbsCos(c.a, edges[0]) > 0.999 && AbsCos(c.b, edges[1]) > 0.999;
      const bool ba = AbsCos(c.a, edges[1]) > 0.999 && AbsCos(c.b, edges[0]) > 0.999;
      EXPECT_TRUE(ab || ba) << "a = " << c.a.transpose() << ", b = " << c.b.transpose();
    }
  }
  EXPECT_EQ(full, 12);
  EXPECT_EQ(partial, 24 * (n - 1));
}

// The constraints follow features.feature_edge, the kept chains: cube chains too short to keep
// give no constraints.
TEST(FeatureConstraintsTest, IgnoredChainsGiveNoConstraints) {
  const TriMesh mesh = test::MakeCubeMesh(2);
  FeatureOptions options;
  options.sharp_angle_deg = 30.0;
  options.min_chain_edges = 3;
  const Features features = Detect(mesh, options);
  ASSERT_EQ(features.sharp_edges, 24);
  ASSERT_EQ(features.ignored_chains, 12);
  std::vector<RawConstraint> constraints;
  const FeatureConstraintCounts counts = AddFeatureConstraints(mesh, features, &constraints);
  EXPECT_TRUE(constraints.empty());
  EXPECT_EQ(counts.partial + counts.full + counts.user_kept, 0);
}

// A disk (3 rings, 16 sectors) with boundary = true: exactly the 16 faces with a boundary edge
// are constrained, partially, along that edge (the chord: perpendicular to the radius through
// its midpoint, i.e. tangent to the circle there).
TEST(FeatureConstraintsTest, DiskBoundaryFacesFollowTheBoundary) {
  const TriMesh mesh = test::MakeDiskMesh(3, 16);
  FeatureOptions options;
  options.boundary = true;
  const Features features = Detect(mesh, options);
  std::vector<RawConstraint> constraints;
  const FeatureConstraintCounts counts = AddFeatureConstraints(mesh, features, &constraints);
  EXPECT_EQ(counts.partial, 16);
  EXPECT_EQ(counts.full, 0);
  EXPECT_EQ(counts.user_kept, 0);
  const auto by_face = ByFace(constraints);
  int boundary_faces = 0;
  for (const auto& fh : mesh.faces()) {
    SCOPED_TRACE("face " + std::to_string(fh.idx()));
    std::vector<int> boundary_edges;
    for (const auto& eh : fh.edges())
      if (eh.is_boundary()) boundary_edges.push_back(eh.idx());
    const auto it = by_face.find(fh.idx());
    if (boundary_edges.empty()) {
      EXPECT_EQ(it, by_face.end());
      continue;
    }
    ++boundary_faces;
    ASSERT_EQ(boundary_edges.size(), 1u);
    ASSERT_NE(it, by_face.end());
    const RawConstraint& c = it->second;
    EXPECT_FALSE(c.full);
    const Vec3 d = EdgeVector(mesh, boundary_edges[0]);
    EXPECT_GT(AbsCos(c.a, d), 0.999);
    EXPECT_NEAR(c.a.z(), 0.0, 1e-12);  // in the disk's plane
    const auto h = mesh.halfedge_handle(mesh.edge_handle(boundary_edges[0]), 0);
    const Vec3 mid =
        0.5 * (P(mesh, mesh.from_vertex_handle(h)) + P(mesh, mesh.to_vertex_handle(h)));
    EXPECT_LT(std::abs(c.a.normalized().dot(mid.normalized())), 1e-9);  // tangent, not radial
  }
  EXPECT_EQ(boundary_faces, 16);
}

// Earlier constraints win: a user constraint on a face next to a feature stays as it was, the
// face gets no second one and is counted in user_kept; a user constraint away from the features
// is not counted; one with an out-of-range face id is skipped.
TEST(FeatureConstraintsTest, EarlierConstraintsAreKeptAndCounted) {
  const TriMesh mesh = test::MakeCubeMesh(4);
  FeatureOptions options;
  options.sharp_angle_deg = 30.0;
  const Features features = Detect(mesh, options);
  std::vector<RawConstraint> reference;
  const FeatureConstraintCounts alone = AddFeatureConstraints(mesh, features, &reference);
  const auto reference_by_face = ByFace(reference);
  const auto cube_edges = CubeEdgesOfFaces(mesh);
  int near_partial = -1, near_full = -1, away = -1;
  for (int f = 0; f < static_cast<int>(mesh.n_faces()); ++f) {
    if (cube_edges[f].size() == 1 && near_partial < 0) near_partial = f;
    if (cube_edges[f].size() == 2 && near_full < 0) near_full = f;
    if (cube_edges[f].empty() && away < 0) away = f;
  }
  ASSERT_GE(near_partial, 0);
  ASSERT_GE(near_full, 0);
  ASSERT_GE(away, 0);

  std::vector<RawConstraint> constraints(4);
  constraints[0].face = near_partial;
  constraints[0].a = Vec3(0.3, 0.4, 0.5);  // not along the edge
  constraints[1].face = near_full;
  constraints[1].full = true;
  constraints[1].a = Vec3(1, 1, 0);
  constraints[1].b = Vec3(0, 1, 1);
  constraints[2].face = away;
  constraints[2].a = Vec3(0, 0, 1);
  constraints[3].face = static_cast<int>(mesh.n_faces()) + 5;  // out of range
  const std::vector<RawConstraint> user = constraints;

  const FeatureConstraintCounts counts = AddFeatureConstraints(mesh, features, &constraints);
  EXPECT_EQ(counts.user_kept, 2);
  EXPECT_EQ(counts.partial, alone.partial - 1);
  EXPECT_EQ(counts.full, alone.full - 1);
  ASSERT_EQ(constraints.size(), user.size() + counts.partial + counts.full);
  // The earlier ones first and unchanged.
  for (size_t i = 0; i < user.size(); ++i) {
    SCOPED_TRACE("user constraint " + std::to_string(i));
    EXPECT_EQ(constraints[i].face, user[i].face);
    EXPECT_EQ(constraints[i].full, user[i].full);
    EXPECT_EQ(constraints[i].a, user[i].a);
    EXPECT_EQ(constraints[i].b, user[i].b);
  }
  // The added ones: the reference's, without the two user faces.
  std::map<int, RawConstraint> added;
  for (size_t i = user.size(); i < constraints.size(); ++i) {
    EXPECT_NE(constraints[i].face, near_partial);
    EXPECT_NE(constraints[i].face, near_full);
    added.emplace(constraints[i].face, constraints[i]);
  }
  EXPECT_EQ(added.size(), reference_by_face.size() - 2);
  for (const auto& [f, c] : added) {
    const auto it = reference_by_face.find(f);
    ASSERT_NE(it, reference_by_face.end());
    EXPECT_EQ(c.full, it->second.full);
    EXPECT_EQ(c.a, it->second.a);
  }
}

TriMesh Triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  TriMesh mesh;
  mesh.add_face(mesh.add_vertex(TriMesh::Point(a.x(), a.y(), a.z())),
                mesh.add_vertex(TriMesh::Point(b.x(), b.y(), b.z())),
                mesh.add_vertex(TriMesh::Point(c.x(), c.y(), c.z())));
  return mesh;
}

// An isosceles triangle on the base (0, 0, 0) - (1, 0, 0) with base angles `deg`, vertices
// listed from `rotation` on (0, 1, 2: which vertex is the face's first).
TriMesh Isosceles(double deg, int rotation) {
  const Vec3 p[3] = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.5 * std::tan(deg * M_PI / 180), 0}};
  return Triangle(p[rotation % 3], p[(rotation + 1) % 3], p[(rotation + 2) % 3]);
}

FeatureConstraintCounts ConstrainBoundary(const TriMesh& mesh,
                                          std::vector<RawConstraint>* constraints) {
  FeatureOptions options;
  options.boundary = true;
  const Features features = Detect(mesh, options);
  EXPECT_EQ(features.boundary_edges, 3);
  return AddFeatureConstraints(mesh, features, constraints);
}

// One triangle with every edge a boundary feature: the equilateral one's edges are 60 degrees
// apart (as lines), a full constraint; a sliver with base angles 8 degrees has its three edges
// 8, 8 and 16 degrees apart as lines, all within 20: a partial one along one of its edges.
TEST(FeatureConstraintsTest, TwoDirectionsMustBeTwentyDegreesApartForAFullConstraint) {
  {
    const TriMesh mesh = Triangle({0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.0) / 2, 0});
    std::vector<RawConstraint> constraints;
    const FeatureConstraintCounts counts = ConstrainBoundary(mesh, &constraints);
    EXPECT_EQ(counts.full, 1);
    EXPECT_EQ(counts.partial, 0);
    ASSERT_EQ(constraints.size(), 1u);
    EXPECT_TRUE(constraints[0].full);
    EXPECT_NEAR(AbsCos(constraints[0].a, constraints[0].b), 0.5, 1e-12);
  }
  for (int rotation = 0; rotation < 3; ++rotation) {
    SCOPED_TRACE("rotation " + std::to_string(rotation));
    const TriMesh mesh = Isosceles(8.0, rotation);
    std::vector<RawConstraint> constraints;
    const FeatureConstraintCounts counts = ConstrainBoundary(mesh, &constraints);
    EXPECT_EQ(counts.full, 0);
    EXPECT_EQ(counts.partial, 1);
    ASSERT_EQ(constraints.size(), 1u);
    EXPECT_FALSE(constraints[0].full);
    double best = 0;
    for (const auto& eh : mesh.edges())
      best = std::max(best, AbsCos(constraints[0].a, EdgeVector(mesh, eh.idx())));
    EXPECT_GT(best, 1 - 1e-12);
  }
}

// The header: "a face next to two directions more than 20 degrees apart ... gets a full
// constraint". A triangle with base angles 11 degrees has its two short edges 22 degrees apart
// (as lines) and the base 11 degrees from each: full, whichever vertex the face lists first.
// (A regression test: only pairs with the face's first feature direction were once compared, so
// with the base first (rotation 0) the face got a partial constraint.)
TEST(FeatureConstraintsTest, FullConstraintDoesNotDependOnEdgeOrder) {
  for (int rotation = 0; rotation < 3; ++rotation) {
    SCOPED_TRACE("rotation " + std::to_string(rotation));
    const TriMesh mesh = Isosceles(11.0, rotation);
    std::vector<RawConstraint> constraints;
    const FeatureConstraintCounts counts = ConstrainBoundary(mesh, &constraints);
    EXPECT_EQ(counts.full, 1);
    EXPECT_EQ(counts.partial, 0);
    ASSERT_EQ(constraints.size(), 1u);
    EXPECT_TRUE(constraints[0].full);
    EXPECT_LT(AbsCos(constraints[0].a, constraints[0].b), std::cos(20.0 * M_PI / 180));
  }
}

// A sawtooth boundary (every other bottom vertex moved out by 0.6 cell: the boundary turns by
// about 62 degrees at each tooth) seen at the triangle scale and at the scale of 3 cells: with
// the window the bottom is one side, not 11 corners, and its faces follow the side's direction.
TEST(FeatureConstraintsTest, AWindowFollowsAZigzagBoundaryAtItsScale) {
  const int n = 12;
  const double h = 1.0 / n;
  TriMesh mesh = test::MakeGridMesh(n, 4, [](double, double) { return 0.0; });
  for (const auto& vh : mesh.vertices()) {
    auto p = mesh.point(vh);
    const int i = static_cast<int>(std::lround(p[0] / h));
    if (std::abs(p[1]) < 1e-12 && i % 2 == 1) p[1] = -0.6 * h;
    mesh.set_point(vh, p);
  }
  FeatureOptions options;
  options.boundary = true;
  const Features fine = Detect(mesh, options);
  options.window = 3.0 * h;
  const Features coarse = Detect(mesh, options);
  EXPECT_EQ(fine.corners, 4 + (n - 1));  // the grid's corners and every tooth
  EXPECT_EQ(coarse.corners, 4);
  EXPECT_EQ(coarse.chains.size(), 4u);
  std::vector<RawConstraint> fine_c, coarse_c;
  AddFeatureConstraints(mesh, fine, &fine_c);
  AddFeatureConstraints(mesh, coarse, &coarse_c);
  ASSERT_EQ(fine_c.size(), coarse_c.size());  // the same faces, other directions
  const Vec3 x(1.0, 0.0, 0.0);
  int bottom = 0;
  const auto fine_by_face = ByFace(fine_c);
  for (const auto& [face, c] : ByFace(coarse_c)) {
    const RawConstraint& f = fine_by_face.at(face);
    Vec3 centroid = Vec3::Zero();
    for (const auto& vh : mesh.fv_range(mesh.face_handle(face))) centroid += P(mesh, vh) / 3.0;
    if (centroid.y() > 0.125 || centroid.x() < 3.0 * h || centroid.x() > 1.0 - 3.0 * h)
      continue;  // the bottom row of cells (0.25 high), away from the grid's corners
    ++bottom;
    EXPECT_FALSE(c.full);
    EXPECT_GT(AbsCos(c.a, x), std::cos(12.0 * M_PI / 180.0)) << "face " << face;
    EXPECT_LT(AbsCos(f.a, x), std::cos(25.0 * M_PI / 180.0)) << "face " << face;  // each tooth's
  }
  EXPECT_GE(bottom, n - 6);
}

}  // namespace
}  // namespace ipvf
