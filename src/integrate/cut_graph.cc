#include "integrate/cut_graph.h"

#include <algorithm>
#include <functional>
#include <limits>

#include "mesh/edge_paths.h"

namespace ipvf {

CutGraph ComputeCutGraph(const TriMesh& mesh, const std::vector<int>& singular_vertices) {
  const int num_edges = static_cast<int>(mesh.n_edges());
  const int num_vertices = static_cast<int>(mesh.n_vertices());

  // 1. Dual spanning tree.
  std::vector<bool> tree(num_edges, false);
  TraverseFaces(
      mesh, [](int) { return true; },
      [&](int, TriMesh::HalfedgeHandle from, int) {
        if (from.is_valid()) tree[mesh.edge_handle(from).idx()] = true;
      });

  // 2. The complement graph, pruned.
  std::vector<bool> in_graph(num_edges, false);
  std::vector<int> degree(num_vertices, 0);
  for (const auto& eh : mesh.edges()) {
    if (tree[eh.idx()]) continue;
    in_graph[eh.idx()] = true;
    ++degree[eh.v0().idx()];
    ++degree[eh.v1().idx()];
  }
  std::vector<int> leaves;
  for (int v = 0; v < num_vertices; ++v)
    if (degree[v] == 1) leaves.push_back(v);
  while (!leaves.empty()) {
    const auto vh = OpenMesh::make_smart(mesh.vertex_handle(leaves.back()), mesh);
    leaves.pop_back();
    if (degree[vh.idx()] != 1) continue;
    for (const auto& eh : vh.edges()) {
      if (!in_graph[eh.idx()]) continue;
      in_graph[eh.idx()] = false;
      degree[vh.idx()] = 0;
      const int other = eh.v0().idx() == vh.idx() ? eh.v1().idx() : eh.v0().idx();
      if (--degree[other] == 1) leaves.push_back(other);
      break;
    }
  }

  // 3. Join the singularities by shortest paths.
  std::vector<bool> on_cut(num_vertices, false);
  for (int v = 0; v < num_vertices; ++v) on_cut[v] = degree[v] > 0;
  for (const auto& vh : mesh.vertices())
    if (vh.is_boundary()) on_cut[vh.idx()] = true;
  std::vector<int> component(num_vertices, -1);  // vertex components, for seeding
  {
    int c = 0;
    for (const auto& seed : mesh.vertices()) {
      if (component[seed.idx()] >= 0) continue;
      std::vector<int> stack = {seed.idx()};
      component[seed.idx()] = c;
      while (!stack.empty()) {
        const auto vh = OpenMesh::make_smart(mesh.vertex_handle(stack.back()), mesh);
        stack.pop_back();
        for (const auto& wh : vh.vertices())
          if (component[wh.idx()] < 0) {
            component[wh.idx()] = c;
            stack.push_back(wh.idx());
          }
      }
      ++c;
    }
    std::vector<bool> component_has_cut(c, false);
    for (int v = 0; v < num_vertices; ++v)
      if (on_cut[v]) component_has_cut[component[v]] = true;
    for (int s : singular_vertices)
      if (!component_has_cut[component[s]]) {
        on_cut[s] = true;
        component_has_cut[component[s]] = true;
      }
  }
  std::vector<double> distance(num_vertices, std::numeric_limits<double>::infinity());
  std::vector<int> parent_edge(num_vertices, -1);
  std::vector<int> sources;
  for (int v = 0; v < num_vertices; ++v)
    if (on_cut[v]) sources.push_back(v);
  EdgePathDistances(mesh, sources, std::numeric_limits<double>::infinity(), &distance, nullptr,
                    &parent_edge);
  std::vector<int> order = singular_vertices;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return distance[a] < distance[b]; });
  std::vector<bool> seam_path(num_edges, false);
  for (int s : order) {
    int v = s;
    while (!on_cut[v] && parent_edge[v] >= 0) {
      on_cut[v] = true;
      const auto eh = OpenMesh::make_smart(mesh.edge_handle(parent_edge[v]), mesh);
      seam_path[eh.idx()] = true;
      v = eh.v0().idx() == v ? eh.v1().idx() : eh.v0().idx();
    }
  }

  CutGraph cut;
  cut.seam.assign(num_edges, false);
  for (const auto& eh : mesh.edges()) {
    if (eh.is_boundary() || !(in_graph[eh.idx()] || seam_path[eh.idx()])) continue;
    cut.seam[eh.idx()] = true;
    ++cut.num_seam_edges;
    cut.length += mesh.calc_edge_length(eh);
  }
  return cut;
}

}  // namespace ipvf
