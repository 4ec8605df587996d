// What is wrong with a written quad mesh, measured on the mesh itself (after the extraction's
// clean-up and the relaxation), for the run's outcome (src/pipeline/run_pipeline.h) and
// report.json: holes, faces that are not quads, non-manifold edges, and inverted quads.
//
// A quad is inverted when its smallest scaled Jacobian is <= 0: at a corner with edges e1 to
// the next corner and e2 to the previous one, SJ = ((e1 x e2) . n) / (|e1| |e2|), n the quad's
// unit Newell normal (1 at a square corner, <= 0 at a reflex or folded one; a corner with a
// zero-length edge counts 0). Polygons along the input's boundary (where the iso-lines do not
// cut the boundary into quads) are counted apart and are not defects: they are what an open
// input without --align_boundary gives.
#ifndef IPVF_QUAD_QUAD_DEFECTS_H_
#define IPVF_QUAD_QUAD_DEFECTS_H_

#include <Eigen/Core>
#include <vector>

#include "quad/quad_extraction.h"

namespace ipvf {

struct QuadDefect {
  enum class Kind { kHoleEdge, kInteriorPolygon, kNonManifoldEdge, kInvertedQuad };
  Kind kind;
  Eigen::Vector3d position;      // the edge's midpoint, the face's centroid
  double scaled_jacobian = 0.0;  // kInvertedQuad: the quad's smallest
};
const char* Name(QuadDefect::Kind kind);  // "hole_edge", "interior_polygon", ...

struct QuadDefects {
  // Edges with a face on one side only that are not on the input's boundary (both ends on it).
  int hole_edges = 0;
  int interior_polygons = 0;   // faces of other than 4 corners with no edge on the boundary
  int boundary_polygons = 0;   // faces of other than 4 corners along the boundary (not defects)
  int non_manifold_edges = 0;  // used by more than two faces
  int inverted_quads = 0;
  double min_scaled_jacobian = 1.0;  // over the quads (1 with none)
  // V - E + F of the quad mesh and of the input: a quad mesh of the same surface has the input's
  // (a lost handle, a lost component or an empty mesh changes it, with or without a hole).
  int euler_characteristic = 0, input_euler_characteristic = 0;
  bool empty = true;              // no face at all
  std::vector<QuadDefect> where;  // every defect above with a place, in face / edge order

  bool TopologyMatches() const {
    return !empty && euler_characteristic == input_euler_characteristic;
  }
  int Count() const {
    return hole_edges + interior_polygons + non_manifold_edges + inverted_quads +
           (TopologyMatches() ? 0 : 1);
  }
};

// The smallest scaled Jacobian of a polygon's corners (see above).
double MinScaledJacobian(const std::vector<Eigen::Vector3d>& corners);

// `input_euler_characteristic`: V - E + F of the mesh the quads were made from.
QuadDefects MeasureQuadDefects(const QuadMesh& quads, int input_euler_characteristic);

}  // namespace ipvf

#endif  // IPVF_QUAD_QUAD_DEFECTS_H_
