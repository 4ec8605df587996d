// The clean-up of the quad mesh that the walks of the extraction wrote (quad_extraction.h):
// the pillows a fold of the rounding leaves, and the holes of walks that could not close.
#ifndef IPVF_QUAD_QUAD_MESH_CLEANUP_H_
#define IPVF_QUAD_QUAD_MESH_CLEANUP_H_

#include <cstddef>
#include <vector>

#include "quad/quad_mesh.h"

namespace ipvf {

// Drops every pair of quads with the same corners in opposite orders (a pocket of no area);
// index[i] is face i's place afterwards (for the faces kept); the dropped faces go to `dropped`
// when it is given. Returns the pairs dropped.
int DropPillowQuads(std::vector<std::vector<int>>* faces, std::vector<size_t>* index,
                    std::vector<std::vector<int>>* dropped = nullptr);

// The holes of a quad mesh away from the input's boundary (QuadExtractionReport::holes_filled):
// loops of half-edges no face has the reverse of, followed where unambiguous. Loops of an even
// number n of distinct corners, 4 <= n <= 12, get n/2 - 1 quads by diagonals (of all such
// splits, the one with the largest smallest scaled Jacobian against the hole's Newell normal,
// with no diagonal along an edge the mesh has; the diagonals add to the corners' valence); the
// others are counted. ExtractQuads calls it. Not in the paper (§6 "Integer rounding" rounds
// with Bommes et al. 2009 and says no more about extraction); ours (docs/quads.md).
struct HoleFilling {
  int filled = 0, quads = 0, left = 0, left_edges = 0;
};
HoleFilling FillQuadHoles(QuadMesh* quads);

}  // namespace ipvf

#endif  // IPVF_QUAD_QUAD_MESH_CLEANUP_H_
