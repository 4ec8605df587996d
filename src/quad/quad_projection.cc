#include "quad/quad_projection.h"

#include <glog/logging.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

#include "mesh/closest_point.h"
#include "mesh/triangle_grid.h"
#include "quad/quad_defects.h"

namespace ipvf {
namespace {

Eigen::Vector3d Point(const TriMesh& mesh, OpenMesh::SmartVertexHandle vh) {
  const auto& p = mesh.point(vh);
  return {p[0], p[1], p[2]};
}

// Edges of a mesh as segments, each with its end vertices and a face next to it: the boundary
// edges (from their boundary halfedge), or the feature edges (from a halfedge with a face).
struct Segment {
  Eigen::Vector3d a, b;
  int va, vb, face;
};
std::vector<Segment> Segments(const TriMesh& mesh,
                              const std::function<bool(OpenMesh::SmartEdgeHandle)>& keep) {
  std::vector<Segment> segments;
  for (const auto& eh : mesh.edges()) {
    if (!keep(eh)) continue;
    const auto heh = eh.h0().is_boundary()       ? eh.h0()
                     : eh.h1().is_boundary()     ? eh.h1()
                     : eh.h0().face().is_valid() ? eh.h0()
                                                 : eh.h1();
    const int face = heh.face().is_valid() ? heh.face().idx() : heh.opp().face().idx();
    segments.push_back(
        {Point(mesh, heh.from()), Point(mesh, heh.to()), heh.from().idx(), heh.to().idx(), face});
  }
  return segments;
}

// Where p lands: the closest point of `design`'s boundary or feature segments (the segment and
// the parameter along it) or of its faces (the face and barycentric coordinates), carried to the
// same place on `surface`.
struct Landing {
  int face = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

Landing OnSegments(const std::vector<Segment>& segments, const TriMesh& surface,
                   const Eigen::Vector3d& p) {
  Landing best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments) {
    const Eigen::Vector3d ab = s.b - s.a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - s.a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    const double d = (s.a + t * ab - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best.face = s.face;
      const Eigen::Vector3d a =
          Point(surface, OpenMesh::make_smart(surface.vertex_handle(s.va), surface));
      const Eigen::Vector3d b =
          Point(surface, OpenMesh::make_smart(surface.vertex_handle(s.vb), surface));
      best.point = a + t * (b - a);
    }
  }
  return best;
}

Landing OnFaces(const TriangleGrid& grid, const TriMesh& design, const TriMesh& surface,
                const Eigen::Vector3d& p) {
  Landing landing;
  const TriangleGrid::Hit hit = grid.Closest(p);
  if (hit.face < 0) return landing;
  landing.face = hit.face;
  // Barycentric coordinates of the hit in the design face, then the same in the surface face.
  std::array<Eigen::Vector3d, 3> d, s;
  int k = 0;
  for (const auto& vh : OpenMesh::make_smart(design.face_handle(hit.face), design).vertices()) {
    d[k] = Point(design, vh);
    s[k] = Point(surface, OpenMesh::make_smart(surface.vertex_handle(vh.idx()), surface));
    ++k;
  }
  const Eigen::Vector3d e1 = d[1] - d[0], e2 = d[2] - d[0], q = hit.point - d[0];
  const double a11 = e1.dot(e1), a12 = e1.dot(e2), a22 = e2.dot(e2);
  const double det = a11 * a22 - a12 * a12;
  double b1 = 0.0, b2 = 0.0;
  if (det > 0.0) {
    b1 = (a22 * q.dot(e1) - a12 * q.dot(e2)) / det;
    b2 = (a11 * q.dot(e2) - a12 * q.dot(e1)) / det;
  }
  landing.point = s[0] + b1 * (s[1] - s[0]) + b2 * (s[2] - s[0]);
  return landing;
}

std::vector<bool> Inverted(const QuadMesh& quads) {
  std::vector<bool> inverted(quads.faces.size(), false);
  for (size_t f = 0; f < quads.faces.size(); ++f) {
    if (quads.faces[f].size() != 4) continue;
    std::vector<Eigen::Vector3d> corners;
    for (int v : quads.faces[f]) corners.push_back(quads.vertices[v]);
    inverted[f] = MinScaledJacobian(corners) <= 0.0;
  }
  return inverted;
}

}  // namespace

QuadProjectionReport ProjectQuadsOnto(const TriMesh& design, const TriMesh& surface,
                                      QuadMesh* quads, const std::vector<bool>& on_feature,
                                      const std::vector<bool>& feature_edge) {
  const auto start = std::chrono::steady_clock::now();
  CHECK_EQ(design.n_faces(), surface.n_faces());
  CHECK_EQ(design.n_vertices(), surface.n_vertices());
  QuadProjectionReport report;
  const std::vector<bool> inverted_before = Inverted(*quads);
  const TriangleGrid grid(design);
  const std::vector<Segment> boundary_segments =
      Segments(design, [](OpenMesh::SmartEdgeHandle eh) { return eh.is_boundary(); });
  const std::vector<Segment> feature_segments = Segments(design, [&](OpenMesh::SmartEdgeHandle eh) {
    return !feature_edge.empty() && feature_edge[eh.idx()];
  });
  const size_t n = quads->vertices.size();
  quads->mesh_face.resize(n, -1);
  quads->mesh_vertex.assign(n, -1);
  double sum = 0.0;
  for (size_t v = 0; v < n; ++v) {
    const Eigen::Vector3d& p = quads->vertices[v];
    const bool boundary = v < quads->on_boundary.size() && quads->on_boundary[v];
    const bool feature = !boundary && v < on_feature.size() && on_feature[v];
    Landing landing = boundary  ? OnSegments(boundary_segments, surface, p)
                      : feature ? OnSegments(feature_segments, surface, p)
                                : Landing();
    const bool on_segment = landing.face >= 0;
    if (!on_segment) landing = OnFaces(grid, design, surface, p);
    if (landing.face < 0) continue;
    const double distance = (landing.point - p).norm();
    report.max_distance = std::max(report.max_distance, distance);
    sum += distance;
    quads->vertices[v] = landing.point;
    quads->mesh_face[v] = landing.face;
    ++report.vertices;
    report.boundary_vertices += boundary;
    report.feature_vertices += feature && on_segment;
  }
  report.mean_distance = report.vertices > 0 ? sum / report.vertices : 0.0;
  const std::vector<bool> inverted_after = Inverted(*quads);
  for (size_t f = 0; f < inverted_after.size(); ++f)
    report.inverted_by_projection += inverted_after[f] && !inverted_before[f];
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace ipvf
