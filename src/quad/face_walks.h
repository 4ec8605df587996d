// The second step of the quad extraction (quad_extraction.h): the faces of the iso-line graph
// (iso_line_graph.h), found by walking it with the rotation order around every vertex, and
// the clean-up of each walk that rounding left imperfect (docs/quads.md section 4).
#ifndef IPVF_QUAD_FACE_WALKS_H_
#define IPVF_QUAD_FACE_WALKS_H_

#include <cstddef>
#include <vector>

#include "quad/iso_line_graph.h"
#include "quad/quad_extraction.h"

namespace ipvf {

struct FaceWalks {
  std::vector<std::vector<int>> faces;  // vertex indices of the graph, counter-clockwise
  // The faces that are interior polygons of an even number of corners up to kMaxSplitCorners:
  // the extraction splits them into quads (polygon_quadrangulation.h).
  std::vector<size_t> to_split;
  std::vector<int> dropped_rays;  // per graph vertex: its rays on lines not written
};

// Fills report's counts of the walks: quads, polygons, non_quad_faces and
// non_quad_boundary_faces, unclosed_faces, degenerate_faces, dangling_lines, pinched_walks,
// collapsed_digons (their meanings: QuadExtractionReport).
FaceWalks WalkFaces(const IsoLineGraph& graph, QuadExtractionReport* report);

// The clean-up of one closed walk of the extraction's face graph (its corners in order),
// exposed for tests. DropDanglingLines removes every x, y, x (cyclically: the walk went to y
// along the only line there and came back), repeatedly, counting in dropped_rays[v] the rays
// of v removed; returns the lines removed. SplitAtRepeatedVertices splits a walk that comes
// back to a vertex into walks with distinct corners (the faces that touch there).
int DropDanglingLines(std::vector<int>* cycle, std::vector<int>* dropped_rays);
std::vector<std::vector<int>> SplitAtRepeatedVertices(std::vector<int> cycle);

}  // namespace ipvf

#endif  // IPVF_QUAD_FACE_WALKS_H_
