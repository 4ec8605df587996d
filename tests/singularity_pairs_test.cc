#include "integrate/singularity_pairs.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <string>
#include <vector>

#include "integrate/matchings.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;

constexpr int kN = 30;  // grid squares per side on [0,1]^2
constexpr double kH = 1.0 / kN;

int GridVertex(int i, int j) { return j * (kN + 1) + i; }

// A flat 30 x 30 grid with a cross field (beta = i alpha, unit length) of angle
//   sum over k of s_k arg(c_f - p_k) / 4
// at each face centroid c_f: index s_k/4 at p_k. Each p_k sits a third of an edge from the grid
// vertex (i_k, 12), inside a face and away from its edges, so the singular vertices are those.
// They lie on the grid row 12, whose vertices have edge-path distance h per column between
// them. The interior vertices off that row are moved in the plane by up to h / 5, so that the
// faces' local frames (real axis along the first edge) differ by angles other than multiples of
// 45 degrees and the transport t_fg matters.
struct FieldSetup {
  FieldSetup(const std::vector<int>& columns, const std::vector<int>& indices)
      : mesh(test::MakeGridMesh(kN, kN, [](double, double) { return 0.0; })) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> jitter(-0.2 * kH, 0.2 * kH);
    for (const auto& vh : mesh.vertices()) {
      const Eigen::Vector3d p = Position(vh.idx());
      if (vh.is_boundary() || vh.idx() / (kN + 1) == 12) continue;
      mesh.set_point(vh, TriMesh::Point(p.x() + jitter(rng), p.y() + jitter(rng), 0.0));
    }
    std::string error;
    EXPECT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error)) << error;
    const Eigen::Vector3d offset(0.3 * kH, 0.1 * kH, 0.0);
    std::vector<Eigen::Vector3d> points;
    for (int i : columns) points.push_back(Position(GridVertex(i, 12)) + offset);
    field = FrameField(geometry.num_faces());
    for (const auto& fh : mesh.faces()) {
      const Eigen::Vector3d c = Centroid(fh.idx());
      double angle = 0.0;
      for (size_t k = 0; k < points.size(); ++k)
        angle += indices[k] * std::atan2(c.y() - points[k].y(), c.x() - points[k].x()) / 4.0;
      const Complex alpha =
          geometry.ToLocal(fh.idx(), Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0));
      field.set(fh.idx(), alpha, Complex(0, 1) * alpha);
    }
  }
  Eigen::Vector3d Position(int v) const {
    const auto& p = mesh.point(mesh.vertex_handle(v));
    return {p[0], p[1], p[2]};
  }
  Eigen::Vector3d Centroid(int f) const {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& vh : mesh.fv_range(mesh.face_handle(f))) c += Position(vh.idx()) / 3.0;
    return c;
  }
  Singularities Find(const FrameField& f) const {
    return ComputeSingularities(mesh, geometry, f, ComputeMatchings(mesh, geometry, f));
  }
  TriMesh mesh;
  MeshGeometry geometry;
  FrameField field;
};

// Index s1/4 at a = (8, 12) and s2/4 at b = (12, 12), 4 edges apart along the row: edge-path
// distance 4 h. Both have valence 8 (i + j even).
struct PairSetup : FieldSetup {
  PairSetup(int s1, int s2) : FieldSetup({8, 12}, {s1, s2}) {}
  const int a = GridVertex(8, 12), b = GridVertex(12, 12);
  const double separation = 4.0 * kH;
};

bool SameFrame(const FrameField& x, const FrameField& y, int f) {
  for (int k = 0; k < 4; ++k)
    if (x.face(f)[k] != y.face(f)[k]) return false;
  return true;
}

TEST(SingularityPairsTest, TheTestFieldHasAPlusAndAMinusQuarter) {
  const PairSetup s(1, -1);
  const Singularities found = s.Find(s.field);
  ASSERT_EQ(found.vertex.size(), 2u);
  EXPECT_EQ(found.vertex[0], s.a);
  EXPECT_EQ(found.index[0], 1);
  EXPECT_EQ(found.vertex[1], s.b);
  EXPECT_EQ(found.index[1], -1);
  EXPECT_EQ(found.inconsistent, 0);
}

// distance 0.2 > 4 h = 0.133: the pair is removed, and only faces of the region around it
// change. The region (singularity_pairs.cc) is the vertices with d(a, v) + d(v, b) <= d(a, b) +
// 2 max(distance, 2 mean edge); edge-path distances are at least Euclidean ones, so every face
// that changed must lie in the Euclidean ellipse |v - a| + |v - b| <= that bound.
TEST(SingularityPairsTest, CancelsAClosePlusMinusPairAndChangesOnlyFacesNearIt) {
  PairSetup s(1, -1);
  const FrameField before = s.field;
  const double distance = 0.2;
  const std::vector<bool> fixed(s.geometry.num_faces(), false);
  const PairCancellation r = CancelSingularityPairs(s.mesh, s.geometry, fixed, distance, &s.field);
  EXPECT_EQ(r.close_pairs, 1);
  EXPECT_EQ(r.cancelled, 1);
  EXPECT_EQ(r.singularities_before, 2);
  EXPECT_EQ(r.singularities_after, 0);
  const Singularities after = s.Find(s.field);
  EXPECT_TRUE(after.vertex.empty());
  EXPECT_EQ(after.inconsistent, 0);

  const double bound = s.separation + 2.0 * std::max(distance, 2.0 * s.geometry.mean_edge_length);
  int changed = 0, far = 0;
  double worst_shape = 0.0;
  for (const auto& fh : s.mesh.faces()) {
    const int f = fh.idx();
    double ellipse = 0.0;  // the largest |v - a| + |v - b| over the face's vertices
    for (const auto& vh : fh.vertices())
      ellipse = std::max(ellipse, (s.Position(vh.idx()) - s.Position(s.a)).norm() +
                                      (s.Position(vh.idx()) - s.Position(s.b)).norm());
    if (ellipse > bound + 1e-12) ++far;
    if (SameFrame(s.field, before, f)) continue;
    ++changed;
    EXPECT_LE(ellipse, bound + 1e-12) << "face " << f << " changed";
    // Each frame is turned as a whole: still a unit cross.
    worst_shape =
        std::max(worst_shape, std::abs(std::abs(s.field.alpha(f)) - 1.0) +
                                  std::abs(s.field.beta(f) - Complex(0, 1) * s.field.alpha(f)));
  }
  // Observed: 311 of the 1800 faces change, 1464 lie outside the bound, and the changed frames
  // are unit crosses to 3e-16.
  EXPECT_GT(changed, 0);
  EXPECT_GT(far, s.geometry.num_faces() / 4);  // the bound leaves many faces outside
  EXPECT_LT(worst_shape, 1e-12);
}

TEST(SingularityPairsTest, APairFartherThanTheDistanceIsKept) {
  PairSetup s(1, -1);
  const FrameField before = s.field;
  const std::vector<bool> fixed(s.geometry.num_faces(), false);
  const PairCancellation r = CancelSingularityPairs(s.mesh, s.geometry, fixed, 0.1, &s.field);
  EXPECT_EQ(r.close_pairs, 0);
  EXPECT_EQ(r.cancelled, 0);
  EXPECT_EQ(r.singularities_before, 2);
  EXPECT_EQ(r.singularities_after, 2);
  EXPECT_EQ(s.field.data(), before.data());
}

// Two +1/4: their indices do not cancel, whatever the distance.
TEST(SingularityPairsTest, ASameSignPairIsNeverCancelled) {
  PairSetup s(1, 1);
  const Singularities found = s.Find(s.field);
  ASSERT_EQ(found.vertex.size(), 2u);
  EXPECT_EQ(found.index[0], 1);
  EXPECT_EQ(found.index[1], 1);
  const FrameField before = s.field;
  const std::vector<bool> fixed(s.geometry.num_faces(), false);
  const PairCancellation r = CancelSingularityPairs(s.mesh, s.geometry, fixed, 0.5, &s.field);
  EXPECT_EQ(r.close_pairs, 0);
  EXPECT_EQ(r.cancelled, 0);
  EXPECT_EQ(r.singularities_after, 2);
  EXPECT_EQ(s.field.data(), before.data());
}

// Fixed faces (constraints) inside the region keep their frames; the pair is still removed.
TEST(SingularityPairsTest, FixedFacesKeepTheirFrames) {
  PairSetup s(1, -1);
  const FrameField before = s.field;
  // The faces of the squares [9, 11] x [14, 16]: two rows above the path, in the region.
  std::vector<bool> fixed(s.geometry.num_faces(), false);
  int num_fixed = 0;
  for (int f = 0; f < s.geometry.num_faces(); ++f) {
    const Eigen::Vector3d c = s.Centroid(f) / kH;
    if (c.x() > 9 && c.x() < 11 && c.y() > 14 && c.y() < 16) fixed[f] = true, ++num_fixed;
  }
  ASSERT_EQ(num_fixed, 8);
  const PairCancellation r = CancelSingularityPairs(s.mesh, s.geometry, fixed, 0.2, &s.field);
  EXPECT_EQ(r.close_pairs, 1);
  EXPECT_EQ(r.cancelled, 1);
  EXPECT_TRUE(s.Find(s.field).vertex.empty());
  int changed = 0;
  for (int f = 0; f < s.geometry.num_faces(); ++f) {
    EXPECT_TRUE(!fixed[f] || SameFrame(s.field, before, f)) << "fixed face " << f;
    changed += !SameFrame(s.field, before, f);
  }
  EXPECT_GT(changed, 0);
}

// Everything fixed: the pair is counted but cannot be removed, and the field stays as it was.
TEST(SingularityPairsTest, AllFacesFixedLeavesTheFieldAsItWas) {
  PairSetup s(1, -1);
  const FrameField before = s.field;
  const std::vector<bool> fixed(s.geometry.num_faces(), true);
  const PairCancellation r = CancelSingularityPairs(s.mesh, s.geometry, fixed, 0.2, &s.field);
  EXPECT_EQ(r.close_pairs, 1);
  EXPECT_EQ(r.cancelled, 0);
  EXPECT_EQ(r.singularities_after, 2);
  EXPECT_EQ(s.field.data(), before.data());
}

// Faces fixed on both sides of the path's middle edges: whatever the function does, fixed
// faces keep their frames, and it either removes the pair or leaves the field unchanged.
TEST(SingularityPairsTest, FixedFacesAcrossThePathAreKeptAndNothingHalfDone) {
  PairSetup s(1, -1);
  const FrameField before = s.field;
  std::vector<bool> fixed(s.geometry.num_faces(), false);
  for (int f = 0; f < s.geometry.num_faces(); ++f) {
    const Eigen::Vector3d c = s.Centroid(f) / kH;
    if (c.x() > 9 && c.x() < 11 && c.y() > 11 && c.y() < 13) fixed[f] = true;
  }
  const PairCancellation r = CancelSingularityPairs(s.mesh, s.geometry, fixed, 0.2, &s.field);
  EXPECT_EQ(r.close_pairs, 1);
  for (int f = 0; f < s.geometry.num_faces(); ++f)
    EXPECT_TRUE(!fixed[f] || SameFrame(s.field, before, f)) << "fixed face " << f;
  if (r.cancelled == 1) {
    EXPECT_TRUE(s.Find(s.field).vertex.empty());
  } else {
    EXPECT_EQ(r.cancelled, 0);
    EXPECT_EQ(s.field.data(), before.data());
    EXPECT_EQ(s.Find(s.field).vertex.size(), 2u);
  }
}

// Clusters: -1/4 at column 8, +2/4 at 10, -1/4 at 12 (2 h apart): no +1/4, so no pair, and the
// indices sum to 0. The cluster is removed, and only faces near the row between columns 8 and
// 12 change (within the region's margin, max(distance, 2 mean edge), of a path vertex, plus
// the members' one-rings: within margin + h of the segment).
TEST(SingularityPairsTest, AClusterSummingToZeroIsRemoved) {
  FieldSetup s({8, 10, 12}, {-1, 2, -1});
  const Singularities found = s.Find(s.field);
  ASSERT_EQ(found.vertex.size(), 3u);
  EXPECT_EQ(found.index_sum, 0);
  const FrameField before = s.field;
  const double distance = 0.2;
  const std::vector<bool> fixed(s.geometry.num_faces(), false);
  const PairCancellation pairs =
      CancelSingularityPairs(s.mesh, s.geometry, fixed, distance, &s.field);
  const ClusterCancellation r =
      CancelSingularityClusters(s.mesh, s.geometry, fixed, distance, &s.field);
  EXPECT_EQ(pairs.close_pairs, 0);
  EXPECT_EQ(r.close_clusters, 1);
  EXPECT_EQ(r.cancelled_clusters, 1);
  EXPECT_EQ(r.singularities_after, 0);
  const Singularities after = s.Find(s.field);
  EXPECT_TRUE(after.vertex.empty());
  EXPECT_EQ(after.inconsistent, 0);
  const double margin = std::max(distance, 2.0 * s.geometry.mean_edge_length);
  const Eigen::Vector3d p = s.Position(GridVertex(8, 12)), q = s.Position(GridVertex(12, 12));
  int changed = 0;
  for (int f = 0; f < s.geometry.num_faces(); ++f) {
    if (SameFrame(s.field, before, f)) continue;
    ++changed;
    double nearest = INFINITY;  // from the face's vertices to the segment p q
    for (const auto& vh : s.mesh.fv_range(s.mesh.face_handle(f))) {
      const Eigen::Vector3d x = s.Position(vh.idx());
      const double t = std::clamp((x - p).dot(q - p) / (q - p).squaredNorm(), 0.0, 1.0);
      nearest = std::min(nearest, (x - (p + t * (q - p))).norm());
    }
    EXPECT_LE(nearest, margin + kH) << "face " << f << " changed";
  }
  EXPECT_GT(changed, 0);
}

// +1/4 at 8, -1/4 at 10 and 12: the pair (8, 10) has the third one in its region, so the pair
// code leaves it; as a cluster (sum -1) the three become one -1/4, at the member nearest the
// others (column 10) or next to it.
TEST(SingularityPairsTest, AClusterSummingToMinusAQuarterLeavesOneMinusQuarter) {
  FieldSetup s({8, 10, 12}, {1, -1, -1});
  ASSERT_EQ(s.Find(s.field).vertex.size(), 3u);
  const std::vector<bool> fixed(s.geometry.num_faces(), false);
  const PairCancellation pairs = CancelSingularityPairs(s.mesh, s.geometry, fixed, 0.2, &s.field);
  const ClusterCancellation r = CancelSingularityClusters(s.mesh, s.geometry, fixed, 0.2, &s.field);
  EXPECT_EQ(pairs.close_pairs, 1);
  EXPECT_EQ(pairs.cancelled, 0);
  EXPECT_EQ(r.close_clusters, 1);
  EXPECT_EQ(r.cancelled_clusters, 1);
  const Singularities after = s.Find(s.field);
  ASSERT_EQ(after.vertex.size(), 1u);
  EXPECT_EQ(after.index[0], -1);
  EXPECT_LE((s.Position(after.vertex[0]) - s.Position(GridVertex(10, 12))).norm(), 1.5 * kH);
}

// Three -1/4 (sum -3): no field of that size removes their index; nothing changes.
TEST(SingularityPairsTest, ASameSignClusterIsNeverTouched) {
  FieldSetup s({8, 10, 12}, {-1, -1, -1});
  const FrameField before = s.field;
  const std::vector<bool> fixed(s.geometry.num_faces(), false);
  const PairCancellation pairs = CancelSingularityPairs(s.mesh, s.geometry, fixed, 0.2, &s.field);
  EXPECT_EQ(pairs.cancelled, 0);  // no +/- pair either
  const ClusterCancellation r = CancelSingularityClusters(s.mesh, s.geometry, fixed, 0.2, &s.field);
  EXPECT_EQ(r.close_clusters, 0);
  EXPECT_EQ(r.singularities_after, 3);
  EXPECT_EQ(s.field.data(), before.data());
}

// A far singularity next to a cluster's paths keeps its index: +1/4 at column 16 (4 h from the
// cluster's end, farther than the distance 0.1 = 3 h, but within the region's margin).
TEST(SingularityPairsTest, ASingularityNearAClusterKeepsItsIndex) {
  FieldSetup s({8, 10, 12, 16}, {-1, 2, -1, 1});
  ASSERT_EQ(s.Find(s.field).vertex.size(), 4u);
  const std::vector<bool> fixed(s.geometry.num_faces(), false);
  const PairCancellation pairs = CancelSingularityPairs(s.mesh, s.geometry, fixed, 0.1, &s.field);
  EXPECT_EQ(pairs.cancelled, 0);  // the +1/4 at 16 is farther than 0.1 from the -1/4 at 12
  const ClusterCancellation r = CancelSingularityClusters(s.mesh, s.geometry, fixed, 0.1, &s.field);
  EXPECT_EQ(r.close_clusters, 1);
  EXPECT_EQ(r.cancelled_clusters, 1);
  const Singularities after = s.Find(s.field);
  ASSERT_EQ(after.vertex.size(), 1u);
  EXPECT_EQ(after.vertex[0], GridVertex(16, 12));
  EXPECT_EQ(after.index[0], 1);
}

}  // namespace
}  // namespace ipvf
