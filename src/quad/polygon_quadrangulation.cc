#include "quad/polygon_quadrangulation.h"

#include <algorithm>
#include <cmath>

#include "quad/quad_corners.h"

namespace ipvf {

EdgeSet EdgesOf(const std::vector<std::vector<int>>& faces) {
  EdgeSet edges;
  for (const auto& f : faces)
    for (size_t i = 0; i < f.size(); ++i) edges.insert(std::minmax(f[i], f[(i + 1) % f.size()]));
  return edges;
}

int QuadrangulatePolygon(const std::vector<int>& loop, QuadMesh* quads, EdgeSet* edges) {
  const int n = static_cast<int>(loop.size());
  const Eigen::Vector3d normal = NewellNormal(quads->vertices, loop);
  auto quality = [&](int i, int a, int b, int j) {
    const std::vector<int> quad = {loop[i], loop[a], loop[b], loop[j]};
    double worst = INFINITY;
    for (int k = 0; k < 4; ++k)
      worst = std::min(worst, ScaledJacobian(quads->vertices, quad, k, normal));
    return worst;
  };
  // best[i][j]: the largest smallest scaled Jacobian of v_i..v_j (INFINITY for an edge);
  // choice[i][j]: the corners a, b of its quad on the chord.
  std::vector<std::vector<double>> best(n, std::vector<double>(n, INFINITY));
  std::vector<std::vector<std::pair<int, int>>> choice(n, std::vector<std::pair<int, int>>(n));
  for (int len = 3; len < n; len += 2)
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      best[i][j] = -INFINITY;
      if (j - i < n - 1 && edges->count(std::minmax(loop[i], loop[j]))) continue;
      for (int a = i + 1; a < j; a += 2)
        for (int b = a + 1; b < j; b += 2) {
          const double q = std::min({quality(i, a, b, j), best[i][a], best[a][b], best[b][j]});
          if (q > best[i][j]) best[i][j] = q, choice[i][j] = {a, b};
        }
    }
  if (best[0][n - 1] == -INFINITY) return 0;
  int added = 0;
  std::vector<std::pair<int, int>> todo = {{0, n - 1}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (j - i < 3) continue;
    const auto [a, b] = choice[i][j];
    quads->faces.push_back({loop[i], loop[a], loop[b], loop[j]});
    ++added;
    for (const auto& [p, q] : {std::pair{i, a}, std::pair{a, b}, std::pair{b, j}})
      if (q - p >= 3) {  // a diagonal
        ++quads->valence[loop[p]];
        ++quads->valence[loop[q]];
        edges->insert(std::minmax(loop[p], loop[q]));
        todo.push_back({p, q});
      }
  }
  return added;
}

}  // namespace ipvf
