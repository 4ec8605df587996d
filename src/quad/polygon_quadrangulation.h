// Quads for a polygon of the quad mesh: the extraction splits the interior polygons its walks
// find and fills the holes they leave (quad_extraction.h) with this. Not in the paper (§6
// "Integer rounding" rounds with Bommes et al. 2009 and says no more about extraction); ours
// (docs/quads.md).
#ifndef IPVF_QUAD_POLYGON_QUADRANGULATION_H_
#define IPVF_QUAD_POLYGON_QUADRANGULATION_H_

#include <set>
#include <utility>
#include <vector>

#include "quad/quad_mesh.h"

namespace ipvf {

// The largest polygon that is split into quads: a hole or an interior polygon of more corners
// stays what it is (and is counted).
constexpr int kMaxSplitCorners = 12;

// Undirected edges as (smaller, larger) vertex index.
using EdgeSet = std::set<std::pair<int, int>>;
EdgeSet EdgesOf(const std::vector<std::vector<int>>& faces);

// A simple polygon of an even number n of corners (4 <= n <= kMaxSplitCorners,
// counter-clockwise) as n/2 - 1 quads by diagonals: of all such quadrangulations, the one whose
// smallest scaled Jacobian (against the polygon's Newell normal, so that a quad folded over is
// negative) is largest, by dynamic programming over the sub-polygons v_i..v_j (j - i odd): the
// chord j - i is an edge of one quad (i, a, b, j), and the three sub-polygons between its
// corners are quadrangulated the same way. A diagonal between two corners that `edges` (the
// mesh's edges, as ordered pairs) already joins is not taken: it would give that edge a third
// face. Each diagonal adds one edge at both its ends (valence) and goes into `edges`. Returns
// the quads added to quads->faces, 0 when every split needs such a diagonal (nothing added).
int QuadrangulatePolygon(const std::vector<int>& loop, QuadMesh* quads, EdgeSet* edges);

}  // namespace ipvf

#endif  // IPVF_QUAD_POLYGON_QUADRANGULATION_H_
