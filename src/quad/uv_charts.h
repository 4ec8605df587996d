// The cut mesh's charts that the quad extraction traces in (iso_line_graph.h): per face its
// triangle in the integer-grid map's UV plane and, across every interior edge, the seam
// transition z -> r z + t to the neighbour's chart (r a power of i, t a Gaussian integer).
#ifndef IPVF_QUAD_UV_CHARTS_H_
#define IPVF_QUAD_UV_CHARTS_H_

#include <array>
#include <complex>
#include <vector>

#include "integrate/seamless_integration.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

// UV distances (a quad edge is 1) below kUvEps count as zero. UV coordinates and seam
// translations within kUvSnap of an integer are that integer: an integer-grid map has exactly
// those, up to the solver's rounding.
constexpr double kUvEps = 1e-9;
constexpr double kUvSnap = 1e-6;

struct ChartTransition {
  std::complex<double> rotation{1.0, 0.0}, translation{0.0, 0.0};
  std::complex<double> Apply(std::complex<double> z) const { return rotation * z + translation; }
};

struct ChartFace {
  std::array<int, 3> vertex{};
  std::array<std::complex<double>, 3> uv;
  std::array<int, 3> neighbour{-1, -1, -1};     // across edge k = (corner k, corner k + 1)
  std::array<int, 3> neighbour_edge{};          // that edge's index in the neighbour
  std::array<ChartTransition, 3> to_neighbour;  // this face's chart -> the neighbour's
  std::array<int, 3> mesh_edge{};
};

// Where a point of a face's closed UV triangle lies.
enum class PointKind { kCorner, kEdge, kInterior };
struct Location {
  bool inside = false;
  PointKind kind = PointKind::kInterior;
  int local = -1;  // the corner (kCorner) or the edge (kEdge, corner local -> local + 1)
};
Location LocateInChart(const ChartFace& f, std::complex<double> z);

std::vector<ChartFace> BuildUvCharts(const TriMesh& mesh, const Parameterization& igm);

}  // namespace ipvf

#endif  // IPVF_QUAD_UV_CHARTS_H_
