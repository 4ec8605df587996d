// The cut graph (paper §3.2 "Seams"): edges along which the mesh is cut into one topological
// disk per connected component, with every singularity on the cut and every handle and boundary
// loop connected.
//
// 1. A dual spanning tree per component (BFS over faces through interior edges).
// 2. The primal edges it does not cross (boundary edges included) form a graph; pruning its
//    degree-1 vertices repeatedly leaves the handle loops and the paths that join boundary loops.
// 3. Each singularity is joined to that graph by a shortest path (edge lengths): one multi-source
//    Dijkstra from the graph's vertices (or, on a component without any, from its first
//    singularity), then each singularity's path back, stopping at the first vertex already on
//    the cut, so no path closes a loop. O(F log F) in all.
#ifndef IPVF_INTEGRATE_CUT_GRAPH_H_
#define IPVF_INTEGRATE_CUT_GRAPH_H_

#include <vector>

#include "mesh/tri_mesh.h"

namespace ipvf {

struct CutGraph {
  std::vector<bool> seam;  // per OpenMesh edge: an interior edge the mesh is cut along
  int num_seam_edges = 0;
  double length = 0.0;  // total length of the seam edges
};

CutGraph ComputeCutGraph(const TriMesh& mesh, const std::vector<int>& singular_vertices);

}  // namespace ipvf

#endif  // IPVF_INTEGRATE_CUT_GRAPH_H_
