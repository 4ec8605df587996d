#include "quad/iso_line_graph.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

namespace ipvf {
namespace {

using Complex = std::complex<double>;

// Tolerances (with kUvEps and kUvSnap, uv_charts.h). Sines and angles below kAngleZero are zero
// (directions are unit; the order of two crossings of one vertex, which the perturbation decides,
// is an angle too); sines below kParallel make a line parallel to an edge, and two unit directions
// closer than kParallel are one. A crossing more than kBehind behind the line's start is not
// on its way (kBehind > kUvEps: a crossing at the start, computed in another chart, may come out
// slightly negative). An edge parameter (0 to 1) within kAtEnd of 0 or 1 is that end.
constexpr double kAngleZero = 1e-12;
constexpr double kParallel = 1e-9;
constexpr double kBehind = 1e-7;
constexpr double kAtEnd = 1e-9;

double Cross(Complex a, Complex b) { return a.real() * b.imag() - a.imag() * b.real(); }
double Dot(Complex a, Complex b) { return a.real() * b.real() + a.imag() * b.imag(); }

// A vertex's identity, equal for the same point seen from every face that has it: its kind,
// then the mesh element, then the rounded position on it. An edge parameter is rounded at
// kEdgeKeyScale for an integer point (computed from either face's UV triangle, which agree to
// about kUvSnap) and at kCrossingKeyScale for a boundary crossing (one chart computes it, and two
// different lines may cross one boundary edge close together).
enum KeyKind : int {
  kKeyMeshVertex = 0,
  kKeyMeshEdge = 1,
  kKeyFaceInterior = 2,
  kKeyBoundaryCrossing = 3
};
using Key = std::tuple<int, long long, long long, long long>;
constexpr double kEdgeKeyScale = 1e6;
constexpr double kCrossingKeyScale = 1e9;

Ray MakeRay(int face, Complex start, Complex direction) {
  Ray ray;
  ray.face = face;
  ray.start = start;
  ray.direction = direction;
  return ray;
}

// Whether the line from q in direction d runs on a boundary edge of f, forwards (the
// interior on its left).
bool RunsAlongBoundary(const ChartFace& f, Complex q, Complex d) {
  for (int k = 0; k < 3; ++k) {
    if (f.neighbour[k] >= 0) continue;
    const Complex e = f.uv[(k + 1) % 3] - f.uv[k];
    const double len = std::abs(e);
    if (std::abs(Cross(e, q - f.uv[k])) / len <= kUvEps &&
        std::abs(Cross(e, d)) / len < kParallel && Dot(e, d) > 0.0)
      return true;
  }
  return false;
}

const Complex kDirections[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};

double AngleFrom(Complex from, Complex d) {
  double a = std::arg(d / from);
  if (a < -kAngleZero) a += 2.0 * M_PI;
  return std::max(a, 0.0);
}

// Directions of the half-open sector from e1 counter-clockwise to e2 (the perturbed direction,
// turned infinitesimally counter-clockwise, lies strictly inside), in angular order.
std::vector<Complex> SectorDirections(Complex e1, Complex e2, bool half_plane) {
  std::vector<Complex> out;
  for (const Complex& d : kDirections) {
    const double a = Cross(e1, d) / std::abs(e1);
    const bool after_e1 = a > kUvEps || (std::abs(a) <= kUvEps && Dot(e1, d) > 0.0);
    const bool before_e2 = half_plane || Cross(d, e2) / std::abs(e2) > kUvEps;
    if (after_e1 && before_e2) out.push_back(d);
  }
  std::sort(out.begin(), out.end(),
            [&](Complex a, Complex b) { return AngleFrom(e1, a) < AngleFrom(e1, b); });
  return out;
}

// The graph, one method per step; TraceIsoLineGraph runs them in order. Every step reads the
// members the earlier ones filled and adds its own.
class IsoLineTracer {
 public:
  IsoLineTracer(const TriMesh& mesh, const Parameterization& igm)
      : mesh_(mesh), nf_(static_cast<int>(mesh.n_faces())), faces_(BuildUvCharts(mesh, igm)) {}

  IsoLineGraph Run() {
    AddGridVertices();
    AddBoundaryCorners();
    AddRays();
    TraceRays();
    AddBoundaryCrossings();
    PairRays();
    CloseBoundaryLoops();
    return std::move(graph_);
  }

 private:
  void AddGridVertices();
  void AddBoundaryCorners();
  void AddRays();
  void TraceRays();
  void TraceRay(const GraphVertex& qv, Ray* ray);
  void AddBoundaryCrossings();
  void PairRays();
  void CloseBoundaryLoops();

  // The key of an integer point z of face fi at loc: equal for the same point seen from the
  // faces that share it (a mesh vertex, a place on a mesh edge, or a face's interior).
  Key KeyOf(int fi, Complex z, const Location& loc) const {
    const ChartFace& f = faces_[fi];
    if (loc.kind == PointKind::kCorner) return {kKeyMeshVertex, f.vertex[loc.local], 0, 0};
    if (loc.kind == PointKind::kEdge) {
      const int k = loc.local, a = f.vertex[k], b = f.vertex[(k + 1) % 3];
      const Complex pa = f.uv[k], pb = f.uv[(k + 1) % 3];
      const double lambda =
          a < b ? std::abs(z - pa) / std::abs(pb - pa) : std::abs(z - pb) / std::abs(pa - pb);
      return {kKeyMeshEdge, f.mesh_edge[k], std::llround(lambda * kEdgeKeyScale), 0};
    }
    return {kKeyFaceInterior, fi, std::llround(z.real()), std::llround(z.imag())};
  }
  // The 3-D point of UV point z of face fi (barycentric).
  Eigen::Vector3d Position(int fi, Complex z) const {
    const ChartFace& f = faces_[fi];
    const double area = Cross(f.uv[1] - f.uv[0], f.uv[2] - f.uv[0]);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const double w = Cross(f.uv[(k + 2) % 3] - f.uv[(k + 1) % 3], z - f.uv[(k + 1) % 3]) / area;
      const auto& x = mesh_.point(mesh_.vertex_handle(f.vertex[k]));
      p += w * Eigen::Vector3d(x[0], x[1], x[2]);
    }
    return p;
  }
  // The ray of vertex vi that starts in face fi with direction d, or kNoTwin.
  int FindRay(int vi, int fi, Complex d) const {
    const GraphVertex& qv = graph_.vertices[vi];
    for (size_t r = 0; r < qv.rays.size(); ++r)
      if (qv.rays[r].face == fi && std::abs(qv.rays[r].direction - d) < kParallel)
        return static_cast<int>(r);
    return kNoTwin;
  }

  const TriMesh& mesh_;
  const int nf_;
  const std::vector<ChartFace> faces_;
  IsoLineGraph graph_;
  std::map<Key, int> index_;
  int num_grid_vertices_ = 0;       // graph_.vertices[0, this) are integer points of the map
  std::vector<int> corner_vertex_;  // per mesh vertex: its sharp-corner vertex, or -1
};

// Quad vertices: the integer points of every closed UV triangle, one per place.
void IsoLineTracer::AddGridVertices() {
  for (int fi = 0; fi < nf_; ++fi) {
    const ChartFace& f = faces_[fi];
    double lo_u = f.uv[0].real(), hi_u = lo_u, lo_v = f.uv[0].imag(), hi_v = lo_v;
    for (const Complex& p : f.uv) {
      lo_u = std::min(lo_u, p.real()), hi_u = std::max(hi_u, p.real());
      lo_v = std::min(lo_v, p.imag()), hi_v = std::max(hi_v, p.imag());
    }
    if (!(Cross(f.uv[1] - f.uv[0], f.uv[2] - f.uv[0]) > 0.0)) continue;  // flipped: no points
    for (double u = std::ceil(lo_u - kUvEps); u <= hi_u + kUvEps; u += 1.0)
      for (double v = std::ceil(lo_v - kUvEps); v <= hi_v + kUvEps; v += 1.0) {
        const Complex z(u, v);
        const Location loc = LocateInChart(f, z);
        if (!loc.inside) continue;
        const auto [it, inserted] =
            index_.emplace(KeyOf(fi, z, loc), static_cast<int>(graph_.vertices.size()));
        if (!inserted) continue;
        GraphVertex qv;
        qv.face = fi;
        qv.point = z;
        qv.location = loc;
        qv.position = Position(fi, z);
        if (loc.kind == PointKind::kCorner) {
          qv.mesh_vertex = f.vertex[loc.local];
          if (mesh_.is_boundary(mesh_.vertex_handle(qv.mesh_vertex))) {
            qv.boundary = true;
            qv.boundary_from = qv.mesh_vertex;
          }
        } else if (loc.kind == PointKind::kEdge && f.neighbour[loc.local] < 0) {
          const int k = loc.local;
          qv.boundary = true;
          qv.boundary_from = f.vertex[k];
          qv.edge_param = std::abs(z - f.uv[k]) / std::abs(f.uv[(k + 1) % 3] - f.uv[k]);
        }
        graph_.vertices.push_back(qv);
      }
  }
  num_grid_vertices_ = static_cast<int>(graph_.vertices.size());
}

// Sharp boundary corners (interior angle below 135 degrees) are vertices too, with no iso-line
// of their own: the boundary of the quad mesh then keeps the corner instead of cutting it off.
void IsoLineTracer::AddBoundaryCorners() {
  corner_vertex_.assign(mesh_.n_vertices(), -1);
  for (const auto& vh : mesh_.vertices()) {
    if (!mesh_.is_boundary(vh)) continue;
    double angle = 0.0;
    int face = -1;
    for (const auto& h : mesh_.voh_range(vh)) {
      if (!h.face().is_valid()) continue;
      const auto& o = mesh_.point(vh);
      const auto a = mesh_.point(h.to()) - o, b = mesh_.point(h.next().to()) - o;
      angle += std::atan2(OpenMesh::cross(a, b).norm(), OpenMesh::dot(a, b));
      face = h.face().idx();
    }
    if (face < 0 || angle > 0.75 * M_PI) continue;
    const Key key{kKeyMeshVertex, vh.idx(), 0, 0};
    const auto it = index_.find(key);
    if (it != index_.end()) {
      corner_vertex_[vh.idx()] = it->second;
      continue;
    }
    const ChartFace& f = faces_[face];
    int j = 0;
    while (f.vertex[j] != vh.idx()) ++j;
    GraphVertex qv;
    qv.face = face;
    qv.point = f.uv[j];
    qv.location = {true, PointKind::kCorner, j};
    qv.position = Position(face, f.uv[j]);
    qv.mesh_vertex = vh.idx();
    qv.boundary = true;
    qv.boundary_from = vh.idx();
    corner_vertex_[vh.idx()] = static_cast<int>(graph_.vertices.size());
    index_.emplace(key, static_cast<int>(graph_.vertices.size()));
    graph_.vertices.push_back(qv);
  }
}

// The iso-lines leaving every integer point, counter-clockwise.
void IsoLineTracer::AddRays() {
  for (int vi = 0; vi < num_grid_vertices_; ++vi) {
    GraphVertex& qv = graph_.vertices[vi];
    const ChartFace& f = faces_[qv.face];
    if (qv.location.kind == PointKind::kInterior) {
      for (const Complex& d : kDirections) qv.rays.push_back(MakeRay(qv.face, qv.point, d));
    } else if (qv.location.kind == PointKind::kEdge) {
      const int k = qv.location.local;
      const Complex e = f.uv[(k + 1) % 3] - f.uv[k];
      for (const Complex& d : SectorDirections(e, -e, true))
        qv.rays.push_back(MakeRay(qv.face, qv.point, d));
      if (f.neighbour[k] >= 0) {
        const ChartFace& g = faces_[f.neighbour[k]];
        const int kk = f.neighbour_edge[k];
        const Complex eg = g.uv[(kk + 1) % 3] - g.uv[kk];
        const Complex z = f.to_neighbour[k].Apply(qv.point);
        for (const Complex& d : SectorDirections(eg, -eg, true))
          qv.rays.push_back(MakeRay(f.neighbour[k], z, d));
      }
    } else {
      const auto vh = mesh_.vertex_handle(qv.mesh_vertex);
      // At a boundary vertex, start after the outgoing boundary halfedge: the first face is
      // then the one whose edge leaves the vertex forwards along the boundary.
      auto first = mesh_.halfedge_handle(vh);
      for (const auto& out : mesh_.voh_range(vh))
        if (!out.face().is_valid()) first = out;
      auto h = OpenMesh::make_smart(first, &mesh_);
      do {
        if (h.face().is_valid()) {
          const int gi = h.face().idx();
          const ChartFace& g = faces_[gi];
          int j = 0;
          while (g.vertex[j] != qv.mesh_vertex) ++j;
          const Complex e1 = g.uv[(j + 1) % 3] - g.uv[j], e2 = g.uv[(j + 2) % 3] - g.uv[j];
          if (Cross(e1, e2) > 0.0)
            for (const Complex& d : SectorDirections(e1, e2, false))
              qv.rays.push_back(MakeRay(gi, g.uv[j], d));
        }
        h = h.prev().opp();  // counter-clockwise
      } while (h != first);
    }
  }
}

// Trace every iso-line to the next integer point, or to the boundary.
void IsoLineTracer::TraceRays() {
  for (GraphVertex& qv : graph_.vertices)
    for (Ray& ray : qv.rays) {
      TraceRay(qv, &ray);
      if (ray.target < 0 && ray.exit_face < 0) ++graph_.open_lines;
    }
}

void IsoLineTracer::TraceRay(const GraphVertex& qv, Ray* ray) {
  const int max_steps = 4 * nf_ + 16;
  int fi = ray->face;
  Complex q = ray->start, d = ray->direction, target = ray->start + ray->direction;
  double kappa = -HUGE_VAL;  // perturbation order of the last edge crossed at q
  ray->along_boundary = qv.boundary && RunsAlongBoundary(faces_[fi], q, d);
  for (int step = 0; step < max_steps; ++step) {
    const ChartFace& f = faces_[fi];
    const Location loc = LocateInChart(f, target);
    if (loc.inside) {
      if (ray->along_boundary && std::abs(target - q) > kUvEps && !RunsAlongBoundary(f, q, d))
        ray->along_boundary = false;
      const auto it = index_.find(KeyOf(fi, target, loc));
      if (it != index_.end()) {
        ray->target = it->second;
        ray->end_face = fi;
        ray->end_direction = d;
      }
      return;
    }
    // The exit edge of the line moved infinitesimally to its left: the smallest crossing
    // parameter s, ties (through a mesh vertex) broken by the perturbation's order kappa.
    int exit = -1;
    double best_s = HUGE_VAL, best_kappa = HUGE_VAL;
    for (int k = 0; k < 3; ++k) {
      const Complex e = f.uv[(k + 1) % 3] - f.uv[k];
      const double len = std::abs(e);
      const double c = Cross(e, d) / len;
      if (c >= -kAngleZero) continue;  // not leaving through this edge
      const double s = (Cross(e, q - f.uv[k]) / len) / -c;
      const double kap = (Dot(e, d) / len) / -c;
      if (s < -kBehind) continue;
      const bool here = s <= kUvEps;
      if (here && kap <= kappa + kAngleZero) continue;  // crossed already
      const double s_eff = here ? 0.0 : s;
      if (s_eff < best_s - kUvEps || (std::abs(s_eff - best_s) <= kUvEps && kap < best_kappa)) {
        exit = k;
        best_s = s_eff;
        best_kappa = kap;
      }
    }
    if (exit < 0) return;  // lost
    if (ray->along_boundary && best_s > kUvEps && !RunsAlongBoundary(f, q, d))
      ray->along_boundary = false;
    if (f.neighbour[exit] < 0) {  // leaves the mesh: a vertex on the boundary, below
      ray->exit_face = fi;
      ray->exit_edge = exit;
      ray->exit_point = q + best_s * d;
      ray->exit_direction = d;
      return;
    }
    const ChartTransition& t = f.to_neighbour[exit];
    q = t.Apply(q + best_s * d);
    target = t.Apply(target);
    d = t.rotation * d;
    kappa = best_kappa;
    fi = f.neighbour[exit];
  }
}

// Boundary vertices where lines leave the mesh, each with the reverse line. A line that left
// along the boundary (it ran on a boundary edge and the boundary turned left) has no reverse
// inside the mesh: it is a boundary edge of the quad mesh.
void IsoLineTracer::AddBoundaryCrossings() {
  std::map<Key, int> crossing;
  const size_t n = graph_.vertices.size();
  for (size_t v = 0; v < n; ++v)
    for (size_t r = 0; r < graph_.vertices[v].rays.size(); ++r) {
      const Ray ray = graph_.vertices[v].rays[r];
      if (ray.exit_face < 0) continue;
      const ChartFace& f = faces_[ray.exit_face];
      const int k = ray.exit_edge;
      const double lambda =
          std::abs(ray.exit_point - f.uv[k]) / std::abs(f.uv[(k + 1) % 3] - f.uv[k]);
      // A line through a corner ends at the corner's vertex.
      int target = -1;
      if (lambda < kAtEnd) target = corner_vertex_[f.vertex[k]];
      if (lambda > 1.0 - kAtEnd) target = corner_vertex_[f.vertex[(k + 1) % 3]];
      if (target < 0) {
        const Key key{kKeyBoundaryCrossing, f.mesh_edge[k],
                      std::llround(lambda * kCrossingKeyScale), 0};
        const auto [it, inserted] = crossing.emplace(key, static_cast<int>(graph_.vertices.size()));
        target = it->second;
        if (inserted) {
          GraphVertex c;
          c.face = ray.exit_face;
          c.point = ray.exit_point;
          c.position = Position(ray.exit_face, ray.exit_point);
          c.boundary = true;
          c.boundary_from = f.vertex[k];
          c.edge_param = lambda;
          graph_.vertices.push_back(c);
          ++graph_.boundary_crossings;
        }
      }
      Ray& out = graph_.vertices[v].rays[r];
      out.target = target;
      out.end_face = ray.exit_face;
      out.end_direction = ray.exit_direction;
      if (ray.along_boundary) {
        out.twin = kBoundaryTwin;
        continue;
      }
      GraphVertex& c = graph_.vertices[target];
      Ray back;
      back.face = ray.exit_face;
      back.start = ray.exit_point;
      back.direction = -ray.exit_direction;
      back.target = static_cast<int>(v);
      back.twin = static_cast<int>(r);
      back.end_face = ray.face;
      back.end_direction = -ray.direction;
      out.twin = static_cast<int>(c.rays.size());
      c.rays.push_back(back);
    }
}

// Pair every line with its reverse.
void IsoLineTracer::PairRays() {
  for (GraphVertex& qv : graph_.vertices)
    for (Ray& ray : qv.rays) {
      if (ray.target < 0 || ray.twin != kNoTwin) continue;  // open, or paired at a crossing
      const Complex back = -ray.end_direction;
      int twin = FindRay(ray.target, ray.end_face, back);
      const ChartFace& f = faces_[ray.end_face];
      // A line that arrived along an edge leaves backwards, moved to its own left, into the
      // face on the other side of that edge.
      for (int k = 0; k < 3 && twin < 0; ++k)
        if (f.neighbour[k] >= 0)
          twin = FindRay(ray.target, f.neighbour[k], f.to_neighbour[k].rotation * back);
      if (twin < 0 && ray.along_boundary && graph_.vertices[ray.target].boundary)
        twin = kBoundaryTwin;
      ray.twin = twin;
      if (twin == kNoTwin) ++graph_.unmatched_lines;
    }
}

// The boundary of the quad mesh: consecutive boundary vertices along each loop. Where no line
// runs along the boundary from one to the next, a chain edge joins them; it is the first ray
// (the forward boundary direction) of its start.
void IsoLineTracer::CloseBoundaryLoops() {
  std::vector<std::vector<std::pair<double, int>>> on_edge(mesh_.n_vertices());
  for (size_t v = 0; v < graph_.vertices.size(); ++v)
    if (graph_.vertices[v].boundary)
      on_edge[graph_.vertices[v].boundary_from].push_back(
          {graph_.vertices[v].edge_param, static_cast<int>(v)});
  std::vector<bool> seen(mesh_.n_vertices(), false);
  std::vector<int> shift(graph_.vertices.size(), 0);
  for (const auto& start : mesh_.halfedges()) {
    if (start.face().is_valid() || seen[start.to().idx()]) continue;
    // start is a boundary halfedge; its opposite runs from start.to() with the interior on
    // its left. Walk the loop that way, collecting the boundary vertices in order.
    std::vector<int> loop;
    auto h = start;
    do {
      const int a = h.to().idx();
      seen[a] = true;
      auto& list = on_edge[a];
      std::sort(list.begin(), list.end());
      for (const auto& [t, v] : list) loop.push_back(v);
      h = h.prev();
    } while (h != start);
    if (loop.empty()) {
      ++graph_.boundary_loops_without_vertices;
      continue;
    }
    for (size_t i = 0; i < loop.size(); ++i) {
      const int p = loop[i], q = loop[(i + 1) % loop.size()];
      bool joined = false;
      for (const Ray& ray : graph_.vertices[p].rays)
        joined |= ray.along_boundary && ray.target == q && ray.twin == kBoundaryTwin;
      if (joined) continue;
      Ray chain;
      chain.face = graph_.vertices[p].face;
      chain.start = graph_.vertices[p].point;
      chain.target = q;
      chain.twin = kBoundaryTwin;
      graph_.vertices[p].rays.insert(graph_.vertices[p].rays.begin(), chain);
      ++shift[p];
    }
  }
  for (GraphVertex& qv : graph_.vertices)
    for (Ray& ray : qv.rays)
      if (ray.twin >= 0) ray.twin += shift[ray.target];
}

}  // namespace

IsoLineGraph TraceIsoLineGraph(const TriMesh& mesh, const Parameterization& igm) {
  return IsoLineTracer(mesh, igm).Run();
}

}  // namespace ipvf
