#include "quad/quad_extraction.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "quad/quad_corners.h"
#include "util/ply_format.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;

// Distances below kEps (UV units; a quad edge is 1) count as zero.
constexpr double kEps = 1e-9;

double Cross(Complex a, Complex b) { return a.real() * b.imag() - a.imag() * b.real(); }
double Dot(Complex a, Complex b) { return a.real() * b.real() + a.imag() * b.imag(); }

struct Transition {
  Complex rotation{1.0, 0.0}, translation{0.0, 0.0};
  Complex Apply(Complex z) const { return rotation * z + translation; }
};

struct Face {
  std::array<int, 3> vertex{};
  std::array<Complex, 3> uv;
  std::array<int, 3> neighbour{-1, -1, -1};  // across edge k = (corner k, corner k + 1)
  std::array<int, 3> neighbour_edge{};       // that edge's index in the neighbour
  std::array<Transition, 3> to_neighbour;    // this face's chart -> the neighbour's
  std::array<int, 3> mesh_edge{};
};

// Where a point of a face's closed triangle lies.
struct Location {
  bool inside = false;
  int kind = 2;  // 0 at corner `local`, 1 on edge `local`, 2 in the interior
  int local = -1;
};

Location Locate(const Face& f, Complex z) {
  Location loc;
  int zeros = 0, zero_edges[3];
  for (int k = 0; k < 3; ++k) {
    const Complex e = f.uv[(k + 1) % 3] - f.uv[k];
    const double s = Cross(e, z - f.uv[k]) / std::abs(e);
    if (s < -kEps) return loc;
    if (s <= kEps) zero_edges[zeros++] = k;
  }
  loc.inside = true;
  if (zeros == 1) {
    loc.kind = 1;
    loc.local = zero_edges[0];
  } else if (zeros == 2) {
    // Edges c - 1 and c meet at corner c.
    const int a = zero_edges[0], b = zero_edges[1];
    loc.kind = 0;
    loc.local = (a + 1) % 3 == b ? b : a;
  } else if (zeros == 3) {
    loc.inside = false;  // a degenerate UV triangle: no integer point is taken from it
  }
  return loc;
}

using Key = std::tuple<int, long long, long long, long long>;

// twin of a ray that runs along the boundary (interior on its left): its reverse would lie
// outside the mesh, so the face walk at its target turns to the last ray there.
constexpr int kBoundaryTwin = -2;

struct Ray {
  int face = -1;
  Complex start, direction;  // in the chart of `face`
  int target = -1, twin = -1;
  int end_face = -1;
  Complex end_direction;
  // The line has run along boundary edges (on them, interior to its left) since it started.
  bool along_boundary = false;
  // Where the line left the mesh through a boundary edge (exit_face < 0: it did not).
  int exit_face = -1, exit_edge = -1;
  Complex exit_point, exit_direction;
};

Ray MakeRay(int face, Complex start, Complex direction) {
  Ray ray;
  ray.face = face;
  ray.start = start;
  ray.direction = direction;
  return ray;
}

struct QuadVertex {
  Eigen::Vector3d position;
  int mesh_vertex = -1;
  int face = -1;
  Complex point;
  Location location;
  // On the boundary: the rays then run counter-clockwise from the forward boundary direction
  // (interior on the left), which is included, to the backward one, which is not.
  bool boundary = false;
  int boundary_from = -1;   // the mesh vertex that starts the boundary edge it lies on
  double edge_param = 0.0;  // position along that edge (interior on the left), 0 at its start
  std::vector<Ray> rays;    // counter-clockwise
};

// Whether the line from q in direction d runs on a boundary edge of f, forwards (the
// interior on its left).
bool RunsAlongBoundary(const Face& f, Complex q, Complex d) {
  for (int k = 0; k < 3; ++k) {
    if (f.neighbour[k] >= 0) continue;
    const Complex e = f.uv[(k + 1) % 3] - f.uv[k];
    const double len = std::abs(e);
    if (std::abs(Cross(e, q - f.uv[k])) / len <= kEps && std::abs(Cross(e, d)) / len < 1e-9 &&
        Dot(e, d) > 0.0)
      return true;
  }
  return false;
}

const Complex kDirections[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};

double AngleFrom(Complex from, Complex d) {
  double a = std::arg(d / from);
  if (a < -1e-12) a += 2.0 * M_PI;
  return std::max(a, 0.0);
}

// Directions of the half-open sector from e1 counter-clockwise to e2 (the perturbed direction,
// turned infinitesimally counter-clockwise, lies strictly inside), in angular order.
std::vector<Complex> SectorDirections(Complex e1, Complex e2, bool half_plane) {
  std::vector<Complex> out;
  for (const Complex& d : kDirections) {
    const double a = Cross(e1, d) / std::abs(e1);
    const bool after_e1 = a > kEps || (std::abs(a) <= kEps && Dot(e1, d) > 0.0);
    const bool before_e2 = half_plane || Cross(d, e2) / std::abs(e2) > kEps;
    if (after_e1 && before_e2) out.push_back(d);
  }
  std::sort(out.begin(), out.end(),
            [&](Complex a, Complex b) { return AngleFrom(e1, a) < AngleFrom(e1, b); });
  return out;
}

// The extraction, one method per step; ExtractQuads below runs them in order. Every step reads
// the members the earlier ones filled and adds its own.
class QuadExtractor {
 public:
  QuadExtractor(const TriMesh& mesh, const Parameterization& igm)
      : mesh_(mesh), igm_(igm), nf_(static_cast<int>(mesh.n_faces())) {}

  QuadExtractionReport Run(QuadMesh* quads) {
    const auto start = std::chrono::steady_clock::now();
    *quads = QuadMesh();
    BuildFaces();
    AddGridVertices();
    AddBoundaryCorners();
    AddRays();
    TraceRays();
    AddBoundaryCrossings();
    PairRays();
    CloseBoundaryLoops();
    WalkFaces(quads);
    WriteVertices(quads);
    DropPillows(quads);
    SplitPolygons(quads);
    FillHoles(quads);
    DropUnusedVertices(quads);
    CountNonManifoldEdges(*quads);
    report_.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report_;
  }

 private:
  void BuildFaces();
  void AddGridVertices();
  void AddBoundaryCorners();
  void AddRays();
  void TraceRays();
  void TraceRay(const QuadVertex& qv, Ray* ray);
  void AddBoundaryCrossings();
  void PairRays();
  void CloseBoundaryLoops();
  void WalkFaces(QuadMesh* quads);
  void AddFace(const std::vector<int>& cycle, bool on_boundary, QuadMesh* quads);
  void WriteVertices(QuadMesh* quads);
  void DropPillows(QuadMesh* quads);
  void SplitPolygons(QuadMesh* quads);
  void FillHoles(QuadMesh* quads);
  void DropUnusedVertices(QuadMesh* quads);
  void CountNonManifoldEdges(const QuadMesh& quads);

  // The key of an integer point z of face fi at loc: equal for the same point seen from the
  // faces that share it (a mesh vertex, a place on a mesh edge, or a face's interior).
  Key KeyOf(int fi, Complex z, const Location& loc) const {
    const Face& f = faces_[fi];
    if (loc.kind == 0) return {0, f.vertex[loc.local], 0, 0};
    if (loc.kind == 1) {
      const int k = loc.local, a = f.vertex[k], b = f.vertex[(k + 1) % 3];
      const Complex pa = f.uv[k], pb = f.uv[(k + 1) % 3];
      const double lambda =
          a < b ? std::abs(z - pa) / std::abs(pb - pa) : std::abs(z - pb) / std::abs(pa - pb);
      return {1, f.mesh_edge[k], std::llround(lambda * 1e6), 0};
    }
    return {2, fi, std::llround(z.real()), std::llround(z.imag())};
  }
  // The 3-D point of UV point z of face fi (barycentric).
  Eigen::Vector3d Position(int fi, Complex z) const {
    const Face& f = faces_[fi];
    const double area = Cross(f.uv[1] - f.uv[0], f.uv[2] - f.uv[0]);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const double w = Cross(f.uv[(k + 2) % 3] - f.uv[(k + 1) % 3], z - f.uv[(k + 1) % 3]) / area;
      const auto& x = mesh_.point(mesh_.vertex_handle(f.vertex[k]));
      p += w * Eigen::Vector3d(x[0], x[1], x[2]);
    }
    return p;
  }
  // The ray of vertex vi that starts in face fi with direction d, or -1.
  int FindRay(int vi, int fi, Complex d) const {
    const QuadVertex& qv = vertices_[vi];
    for (size_t r = 0; r < qv.rays.size(); ++r)
      if (qv.rays[r].face == fi && std::abs(qv.rays[r].direction - d) < 1e-9)
        return static_cast<int>(r);
    return -1;
  }

  const TriMesh& mesh_;
  const Parameterization& igm_;
  const int nf_;
  QuadExtractionReport report_;
  std::vector<int> dropped_rays_;  // per quad vertex: its rays on dangling lines (WalkFaces)
  std::vector<size_t> to_split_;   // the written faces SplitPolygons splits (WalkFaces)
  std::vector<Face> faces_;
  std::vector<QuadVertex> vertices_;
  std::map<Key, int> index_;
  int num_grid_vertices_ = 0;       // vertices_[0, this) are integer points of the map
  std::vector<int> corner_vertex_;  // per mesh vertex: its sharp-corner quad vertex, or -1
};

// Faces, their UV triangles and the transitions to their neighbours.
void QuadExtractor::BuildFaces() {
  faces_.assign(nf_, Face());
  for (const auto& fh : mesh_.faces()) {
    Face& f = faces_[fh.idx()];
    int j = 0;
    for (const auto& vh : fh.vertices()) f.vertex[j++] = vh.idx();
    // Coordinates within 1e-6 of an integer are snapped to it: the iso-lines are axis-aligned,
    // so a mesh vertex on one (common next to singularities, where the map follows mesh
    // edges) then gives exact zeros in every predicate instead of near-zeros of either sign.
    for (int k = 0; k < 3; ++k) {
      const Complex z = igm_.uv[igm_.corner[fh.idx()][k]];
      auto snap = [](double x) { return std::abs(x - std::round(x)) < 1e-6 ? std::round(x) : x; };
      f.uv[k] = Complex(snap(z.real()), snap(z.imag()));
    }
  }
  for (const auto& fh : mesh_.faces()) {
    Face& f = faces_[fh.idx()];
    for (const auto& h : fh.halfedges()) {
      const int a = h.from().idx(), b = h.to().idx();
      int k = 0;
      while (k < 3 && !(f.vertex[k] == a && f.vertex[(k + 1) % 3] == b)) ++k;
      if (k == 3) continue;
      f.mesh_edge[k] = h.edge().idx();
      if (!h.opp().face().is_valid()) continue;
      const int g = h.opp().face().idx();
      const Face& n = faces_[g];
      int ia = 0, ib = 0;
      for (int i = 0; i < 3; ++i) {
        if (n.vertex[i] == a) ia = i;
        if (n.vertex[i] == b) ib = i;
      }
      f.neighbour[k] = g;
      f.neighbour_edge[k] = ib;  // in g the edge runs b -> a, from corner ib
      Complex r = (n.uv[ib] - n.uv[ia]) / (f.uv[(k + 1) % 3] - f.uv[k]);
      // Snap to the nearest unit and the translation to the nearest Gaussian integer (an
      // integer-grid map has exactly those); a non-integer map keeps its values.
      r = std::abs(r.real()) >= std::abs(r.imag()) ? Complex(r.real() > 0 ? 1 : -1, 0)
                                                   : Complex(0, r.imag() > 0 ? 1 : -1);
      Complex t = n.uv[ia] - r * f.uv[k];
      const Complex rounded(std::round(t.real()), std::round(t.imag()));
      if (std::abs(t - rounded) < 1e-6) t = rounded;
      f.to_neighbour[k] = {r, t};
    }
  }
}

// Quad vertices: the integer points of every closed UV triangle, one per place.
void QuadExtractor::AddGridVertices() {
  for (int fi = 0; fi < nf_; ++fi) {
    const Face& f = faces_[fi];
    double lo_u = f.uv[0].real(), hi_u = lo_u, lo_v = f.uv[0].imag(), hi_v = lo_v;
    for (const Complex& p : f.uv) {
      lo_u = std::min(lo_u, p.real()), hi_u = std::max(hi_u, p.real());
      lo_v = std::min(lo_v, p.imag()), hi_v = std::max(hi_v, p.imag());
    }
    if (!(Cross(f.uv[1] - f.uv[0], f.uv[2] - f.uv[0]) > 0.0)) continue;  // flipped: no points
    for (double u = std::ceil(lo_u - kEps); u <= hi_u + kEps; u += 1.0)
      for (double v = std::ceil(lo_v - kEps); v <= hi_v + kEps; v += 1.0) {
        const Complex z(u, v);
        const Location loc = Locate(f, z);
        if (!loc.inside) continue;
        const auto [it, inserted] =
            index_.emplace(KeyOf(fi, z, loc), static_cast<int>(vertices_.size()));
        if (!inserted) continue;
        QuadVertex qv;
        qv.face = fi;
        qv.point = z;
        qv.location = loc;
        qv.position = Position(fi, z);
        if (loc.kind == 0) {
          qv.mesh_vertex = f.vertex[loc.local];
          if (mesh_.is_boundary(mesh_.vertex_handle(qv.mesh_vertex))) {
            qv.boundary = true;
            qv.boundary_from = qv.mesh_vertex;
          }
        } else if (loc.kind == 1 && f.neighbour[loc.local] < 0) {
          const int k = loc.local;
          qv.boundary = true;
          qv.boundary_from = f.vertex[k];
          qv.edge_param = std::abs(z - f.uv[k]) / std::abs(f.uv[(k + 1) % 3] - f.uv[k]);
        }
        vertices_.push_back(qv);
      }
  }
  num_grid_vertices_ = static_cast<int>(vertices_.size());
}

// Sharp boundary corners (interior angle below 135 degrees) are vertices too, with no iso-line
// of their own: the boundary of the quad mesh then keeps the corner instead of cutting it off.
void QuadExtractor::AddBoundaryCorners() {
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
    const Key key{0, vh.idx(), 0, 0};
    const auto it = index_.find(key);
    if (it != index_.end()) {
      corner_vertex_[vh.idx()] = it->second;
      continue;
    }
    const Face& f = faces_[face];
    int j = 0;
    while (f.vertex[j] != vh.idx()) ++j;
    QuadVertex qv;
    qv.face = face;
    qv.point = f.uv[j];
    qv.location = {true, 0, j};
    qv.position = Position(face, f.uv[j]);
    qv.mesh_vertex = vh.idx();
    qv.boundary = true;
    qv.boundary_from = vh.idx();
    corner_vertex_[vh.idx()] = static_cast<int>(vertices_.size());
    index_.emplace(key, static_cast<int>(vertices_.size()));
    vertices_.push_back(qv);
  }
}

// The iso-lines leaving every integer point, counter-clockwise.
void QuadExtractor::AddRays() {
  for (int vi = 0; vi < num_grid_vertices_; ++vi) {
    QuadVertex& qv = vertices_[vi];
    const Face& f = faces_[qv.face];
    if (qv.location.kind == 2) {
      for (const Complex& d : kDirections) qv.rays.push_back(MakeRay(qv.face, qv.point, d));
    } else if (qv.location.kind == 1) {
      const int k = qv.location.local;
      const Complex e = f.uv[(k + 1) % 3] - f.uv[k];
      for (const Complex& d : SectorDirections(e, -e, true))
        qv.rays.push_back(MakeRay(qv.face, qv.point, d));
      if (f.neighbour[k] >= 0) {
        const Face& g = faces_[f.neighbour[k]];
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
          const Face& g = faces_[gi];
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
void QuadExtractor::TraceRays() {
  for (QuadVertex& qv : vertices_)
    for (Ray& ray : qv.rays) {
      TraceRay(qv, &ray);
      if (ray.target < 0 && ray.exit_face < 0) ++report_.open_lines;
    }
}

void QuadExtractor::TraceRay(const QuadVertex& qv, Ray* ray) {
  const int max_steps = 4 * nf_ + 16;
  int fi = ray->face;
  Complex q = ray->start, d = ray->direction, target = ray->start + ray->direction;
  double kappa = -HUGE_VAL;  // perturbation order of the last edge crossed at q
  ray->along_boundary = qv.boundary && RunsAlongBoundary(faces_[fi], q, d);
  for (int step = 0; step < max_steps; ++step) {
    const Face& f = faces_[fi];
    const Location loc = Locate(f, target);
    if (loc.inside) {
      if (ray->along_boundary && std::abs(target - q) > kEps && !RunsAlongBoundary(f, q, d))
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
      if (c >= -1e-12) continue;  // not leaving through this edge
      const double s = (Cross(e, q - f.uv[k]) / len) / -c;
      const double kap = (Dot(e, d) / len) / -c;
      if (s < -1e-7) continue;
      const bool here = s <= kEps;
      if (here && kap <= kappa + 1e-12) continue;  // crossed already
      const double s_eff = here ? 0.0 : s;
      if (s_eff < best_s - kEps || (std::abs(s_eff - best_s) <= kEps && kap < best_kappa)) {
        exit = k;
        best_s = s_eff;
        best_kappa = kap;
      }
    }
    if (exit < 0) return;  // lost
    if (ray->along_boundary && best_s > kEps && !RunsAlongBoundary(f, q, d))
      ray->along_boundary = false;
    if (f.neighbour[exit] < 0) {  // leaves the mesh: a vertex on the boundary, below
      ray->exit_face = fi;
      ray->exit_edge = exit;
      ray->exit_point = q + best_s * d;
      ray->exit_direction = d;
      return;
    }
    const Transition& t = f.to_neighbour[exit];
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
void QuadExtractor::AddBoundaryCrossings() {
  std::map<Key, int> crossing;
  const size_t n = vertices_.size();
  for (size_t v = 0; v < n; ++v)
    for (size_t r = 0; r < vertices_[v].rays.size(); ++r) {
      const Ray ray = vertices_[v].rays[r];
      if (ray.exit_face < 0) continue;
      const Face& f = faces_[ray.exit_face];
      const int k = ray.exit_edge;
      const double lambda =
          std::abs(ray.exit_point - f.uv[k]) / std::abs(f.uv[(k + 1) % 3] - f.uv[k]);
      // A line through a corner ends at the corner's vertex.
      int target = -1;
      if (lambda < 1e-9) target = corner_vertex_[f.vertex[k]];
      if (lambda > 1.0 - 1e-9) target = corner_vertex_[f.vertex[(k + 1) % 3]];
      if (target < 0) {
        const Key key{3, f.mesh_edge[k], std::llround(lambda * 1e9), 0};
        const auto [it, inserted] = crossing.emplace(key, static_cast<int>(vertices_.size()));
        target = it->second;
        if (inserted) {
          QuadVertex c;
          c.face = ray.exit_face;
          c.point = ray.exit_point;
          c.position = Position(ray.exit_face, ray.exit_point);
          c.boundary = true;
          c.boundary_from = f.vertex[k];
          c.edge_param = lambda;
          vertices_.push_back(c);
          ++report_.boundary_crossings;
        }
      }
      Ray& out = vertices_[v].rays[r];
      out.target = target;
      out.end_face = ray.exit_face;
      out.end_direction = ray.exit_direction;
      if (ray.along_boundary) {
        out.twin = kBoundaryTwin;
        continue;
      }
      QuadVertex& c = vertices_[target];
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
void QuadExtractor::PairRays() {
  for (QuadVertex& qv : vertices_)
    for (Ray& ray : qv.rays) {
      if (ray.target < 0 || ray.twin != -1) continue;  // open, or paired at a crossing
      const Complex back = -ray.end_direction;
      int twin = FindRay(ray.target, ray.end_face, back);
      const Face& f = faces_[ray.end_face];
      // A line that arrived along an edge leaves backwards, moved to its own left, into the
      // face on the other side of that edge.
      for (int k = 0; k < 3 && twin < 0; ++k)
        if (f.neighbour[k] >= 0)
          twin = FindRay(ray.target, f.neighbour[k], f.to_neighbour[k].rotation * back);
      if (twin < 0 && ray.along_boundary && vertices_[ray.target].boundary) twin = kBoundaryTwin;
      ray.twin = twin;
      if (twin == -1) ++report_.unmatched_lines;
    }
}

// The boundary of the quad mesh: consecutive boundary vertices along each loop. Where no line
// runs along the boundary from one to the next, a chain edge joins them; it is the first ray
// (the forward boundary direction) of its start.
void QuadExtractor::CloseBoundaryLoops() {
  std::vector<std::vector<std::pair<double, int>>> on_edge(mesh_.n_vertices());
  for (size_t v = 0; v < vertices_.size(); ++v)
    if (vertices_[v].boundary)
      on_edge[vertices_[v].boundary_from].push_back({vertices_[v].edge_param, static_cast<int>(v)});
  std::vector<bool> seen(mesh_.n_vertices(), false);
  std::vector<int> shift(vertices_.size(), 0);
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
      ++report_.boundary_loops_without_vertices;
      continue;
    }
    for (size_t i = 0; i < loop.size(); ++i) {
      const int p = loop[i], q = loop[(i + 1) % loop.size()];
      bool joined = false;
      for (const Ray& ray : vertices_[p].rays)
        joined |= ray.along_boundary && ray.target == q && ray.twin == kBoundaryTwin;
      if (joined) continue;
      Ray chain;
      chain.face = vertices_[p].face;
      chain.start = vertices_[p].point;
      chain.target = q;
      chain.twin = kBoundaryTwin;
      vertices_[p].rays.insert(vertices_[p].rays.begin(), chain);
      ++shift[p];
    }
  }
  for (QuadVertex& qv : vertices_)
    for (Ray& ray : qv.rays)
      if (ray.twin >= 0) ray.twin += shift[ray.target];
}

// A simple polygon of an even number n of corners (4 <= n <= kMaxSplitCorners,
// counter-clockwise) as n/2 - 1 quads by diagonals: of all such quadrangulations, the one whose
// smallest scaled Jacobian (against the polygon's Newell normal, so that a quad folded over is
// negative) is largest, by dynamic programming over the sub-polygons v_i..v_j (j - i odd): the
// chord j - i is an edge of one quad (i, a, b, j), and the three sub-polygons between its
// corners are quadrangulated the same way. A diagonal between two corners that `edges` (the
// mesh's edges, as ordered pairs) already joins is not taken: it would give that edge a third
// face. Each diagonal adds one edge at both its ends (valence) and goes into `edges`. Returns
// the quads added to quads->faces, 0 when every split needs such a diagonal (nothing added).
constexpr int kMaxSplitCorners = 12;
using EdgeSet = std::set<std::pair<int, int>>;
EdgeSet EdgesOf(const std::vector<std::vector<int>>& faces) {
  EdgeSet edges;
  for (const auto& f : faces)
    for (size_t i = 0; i < f.size(); ++i) edges.insert(std::minmax(f[i], f[(i + 1) % f.size()]));
  return edges;
}
int QuadrangulatePolygon(const std::vector<int>& loop, QuadMesh* quads, EdgeSet* edges) {
  const int n = static_cast<int>(loop.size());
  const Eigen::Vector3d normal = NewellNormal(quads->vertices, loop);
  auto quality = [&](int i, int a, int b, int j) {
    const std::vector<int> quad = {loop[i], loop[a], loop[b], loop[j]};
    double worst = INFINITY;
    for (int k = 0; k < 4; ++k)
      worst = std::min(worst, ScaledJacobian(quads->vertices, quad, k, normal));
    return worst;
  };
  // best[i][j]: the largest smallest scaled Jacobian of v_i..v_j (INFINITY for an edge);
  // choice[i][j]: the corners a, b of its quad on the chord.
  std::vector<std::vector<double>> best(n, std::vector<double>(n, INFINITY));
  std::vector<std::vector<std::pair<int, int>>> choice(n, std::vector<std::pair<int, int>>(n));
  for (int len = 3; len < n; len += 2)
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      best[i][j] = -INFINITY;
      if (j - i < n - 1 && edges->count(std::minmax(loop[i], loop[j]))) continue;
      for (int a = i + 1; a < j; a += 2)
        for (int b = a + 1; b < j; b += 2) {
          const double q = std::min({quality(i, a, b, j), best[i][a], best[a][b], best[b][j]});
          if (q > best[i][j]) best[i][j] = q, choice[i][j] = {a, b};
        }
    }
  if (best[0][n - 1] == -INFINITY) return 0;
  int added = 0;
  std::vector<std::pair<int, int>> todo = {{0, n - 1}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (j - i < 3) continue;
    const auto [a, b] = choice[i][j];
    quads->faces.push_back({loop[i], loop[a], loop[b], loop[j]});
    ++added;
    for (const auto& [p, q] : {std::pair{i, a}, std::pair{a, b}, std::pair{b, j}})
      if (q - p >= 3) {  // a diagonal
        ++quads->valence[loop[p]];
        ++quads->valence[loop[q]];
        edges->insert(std::minmax(loop[p], loop[q]));
        todo.push_back({p, q});
      }
  }
  return added;
}

// Faces: from a line a -> b, turn to the line before the reverse one at b. A walk that cannot
// close because it runs into a lost or unmatched iso-line is counted (unclosed, not written;
// open_lines and unmatched_lines say why). A closed one loses its dangling lines, is split
// where it comes back to a vertex, and each part is one face (AddFace).
void QuadExtractor::WalkFaces(QuadMesh* quads) {
  std::vector<std::vector<bool>> used(vertices_.size());
  size_t total_rays = 0;
  for (size_t v = 0; v < vertices_.size(); ++v) {
    used[v].assign(vertices_[v].rays.size(), false);
    total_rays += vertices_[v].rays.size();
  }
  dropped_rays_.assign(vertices_.size(), 0);
  for (size_t v0 = 0; v0 < vertices_.size(); ++v0)
    for (size_t r0 = 0; r0 < vertices_[v0].rays.size(); ++r0) {
      if (used[v0][r0]) continue;
      std::vector<int> cycle;
      int v = static_cast<int>(v0), r = static_cast<int>(r0);
      bool closed = false, on_boundary = false;
      for (size_t guard = 0; guard <= total_rays; ++guard) {
        if (used[v][r]) break;
        used[v][r] = true;
        cycle.push_back(v);
        const Ray& ray = vertices_[v].rays[r];
        if (ray.target < 0 || ray.twin == -1) break;
        on_boundary |= ray.twin == kBoundaryTwin;
        const int next_v = ray.target;
        const int k = static_cast<int>(vertices_[next_v].rays.size());
        // A boundary edge's reverse would be the backward boundary direction at its target,
        // after the last ray there.
        const int next_r = ray.twin == kBoundaryTwin ? k - 1 : (ray.twin + k - 1) % k;
        v = next_v;
        r = next_r;
        if (v == static_cast<int>(v0) && r == static_cast<int>(r0)) {
          closed = true;
          break;
        }
      }
      if (!closed) {
        ++report_.non_quad_faces;
        report_.non_quad_boundary_faces += on_boundary;
        ++report_.unclosed_faces;
        continue;
      }
      report_.dangling_lines += DropDanglingLines(&cycle, &dropped_rays_);
      const std::vector<std::vector<int>> parts = SplitAtRepeatedVertices(cycle);
      report_.pinched_walks += parts.size() > 1;
      for (const std::vector<int>& part : parts) AddFace(part, on_boundary, quads);
    }
}

// One closed walk (or a part of one, SplitAtRepeatedVertices) with no dangling line: a quad, a
// digon away from the boundary (collapsed: its two lines are one edge of the faces on their
// other sides), an interior polygon of an even number of corners up to kMaxSplitCorners (split
// into quads, SplitPolygons), another polygon, or fewer than 3 corners at the boundary
// (degenerate: not written).
void QuadExtractor::AddFace(const std::vector<int>& cycle, bool on_boundary, QuadMesh* quads) {
  if (cycle.size() == 2 && !on_boundary && cycle[0] != cycle[1]) {
    ++report_.non_quad_faces;
    ++report_.collapsed_digons;
    ++dropped_rays_[cycle[0]];
    ++dropped_rays_[cycle[1]];
    return;
  }
  if (cycle.size() == 4) {
    quads->faces.push_back(cycle);
    ++report_.quads;
    return;
  }
  ++report_.non_quad_faces;
  report_.non_quad_boundary_faces += on_boundary;
  if (cycle.size() < 3) {
    ++report_.degenerate_faces;
    return;
  }
  if (!on_boundary && cycle.size() % 2 == 0 && cycle.size() <= kMaxSplitCorners)
    to_split_.push_back(quads->faces.size());
  else
    ++report_.polygons;
  quads->faces.push_back(cycle);
}

void QuadExtractor::WriteVertices(QuadMesh* quads) {
  for (const QuadVertex& qv : vertices_) {
    quads->vertices.push_back(qv.position);
    // At a boundary vertex the incoming boundary edge is not one of its rays.
    const int valence = static_cast<int>(qv.rays.size()) + (qv.boundary ? 1 : 0) -
                        dropped_rays_[quads->vertices.size() - 1];
    quads->valence.push_back(valence);
    quads->mesh_vertex.push_back(qv.mesh_vertex);
    quads->mesh_face.push_back(qv.face);
    quads->on_boundary.push_back(qv.boundary);
  }
}

void QuadExtractor::FillHoles(QuadMesh* quads) {
  const HoleFilling h = FillQuadHoles(quads);
  report_.holes_filled = h.filled;
  report_.hole_quads = h.quads;
  report_.holes_left = h.left;
  report_.holes_left_edges = h.left_edges;
}

// Quads of the walks with the same corners in opposite orders (DropPillowQuads).
// Their edges that no other face has are gone: one edge less at both ends (valence).
void QuadExtractor::DropPillows(QuadMesh* quads) {
  std::vector<size_t> index;
  std::vector<std::vector<int>> dropped;
  const int pillows = DropPillowQuads(&quads->faces, &index, &dropped);
  if (pillows == 0) return;
  report_.pillows = pillows;
  report_.quads -= 2 * pillows;
  for (size_t& i : to_split_) i = index[i];  // polygons: never dropped
  const EdgeSet kept = EdgesOf(quads->faces);
  for (const auto& [a, b] : EdgesOf(dropped))  // a set: a pillow's shared edges once
    if (!kept.count({a, b})) --quads->valence[a], --quads->valence[b];
}

// Edges of the written mesh with more than two faces.
void QuadExtractor::CountNonManifoldEdges(const QuadMesh& quads) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& f : quads.faces)
    for (size_t i = 0; i < f.size(); ++i) ++uses[std::minmax(f[i], f[(i + 1) % f.size()])];
  for (const auto& [edge, count] : uses) report_.non_manifold_edges += count > 2;
}

// The interior polygons of 6 to kMaxSplitCorners corners, even, that the walks found (WalkFaces)
// as quads, as a hole of that size is filled (QuadrangulatePolygon). Polygons with a boundary
// edge stay as they are: they are the cells the boundary cuts.
void QuadExtractor::SplitPolygons(QuadMesh* quads) {
  if (to_split_.empty()) return;
  std::vector<bool> split(quads->faces.size(), false);
  for (size_t i : to_split_) split[i] = true;
  EdgeSet edges = EdgesOf(quads->faces);
  std::vector<std::vector<int>> faces, polygons;
  for (size_t i = 0; i < quads->faces.size(); ++i)
    (split[i] ? polygons : faces).push_back(std::move(quads->faces[i]));
  quads->faces = std::move(faces);
  for (std::vector<int>& p : polygons) {
    if (const int added = QuadrangulatePolygon(p, quads, &edges); added > 0) {
      report_.split_quads += added;
      ++report_.split_polygons;
    } else {
      ++report_.polygons;  // no split without an edge that is there already: kept
      quads->faces.push_back(std::move(p));
    }
  }
}

// Quad vertices on no written face (the far ends of dangling lines, the corners of walks not
// written) are not written; the counts of vertices are of the mesh written, after the
// diagonals of the split polygons and filled holes.
void QuadExtractor::DropUnusedVertices(QuadMesh* quads) {
  std::vector<int> index(quads->vertices.size(), -1);
  for (const auto& f : quads->faces)
    for (int v : f) index[v] = 0;
  int kept = 0;
  for (size_t v = 0; v < index.size(); ++v) {
    if (index[v] < 0) continue;
    index[v] = kept;
    quads->vertices[kept] = quads->vertices[v];
    quads->valence[kept] = quads->valence[v];
    quads->mesh_vertex[kept] = quads->mesh_vertex[v];
    quads->mesh_face[kept] = quads->mesh_face[v];
    quads->on_boundary[kept] = quads->on_boundary[v];
    ++kept;
  }
  quads->vertices.resize(kept);
  quads->valence.resize(kept);
  quads->mesh_vertex.resize(kept);
  quads->mesh_face.resize(kept);
  quads->on_boundary.resize(kept);
  for (auto& f : quads->faces)
    for (int& v : f) v = index[v];
  report_.vertices = kept;
  report_.boundary_vertices = 0;
  for (int v = 0; v < kept; ++v) {
    report_.boundary_vertices += quads->on_boundary[v];
    report_.irregular_vertices += !quads->on_boundary[v] && quads->valence[v] != 4;
  }
}

}  // namespace

// Two quads with the same corners in opposite orders: where the rounding folded the map, a
// pocket of no area (each is the other's neighbour across all four edges) that hangs on the
// surface's edges. Both are dropped; the faces around keep every edge's two sides.
int DropPillowQuads(std::vector<std::vector<int>>* faces, std::vector<size_t>* index,
                    std::vector<std::vector<int>>* dropped) {
  auto canonical = [](std::vector<int> f) {
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    return f;
  };
  std::map<std::vector<int>, size_t> unpaired;  // a quad's corners, from the smallest
  std::vector<bool> drop(faces->size(), false);
  int pillows = 0;
  for (size_t i = 0; i < faces->size(); ++i) {
    const std::vector<int>& f = (*faces)[i];
    if (f.size() != 4) continue;
    const auto twin = unpaired.find(canonical({f.rbegin(), f.rend()}));
    if (twin == unpaired.end()) {
      unpaired.emplace(canonical(f), i);
      continue;
    }
    drop[i] = drop[twin->second] = true;
    unpaired.erase(twin);
    ++pillows;
  }
  index->assign(faces->size(), 0);
  size_t kept = 0;
  for (size_t i = 0; i < faces->size(); ++i) {
    (*index)[i] = kept;
    if (drop[i]) {
      if (dropped) dropped->push_back(std::move((*faces)[i]));
      continue;
    }
    if (kept != i) (*faces)[kept] = std::move((*faces)[i]);
    ++kept;
  }
  faces->resize(kept);
  return pillows;
}

// A walk that runs x -> y -> x turned back at y: the line x - y is the only one at y (rounding
// put singularities together there, or a fold left y with one line). Both sides of that line
// are in this walk; it bounds no face, and the walk without it is the face around it. Dropped
// (repeatedly: a chain of such lines goes one line at a time), with y's and x's rays on it
// counted in dropped_rays. Returns the lines dropped.
int DropDanglingLines(std::vector<int>* cycle, std::vector<int>* dropped_rays) {
  int dropped = 0;
  for (bool found = true; found && cycle->size() > 2;) {
    found = false;
    const size_t n = cycle->size();
    for (size_t i = 0; i < n; ++i) {
      if ((*cycle)[(i + n - 1) % n] != (*cycle)[(i + 1) % n]) continue;
      // x = cycle[i - 1], y = cycle[i]: bring x to the front, then erase y and x's repeat.
      std::rotate(cycle->begin(), cycle->begin() + (i + n - 1) % n, cycle->end());
      ++(*dropped_rays)[(*cycle)[0]];
      ++(*dropped_rays)[(*cycle)[1]];
      cycle->erase(cycle->begin() + 1, cycle->begin() + 3);
      ++dropped;
      found = true;
      break;
    }
  }
  return dropped;
}

// A closed walk that comes back to a vertex (not along a dangling line) bounds two faces that
// touch at that vertex: split there, repeatedly, into walks with distinct corners. The faces
// around the vertex still close a fan (each of the walk's two corners there is one face now).
std::vector<std::vector<int>> SplitAtRepeatedVertices(std::vector<int> cycle) {
  std::vector<std::vector<int>> parts;
  for (bool found = true; found;) {
    found = false;
    std::map<int, size_t> first;
    for (size_t j = 0; j < cycle.size() && !found; ++j) {
      const auto [it, inserted] = first.emplace(cycle[j], j);
      if (inserted) continue;
      const size_t i = it->second;
      parts.emplace_back(cycle.begin() + i, cycle.begin() + j);
      cycle.erase(cycle.begin() + i + 1, cycle.begin() + j + 1);
      found = true;
    }
  }
  parts.push_back(std::move(cycle));
  return parts;
}

QuadExtractionReport ExtractQuads(const TriMesh& mesh, const Parameterization& igm,
                                  QuadMesh* quads) {
  return QuadExtractor(mesh, igm).Run(quads);
}

// Loops of half-edges whose reverse no written face has, away from the input's boundary: the
// holes that walks not written leave (QuadExtractionReport::holes_filled). A loop is followed
// only where it is unambiguous (one such half-edge leaves each of its vertices).
HoleFilling FillQuadHoles(QuadMesh* quads) {
  HoleFilling h;
  std::map<std::pair<int, int>, int> half;  // directed edge -> times used
  for (const auto& f : quads->faces)
    for (size_t i = 0; i < f.size(); ++i) ++half[{f[i], f[(i + 1) % f.size()]}];
  std::map<int, std::vector<int>> next;  // open half-edges a -> b, by a
  int open = 0, closed = 0;              // open half-edges; of those, filled or the input's
  for (const auto& [e, count] : half)
    if (count == 1 && !half.count({e.second, e.first})) {
      next[e.first].push_back(e.second);
      ++open;
    }
  // The mesh's edges, for QuadrangulatePolygon: from `half`, when the first hole is filled.
  std::optional<EdgeSet> edges;
  std::set<int> done;
  for (const auto& [start, targets] : next) {
    if (done.count(start)) continue;
    std::vector<int> loop;
    bool simple = true;
    for (int v = start; loop.size() <= next.size();) {
      if (done.count(v)) {
        simple = v == start && !loop.empty();
        break;
      }
      const auto it = next.find(v);
      if (it == next.end() || it->second.size() != 1) {
        simple = false;
        break;
      }
      done.insert(v);
      loop.push_back(v);
      v = it->second[0];
    }
    bool at_boundary = false;
    for (int v : loop) at_boundary |= quads->on_boundary[v];
    const int n = static_cast<int>(loop.size());
    if (at_boundary) {  // the input's own boundary
      closed += n;
      continue;
    }
    if (!simple || n < 4 || n % 2 != 0 || n > kMaxSplitCorners) {
      ++h.left;
      continue;
    }
    // The faces around run a -> b along the loop; the filling runs b -> a: the loop reversed.
    std::reverse(loop.begin(), loop.end());
    if (!edges) {
      edges.emplace();
      for (const auto& [e, count] : half) edges->insert(std::minmax(e.first, e.second));
    }
    const int added = QuadrangulatePolygon(loop, quads, &*edges);
    if (added == 0) {
      ++h.left;
      continue;
    }
    closed += n;
    h.quads += added;
    ++h.filled;
  }
  // Every open half-edge not filled and not on a loop of the input's boundary, also those a
  // walk stopped short of at a vertex with two of them.
  h.left_edges = open - closed;
  return h;
}

std::string FormatQuadObj(const QuadMesh& quads) {
  std::string out = "# ipvf quad mesh\n";
  char line[128];
  for (const Eigen::Vector3d& p : quads.vertices) {
    std::snprintf(line, sizeof(line), "v %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    out += line;
  }
  for (const auto& f : quads.faces) {
    out += 'f';
    for (int v : f) out += ' ' + std::to_string(v + 1);
    out += '\n';
  }
  return out;
}

std::string FormatQuadPly(const QuadMesh& quads) {
  PlyMesh ply;
  ply.comment = "ipvf quad mesh";
  ply.vertices = quads.vertices;
  ply.faces = quads.faces;
  return FormatPly(ply);
}

}  // namespace ipvf
