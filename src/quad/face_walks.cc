#include "quad/face_walks.h"

#include <algorithm>
#include <map>
#include <utility>

#include "quad/polygon_quadrangulation.h"

namespace ipvf {
namespace {

class FaceWalker {
 public:
  FaceWalker(const IsoLineGraph& graph, QuadExtractionReport* report)
      : graph_(graph), report_(report) {}
  FaceWalks Walks() {
    Run();
    return std::move(walks_);
  }

 private:
  void Run();
  void AddFace(const std::vector<int>& cycle, bool on_boundary);

  const IsoLineGraph& graph_;
  QuadExtractionReport* report_;
  FaceWalks walks_;
};

// Faces: from a line a -> b, turn to the line before the reverse one at b. A walk that cannot
// close because it runs into a lost or unmatched iso-line is counted (unclosed, not written;
// open_lines and unmatched_lines say why). A closed one loses its dangling lines, is split
// where it comes back to a vertex, and each part is one face (AddFace).
void FaceWalker::Run() {
  std::vector<std::vector<bool>> used(graph_.vertices.size());
  size_t total_rays = 0;
  for (size_t v = 0; v < graph_.vertices.size(); ++v) {
    used[v].assign(graph_.vertices[v].rays.size(), false);
    total_rays += graph_.vertices[v].rays.size();
  }
  walks_.dropped_rays.assign(graph_.vertices.size(), 0);
  for (size_t v0 = 0; v0 < graph_.vertices.size(); ++v0)
    for (size_t r0 = 0; r0 < graph_.vertices[v0].rays.size(); ++r0) {
      if (used[v0][r0]) continue;
      std::vector<int> cycle;
      int v = static_cast<int>(v0), r = static_cast<int>(r0);
      bool closed = false, on_boundary = false;
      for (size_t guard = 0; guard <= total_rays; ++guard) {
        if (used[v][r]) break;
        used[v][r] = true;
        cycle.push_back(v);
        const Ray& ray = graph_.vertices[v].rays[r];
        if (ray.target < 0 || ray.twin == kNoTwin) break;
        on_boundary |= ray.twin == kBoundaryTwin;
        const int next_v = ray.target;
        const int k = static_cast<int>(graph_.vertices[next_v].rays.size());
        // A boundary edge's reverse would be the backward boundary direction at its target,
        // after the last ray there.
        const int next_r = ray.twin == kBoundaryTwin ? k - 1 : (ray.twin + k - 1) % k;
        v = next_v;
        r = next_r;
        if (v == static_cast<int>(v0) && r == static_cast<int>(r0)) {
          closed = true;
          break;
        }
      }
      if (!closed) {
        ++report_->non_quad_faces;
        report_->non_quad_boundary_faces += on_boundary;
        ++report_->unclosed_faces;
        continue;
      }
      report_->dangling_lines += DropDanglingLines(&cycle, &walks_.dropped_rays);
      const std::vector<std::vector<int>> parts = SplitAtRepeatedVertices(cycle);
      report_->pinched_walks += parts.size() > 1;
      for (const std::vector<int>& part : parts) AddFace(part, on_boundary);
    }
}

// One closed walk (or a part of one, SplitAtRepeatedVertices) with no dangling line: a quad, a
// digon away from the boundary (collapsed: its two lines are one edge of the faces on their
// other sides), an interior polygon of an even number of corners up to kMaxSplitCorners (split
// into quads, SplitPolygons), another polygon, or fewer than 3 corners at the boundary
// (degenerate: not written).
void FaceWalker::AddFace(const std::vector<int>& cycle, bool on_boundary) {
  if (cycle.size() == 2 && !on_boundary && cycle[0] != cycle[1]) {
    ++report_->non_quad_faces;
    ++report_->collapsed_digons;
    ++walks_.dropped_rays[cycle[0]];
    ++walks_.dropped_rays[cycle[1]];
    return;
  }
  if (cycle.size() == 4) {
    walks_.faces.push_back(cycle);
    ++report_->quads;
    return;
  }
  ++report_->non_quad_faces;
  report_->non_quad_boundary_faces += on_boundary;
  if (cycle.size() < 3) {
    ++report_->degenerate_faces;
    return;
  }
  if (!on_boundary && cycle.size() % 2 == 0 && cycle.size() <= size_t{kMaxSplitCorners})
    walks_.to_split.push_back(walks_.faces.size());
  else
    ++report_->polygons;
  walks_.faces.push_back(cycle);
}

}  // namespace

FaceWalks WalkFaces(const IsoLineGraph& graph, QuadExtractionReport* report) {
  return FaceWalker(graph, report).Walks();
}

// A walk that runs x -> y -> x turned back at y: the line x - y is the only one at y (rounding
// put singularities together there, or a fold left y with one line). Both sides of that line
// are in this walk; it bounds no face, and the walk without it is the face around it. Dropped
// (repeatedly: a chain of such lines goes one line at a time), with y's and x's rays on it
// counted in dropped_rays. Returns the lines dropped.
int DropDanglingLines(std::vector<int>* cycle, std::vector<int>* dropped_rays) {
  int dropped = 0;
  for (bool found = true; found && cycle->size() > 2;) {
    found = false;
    const size_t n = cycle->size();
    for (size_t i = 0; i < n; ++i) {
      if ((*cycle)[(i + n - 1) % n] != (*cycle)[(i + 1) % n]) continue;
      // x = cycle[i - 1], y = cycle[i]: bring x to the front, then erase y and x's repeat.
      std::rotate(cycle->begin(), cycle->begin() + (i + n - 1) % n, cycle->end());
      ++(*dropped_rays)[(*cycle)[0]];
      ++(*dropped_rays)[(*cycle)[1]];
      cycle->erase(cycle->begin() + 1, cycle->begin() + 3);
      ++dropped;
      found = true;
      break;
    }
  }
  return dropped;
}

// A closed walk that comes back to a vertex (not along a dangling line) bounds two faces that
// touch at that vertex: split there, repeatedly, into walks with distinct corners. The faces
// around the vertex still close a fan (each of the walk's two corners there is one face now).
std::vector<std::vector<int>> SplitAtRepeatedVertices(std::vector<int> cycle) {
  std::vector<std::vector<int>> parts;
  for (bool found = true; found;) {
    found = false;
    std::map<int, size_t> first;
    for (size_t j = 0; j < cycle.size() && !found; ++j) {
      const auto [it, inserted] = first.emplace(cycle[j], j);
      if (inserted) continue;
      const size_t i = it->second;
      parts.emplace_back(cycle.begin() + i, cycle.begin() + j);
      cycle.erase(cycle.begin() + i + 1, cycle.begin() + j + 1);
      found = true;
    }
  }
  parts.push_back(std::move(cycle));
  return parts;
}

}  // namespace ipvf
