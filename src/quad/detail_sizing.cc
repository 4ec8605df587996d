#include "quad/detail_sizing.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "mesh/triangle_grid.h"

namespace ipvf {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct DualGraph {
  std::vector<Eigen::Vector3d> centroid;
  std::vector<std::vector<std::pair<int, double>>> next;  // (face, centroid distance)
};

DualGraph BuildDualGraph(const TriMesh& mesh, const MeshGeometry& geometry) {
  DualGraph graph;
  const int n = geometry.num_faces();
  graph.centroid.assign(n, Eigen::Vector3d::Zero());
  for (const auto& fh : mesh.faces()) {
    for (const auto& vh : fh.vertices()) {
      const auto& p = mesh.point(vh);
      graph.centroid[fh.idx()] += Eigen::Vector3d(p[0], p[1], p[2]) / 3.0;
    }
  }
  graph.next.resize(n);
  for (const InteriorEdge& e : geometry.interior_edges) {
    const double d = (graph.centroid[e.f] - graph.centroid[e.g]).norm();
    graph.next[e.f].push_back({e.g, d});
    graph.next[e.g].push_back({e.f, d});
  }
  return graph;
}

// Per face: its normal averaged with its edge neighbours' (area-weighted), and the mean length
// of its edges.
void FaceNormalsAndEdges(const TriMesh& mesh, const MeshGeometry& geometry, const DualGraph& graph,
                         std::vector<Eigen::Vector3d>* normal, std::vector<double>* edge) {
  const int n = geometry.num_faces();
  normal->assign(n, Eigen::Vector3d::Zero());
  edge->assign(n, 0.0);
  for (int f = 0; f < n; ++f) {
    Eigen::Vector3d m = geometry.face_area[f] * geometry.face_n[f];
    for (const auto& [g, d] : graph.next[f]) m += geometry.face_area[g] * geometry.face_n[g];
    (*normal)[f] = m.norm() > 0.0 ? m.normalized() : geometry.face_n[f];
  }
  for (const auto& fh : mesh.faces()) {
    double sum = 0.0;
    for (const auto& heh : fh.halfedges()) sum += mesh.calc_edge_length(heh);
    (*edge)[fh.idx()] = sum / 3.0;
  }
}

// The faces within `radius` of `source` along the dual graph (Dijkstra), in the order they are
// settled; `dist` is all-infinite on entry and on return.
class Ball {
 public:
  explicit Ball(int n) : dist_(n, std::numeric_limits<double>::infinity()) {}

  template <typename Visit>
  void Run(const DualGraph& graph, int source, double radius, Visit visit) {
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    dist_[source] = 0.0;
    touched_.push_back(source);
    queue.push({0.0, source});
    while (!queue.empty()) {
      const auto [d, f] = queue.top();
      queue.pop();
      if (d > dist_[f]) continue;
      visit(f);
      for (const auto& [g, w] : graph.next[f]) {
        const double dg = d + w;
        if (dg > radius || dg >= dist_[g]) continue;
        if (std::isinf(dist_[g])) touched_.push_back(g);
        dist_[g] = dg;
        queue.push({dg, g});
      }
    }
    for (int f : touched_) dist_[f] = std::numeric_limits<double>::infinity();
    touched_.clear();
  }

 private:
  std::vector<double> dist_;
  std::vector<int> touched_;
};

}  // namespace

DetailSizing ComputeDetailSizing(const TriMesh& mesh, const MeshGeometry& geometry,
                                 double quad_edge, const std::vector<Eigen::Vector3d>& points,
                                 const DetailSizingOptions& options) {
  const int n = geometry.num_faces();
  DetailSizing sizing;
  sizing.factor.assign(n, 1.0);
  if (!(options.max_factor > 1.0) || !(quad_edge > 0.0) || n == 0) return sizing;
  const DualGraph graph = BuildDualGraph(mesh, geometry);
  std::vector<Eigen::Vector3d> normal;
  std::vector<double> edge;
  FaceNormalsAndEdges(mesh, geometry, graph, &normal, &edge);

  // Near the points: the faces within radius L of each point's closest face.
  Ball ball(n);
  std::vector<bool> near(n, false);
  if (!points.empty()) {
    const TriangleGrid grid(mesh);
    for (const Eigen::Vector3d& p : points) {
      const int face = grid.Closest(p).face;
      if (face >= 0)
        ball.Run(graph, face, options.radius * quad_edge, [&](int g) { near[g] = true; });
    }
  }
  // s0: the largest turn within one quad edge over the allowed one, at least min_factor near
  // the points, capped.
  const double max_turn = options.max_turn_deg * kPi / 180.0;
  std::vector<double> log_s(n, 0.0);
  for (int f = 0; f < n; ++f) {
    double turn = 0.0, edge_sum = 0.0;
    int count = 0;
    ball.Run(graph, f, quad_edge, [&](int g) {
      turn = std::max(turn, std::acos(std::clamp(normal[f].dot(normal[g]), -1.0, 1.0)));
      edge_sum += edge[g];
      ++count;
    });
    const double cap = std::min(options.max_factor, quad_edge * count / edge_sum);
    const double wanted =
        std::max(near[f] ? options.min_factor : 1.0, max_turn > 0.0 ? turn / max_turn : 1.0);
    const double s0 = std::clamp(wanted, 1.0, std::max(cap, 1.0));
    log_s[f] = std::log(s0);
  }

  // The spread: log s_f = max_g (log s0_g - d(f, g) / (spread L)), by a Dijkstra from every face
  // at once, largest value first (the result does not depend on the order of ties).
  const double rate = 1.0 / (options.spread * quad_edge);
  using Item = std::pair<double, int>;
  std::priority_queue<Item> queue;
  for (int f = 0; f < n; ++f)
    if (log_s[f] > 0.0) queue.push({log_s[f], f});
  while (!queue.empty()) {
    const auto [v, f] = queue.top();
    queue.pop();
    if (v < log_s[f]) continue;
    for (const auto& [g, w] : graph.next[f]) {
      const double vg = v - w * rate;
      if (vg <= log_s[g]) continue;
      log_s[g] = vg;
      queue.push({vg, g});
    }
  }
  for (int f = 0; f < n; ++f) {
    sizing.factor[f] = std::exp(log_s[f]);
    if (log_s[f] > 0.0) ++sizing.refined_faces;
    sizing.max_factor = std::max(sizing.max_factor, sizing.factor[f]);
  }
  return sizing;
}

FrameField ScaleField(const FrameField& field, const std::vector<double>& factor) {
  FrameField scaled = field;
  for (int f = 0; f < scaled.num_faces(); ++f)
    scaled.set(f, factor[f] * field.alpha(f), factor[f] * field.beta(f));
  return scaled;
}

}  // namespace ipvf
