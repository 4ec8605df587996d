#include "quad/quad_defects.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <map>
#include <utility>

namespace ipvf {

const char* Name(QuadDefect::Kind kind) {
  switch (kind) {
    case QuadDefect::Kind::kHoleEdge:
      return "hole_edge";
    case QuadDefect::Kind::kInteriorPolygon:
      return "interior_polygon";
    case QuadDefect::Kind::kNonManifoldEdge:
      return "non_manifold_edge";
    case QuadDefect::Kind::kInvertedQuad:
      return "inverted_quad";
  }
  return "";
}

double MinScaledJacobian(const std::vector<Eigen::Vector3d>& corners) {
  const size_t n = corners.size();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // Newell's
  for (size_t i = 0; i < n; ++i) normal += corners[i].cross(corners[(i + 1) % n]);
  if (!(normal.norm() > 0.0)) return 0.0;
  normal.normalize();
  double smallest = 1.0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d e1 = corners[(i + 1) % n] - corners[i];
    const Eigen::Vector3d e2 = corners[(i + n - 1) % n] - corners[i];
    const double lengths = e1.norm() * e2.norm();
    smallest = std::min(smallest, lengths > 0.0 ? e1.cross(e2).dot(normal) / lengths : 0.0);
  }
  return smallest;
}

QuadDefects MeasureQuadDefects(const QuadMesh& quads, int input_euler_characteristic) {
  QuadDefects d;
  d.input_euler_characteristic = input_euler_characteristic;
  d.empty = quads.faces.empty();
  // Per undirected edge: the faces that use it.
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (size_t f = 0; f < quads.faces.size(); ++f) {
    const std::vector<int>& face = quads.faces[f];
    for (size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(f));
    }
  }
  auto on_boundary = [&](int v) {
    return v < static_cast<int>(quads.on_boundary.size()) && quads.on_boundary[v];
  };
  // Vertices on no face (none are written, but count only those used).
  std::vector<bool> used(quads.vertices.size(), false);
  for (const std::vector<int>& face : quads.faces)
    for (int v : face) used[v] = true;
  d.euler_characteristic = static_cast<int>(std::count(used.begin(), used.end(), true)) -
                           static_cast<int>(edge_faces.size()) +
                           static_cast<int>(quads.faces.size());
  std::vector<bool> touches_boundary(quads.faces.size(), false);
  for (const auto& [edge, faces] : edge_faces) {
    const Eigen::Vector3d mid = 0.5 * (quads.vertices[edge.first] + quads.vertices[edge.second]);
    if (faces.size() > 2) {
      ++d.non_manifold_edges;
      d.where.push_back({QuadDefect::Kind::kNonManifoldEdge, mid});
    } else if (faces.size() == 1) {
      if (on_boundary(edge.first) && on_boundary(edge.second)) {
        touches_boundary[faces[0]] = true;
      } else {
        ++d.hole_edges;
        d.where.push_back({QuadDefect::Kind::kHoleEdge, mid});
      }
    }
  }
  for (size_t f = 0; f < quads.faces.size(); ++f) {
    std::vector<Eigen::Vector3d> corners;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int v : quads.faces[f]) {
      corners.push_back(quads.vertices[v]);
      centroid += quads.vertices[v];
    }
    centroid /= static_cast<double>(corners.size());
    if (corners.size() != 4) {
      if (touches_boundary[f]) {
        ++d.boundary_polygons;
      } else {
        ++d.interior_polygons;
        d.where.push_back({QuadDefect::Kind::kInteriorPolygon, centroid});
      }
      continue;
    }
    const double sj = MinScaledJacobian(corners);
    d.min_scaled_jacobian = std::min(d.min_scaled_jacobian, sj);
    if (sj <= 0.0) {
      ++d.inverted_quads;
      d.where.push_back({QuadDefect::Kind::kInvertedQuad, centroid, sj});
    }
  }
  return d;
}

}  // namespace ipvf
