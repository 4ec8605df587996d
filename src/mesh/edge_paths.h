// Shortest paths along mesh edges (Dijkstra, edge lengths from the mesh points): the cut
// graph's paths to the singularities (src/integrate/cut_graph.cc) and the regions between
// close singularity pairs (src/integrate/singularity_pairs.cc).
#ifndef IPVF_MESH_EDGE_PATHS_H_
#define IPVF_MESH_EDGE_PATHS_H_

#include <vector>

#include "mesh/tri_mesh.h"

namespace ipvf {

// Distances from `sources` (distance 0) along mesh edges; a vertex farther than `limit` keeps
// its entry in *dist, which must be +infinity for every vertex not reached before (so that a
// caller can reuse *dist, resetting only the vertices listed in *touched). When given,
// *touched gets every vertex this call gives a finite distance (sources first), and
// *parent_edge (sized #V) the OpenMesh edge from each reached vertex to its predecessor.
void EdgePathDistances(const TriMesh& mesh, const std::vector<int>& sources, double limit,
                       std::vector<double>* dist, std::vector<int>* touched = nullptr,
                       std::vector<int>* parent_edge = nullptr);

}  // namespace ipvf

#endif  // IPVF_MESH_EDGE_PATHS_H_
