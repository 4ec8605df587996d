#include "mesh/edge_paths.h"

#include <cmath>
#include <functional>
#include <queue>
#include <utility>

namespace ipvf {

void EdgePathDistances(const TriMesh& mesh, const std::vector<int>& sources, double limit,
                       std::vector<double>* dist, std::vector<int>* touched,
                       std::vector<int>* parent_edge) {
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int s : sources) {
    if (touched && std::isinf((*dist)[s])) touched->push_back(s);
    (*dist)[s] = 0.0;
    queue.emplace(0.0, s);
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > (*dist)[v]) continue;
    for (const auto& h : mesh.voh_range(mesh.vertex_handle(v))) {
      const int w = h.to().idx();
      const double nd = d + mesh.calc_edge_length(h);
      if (nd > limit || nd >= (*dist)[w]) continue;
      if (touched && std::isinf((*dist)[w])) touched->push_back(w);
      (*dist)[w] = nd;
      if (parent_edge) (*parent_edge)[w] = h.edge().idx();
      queue.emplace(nd, w);
    }
  }
}

}  // namespace ipvf
