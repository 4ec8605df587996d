#include "mesh/triangle_grid.h"

#include <algorithm>
#include <cmath>

namespace ipvf {

TriangleGrid::TriangleGrid(const TriMesh& mesh) {
  triangles_.reserve(mesh.n_faces());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  double edge_sum = 0.0;
  for (const auto& fh : mesh.faces()) {
    const Triangle3 t = FaceTriangle(mesh, fh.idx());
    for (const auto& p : t) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    edge_sum += (t[1] - t[0]).norm() + (t[2] - t[1]).norm() + (t[0] - t[2]).norm();
    triangles_.push_back(t);
  }
  const long n = static_cast<long>(triangles_.size());
  if (n == 0) return;
  origin_ = lo;
  // Cells of about two mean edge lengths, but no more cells than 4 per triangle (a surface
  // fills few of the cells of its bounding box).
  const Eigen::Vector3d extent = (hi - lo).cwiseMax(1e-12);
  const double volume_cell = std::cbrt(extent.prod() / (4.0 * static_cast<double>(n)));
  cell_ = std::max({2.0 * edge_sum / (3.0 * static_cast<double>(n)), volume_cell, 1e-12});
  for (int a = 0; a < 3; ++a)
    dims_[a] = std::max(1L, static_cast<long>(std::ceil(extent[a] / cell_)));
  auto clamp_cell = [&](double x, int a) {
    return std::clamp(static_cast<long>(std::floor((x - origin_[a]) / cell_)), 0L, dims_[a] - 1);
  };
  // (cell, face) pairs, then compressed rows.
  std::vector<std::pair<long, int>> pairs;
  for (int f = 0; f < n; ++f) {
    const Triangle3& t = triangles_[f];
    long b[3][2];
    for (int a = 0; a < 3; ++a) {
      const double mn = std::min({t[0][a], t[1][a], t[2][a]});
      const double mx = std::max({t[0][a], t[1][a], t[2][a]});
      b[a][0] = clamp_cell(mn, a);
      b[a][1] = clamp_cell(mx, a);
    }
    for (long z = b[2][0]; z <= b[2][1]; ++z)
      for (long y = b[1][0]; y <= b[1][1]; ++y)
        for (long x = b[0][0]; x <= b[0][1]; ++x) pairs.emplace_back(CellIndex(x, y, z), f);
  }
  std::sort(pairs.begin(), pairs.end());
  const long cells = dims_[0] * dims_[1] * dims_[2];
  offsets_.assign(cells + 1, 0);
  faces_.reserve(pairs.size());
  for (const auto& [c, f] : pairs) {
    ++offsets_[c + 1];
    faces_.push_back(f);
  }
  for (long c = 0; c < cells; ++c) offsets_[c + 1] += offsets_[c];
}

TriangleGrid::Hit TriangleGrid::Closest(const Eigen::Vector3d& p) const {
  Hit best;
  if (triangles_.empty()) return best;
  best.squared_distance = INFINITY;
  long c[3];
  for (int a = 0; a < 3; ++a)
    c[a] = std::clamp(static_cast<long>(std::floor((p[a] - origin_[a]) / cell_)), 0L, dims_[a] - 1);
  // The distance from p to the grid box. For a point q of the box and p' the point of the box
  // closest to p (in the clamped cell), |p - q|^2 >= |p - p'|^2 + |p' - q|^2 (the box is convex).
  const Eigen::Vector3d box_hi = origin_ + cell_ * Eigen::Vector3d(dims_[0], dims_[1], dims_[2]);
  const double outside = (p - p.cwiseMax(origin_).cwiseMin(box_hi)).norm();
  const long max_ring = std::max({dims_[0], dims_[1], dims_[2]});
  auto visit = [&](long x, long y, long z) {
    const long cell = CellIndex(x, y, z);
    for (int k = offsets_[cell]; k < offsets_[cell + 1]; ++k) {
      const int f = faces_[k];
      const Eigen::Vector3d q = ClosestPoint(p, triangles_[f]);
      const double d = (q - p).squaredNorm();
      if (d < best.squared_distance || (d == best.squared_distance && f < best.face)) {
        best.face = f;
        best.point = q;
        best.squared_distance = d;
      }
    }
  };
  for (long r = 0; r <= max_ring; ++r) {
    // The shell of cells at Chebyshev distance r from c, inside the grid.
    for (long z = std::max(0L, c[2] - r); z <= std::min(dims_[2] - 1, c[2] + r); ++z)
      for (long y = std::max(0L, c[1] - r); y <= std::min(dims_[1] - 1, c[1] + r); ++y) {
        const bool face_zy = std::abs(z - c[2]) == r || std::abs(y - c[1]) == r;
        if (face_zy) {
          for (long x = std::max(0L, c[0] - r); x <= std::min(dims_[0] - 1, c[0] + r); ++x)
            visit(x, y, z);
        } else {
          if (c[0] - r >= 0) visit(c[0] - r, y, z);
          if (r > 0 && c[0] + r < dims_[0]) visit(c[0] + r, y, z);
        }
      }
    // Every cell not visited yet is at least r cells from c's cell: farther than r * cell_
    // from p' (above).
    const double ring = static_cast<double>(r) * cell_;
    if (best.face >= 0 && best.squared_distance <= outside * outside + ring * ring) break;
  }
  return best;
}

}  // namespace ipvf
