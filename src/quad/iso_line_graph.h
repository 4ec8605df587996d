// The first half of the quad extraction (quad_extraction.h): the graph whose vertices are the
// integer points of an integer-grid map and whose edges are the integer iso-lines between
// them, traced across the cut mesh through the seam transitions. face_walks.h turns it into
// faces.
//
// Every vertex lists its rays (the iso-lines leaving it) counter-clockwise; a ray knows the
// vertex it reaches and its reverse there (`twin`), so that the faces are the cycles of "follow
// a ray, turn to the ray before its reverse". Degenerate positions (integer points on mesh
// edges and vertices, iso-lines through mesh vertices or along edges) are resolved by one
// symbolic perturbation: every traced line is moved infinitesimally to its left.
#ifndef IPVF_QUAD_ISO_LINE_GRAPH_H_
#define IPVF_QUAD_ISO_LINE_GRAPH_H_

#include <Eigen/Core>
#include <complex>
#include <vector>

#include "integrate/seamless_integration.h"
#include "mesh/tri_mesh.h"
#include "quad/uv_charts.h"

namespace ipvf {

// Ray::twin of a ray whose reverse is not an iso-line inside the mesh.
// kNoTwin: the reverse was not found (an unmatched line, a defect). kBoundaryTwin: the ray
// runs along the boundary (interior on its left); the face walk at its target turns to the
// last ray there.
constexpr int kNoTwin = -1;
constexpr int kBoundaryTwin = -2;

struct Ray {
  int face = -1;
  std::complex<double> start, direction;  // in the chart of `face`
  int target = -1;                        // the vertex reached, or -1 (a line lost inside the mesh)
  int twin = kNoTwin;  // the reverse ray's index at `target`, or kNoTwin, kBoundaryTwin
  int end_face = -1;
  std::complex<double> end_direction;
  // The line has run along boundary edges (on them, interior to its left) since it started.
  bool along_boundary = false;
  // Where the line left the mesh through a boundary edge (exit_face < 0: it did not).
  int exit_face = -1, exit_edge = -1;
  std::complex<double> exit_point, exit_direction;
};

struct GraphVertex {
  Eigen::Vector3d position;
  int mesh_vertex = -1;        // the input vertex it lies on, or -1
  int face = -1;               // a triangle of the input it lies on
  std::complex<double> point;  // in the chart of `face`
  Location location;
  // On the boundary: the rays then run counter-clockwise from the forward boundary direction
  // (interior on the left), which is included, to the backward one, which is not.
  bool boundary = false;
  int boundary_from = -1;   // the mesh vertex that starts the boundary edge it lies on
  double edge_param = 0.0;  // position along that edge (interior on the left), 0 at its start
  std::vector<Ray> rays;    // counter-clockwise
};

struct IsoLineGraph {
  // The integer points of the map, then the sharp boundary corners (kept as vertices, with no
  // iso-line of their own), then the points where iso-lines leave the mesh.
  std::vector<GraphVertex> vertices;
  int open_lines = 0;                       // iso-lines lost inside the mesh (gave up tracing)
  int unmatched_lines = 0;                  // traced lines whose reverse was not found
  int boundary_crossings = 0;               // vertices where an iso-line leaves the mesh
  int boundary_loops_without_vertices = 0;  // boundary loops no iso-line reaches
};

IsoLineGraph TraceIsoLineGraph(const TriMesh& mesh, const Parameterization& igm);

}  // namespace ipvf

#endif  // IPVF_QUAD_ISO_LINE_GRAPH_H_
