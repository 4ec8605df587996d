// Quad vertices made on one triangle mesh placed on another of the same surface: the quads of a run
// with a proxy are traced on the decimated proxy, a few faces per quad, and then put on the input's
// surface. The proxy is decimated from the mesh the field was designed on, which is a smoothed copy
// of the input when the design made one (the copy has the input's faces; smoothing shrinks curved
// parts by a good part of a quad edge). So each vertex goes to the closest point of that design
// mesh (TriangleGrid: exact), and from there to the point with the same barycentric coordinates in
// the same face of the input; a vertex on the boundary goes to the closest point of the design
// mesh's boundary edges, and from there to the same edge of the input, so that boundaries stay on
// the boundary. The connectivity is kept. Quads that the move inverts (smallest scaled Jacobian,
// src/quad/quad_defects.h, above 0 before and not after) are counted; the relaxation that follows
// (quad_relaxation.h) accepts every move that raises their smallest scaled Jacobian, and what stays
// inverted is a defect of the run.
#ifndef IPVF_QUAD_QUAD_PROJECTION_H_
#define IPVF_QUAD_QUAD_PROJECTION_H_

#include <vector>

#include "mesh/tri_mesh.h"
#include "quad/quad_extraction.h"

namespace ipvf {

struct QuadProjectionReport {
  int vertices = 0, boundary_vertices = 0, feature_vertices = 0;
  double max_distance = 0.0, mean_distance = 0.0;  // how far the vertices moved
  int inverted_by_projection = 0;  // quads not inverted before the move and inverted after
  double seconds = 0.0;
};

// Moves every vertex of `quads` onto `surface` through `design` (the mesh the quads were made
// near; same faces and vertices as `surface`, other positions; may be `surface` itself). Its
// mesh_face becomes the face it lands on, its mesh_vertex -1. A vertex on a followed feature
// curve (on_feature, per quad vertex; empty: none) goes, as a boundary vertex does, to the
// closest point of design's feature edges (feature_edge, per edge of design and surface) and
// from there to the same edge of surface, so that it stays on the curve.
QuadProjectionReport ProjectQuadsOnto(const TriMesh& design, const TriMesh& surface,
                                      QuadMesh* quads, const std::vector<bool>& on_feature = {},
                                      const std::vector<bool>& feature_edge = {});

}  // namespace ipvf

#endif  // IPVF_QUAD_QUAD_PROJECTION_H_
