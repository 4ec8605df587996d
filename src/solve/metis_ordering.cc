#include "solve/metis_ordering.h"

#include <metis.h>

namespace ipvf {

bool NestedDissectionOrder(const MeshGeometry& geometry, std::vector<int>* position,
                           std::string* error) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(geometry.interior_edges.size());
  for (const InteriorEdge& e : geometry.interior_edges) edges.push_back({e.f, e.g});
  return NestedDissectionOrder(geometry.num_faces(), edges, position, error);
}

bool NestedDissectionOrder(int n, const std::vector<std::pair<int, int>>& edges,
                           std::vector<int>* position, std::string* error) {
  std::vector<idx_t> degree(n + 1, 0);
  for (const auto& [f, g] : edges) {
    ++degree[f + 1];
    ++degree[g + 1];
  }
  std::vector<idx_t> xadj(n + 1, 0);
  for (int f = 0; f < n; ++f) xadj[f + 1] = xadj[f] + degree[f + 1];
  std::vector<idx_t> adjncy(xadj[n]), fill(xadj.begin(), xadj.end() - 1);
  for (const auto& [f, g] : edges) {
    adjncy[fill[f]++] = g;
    adjncy[fill[g]++] = f;
  }
  idx_t nvtxs = n;
  std::vector<idx_t> perm(n), iperm(n);
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  if (n == 0) return true;
  const int status =
      METIS_NodeND(&nvtxs, xadj.data(), adjncy.data(), nullptr, options, perm.data(), iperm.data());
  if (status != METIS_OK) {
    *error = "METIS_NodeND failed (status " + std::to_string(status) + ")";
    return false;
  }
  position->assign(iperm.begin(), iperm.end());
  return true;
}

}  // namespace ipvf
