#include "quad/flip_repair.h"

#include <ceres/ceres.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <deque>

#include "cost_functions/uv_fold_term.h"
#include "integrate/param_measures.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;

// Every copy as rotation * psi(representative copy of its vertex) + offset, through the seam
// transitions of the current map (exact for it).
struct CopyFrames {
  std::vector<int> representative;  // per mesh vertex, or -1
  std::vector<Complex> rotation, offset;
};

CopyFrames ComputeCopyFrames(int num_vertices, const Parameterization& p) {
  CopyFrames out;
  const int n = static_cast<int>(p.uv.size());
  out.representative.assign(num_vertices, -1);
  out.rotation.assign(n, 0.0);
  out.offset.assign(n, 0.0);
  // Seam links between copies: g = R f + t at each endpoint.
  struct Link {
    int to;
    Complex R, t;
  };
  std::vector<std::vector<Link>> links(n);
  for (const SeamEdge& s : p.seams) {
    const Complex R = PowI(s.shift);
    for (int j = 0; j < 2; ++j) {
      const int f = s.f_side[j], g = s.g_side[j];
      if (f == g) continue;
      const Complex t = p.uv[g] - R * p.uv[f];
      links[f].push_back({g, R, t});
      links[g].push_back({f, std::conj(R), -std::conj(R) * t});  // f = R^-1 (g - t)
    }
  }
  std::vector<bool> seen(n, false);
  for (int c = 0; c < n; ++c) {
    const int v = p.vertex_of[c];
    if (seen[c]) continue;
    if (out.representative[v] < 0) out.representative[v] = c;
    seen[c] = true;
    out.rotation[c] = 1.0;
    out.offset[c] = 0.0;
    // c is psi itself; its linked copies follow.
    std::deque<int> queue = {c};
    while (!queue.empty()) {
      const int a = queue.front();
      queue.pop_front();
      for (const Link& l : links[a]) {
        if (seen[l.to]) continue;
        seen[l.to] = true;
        out.rotation[l.to] = l.R * out.rotation[a];
        out.offset[l.to] = l.R * out.offset[a] + l.t;
        queue.push_back(l.to);
      }
    }
  }
  return out;
}

}  // namespace

namespace {

// The mesh's faces as vertex triples, and the faces around every vertex.
struct Incidence {
  std::vector<std::array<int, 3>> face_vertex;
  std::vector<std::vector<int>> vertex_faces;
};

// Per vertex: its ring distance (up to `rings`) from a vertex of a folded face, or -1.
std::vector<int> RingsAroundFolds(const Incidence& in, const Parameterization& param, int rings) {
  const int nf = static_cast<int>(in.face_vertex.size());
  std::vector<int> ring(in.vertex_faces.size(), -1);
  std::deque<int> queue;
  for (int f = 0; f < nf; ++f)
    if (!(TwiceUvArea(param, param.uv, f) > 0.0))
      for (int v : in.face_vertex[f])
        if (ring[v] < 0) ring[v] = 0, queue.push_back(v);
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    if (ring[v] >= rings) continue;
    for (int f : in.vertex_faces[v])
      for (int w : in.face_vertex[f])
        if (ring[w] < 0) ring[w] = ring[v] + 1, queue.push_back(w);
  }
  return ring;
}

// One round: the UVs of the `variable` vertices (their representative copies') re-solved on the
// faces around them, the Poisson residual plus a fold penalty weighted 1x, 10x, ... until no
// face of the region is folded; written back into param.
void UnfoldRegion(const TriMesh& mesh, const MeshGeometry& geometry, const Incidence& in,
                  const CopyFrames& frames, const std::vector<bool>& variable,
                  const FlipRepairOptions& options, Parameterization* param) {
  const int nf = static_cast<int>(in.face_vertex.size());
  const int nv = static_cast<int>(in.vertex_faces.size());
  std::vector<std::array<double, 2>> psi(nv);
  std::vector<bool> in_problem(nv, false);
  double fold_scale = 1.0;
  double mean_target = 0.0;  // the region's mean target UV area (below)
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  std::vector<int> faces;
  for (int f = 0; f < nf; ++f) {
    bool touches = false;
    for (int v : in.face_vertex[f]) touches |= variable[v];
    if (!touches) continue;
    faces.push_back(f);
    UvFaceConstants c;
    Complex p[3];
    const auto q0 = mesh.point(mesh.vertex_handle(in.face_vertex[f][0]));
    for (int j = 0; j < 3; ++j) {
      const auto q = mesh.point(mesh.vertex_handle(in.face_vertex[f][j])) - q0;
      p[j] = geometry.ToLocal(f, Eigen::Vector3d(q[0], q[1], q[2]));
    }
    const double area = geometry.face_area[f], w = std::sqrt(area);
    double* blocks[3];
    for (int j = 0; j < 3; ++j) {
      // Hat-function gradient: i (p_{j+2} - p_{j+1}) / (2A), as in the integration.
      c.gradient[j] = w * Complex(0.0, 1.0) * (p[(j + 2) % 3] - p[(j + 1) % 3]) / (2.0 * area);
      const int v = in.face_vertex[f][j], copy = param->corner[f][j];
      const int rep = frames.representative[v];
      c.rotation[j] = frames.rotation[copy];
      c.offset[j] = frames.offset[copy];
      if (!in_problem[v]) {
        in_problem[v] = true;
        psi[v] = {param->uv[rep].real(), param->uv[rep].imag()};
      }
      blocks[j] = psi[v].data();
    }
    c.alpha = w * param->combed.alpha(f);
    c.beta = w * param->combed.beta(f);
    const double target =
        area * std::imag(param->combed.beta(f) * std::conj(param->combed.alpha(f)));
    c.min_area = options.min_area_fraction * std::max(target, 0.0);
    mean_target += std::max(target, 0.0);
    c.fold_scale = &fold_scale;
    problem.AddResidualBlock(UvFaceFunctor::Create(c), nullptr, blocks[0], blocks[1], blocks[2]);
  }
  for (int v = 0; v < nv; ++v)
    if (in_problem[v] && !variable[v]) problem.SetParameterBlockConstant(psi[v].data());
  // The fold residual scaled to the Poisson residual's size: a unit UV-area deficit weighs
  // like a gradient error of 1 / sqrt(mean target area); then 10x, 100x, ...
  mean_target /= std::max<size_t>(1, faces.size());
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver_options.max_num_iterations = 100;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  bool unfolded = false;
  for (int step = 0; step < 6 && !unfolded; ++step) {
    fold_scale = std::pow(10.0, step) / std::sqrt(std::max(mean_target, 1e-300));
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options, &problem, &summary);
    // Write back, then check the region's faces.
    for (int v = 0; v < nv; ++v)
      if (variable[v]) {
        const Complex z(psi[v][0], psi[v][1]);
        for (int f : in.vertex_faces[v])
          for (int j = 0; j < 3; ++j)
            if (in.face_vertex[f][j] == v) {
              const int copy = param->corner[f][j];
              param->uv[copy] = frames.rotation[copy] * z + frames.offset[copy];
            }
      }
    unfolded = true;
    for (int f : faces) unfolded &= TwiceUvArea(*param, param->uv, f) > 0.0;
  }
}

}  // namespace

FlipRepairReport RepairFlips(const TriMesh& mesh, const MeshGeometry& geometry,
                             const std::vector<bool>& fixed_vertex,
                             const FlipRepairOptions& options, Parameterization* param) {
  const auto start = std::chrono::steady_clock::now();
  FlipRepairReport report;
  const int nf = static_cast<int>(mesh.n_faces()), nv = static_cast<int>(mesh.n_vertices());
  auto count_flips = [&]() { return CountFlippedFaces(*param, param->uv); };
  report.flips_before = report.flips_after = count_flips();
  if (report.flips_before == 0) return report;

  Incidence in;
  in.face_vertex.resize(nf);
  for (const auto& fh : mesh.faces()) {
    int j = 0;
    for (const auto& vh : fh.vertices()) in.face_vertex[fh.idx()][j++] = vh.idx();
  }
  in.vertex_faces.resize(nv);
  for (int f = 0; f < nf; ++f)
    for (int v : in.face_vertex[f]) in.vertex_faces[v].push_back(f);

  for (int round = 0; round < options.rounds && report.flips_after > 0; ++round) {
    const CopyFrames frames = ComputeCopyFrames(nv, *param);
    // The region: vertices within `rings` rings of a folded face's vertices; its unknowns one UV
    // per free vertex (its representative copy's).
    const std::vector<int> ring = RingsAroundFolds(in, *param, options.rings + round);
    std::vector<bool> variable(nv, false);
    int moved = 0;
    for (int v = 0; v < nv; ++v) {
      if (ring[v] < 0 || fixed_vertex[v] || frames.representative[v] < 0) continue;
      variable[v] = true;
      ++moved;
    }
    if (moved == 0) break;
    UnfoldRegion(mesh, geometry, in, frames, variable, options, param);
    ++report.rounds;
    report.moved_vertices = std::max(report.moved_vertices, moved);
    report.flips_after = count_flips();
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace ipvf
