#include "quad/uv_charts.h"

#include <cmath>

namespace ipvf {
namespace {

using Complex = std::complex<double>;

double Cross(Complex a, Complex b) { return a.real() * b.imag() - a.imag() * b.real(); }

}  // namespace

Location LocateInChart(const ChartFace& f, Complex z) {
  Location loc;
  int zeros = 0, zero_edges[3];
  for (int k = 0; k < 3; ++k) {
    const Complex e = f.uv[(k + 1) % 3] - f.uv[k];
    const double s = Cross(e, z - f.uv[k]) / std::abs(e);
    if (s < -kUvEps) return loc;
    if (s <= kUvEps) zero_edges[zeros++] = k;
  }
  loc.inside = true;
  if (zeros == 1) {
    loc.kind = PointKind::kEdge;
    loc.local = zero_edges[0];
  } else if (zeros == 2) {
    // Edges c - 1 and c meet at corner c.
    const int a = zero_edges[0], b = zero_edges[1];
    loc.kind = PointKind::kCorner;
    loc.local = (a + 1) % 3 == b ? b : a;
  } else if (zeros == 3) {
    loc.inside = false;  // a degenerate UV triangle: no integer point is taken from it
  }
  return loc;
}

std::vector<ChartFace> BuildUvCharts(const TriMesh& mesh, const Parameterization& igm) {
  std::vector<ChartFace> faces(mesh.n_faces());
  for (const auto& fh : mesh.faces()) {
    ChartFace& f = faces[fh.idx()];
    int j = 0;
    for (const auto& vh : fh.vertices()) f.vertex[j++] = vh.idx();
    // Coordinates within kUvSnap of an integer are snapped to it: the iso-lines are axis-aligned,
    // so a mesh vertex on one (common next to singularities, where the map follows mesh
    // edges) then gives exact zeros in every predicate instead of near-zeros of either sign.
    for (int k = 0; k < 3; ++k) {
      const Complex z = igm.uv[igm.corner[fh.idx()][k]];
      auto snap = [](double x) {
        return std::abs(x - std::round(x)) < kUvSnap ? std::round(x) : x;
      };
      f.uv[k] = Complex(snap(z.real()), snap(z.imag()));
    }
  }
  for (const auto& fh : mesh.faces()) {
    ChartFace& f = faces[fh.idx()];
    for (const auto& h : fh.halfedges()) {
      const int a = h.from().idx(), b = h.to().idx();
      int k = 0;
      while (k < 3 && !(f.vertex[k] == a && f.vertex[(k + 1) % 3] == b)) ++k;
      if (k == 3) continue;
      f.mesh_edge[k] = h.edge().idx();
      if (!h.opp().face().is_valid()) continue;
      const int g = h.opp().face().idx();
      const ChartFace& n = faces[g];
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
      if (std::abs(t - rounded) < kUvSnap) t = rounded;
      f.to_neighbour[k] = {r, t};
    }
  }
  return faces;
}

}  // namespace ipvf
