#include "field/curl_measure.h"

#include <algorithm>
#include <cmath>

namespace ipvf {

int BestOrderPreservingShift(const Eigen::Vector3d& e, const Eigen::Vector3d& alpha_f,
                             const Eigen::Vector3d& beta_f, const Eigen::Vector3d& alpha_g,
                             const Eigen::Vector3d& beta_g, double* curl) {
  const double xf[2] = {alpha_f.dot(e), beta_f.dot(e)};
  const double xg[4] = {alpha_g.dot(e), beta_g.dot(e), -alpha_g.dot(e), -beta_g.dot(e)};
  int best_k = 0;
  double best = INFINITY;
  for (int k = 0; k < 4; ++k) {
    const double c = std::max(std::fabs(xf[0] - xg[k]), std::fabs(xf[1] - xg[(k + 1) % 4]));
    if (c < best) {
      best = c;
      best_k = k;
    }
  }
  *curl = best;
  return best_k;
}

Eigen::Vector3d EdgeDirection(const TriMesh& mesh, const InteriorEdge& edge) {
  const auto p0 = mesh.point(mesh.vertex_handle(edge.v0));
  const auto p1 = mesh.point(mesh.vertex_handle(edge.v1));
  return Eigen::Vector3d(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]).normalized();
}

namespace {

// Per interior edge, edge_curl(edge) over the field's mean length.
template <typename EdgeCurl>
std::vector<double> RelativeCurl(const MeshGeometry& geometry, const FrameField& field,
                                 const EdgeCurl& edge_curl) {
  const double mean_length = field.MeanLength();
  const double inv = mean_length > 0.0 ? 1.0 / mean_length : 1.0;
  std::vector<double> curl(geometry.interior_edges.size(), 0.0);
  for (size_t i = 0; i < geometry.interior_edges.size(); ++i)
    curl[i] = edge_curl(geometry.interior_edges[i]) * inv;
  return curl;
}

}  // namespace

std::vector<double> OrderPreservingCurl(const TriMesh& mesh, const MeshGeometry& geometry,
                                        const FrameField& field) {
  return RelativeCurl(geometry, field, [&](const InteriorEdge& edge) {
    double c = 0.0;
    BestOrderPreservingShift(
        EdgeDirection(mesh, edge), geometry.ToWorld(edge.f, field.alpha(edge.f)),
        geometry.ToWorld(edge.f, field.beta(edge.f)), geometry.ToWorld(edge.g, field.alpha(edge.g)),
        geometry.ToWorld(edge.g, field.beta(edge.g)), &c);
    return c;
  });
}

std::vector<double> SixFieldCurl(const TriMesh& mesh, const MeshGeometry& geometry,
                                 const FrameField& field) {
  return RelativeCurl(geometry, field, [&](const InteriorEdge& edge) {
    const Eigen::Vector3d e = EdgeDirection(mesh, edge);
    Eigen::Vector3d vf[6], vg[6];
    for (int j = 0; j < 6; ++j) {
      vf[j] = geometry.ToWorld(edge.f, SixFieldVector(field, edge.f, j));
      vg[j] = geometry.ToWorld(edge.g, SixFieldVector(field, edge.g, j));
    }
    double best = INFINITY;
    for (int k = 0; k < 6; ++k) {
      double worst = 0.0;
      for (int j = 0; j < 3; ++j)  // j + 3 is -(j): the same projection
        worst = std::max(worst, std::abs((vf[j] - vg[(j + k) % 6]).dot(e)));
      best = std::min(best, worst);
    }
    return best;
  });
}

CurlStats SummarizeCurl(const MeshGeometry& geometry, const std::vector<double>& curl,
                        const std::vector<bool>& constrained) {
  CurlStats s;
  s.num_edges = static_cast<int>(curl.size());
  double sum = 0.0, sum_u = 0.0;
  int count_u = 0;
  for (size_t i = 0; i < curl.size(); ++i) {
    const InteriorEdge& edge = geometry.interior_edges[i];
    sum += curl[i];
    if (curl[i] > s.max || s.argmax_edge < 0) {
      s.max = curl[i];
      s.argmax_edge = edge.edge_index;
    }
    const bool both = !constrained.empty() && constrained[edge.f] && constrained[edge.g];
    if (!both) {
      sum_u += curl[i];
      ++count_u;
      s.max_unconstrained_pairs = std::max(s.max_unconstrained_pairs, curl[i]);
    }
  }
  if (!curl.empty()) s.mean = sum / curl.size();
  if (count_u > 0) s.mean_unconstrained_pairs = sum_u / count_u;
  return s;
}

}  // namespace ipvf
