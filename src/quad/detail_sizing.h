// Quads finer where the surface has detail smaller than a quad and around the defects of a quad
// mesh (docs/quads.md section 8): a per-face factor s_f >= 1 that multiplies
// the field before the integer-grid map, so that the map's gradient (grad u ~ alpha,
// src/integrate/seamless_integration.h) and the grid lines per length grow by s_f there. The
// paper has one global scale (§6 "Integer rounding"); where the surface has a tip, a thin fold
// or a handle smaller than a quad, a fixed quad size makes the rounding fold quads over or leave
// walks that do not close (section 7). The pipeline's ComputeQuads uses it for its last retry
// only, so a run that the other roundings make clean is not changed.
//
// The rule: no quad edge spans more than max_turn of turn of the surface normal. With theta_f
// the largest angle between the (one-ring averaged) normal of face f and that of any face within
// one quad edge L of it along the dual graph, s0_f = theta_f / max_turn, and at least min_factor
// within radius quad edges (along the dual graph) of a given point's closest face (a defect's
// position). s0 is capped at max_factor,
// never finer than the mesh's own edges around f (L / their mean length), and at least 1. It is
// spread so that the quad size changes by at most a factor e per `spread` quad edges: s_f =
// max_g s0_g exp(-d(f, g) / (spread L)), so the least-squares integration of the scaled field
// (its curl is grad(s) x alpha, small where s varies slowly) stays close to it.
//
// Measured on the mesh the map is made on (the quad-scale design copy, or the proxy): its
// smoothing and decimation at the quads' scale keep noise finer than a quad out of theta.
//
// Departure: the paper's field is integrable by construction, and the scaled one is so only
// where s is constant; the seamless map of the scaled field is its least-squares fit.
#ifndef IPVF_QUAD_DETAIL_SIZING_H_
#define IPVF_QUAD_DETAIL_SIZING_H_

#include <vector>

#include "field/frame_field.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

struct DetailSizingOptions {
  bool enabled = true;         // the pipeline's last retry (ComputeQuads)
  double radius = 2.0;         // quad edges around each point
  double min_factor = 2.0;     // quads at least this much finer there
  double max_turn_deg = 60.0;  // and finer where the normal turns more within a quad edge
  double max_factor = 3.0;     // quads at most this much finer
  double spread = 2.0;         // quad edges per factor e of change
};

struct DetailSizing {
  std::vector<double> factor;  // per face, >= 1
  int refined_faces = 0;       // faces with factor > 1
  double max_factor = 1.0;
};

// `quad_edge` is L in the mesh's lengths; `points`: where the quads are at least min_factor
// finer (may be empty).
DetailSizing ComputeDetailSizing(const TriMesh& mesh, const MeshGeometry& geometry,
                                 double quad_edge, const std::vector<Eigen::Vector3d>& points,
                                 const DetailSizingOptions& options);

// alpha_f and beta_f times factor_f.
FrameField ScaleField(const FrameField& field, const std::vector<double>& factor);

}  // namespace ipvf

#endif  // IPVF_QUAD_DETAIL_SIZING_H_
