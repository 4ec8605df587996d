#include "quad/quad_extraction.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <utility>

#include "quad/face_walks.h"
#include "quad/iso_line_graph.h"
#include "quad/polygon_quadrangulation.h"
#include "quad/quad_mesh_cleanup.h"

namespace ipvf {
namespace {

// From the walks to the mesh written: the graph's vertices, then the clean-up, one method per
// step, in the order Write runs them.
class QuadMeshWriter {
 public:
  QuadMeshWriter(const IsoLineGraph& graph, FaceWalks walks, QuadExtractionReport* report)
      : graph_(graph), walks_(std::move(walks)), report_(*report) {}

  void Write(QuadMesh* quads) {
    quads->faces = std::move(walks_.faces);
    WriteVertices(quads);
    DropPillows(quads);
    SplitPolygons(quads);
    FillHoles(quads);
    DropUnusedVertices(quads);
    CountNonManifoldEdges(*quads);
  }

 private:
  void WriteVertices(QuadMesh* quads);
  void DropPillows(QuadMesh* quads);
  void SplitPolygons(QuadMesh* quads);
  void FillHoles(QuadMesh* quads);
  void DropUnusedVertices(QuadMesh* quads);
  void CountNonManifoldEdges(const QuadMesh& quads);

  const IsoLineGraph& graph_;
  FaceWalks walks_;
  QuadExtractionReport& report_;
};

void QuadMeshWriter::WriteVertices(QuadMesh* quads) {
  for (const GraphVertex& qv : graph_.vertices) {
    quads->vertices.push_back(qv.position);
    // At a boundary vertex the incoming boundary edge is not one of its rays.
    const int valence = static_cast<int>(qv.rays.size()) + (qv.boundary ? 1 : 0) -
                        walks_.dropped_rays[quads->vertices.size() - 1];
    quads->valence.push_back(valence);
    quads->mesh_vertex.push_back(qv.mesh_vertex);
    quads->mesh_face.push_back(qv.face);
    quads->on_boundary.push_back(qv.boundary);
  }
}

void QuadMeshWriter::FillHoles(QuadMesh* quads) {
  const HoleFilling h = FillQuadHoles(quads);
  report_.holes_filled = h.filled;
  report_.hole_quads = h.quads;
  report_.holes_left = h.left;
  report_.holes_left_edges = h.left_edges;
}

// Quads of the walks with the same corners in opposite orders (DropPillowQuads).
// Their edges that no other face has are gone: one edge less at both ends (valence).
void QuadMeshWriter::DropPillows(QuadMesh* quads) {
  std::vector<size_t> index;
  std::vector<std::vector<int>> dropped;
  const int pillows = DropPillowQuads(&quads->faces, &index, &dropped);
  if (pillows == 0) return;
  report_.pillows = pillows;
  report_.quads -= 2 * pillows;
  for (size_t& i : walks_.to_split) i = index[i];  // polygons: never dropped
  const EdgeSet kept = EdgesOf(quads->faces);
  for (const auto& [a, b] : EdgesOf(dropped))  // a set: a pillow's shared edges once
    if (!kept.count({a, b})) --quads->valence[a], --quads->valence[b];
}

// Edges of the written mesh with more than two faces.
void QuadMeshWriter::CountNonManifoldEdges(const QuadMesh& quads) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& f : quads.faces)
    for (size_t i = 0; i < f.size(); ++i) ++uses[std::minmax(f[i], f[(i + 1) % f.size()])];
  for (const auto& [edge, count] : uses) report_.non_manifold_edges += count > 2;
}

// The interior polygons of 6 to kMaxSplitCorners corners, even, that the walks found (WalkFaces)
// as quads, as a hole of that size is filled (QuadrangulatePolygon). Polygons with a boundary
// edge stay as they are: they are the cells the boundary cuts.
void QuadMeshWriter::SplitPolygons(QuadMesh* quads) {
  if (walks_.to_split.empty()) return;
  std::vector<bool> split(quads->faces.size(), false);
  for (size_t i : walks_.to_split) split[i] = true;
  EdgeSet edges = EdgesOf(quads->faces);
  std::vector<std::vector<int>> faces, polygons;
  for (size_t i = 0; i < quads->faces.size(); ++i)
    (split[i] ? polygons : faces).push_back(std::move(quads->faces[i]));
  quads->faces = std::move(faces);
  for (std::vector<int>& p : polygons) {
    if (const int added = QuadrangulatePolygon(p, quads, &edges); added > 0) {
      report_.split_quads += added;
      ++report_.split_polygons;
    } else {
      ++report_.polygons;  // no split without an edge that is there already: kept
      quads->faces.push_back(std::move(p));
    }
  }
}

// Quad vertices on no written face (the far ends of dangling lines, the corners of walks not
// written) are not written; the counts of vertices are of the mesh written, after the
// diagonals of the split polygons and filled holes.
void QuadMeshWriter::DropUnusedVertices(QuadMesh* quads) {
  std::vector<int> index(quads->vertices.size(), -1);
  for (const auto& f : quads->faces)
    for (int v : f) index[v] = 0;
  int kept = 0;
  for (size_t v = 0; v < index.size(); ++v) {
    if (index[v] < 0) continue;
    index[v] = kept;
    quads->vertices[kept] = quads->vertices[v];
    quads->valence[kept] = quads->valence[v];
    quads->mesh_vertex[kept] = quads->mesh_vertex[v];
    quads->mesh_face[kept] = quads->mesh_face[v];
    quads->on_boundary[kept] = quads->on_boundary[v];
    ++kept;
  }
  quads->vertices.resize(kept);
  quads->valence.resize(kept);
  quads->mesh_vertex.resize(kept);
  quads->mesh_face.resize(kept);
  quads->on_boundary.resize(kept);
  for (auto& f : quads->faces)
    for (int& v : f) v = index[v];
  report_.vertices = kept;
  report_.boundary_vertices = 0;
  for (int v = 0; v < kept; ++v) {
    report_.boundary_vertices += quads->on_boundary[v];
    report_.irregular_vertices += !quads->on_boundary[v] && quads->valence[v] != 4;
  }
}

}  // namespace

QuadExtractionReport ExtractQuads(const TriMesh& mesh, const Parameterization& igm,
                                  QuadMesh* quads) {
  const auto start = std::chrono::steady_clock::now();
  *quads = QuadMesh();
  QuadExtractionReport report;
  const IsoLineGraph graph = TraceIsoLineGraph(mesh, igm);
  report.open_lines = graph.open_lines;
  report.unmatched_lines = graph.unmatched_lines;
  report.boundary_crossings = graph.boundary_crossings;
  report.boundary_loops_without_vertices = graph.boundary_loops_without_vertices;
  QuadMeshWriter(graph, WalkFaces(graph, &report), &report).Write(quads);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace ipvf
