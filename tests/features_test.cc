#include "mesh/features.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "test_meshes.h"

namespace ipvf {
namespace {

using Vec3 = Eigen::Vector3d;

Vec3 P(const TriMesh& mesh, int v) {
  const auto& p = mesh.point(mesh.vertex_handle(v));
  return {p[0], p[1], p[2]};
}

int From(const TriMesh& mesh, int e) {
  return mesh.from_vertex_handle(mesh.halfedge_handle(mesh.edge_handle(e), 0)).idx();
}
int To(const TriMesh& mesh, int e) {
  return mesh.to_vertex_handle(mesh.halfedge_handle(mesh.edge_handle(e), 0)).idx();
}

MeshGeometry Geometry(const TriMesh& mesh) {
  MeshGeometry geometry;
  std::string error;
  EXPECT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error)) << error;
  return geometry;
}

Features Detect(const TriMesh& mesh, const FeatureOptions& options) {
  return DetectFeatures(mesh, Geometry(mesh), options);
}

FeatureOptions Sharp(double deg) {
  FeatureOptions options;
  options.sharp_angle_deg = deg;
  return options;
}

FeatureOptions Boundary() {
  FeatureOptions options;
  options.boundary = true;
  return options;
}

// Structural invariants of every chain: edges.size() + 1 vertices, edge i joins vertices i and
// i + 1, every chain edge is marked in feature_edge, no edge in two chains, the marked edges are
// exactly the chains' edges, closed chains repeat their first vertex, and length is the sum of
// the chain edges' lengths.
void ExpectConsistent(const TriMesh& mesh, const Features& features) {
  ASSERT_EQ(features.feature_edge.size(), mesh.n_edges());
  std::set<int> in_chains;
  double length = 0.0;
  for (size_t c = 0; c < features.chains.size(); ++c) {
    SCOPED_TRACE("chain " + std::to_string(c));
    const FeatureChain& chain = features.chains[c];
    ASSERT_FALSE(chain.edges.empty());
    ASSERT_EQ(chain.vertices.size(), chain.edges.size() + 1);
    for (size_t i = 0; i < chain.edges.size(); ++i) {
      const int e = chain.edges[i];
      const int a = From(mesh, e), b = To(mesh, e);
      const int u = chain.vertices[i], w = chain.vertices[i + 1];
      EXPECT_TRUE((a == u && b == w) || (a == w && b == u)) << "edge " << i;
      EXPECT_TRUE(features.feature_edge[e]);
      EXPECT_TRUE(in_chains.insert(e).second) << "edge " << e << " in two chains";
      EXPECT_EQ(mesh.is_boundary(mesh.edge_handle(e)), chain.boundary);
      length += (P(mesh, a) - P(mesh, b)).norm();
    }
    if (chain.closed) {
      EXPECT_EQ(chain.vertices.front(), chain.vertices.back());
    }
  }
  int marked = 0;
  for (bool f : features.feature_edge) marked += f;
  EXPECT_EQ(marked, static_cast<int>(in_chains.size()));
  EXPECT_NEAR(features.length, length, 1e-9);
}

bool IsCubeCorner(const Vec3& p) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(p[k]) > 1e-12 && std::abs(p[k] - 1) > 1e-12) return false;
  return true;
}

// The axis of the cube edge that the mesh edge lies on (two coordinates of both endpoints in
// {0, 1} and equal), or -1.
int CubeEdgeAxis(const TriMesh& mesh, int e) {
  const Vec3 a = P(mesh, From(mesh, e)), b = P(mesh, To(mesh, e));
  auto on01 = [](double x) { return std::abs(x) < 1e-12 || std::abs(x - 1) < 1e-12; };
  for (int axis = 0; axis < 3; ++axis) {
    bool on = true;
    for (int k = 0; k < 3; ++k)
      if (k != axis) on &= on01(a[k]) && on01(b[k]) && std::abs(a[k] - b[k]) < 1e-12;
    if (on && std::abs(a[axis] - b[axis]) > 1e-12) return axis;
  }
  return -1;
}

// A cube at 30 degrees: the mesh edges on the 12 cube edges are sharp (12 n of them) and no
// other; 12 open chains of n edges from one cube corner to another along one axis; 8 corners;
// total length 12.
TEST(FeaturesTest, CubeHasTwelveSharpChainsAndEightCorners) {
  for (int n : {3, 4, 7}) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const TriMesh mesh = test::MakeCubeMesh(n);
    const Features features = Detect(mesh, Sharp(30.0));
    ExpectConsistent(mesh, features);
    EXPECT_EQ(features.sharp_edges, 12 * n);
    EXPECT_EQ(features.boundary_edges, 0);
    EXPECT_EQ(features.ignored_chains, 0);
    EXPECT_EQ(features.ignored_edges, 0);
    EXPECT_EQ(features.corners, 8);
    EXPECT_NEAR(features.length, 12.0, 1e-9);
    for (const auto& eh : mesh.edges())
      EXPECT_EQ(features.feature_edge[eh.idx()], CubeEdgeAxis(mesh, eh.idx()) >= 0)
          << "edge " << eh.idx();
    ASSERT_EQ(features.chains.size(), 12u);
    std::set<std::pair<int, int>> ends;
    for (const FeatureChain& chain : features.chains) {
      EXPECT_FALSE(chain.boundary);
      EXPECT_FALSE(chain.closed);
      ASSERT_EQ(static_cast<int>(chain.edges.size()), n);
      const Vec3 first = P(mesh, chain.vertices.front()), last = P(mesh, chain.vertices.back());
      EXPECT_TRUE(IsCubeCorner(first));
      EXPECT_TRUE(IsCubeCorner(last));
      EXPECT_NEAR((last - first).norm(), 1.0, 1e-12);  // one cube edge, not two
      for (size_t i = 1; i + 1 < chain.vertices.size(); ++i)
        EXPECT_FALSE(IsCubeCorner(P(mesh, chain.vertices[i])));
      const int axis = CubeEdgeAxis(mesh, chain.edges[0]);
      for (int e : chain.edges) EXPECT_EQ(CubeEdgeAxis(mesh, e), axis);
      ends.insert(std::minmax(chain.vertices.front(), chain.vertices.back()));
    }
    EXPECT_EQ(ends.size(), 12u);  // the 12 distinct cube edges
  }
}

// The cube's dihedral angles are 90 degrees: thresholds above 90 (and 0, which is off) find
// nothing; just below 90 finds all 12 n.
TEST(FeaturesTest, CubeThresholdAboveNinetyFindsNothing) {
  const TriMesh mesh = test::MakeCubeMesh(4);
  for (double deg : {0.0, 91.0, 120.0, 179.0}) {
    SCOPED_TRACE("deg = " + std::to_string(deg));
    const Features features = Detect(mesh, Sharp(deg));
    EXPECT_EQ(features.sharp_edges, 0);
    EXPECT_TRUE(features.chains.empty());
    EXPECT_EQ(features.corners, 0);
    EXPECT_EQ(features.length, 0.0);
    EXPECT_EQ(std::count(features.feature_edge.begin(), features.feature_edge.end(), true), 0);
  }
  EXPECT_EQ(Detect(mesh, Sharp(89.0)).sharp_edges, 48);
  // A closed mesh has no boundary, asked for or not.
  FeatureOptions both = Sharp(30.0);
  both.boundary = true;
  const Features features = Detect(mesh, both);
  EXPECT_EQ(features.boundary_edges, 0);
  EXPECT_EQ(features.chains.size(), 12u);
}

// A V fold z = tan(20 deg) |x - 1/2| of an 8 x 6 grid: 40 degrees between the halves' normals
// at the crease x = 1/2 and 0 elsewhere. 30 degrees: the crease's 6 edges are sharp, one open
// chain from y = 0 to y = 1; 50 degrees: none.
TEST(FeaturesTest, ThresholdComparesTheDihedralAngleInDegrees) {
  const double s = std::tan(20.0 * M_PI / 180.0);
  const TriMesh mesh =
      test::MakeGridMesh(8, 6, [s](double x, double) { return s * std::abs(x - 0.5); });
  const Features sharp = Detect(mesh, Sharp(30.0));
  ExpectConsistent(mesh, sharp);
  EXPECT_EQ(sharp.sharp_edges, 6);
  EXPECT_EQ(sharp.boundary_edges, 0);
  ASSERT_EQ(sharp.chains.size(), 1u);
  const FeatureChain& chain = sharp.chains[0];
  EXPECT_FALSE(chain.closed);
  EXPECT_FALSE(chain.boundary);
  ASSERT_EQ(chain.edges.size(), 6u);
  for (int v : chain.vertices) EXPECT_NEAR(P(mesh, v).x(), 0.5, 1e-12);
  const double y0 = P(mesh, chain.vertices.front()).y(), y1 = P(mesh, chain.vertices.back()).y();
  EXPECT_NEAR(std::min(y0, y1), 0.0, 1e-12);
  EXPECT_NEAR(std::max(y0, y1), 1.0, 1e-12);
  EXPECT_NEAR(sharp.length, 1.0, 1e-12);

  EXPECT_EQ(Detect(mesh, Sharp(39.0)).sharp_edges, 6);
  const Features none = Detect(mesh, Sharp(41.0));
  EXPECT_EQ(none.sharp_edges, 0);
  EXPECT_TRUE(none.chains.empty());
}

// The V fold (8 x 6) with boundary = true as well: the crease's ends have 2 boundary edges and 1
// sharp one, corners, which split the bottom and top sides: 7 chains (the crease, 6 edges; the
// bottom and top halves, 4 edges each; the left and right sides, 6 each), 6 corners.
TEST(FeaturesTest, SharpChainEndingOnTheBoundarySplitsIt) {
  const double s = std::tan(20.0 * M_PI / 180.0);
  const TriMesh mesh =
      test::MakeGridMesh(8, 6, [s](double x, double) { return s * std::abs(x - 0.5); });
  FeatureOptions options = Sharp(30.0);
  options.boundary = true;
  const Features features = Detect(mesh, options);
  ExpectConsistent(mesh, features);
  EXPECT_EQ(features.sharp_edges, 6);
  EXPECT_EQ(features.boundary_edges, 28);
  EXPECT_EQ(features.corners, 6);
  std::multiset<int> boundary_lengths;
  int sharp_chains = 0;
  for (const FeatureChain& chain : features.chains) {
    EXPECT_FALSE(chain.closed);
    if (chain.boundary) {
      boundary_lengths.insert(static_cast<int>(chain.edges.size()));
    } else {
      ++sharp_chains;
      EXPECT_EQ(chain.edges.size(), 6u);
    }
  }
  EXPECT_EQ(sharp_chains, 1);
  EXPECT_EQ(boundary_lengths, (std::multiset<int>{4, 4, 4, 4, 6, 6}));
  // The fold's length across: 2 halves of width 1/2 at slope tan(20 deg).
  const double across = 1.0 / std::cos(20.0 * M_PI / 180.0);
  EXPECT_NEAR(features.length, 1.0 + 2 * across + 2.0, 1e-9);
}

// An ignored sharp chain is "not a feature" (the header: a bevel or noise; feature_edge: in a
// kept chain), so it must not make corners of the kept chains: a fold of an 8 x 2 grid has a
// 2-edge crease, ignored at min_chain_edges = 3; the boundary must come out as without sharp
// edges: 4 sides (8, 2, 8, 2 edges), 4 corners.
// (A regression test: corners were once decided from all detected feature edges before short
// chains were dropped, so the ignored crease's ends split the bottom and top sides: 6 chains.)
TEST(FeaturesTest, IgnoredSharpChainDoesNotSplitTheBoundary) {
  const double s = std::tan(20.0 * M_PI / 180.0);
  const TriMesh mesh =
      test::MakeGridMesh(8, 2, [s](double x, double) { return s * std::abs(x - 0.5); });
  FeatureOptions options = Sharp(30.0);
  options.boundary = true;
  const Features features = Detect(mesh, options);
  ExpectConsistent(mesh, features);
  EXPECT_EQ(features.sharp_edges, 2);
  EXPECT_EQ(features.ignored_chains, 1);
  EXPECT_EQ(features.ignored_edges, 2);
  const Features boundary_only = Detect(mesh, Boundary());
  ASSERT_EQ(boundary_only.chains.size(), 4u);
  ASSERT_EQ(boundary_only.corners, 4);
  EXPECT_EQ(features.chains.size(), 4u);
  EXPECT_EQ(features.corners, 4);
  EXPECT_NEAR(features.length, boundary_only.length, 1e-12);
}

// An icosphere (3 subdivisions, neighbouring normals a few degrees apart) is smooth at 30.
TEST(FeaturesTest, SmoothSphereHasNoFeatures) {
  const TriMesh mesh = test::MakeIcosphereMesh(3);
  const MeshGeometry geometry = Geometry(mesh);
  double max_angle = 0.0;
  for (const auto& eh : mesh.edges()) {
    const int f = eh.h0().face().idx(), g = eh.h1().face().idx();
    max_angle = std::max(
        max_angle, std::acos(std::clamp(geometry.face_n[f].dot(geometry.face_n[g]), -1.0, 1.0)));
  }
  ASSERT_LT(max_angle * 180 / M_PI, 15.0);  // the premise
  FeatureOptions options = Sharp(30.0);
  options.boundary = true;
  const Features features = DetectFeatures(mesh, geometry, options);
  EXPECT_EQ(features.sharp_edges, 0);
  EXPECT_EQ(features.boundary_edges, 0);
  EXPECT_TRUE(features.chains.empty());
  EXPECT_EQ(features.ignored_chains, 0);
  EXPECT_EQ(features.corners, 0);
  EXPECT_EQ(features.length, 0.0);
}

// A threshold below every dihedral angle of the icosphere makes every edge sharp: every vertex
// has 5 or 6 sharp edges, so every vertex is a corner and every chain is one edge long, shorter
// than min_chain_edges = 3: all ignored and counted.
TEST(FeaturesTest, EverySharpEdgeBetweenCornersIsAnIgnoredChain) {
  const TriMesh mesh = test::MakeIcosphereMesh(1);
  const int ne = static_cast<int>(mesh.n_edges());
  const Features features = Detect(mesh, Sharp(1.0));
  ExpectConsistent(mesh, features);
  EXPECT_EQ(features.sharp_edges, ne);
  EXPECT_TRUE(features.chains.empty());
  EXPECT_EQ(features.ignored_chains, ne);
  EXPECT_EQ(features.ignored_edges, ne);
  EXPECT_EQ(features.corners, 0);  // no kept chain ends anywhere
  EXPECT_EQ(features.length, 0.0);
}

// Cube chains are n edges long: kept when n >= min_chain_edges, else all 12 ignored and counted
// (the edges are still detected as sharp).
TEST(FeaturesTest, ShortSharpChainsAreIgnoredAndCounted) {
  const TriMesh mesh = test::MakeCubeMesh(2);
  FeatureOptions options = Sharp(30.0);
  options.min_chain_edges = 3;
  const Features ignored = Detect(mesh, options);
  ExpectConsistent(mesh, ignored);
  EXPECT_EQ(ignored.sharp_edges, 24);
  EXPECT_TRUE(ignored.chains.empty());
  EXPECT_EQ(ignored.ignored_chains, 12);
  EXPECT_EQ(ignored.ignored_edges, 24);
  EXPECT_EQ(ignored.corners, 0);
  EXPECT_EQ(ignored.length, 0.0);

  options.min_chain_edges = 2;  // exactly the chain length: kept
  const Features kept = Detect(mesh, options);
  ExpectConsistent(mesh, kept);
  EXPECT_EQ(kept.chains.size(), 12u);
  EXPECT_EQ(kept.ignored_chains, 0);
  EXPECT_EQ(kept.ignored_edges, 0);
  EXPECT_EQ(kept.corners, 8);
  EXPECT_NEAR(kept.length, 12.0, 1e-9);
}

// The run's warnings about the sharp edges: none on a cube with its 12 chains kept; one when
// nothing is above the angle (a sphere), naming the flag; one when more than a quarter of the
// sharp edges are in ignored chains (every chain of the icosphere at 1 degree, the cube's 24
// edges with min_chain_edges = 3), with the counts and the share; none without the flag.
TEST(FeaturesTest, WarningsSayWhenThereIsNothingOrOnlyShortChainsToFollow) {
  const TriMesh cube = test::MakeCubeMesh(4);
  EXPECT_TRUE(FeatureWarnings(Detect(cube, Sharp(30.0)), Sharp(30.0)).empty());

  const TriMesh sphere = test::MakeIcosphereMesh(3);
  const std::vector<std::string> nothing =
      FeatureWarnings(Detect(sphere, Sharp(30.0)), Sharp(30.0));
  ASSERT_EQ(nothing.size(), 1u);
  EXPECT_NE(nothing[0].find("--align_sharp_edges=30: no edge"), std::string::npos) << nothing[0];
  EXPECT_TRUE(FeatureWarnings(Detect(sphere, Boundary()), Boundary()).empty());

  const TriMesh ico = test::MakeIcosphereMesh(1);
  const int ne = static_cast<int>(ico.n_edges());
  const std::vector<std::string> noise = FeatureWarnings(Detect(ico, Sharp(1.0)), Sharp(1.0));
  ASSERT_EQ(noise.size(), 1u);
  const std::string counts = std::to_string(ne) + " of the " + std::to_string(ne) +
                             " sharp edges (100%) are in chains shorter than 3 edges";
  EXPECT_NE(noise[0].find(counts), std::string::npos) << noise[0];

  const TriMesh small_cube = test::MakeCubeMesh(2);
  FeatureOptions options = Sharp(30.0);
  EXPECT_EQ(FeatureWarnings(Detect(small_cube, options), options).size(), 1u);
  options.min_chain_edges = 2;
  EXPECT_TRUE(FeatureWarnings(Detect(small_cube, options), options).empty());
}

// An open 5 x 3 grid with boundary = true: the boundary turns by 90 degrees at the 4 grid
// corners and 0 elsewhere. Corner angle 45 (default): 4 open chains, one per side (5, 3, 5, 3
// edges, each straight from corner to corner), 4 corners. Corner angle 100: one closed chain of
// all 16 boundary edges, no corner.
TEST(FeaturesTest, GridBoundarySplitsAtCornersByTurningAngle) {
  const TriMesh mesh = test::MakeGridMesh(5, 3, [](double, double) { return 0.0; });
  const Features sides = Detect(mesh, Boundary());
  ExpectConsistent(mesh, sides);
  EXPECT_EQ(sides.boundary_edges, 16);
  EXPECT_EQ(sides.sharp_edges, 0);
  EXPECT_EQ(sides.corners, 4);
  EXPECT_NEAR(sides.length, 4.0, 1e-12);
  ASSERT_EQ(sides.chains.size(), 4u);
  std::multiset<int> lengths;
  for (const FeatureChain& chain : sides.chains) {
    EXPECT_TRUE(chain.boundary);
    EXPECT_FALSE(chain.closed);
    lengths.insert(static_cast<int>(chain.edges.size()));
    const Vec3 first = P(mesh, chain.vertices.front()), last = P(mesh, chain.vertices.back());
    const Vec3 d = (last - first).normalized();
    // A side: from one grid corner to another, every vertex on the segment between them.
    for (const Vec3& end : {first, last})
      EXPECT_TRUE((std::abs(end.x()) < 1e-12 || std::abs(end.x() - 1) < 1e-12) &&
                  (std::abs(end.y()) < 1e-12 || std::abs(end.y() - 1) < 1e-12));
    for (int v : chain.vertices) EXPECT_LT((P(mesh, v) - first).cross(d).norm(), 1e-12);
  }
  EXPECT_EQ(lengths, (std::multiset<int>{3, 3, 5, 5}));

  FeatureOptions loose = Boundary();
  loose.corner_angle_deg = 100.0;
  const Features loop = Detect(mesh, loose);
  ExpectConsistent(mesh, loop);
  EXPECT_EQ(loop.corners, 0);
  ASSERT_EQ(loop.chains.size(), 1u);
  EXPECT_TRUE(loop.chains[0].closed);
  EXPECT_TRUE(loop.chains[0].boundary);
  EXPECT_EQ(loop.chains[0].edges.size(), 16u);
  EXPECT_NEAR(loop.length, 4.0, 1e-12);
}

// Boundary chains are kept whatever their length: a 16-sector disk's boundary turns by 22.5
// degrees at every vertex. Corner angle 45: one closed chain of 16 edges. Corner angle 20: every
// boundary vertex a corner, 16 one-edge chains, all kept although min_chain_edges = 3.
TEST(FeaturesTest, BoundaryChainsAreKeptWhateverTheirLength) {
  const TriMesh mesh = test::MakeDiskMesh(3, 16);
  const Features loop = Detect(mesh, Boundary());
  ExpectConsistent(mesh, loop);
  EXPECT_EQ(loop.boundary_edges, 16);
  ASSERT_EQ(loop.chains.size(), 1u);
  EXPECT_TRUE(loop.chains[0].closed);
  EXPECT_EQ(loop.chains[0].edges.size(), 16u);
  EXPECT_EQ(loop.corners, 0);
  EXPECT_NEAR(loop.length, 16 * 2 * std::sin(M_PI / 16), 1e-12);
  for (int v : loop.chains[0].vertices) EXPECT_NEAR(P(mesh, v).norm(), 1.0, 1e-12);

  FeatureOptions tight = Boundary();
  tight.corner_angle_deg = 20.0;
  const Features pieces = Detect(mesh, tight);
  ExpectConsistent(mesh, pieces);
  EXPECT_EQ(pieces.chains.size(), 16u);
  for (const FeatureChain& chain : pieces.chains) {
    EXPECT_EQ(chain.edges.size(), 1u);
    EXPECT_FALSE(chain.closed);
  }
  EXPECT_EQ(pieces.corners, 16);
  EXPECT_EQ(pieces.ignored_chains, 0);
  EXPECT_NEAR(pieces.length, loop.length, 1e-12);

  // Boundary off: nothing.
  const Features off = Detect(mesh, FeatureOptions());
  EXPECT_EQ(off.boundary_edges, 0);
  EXPECT_TRUE(off.chains.empty());
}

// An open cylinder (16 around, 5 along): two closed boundary circles. At 20 degrees the 16
// vertical lines (22.5 degrees between neighbouring columns) are sharp too and end at the
// circles, which they split (a vertex with 2 boundary edges and 1 sharp one is a corner): 16
// sharp chains of 5 edges and 2 x 16 boundary chains of 1 edge, 32 corners.
TEST(FeaturesTest, CylinderCirclesAreClosedChainsUntilSharpLinesSplitThem) {
  const TriMesh mesh = test::MakeCylinderMesh(1.0, 2.0, 16, 5);
  const Features circles = Detect(mesh, Boundary());
  ExpectConsistent(mesh, circles);
  ASSERT_EQ(circles.chains.size(), 2u);
  for (const FeatureChain& chain : circles.chains) {
    EXPECT_TRUE(chain.closed);
    EXPECT_EQ(chain.edges.size(), 16u);
    const double z = P(mesh, chain.vertices[0]).z();
    EXPECT_NEAR(std::abs(z), 1.0, 1e-12);
    for (int v : chain.vertices) EXPECT_NEAR(P(mesh, v).z(), z, 1e-12);
  }
  EXPECT_EQ(circles.corners, 0);

  FeatureOptions both = Boundary();
  both.sharp_angle_deg = 20.0;
  const Features split = Detect(mesh, both);
  ExpectConsistent(mesh, split);
  EXPECT_EQ(split.sharp_edges, 16 * 5);
  EXPECT_EQ(split.boundary_edges, 32);
  EXPECT_EQ(split.corners, 32);
  int sharp_chains = 0, boundary_chains = 0;
  for (const FeatureChain& chain : split.chains) {
    EXPECT_FALSE(chain.closed);
    if (chain.boundary) {
      ++boundary_chains;
      EXPECT_EQ(chain.edges.size(), 1u);
    } else {
      ++sharp_chains;
      EXPECT_EQ(chain.edges.size(), 5u);
      // Vertical: constant angle around the axis.
      const Vec3 p0 = P(mesh, chain.vertices[0]);
      for (int v : chain.vertices) EXPECT_LT((P(mesh, v) - p0).head<2>().norm(), 1e-12);
    }
  }
  EXPECT_EQ(sharp_chains, 16);
  EXPECT_EQ(boundary_chains, 32);
  EXPECT_EQ(Detect(mesh, Sharp(25.0)).sharp_edges, 0);
}

// Boundary loops: the unit square's one loop of length 4, an open cylinder's two, none on a
// torus; the small-hole warning when a loop is under 4 quad edges around, with the count and
// the shortest loop in quad edges.
TEST(FeaturesTest, BoundaryLoopsShorterThanAQuadAreSaid) {
  const TriMesh square = test::MakeGridMesh(5, 3, [](double, double) { return 0.0; });
  const std::vector<double> one = BoundaryLoopLengths(square);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0], 4.0, 1e-12);
  const TriMesh cylinder = test::MakeCylinderMesh(1.0, 2.0, 16, 4);
  const std::vector<double> two = BoundaryLoopLengths(cylinder);
  ASSERT_EQ(two.size(), 2u);
  for (double length : two) EXPECT_NEAR(length, 32.0 * std::sin(M_PI / 16.0), 1e-9);
  EXPECT_TRUE(BoundaryLoopLengths(test::MakeTorusMesh(2.0, 0.5, 12, 8)).empty());

  EXPECT_TRUE(SmallHoleWarning(square, 0.5).empty());  // 4 quad edges = 2 < 4
  const std::string small = SmallHoleWarning(square, 2.0);
  EXPECT_NE(small.find("1 of the 1 boundary loops"), std::string::npos) << small;
  EXPECT_NE(small.find("the shortest loop is 2.00 quad edges"), std::string::npos) << small;
  EXPECT_NE(SmallHoleWarning(cylinder, 2.0).find("2 of the 2"), std::string::npos);
  EXPECT_TRUE(SmallHoleWarning(square, 0.0).empty());
}

}  // namespace
}  // namespace ipvf
