#include "quad/quad_relaxation.h"

#include <glog/logging.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "mesh/closest_point.h"
#include "quad/quad_corners.h"

namespace ipvf {
namespace {

using Vec3 = Eigen::Vector3d;

// The input surface: triangles, their normals and the faces around each vertex, for the
// local closest-point walk.
class Surface {
 public:
  explicit Surface(const TriMesh& mesh) : mesh_(mesh) {
    triangles_.resize(mesh.n_faces());
    normals_.resize(mesh.n_faces());
    for (const auto& fh : mesh.faces()) {
      triangles_[fh.idx()] = FaceTriangle(mesh, fh.idx());
      const Triangle3& t = triangles_[fh.idx()];
      const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
      normals_[fh.idx()] = n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::Zero();
    }
  }
  const Vec3& Normal(int face) const { return normals_[face]; }

  // The closest point of the surface to p near `*face`: the closest over the faces around the
  // three corners of *face, repeated from the new face until it stays (a walk; moves are a
  // fraction of a quad edge, so a few steps).
  Vec3 Project(const Vec3& p, int* face) const {
    Vec3 best = ClosestPoint(p, triangles_[*face]);
    double best_d2 = (best - p).squaredNorm();
    for (int step = 0; step < 32; ++step) {
      int next = *face;
      for (const auto& vh : OpenMesh::make_smart(mesh_.face_handle(*face), mesh_).vertices())
        for (const auto& gh : vh.faces()) {
          const Vec3 q = ClosestPoint(p, triangles_[gh.idx()]);
          const double d2 = (q - p).squaredNorm();
          if (d2 < best_d2) best = q, best_d2 = d2, next = gh.idx();
        }
      if (next == *face) break;
      *face = next;
    }
    return best;
  }

 private:
  const TriMesh& mesh_;
  std::vector<Triangle3> triangles_;
  std::vector<Vec3> normals_;
};

// One corner of a face at a vertex: the face and the corner's position in it.
struct Corner {
  int face, index;
};

// |corner angle - 90 deg| (90 for a zero edge), as benchmarks/quad_quality measures it.
double AngleDeviation(const std::vector<Vec3>& x, const std::vector<int>& f, int k) {
  Vec3 e1, e2;
  CornerEdges(x, f, k, &e1, &e2);
  if (e1.norm() == 0.0 || e2.norm() == 0.0) return 90.0;
  return std::abs(std::atan2(e1.cross(e2).norm(), e1.dot(e2)) * 180.0 / M_PI - 90.0);
}

// The relaxation's cost of a corner: cos^2 of its angle, (e1 . e2)^2 / (|e1|^2 |e2|^2); 0 at a
// right angle and growing monotonically with |angle - 90 deg| (1 for a zero edge). No
// trigonometry: the cost is evaluated six times per move.
double CornerCost(const std::vector<Vec3>& x, const std::vector<int>& f, int k) {
  Vec3 e1, e2;
  CornerEdges(x, f, k, &e1, &e2);
  const double l = e1.squaredNorm() * e2.squaredNorm();
  const double d = e1.dot(e2);
  return l > 0.0 ? d * d / l : 1.0;
}

class Relaxer {
 public:
  Relaxer(const TriMesh& mesh, const std::vector<bool>& feature_edge,
          const QuadRelaxOptions& options, QuadMesh* quads)
      : mesh_(mesh), surface_(mesh), options_(options), quads_(*quads), x_(quads->vertices) {
    CHECK_EQ(quads_.mesh_face.size(), quads_.vertices.size());
    CHECK_EQ(quads_.mesh_vertex.size(), quads_.vertices.size());
    CHECK_EQ(quads_.on_boundary.size(), quads_.vertices.size());
    corners_.resize(x_.size());
    for (int fi = 0; fi < static_cast<int>(quads_.faces.size()); ++fi)
      for (int k = 0; k < static_cast<int>(quads_.faces[fi].size()); ++k)
        corners_[quads_.faces[fi][k]].push_back({fi, k});
    free_.assign(x_.size(), false);
    for (size_t v = 0; v < x_.size(); ++v)
      free_[v] =
          !quads_.on_boundary[v] && !OnFeatureCurve(mesh, feature_edge, quads_, v) && ClosesFan(v);
  }

  QuadRelaxReport Run() {
    QuadRelaxReport report;
    for (bool f : free_) (f ? report.free_vertices : report.fixed_vertices)++;
    Measure(&report.angle_deviation_before, &report.min_scaled_jacobian_before);
    double cost = TotalAngleCost();
    for (int sweep = 0; sweep < options_.sweeps; ++sweep) {
      ++report.sweeps;
      long accepted = 0;
      double decrease = 0.0;  // of the total cost: a move changes only the corners around v
      for (size_t v = 0; v < x_.size(); ++v) {
        if (!free_[v]) continue;
        const double lowered = Move(static_cast<int>(v));
        if (lowered > 0.0) {
          ++accepted;
          decrease += lowered;
        } else {
          ++report.rejected_moves;
        }
      }
      report.accepted_moves += accepted;
      if (accepted == 0 || decrease < options_.min_sweep_decrease * cost) break;
      cost -= decrease;
    }
    Measure(&report.angle_deviation_after, &report.min_scaled_jacobian_after);
    quads_.vertices = x_;
    return report;
  }

 private:
  // Every edge v-n is shared by exactly two faces around v, so the faces close a disk.
  bool ClosesFan(size_t v) const {
    if (corners_[v].size() < 3) return false;
    std::vector<int> ends;
    for (const Corner& c : corners_[v]) {
      const auto& f = quads_.faces[c.face];
      const int m = static_cast<int>(f.size());
      ends.push_back(f[(c.index + 1) % m]);
      ends.push_back(f[(c.index + m - 1) % m]);
    }
    std::sort(ends.begin(), ends.end());
    for (size_t i = 0; i < ends.size(); i += 2)
      if (i + 1 >= ends.size() || ends[i] != ends[i + 1] ||
          (i + 2 < ends.size() && ends[i + 2] == ends[i]))
        return false;
    return true;
  }

  // The smallest scaled Jacobian over the corners of the faces around v, each corner measured
  // against the surface normal under it and against its face's own (Newell) normal: a quad
  // across a crease can be unfolded on the surface and still twisted in its own plane.
  double WorstAround(int v) const {
    double worst = std::numeric_limits<double>::infinity();
    for (const Corner& c : corners_[v]) {
      const auto& f = quads_.faces[c.face];
      const Vec3 newell = NewellNormal(x_, f);
      for (int k = 0; k < static_cast<int>(f.size()); ++k)
        worst = std::min(worst, CornerJacobian(f, k, newell));
    }
    return worst;
  }

  // A corner's scaled Jacobian, the smaller against the face's Newell normal and against the
  // surface normal under the corner.
  double CornerJacobian(const std::vector<int>& f, int k, const Vec3& newell) const {
    return std::min(ScaledJacobian(x_, f, k, newell),
                    ScaledJacobian(x_, f, k, surface_.Normal(quads_.mesh_face[f[k]])));
  }

  double TotalAngleCost() const {
    double cost = 0.0;
    for (const auto& f : quads_.faces)
      for (int k = 0; k < static_cast<int>(f.size()); ++k) cost += CornerCost(x_, f, k);
    return cost;
  }

  // The cost of the corners that depend on v: in each face around v, v's corner and its two
  // neighbours' (a move changes no other corner, so only differences of this are meaningful).
  double AngleCostAround(int v) const {
    double cost = 0.0;
    for (const Corner& c : corners_[v]) {
      const auto& f = quads_.faces[c.face];
      const int m = static_cast<int>(f.size());
      for (int d = m - 1; d <= m + 1; ++d) cost += CornerCost(x_, f, (c.index + d) % m);
    }
    return cost;
  }

  // Moves v to old + step (projected to the surface) if that lowers the angle cost around v
  // and keeps the scaled Jacobians (see the header), and returns by how much the cost fell;
  // else puts it back and returns 0. *worst_before is the smallest scaled Jacobian around v at
  // `old`, NaN until needed: worst >= min(worst_before, threshold) holds at once when
  // worst >= threshold, as it does for most moves, so it is measured only otherwise.
  double TryStep(int v, const Vec3& old, int old_face, const Vec3& step, double* worst_before,
                 double cost_before) {
    int face = old_face;
    const Vec3 trial = surface_.Project(old + step, &face);
    x_[v] = trial;
    quads_.mesh_face[v] = face;
    const double worst = WorstAround(v);
    bool keep = std::isfinite(worst) && worst >= options_.min_scaled_jacobian;
    if (std::isfinite(worst) && !keep) {
      if (std::isnan(*worst_before)) {
        x_[v] = old;
        quads_.mesh_face[v] = old_face;
        *worst_before = WorstAround(v);
        x_[v] = trial;
        quads_.mesh_face[v] = face;
      }
      keep = worst >= *worst_before;
    }
    if (keep) {
      const double cost = AngleCostAround(v);
      if (cost < cost_before * (1.0 - 1e-9)) return cost_before - cost;
    }
    x_[v] = old;
    quads_.mesh_face[v] = old_face;
    return 0.0;
  }

  // One Newton step on the angle cost around v, in the tangent plane at v, with the gradient
  // and Hessian from differences (steepest descent where the Hessian is not positive
  // definite), backtracked. Returns by how much the angle cost around v fell (0: not moved).
  double Move(int v) {
    const Vec3 old = x_[v];
    const int old_face = quads_.mesh_face[v];
    const double cost_before = AngleCostAround(v);
    double worst_before = std::numeric_limits<double>::quiet_NaN();  // TryStep measures it
    const Vec3 n = surface_.Normal(old_face);
    if (n.isZero()) return 0.0;
    const Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    double scale = 0.0;
    for (const Corner& c : corners_[v]) {
      const auto& f = quads_.faces[c.face];
      scale += (x_[f[(c.index + 1) % f.size()]] - old).norm();
    }
    scale /= static_cast<double>(corners_[v].size());
    // The cost as a function of the offset (a, b) along t1, t2; its gradient and Hessian by
    // differences with step h.
    auto cost_at = [&](double a, double b) {
      x_[v] = old + a * t1 + b * t2;
      return AngleCostAround(v);
    };
    const double h = 1e-3 * scale;
    const double c0 = cost_before, cx = cost_at(h, 0.0), cmx = cost_at(-h, 0.0);
    const double cy = cost_at(0.0, h), cmy = cost_at(0.0, -h), cxy = cost_at(h, h);
    x_[v] = old;
    const Eigen::Vector2d gradient((cx - cmx) / (2.0 * h), (cy - cmy) / (2.0 * h));
    if (!(gradient.norm() > 0.0)) return 0.0;
    Eigen::Matrix2d hessian;
    hessian(0, 0) = (cx - 2.0 * c0 + cmx) / (h * h);
    hessian(1, 1) = (cy - 2.0 * c0 + cmy) / (h * h);
    hessian(0, 1) = hessian(1, 0) = (cxy - cx - cy + c0) / (h * h);
    // Newton's step where the Hessian is positive definite (the local minimum of the cost's
    // quadratic model), else steepest descent; at most a third of the mean edge, backtracked.
    Eigen::Vector2d step = -gradient.normalized() * 0.1 * scale;
    if (hessian.determinant() > 0.0 && hessian(0, 0) > 0.0) step = -hessian.inverse() * gradient;
    if (step.norm() > scale / 3.0) step *= scale / 3.0 / step.norm();
    for (double t = 1.0; t >= 1e-2; t *= 0.5) {
      const double lowered = TryStep(v, old, old_face, t * (step.x() * t1 + step.y() * t2),
                                     &worst_before, cost_before);
      if (lowered > 0.0) return lowered;
    }
    return 0.0;
  }

  void Measure(double* angle_mean, double* jacobian_min) const {
    double sum = 0.0, worst = std::numeric_limits<double>::infinity();
    long corners = 0;
    for (const auto& f : quads_.faces) {
      if (f.size() != 4) continue;
      const Vec3 newell = NewellNormal(x_, f);
      for (int k = 0; k < 4; ++k) {
        sum += AngleDeviation(x_, f, k);
        worst = std::min(worst, CornerJacobian(f, k, newell));
        ++corners;
      }
    }
    *angle_mean = corners > 0 ? sum / corners : 0.0;
    *jacobian_min = corners > 0 ? worst : 0.0;
  }

  const TriMesh& mesh_;
  const Surface surface_;
  const QuadRelaxOptions& options_;
  QuadMesh& quads_;
  std::vector<Vec3> x_;
  std::vector<std::vector<Corner>> corners_;
  std::vector<bool> free_;
};

}  // namespace

bool OnFeatureCurve(const TriMesh& mesh, const std::vector<bool>& feature_edge,
                    const QuadMesh& quads, size_t v) {
  if (feature_edge.empty()) return false;
  if (quads.mesh_vertex[v] >= 0) {
    for (const auto& eh :
         OpenMesh::make_smart(mesh.vertex_handle(quads.mesh_vertex[v]), mesh).edges())
      if (feature_edge[eh.idx()]) return true;
    return false;
  }
  const Vec3& x = quads.vertices[v];
  const auto fh = OpenMesh::make_smart(mesh.face_handle(quads.mesh_face[v]), mesh);
  const double tol = 1e-9 * (x.norm() + 1.0);
  for (const auto& heh : fh.halfedges()) {
    if (!feature_edge[heh.edge().idx()]) continue;
    const auto& a = mesh.point(heh.from());
    const auto& b = mesh.point(heh.to());
    const Vec3 pa(a[0], a[1], a[2]), pb(b[0], b[1], b[2]);
    const Vec3 q = pa + (x - pa).dot(pb - pa) / (pb - pa).squaredNorm() * (pb - pa);
    if ((q - x).norm() <= tol + 1e-7 * (pb - pa).norm()) return true;
  }
  return false;
}

QuadRelaxReport RelaxQuads(const TriMesh& mesh, const std::vector<bool>& feature_edge,
                           const QuadRelaxOptions& options, QuadMesh* quads) {
  const auto start = std::chrono::steady_clock::now();
  QuadRelaxReport report = Relaxer(mesh, feature_edge, options, quads).Run();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace ipvf
