// A METIS nested-dissection order of the faces (the dual graph through interior edges), for
// the sparse Cholesky factorization of the Gauss-Newton normal matrix. Ceres 2.1 has no
// nested-dissection option of its own for SPARSE_NORMAL_CHOLESKY; given an ordering with one
// group per face, it keeps that order (constrained AMD cannot reorder within singleton groups).
#ifndef IPVF_SOLVE_METIS_ORDERING_H_
#define IPVF_SOLVE_METIS_ORDERING_H_

#include <string>
#include <vector>

#include "mesh/mesh_geometry.h"

namespace ipvf {

// position[f] = the place of face f in the elimination order. False (and a message) if METIS fails.
bool NestedDissectionOrder(const MeshGeometry& geometry, std::vector<int>* position,
                           std::string* error);
// The same for any face graph given as its edges (f, g), f != g, each listed once.
bool NestedDissectionOrder(int num_faces, const std::vector<std::pair<int, int>>& edges,
                           std::vector<int>* position, std::string* error);

}  // namespace ipvf

#endif  // IPVF_SOLVE_METIS_ORDERING_H_
