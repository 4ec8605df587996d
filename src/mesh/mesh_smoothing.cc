#include "mesh/mesh_smoothing.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Geometry>
#include <Eigen/SparseCore>
#include <cmath>
#include <vector>

namespace ipvf {

bool ImplicitSmoothing(const TriMesh& mesh, double t, TriMesh* smoothed, std::string* error) {
  *smoothed = mesh;
  const int n = static_cast<int>(mesh.n_vertices());
  if (n == 0 || !(t > 0.0)) return true;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(mesh.n_faces() * 9 + n);
  std::vector<double> area(n, 0.0);
  for (const auto& fh : mesh.faces()) {
    int v[3], j = 0;
    for (const auto& vh : fh.vertices()) v[j++] = vh.idx();
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) {
      const auto& q = mesh.point(mesh.vertex_handle(v[k]));
      p[k] = Eigen::Vector3d(q[0], q[1], q[2]);
    }
    const double double_area = (p[1] - p[0]).cross(p[2] - p[0]).norm();
    for (int k = 0; k < 3; ++k) area[v[k]] += double_area / 6.0;
    if (!(double_area > 0.0)) continue;
    for (int k = 0; k < 3; ++k) {
      // The angle at corner k is opposite the edge (k+1, k+2): weight cot / 2 on that edge.
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      const double cot = (p[a] - p[k]).dot(p[b] - p[k]) / double_area;
      const double w = 0.5 * cot;
      triplets.emplace_back(v[a], v[b], -w);
      triplets.emplace_back(v[b], v[a], -w);
      triplets.emplace_back(v[a], v[a], w);
      triplets.emplace_back(v[b], v[b], w);
    }
  }
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SparseMatrix<double> A = t * L;
  Eigen::MatrixXd rhs(n, 3);
  for (int i = 0; i < n; ++i) {
    // Isolated vertices keep their place (a unit mass, no Laplacian row).
    const double m = area[i] > 0.0 ? area[i] : 1.0;
    A.coeffRef(i, i) += m;
    const auto& q = mesh.point(mesh.vertex_handle(i));
    rhs.row(i) = m * Eigen::RowVector3d(q[0], q[1], q[2]);
  }
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> cholesky(A);
  if (cholesky.info() != Eigen::Success) {
    *error = "smoothing: the sparse Cholesky factorization failed";
    return false;
  }
  const Eigen::MatrixXd x = cholesky.solve(rhs);
  if (cholesky.info() != Eigen::Success || !x.allFinite()) {
    *error = "smoothing: the sparse Cholesky solve failed";
    return false;
  }
  for (int i = 0; i < n; ++i)
    smoothed->set_point(smoothed->vertex_handle(i), TriMesh::Point(x(i, 0), x(i, 1), x(i, 2)));
  return true;
}

}  // namespace ipvf
