// Quad extraction from an integer-grid map (quad issue, item 2): the integer points of the
// map are the quad vertices; from each, the four (at a singularity 4 - index) integer
// iso-lines are traced across the cut mesh, through the seam transitions, to the next integer
// point; the quads are the faces of that graph, found by walking it with the rotation order
// around every vertex. Degenerate positions (integer points on mesh edges and vertices,
// iso-lines through mesh vertices or along edges) are resolved by one symbolic perturbation:
// every traced line is moved infinitesimally to its left.
//
// Everything that goes wrong is counted, not hidden: lines that leave the mesh (boundaries),
// lines whose reverse is not found, faces that are not quads, edges used by more than two
// faces. The result is a pure quad mesh only when all of those are 0, which needs an
// integer-grid map without flips and with every rounded quantity integer.
#ifndef IPVF_QUAD_QUAD_EXTRACTION_H_
#define IPVF_QUAD_QUAD_EXTRACTION_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "integrate/seamless_integration.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

struct QuadMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;  // counter-clockwise; quads when extraction succeeds
  std::vector<int> valence;             // traced iso-lines per vertex
  std::vector<int> mesh_vertex;         // the input vertex a quad vertex sits on, or -1
};

struct QuadExtractionReport {
  int vertices = 0, quads = 0;
  int non_quad_faces = 0;      // faces with other than 4 corners
  int open_lines = 0;          // iso-lines that reached a boundary (or gave up)
  int unmatched_lines = 0;     // traced lines whose reverse line was not found
  int non_manifold_edges = 0;  // quad edges used by more than two faces, or twice one way
  int irregular_vertices = 0;  // valence != 4
  double seconds = 0.0;
  bool IsPureQuadMesh() const {
    return non_quad_faces == 0 && open_lines == 0 && unmatched_lines == 0 &&
           non_manifold_edges == 0;
  }
};

QuadExtractionReport ExtractQuads(const TriMesh& mesh, const Parameterization& igm,
                                  QuadMesh* quads);

// OBJ text of the quad mesh (v, then f with 1-based indices).
std::string FormatQuadObj(const QuadMesh& quads);

}  // namespace ipvf

#endif  // IPVF_QUAD_QUAD_EXTRACTION_H_
