#include "quad/quad_mesh_cleanup.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "quad/polygon_quadrangulation.h"

namespace ipvf {

// Two quads with the same corners in opposite orders: where the rounding folded the map, a
// pocket of no area (each is the other's neighbour across all four edges) that hangs on the
// surface's edges. Both are dropped; the faces around keep every edge's two sides.
int DropPillowQuads(std::vector<std::vector<int>>* faces, std::vector<size_t>* index,
                    std::vector<std::vector<int>>* dropped) {
  auto canonical = [](std::vector<int> f) {
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    return f;
  };
  std::map<std::vector<int>, size_t> unpaired;  // a quad's corners, from the smallest
  std::vector<bool> drop(faces->size(), false);
  int pillows = 0;
  for (size_t i = 0; i < faces->size(); ++i) {
    const std::vector<int>& f = (*faces)[i];
    if (f.size() != 4) continue;
    const auto twin = unpaired.find(canonical({f.rbegin(), f.rend()}));
    if (twin == unpaired.end()) {
      unpaired.emplace(canonical(f), i);
      continue;
    }
    drop[i] = drop[twin->second] = true;
    unpaired.erase(twin);
    ++pillows;
  }
  index->assign(faces->size(), 0);
  size_t kept = 0;
  for (size_t i = 0; i < faces->size(); ++i) {
    (*index)[i] = kept;
    if (drop[i]) {
      if (dropped) dropped->push_back(std::move((*faces)[i]));
      continue;
    }
    if (kept != i) (*faces)[kept] = std::move((*faces)[i]);
    ++kept;
  }
  faces->resize(kept);
  return pillows;
}

// Loops of half-edges whose reverse no written face has, away from the input's boundary: the
// holes that walks not written leave (QuadExtractionReport::holes_filled). A loop is followed
// only where it is unambiguous (one such half-edge leaves each of its vertices).
HoleFilling FillQuadHoles(QuadMesh* quads) {
  HoleFilling h;
  std::map<std::pair<int, int>, int> half;  // directed edge -> times used
  for (const auto& f : quads->faces)
    for (size_t i = 0; i < f.size(); ++i) ++half[{f[i], f[(i + 1) % f.size()]}];
  std::map<int, std::vector<int>> next;  // open half-edges a -> b, by a
  int open = 0, closed = 0;              // open half-edges; of those, filled or the input's
  for (const auto& [e, count] : half)
    if (count == 1 && !half.count({e.second, e.first})) {
      next[e.first].push_back(e.second);
      ++open;
    }
  // The mesh's edges, for QuadrangulatePolygon: from `half`, when the first hole is filled.
  std::optional<EdgeSet> edges;
  std::set<int> done;
  for (const auto& [start, targets] : next) {
    if (done.count(start)) continue;
    std::vector<int> loop;
    bool simple = true;
    for (int v = start; loop.size() <= next.size();) {
      if (done.count(v)) {
        simple = v == start && !loop.empty();
        break;
      }
      const auto it = next.find(v);
      if (it == next.end() || it->second.size() != 1) {
        simple = false;
        break;
      }
      done.insert(v);
      loop.push_back(v);
      v = it->second[0];
    }
    bool at_boundary = false;
    for (int v : loop) at_boundary |= quads->on_boundary[v];
    const int n = static_cast<int>(loop.size());
    if (at_boundary) {  // the input's own boundary
      closed += n;
      continue;
    }
    if (!simple || n < 4 || n % 2 != 0 || n > kMaxSplitCorners) {
      ++h.left;
      continue;
    }
    // The faces around run a -> b along the loop; the filling runs b -> a: the loop reversed.
    std::reverse(loop.begin(), loop.end());
    if (!edges) {
      edges.emplace();
      for (const auto& [e, count] : half) edges->insert(std::minmax(e.first, e.second));
    }
    const int added = QuadrangulatePolygon(loop, quads, &*edges);
    if (added == 0) {
      ++h.left;
      continue;
    }
    closed += n;
    h.quads += added;
    ++h.filled;
  }
  // Every open half-edge not filled and not on a loop of the input's boundary, also those a
  // walk stopped short of at a vertex with two of them.
  h.left_edges = open - closed;
  return h;
}

}  // namespace ipvf
