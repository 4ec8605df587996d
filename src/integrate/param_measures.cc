#include "integrate/param_measures.h"

#include <algorithm>
#include <cmath>

namespace ipvf {

ParamMeasures MeasureParameterization(const TriMesh& mesh, const MeshGeometry& geometry,
                                      const Parameterization& param) {
  ParamMeasures m;
  m.face_poisson_error.assign(mesh.n_faces(), 0.0);
  m.face_flipped.assign(mesh.n_faces(), false);
  double uv_edge_sum = 0.0;
  int uv_edges = 0;
  for (const auto& fh : mesh.faces()) {
    const int f = fh.idx();
    Eigen::Vector3d P[3];
    std::complex<double> uv[3];
    int j = 0;
    for (const auto& vh : fh.vertices()) {
      const auto& q = mesh.point(vh);
      P[j] = Eigen::Vector3d(q[0], q[1], q[2]);
      uv[j] = param.uv[param.corner[f][j]];
      ++j;
    }
    if (!(TwiceUvArea(param, param.uv, f) > 0.0)) {
      if (m.flipped_faces == 0) m.first_flipped_face = f;
      ++m.flipped_faces;
      m.face_flipped[f] = true;
    }
    for (int k = 0; k < 3; ++k) uv_edge_sum += std::abs(uv[(k + 1) % 3] - uv[k]);
    uv_edges += 3;
    // 3-D gradients of the piecewise-linear u and v: sum_k h_k (n x e_k) / (2A).
    const Eigen::Vector3d cross = (P[1] - P[0]).cross(P[2] - P[0]);
    const double twice_area = cross.norm();
    const Eigen::Vector3d n = cross / twice_area;
    Eigen::Vector3d grad_u = Eigen::Vector3d::Zero(), grad_v = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d g = n.cross(P[(k + 2) % 3] - P[(k + 1) % 3]) / twice_area;
      grad_u += uv[k].real() * g;
      grad_v += uv[k].imag() * g;
    }
    const Eigen::Vector3d a = geometry.ToWorld(f, param.combed.alpha(f));
    const Eigen::Vector3d b = geometry.ToWorld(f, param.combed.beta(f));
    const double e = ((grad_u - a).norm() + (grad_v - b).norm()) / (a.norm() + b.norm());
    m.poisson_mean += e;
    m.poisson_max = std::max(m.poisson_max, e);
    m.face_poisson_error[f] = e;
  }
  if (mesh.n_faces() > 0) m.poisson_mean /= mesh.n_faces();
  for (const SeamEdge& s : param.seams) {
    const std::complex<double> df = param.uv[s.f_side[1]] - param.uv[s.f_side[0]];
    const std::complex<double> dg = param.uv[s.g_side[1]] - param.uv[s.g_side[0]];
    m.seam_mismatch = std::max(m.seam_mismatch, std::abs(dg - SeamRotation(param.n, s.shift) * df));
  }
  const double mean_uv_edge = uv_edges > 0 ? uv_edge_sum / uv_edges : 0.0;
  m.seam_mismatch_relative = mean_uv_edge > 0.0 ? m.seam_mismatch / mean_uv_edge : 0.0;
  return m;
}

}  // namespace ipvf
