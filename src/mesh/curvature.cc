#include "mesh/curvature.h"

#include <glog/logging.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace ipvf {
namespace {

Eigen::Vector3d ToEigen(const TriMesh::Point& p) { return {p[0], p[1], p[2]}; }

// The face's vertices in its own order (vertex 0 -> 1 is MeshGeometry's real axis).
std::array<TriMesh::VertexHandle, 3> FaceVertices(const TriMesh& mesh, TriMesh::FaceHandle fh) {
  const auto heh = OpenMesh::make_smart(fh, mesh).halfedge().next();
  return {heh.from(), heh.to(), heh.next().to()};
}

// Rusinkiewicz 2004 §3: II in the face frame (u, v) from the three edges and the vertex normals,
// least squares over the six equations II [e.u, e.v] = [dn.u, dn.v] in (e, f, g) of
// II = [e f; f g].
Eigen::Matrix2d FaceTensor(const TriMesh& mesh, const MeshGeometry& geometry, int f,
                           const std::vector<Eigen::Vector3d>& normals) {
  const auto vh = FaceVertices(mesh, mesh.face_handle(f));
  const Eigen::Vector3d& u = geometry.face_x[f];
  const Eigen::Vector3d& v = geometry.face_y[f];
  Eigen::Matrix<double, 6, 3> A = Eigen::Matrix<double, 6, 3>::Zero();
  Eigen::Matrix<double, 6, 1> rhs;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const Eigen::Vector3d e = ToEigen(mesh.point(vh[j])) - ToEigen(mesh.point(vh[i]));
    const Eigen::Vector3d dn = normals[vh[j].idx()] - normals[vh[i].idx()];
    const double eu = e.dot(u), ev = e.dot(v);
    A.row(2 * i) << eu, ev, 0.0;
    A.row(2 * i + 1) << 0.0, eu, ev;
    rhs(2 * i) = dn.dot(u);
    rhs(2 * i + 1) = dn.dot(v);
  }
  const Eigen::Vector3d efg = A.colPivHouseholderQr().solve(rhs);
  Eigen::Matrix2d II;
  II << efg(0), efg(1), efg(1), efg(2);
  return II;
}

// Face g's tensor expressed in face f's frame: g's frame is rotated by the smallest rotation that
// takes n_g to n_f (Rusinkiewicz 2004 §3, "Rotating the coordinate system"), then II_g is written
// in f's axes. Needs n_g . n_f > -1.
Eigen::Matrix2d TensorInFrameOf(const MeshGeometry& geometry, int g, int f,
                                const Eigen::Matrix2d& II_g) {
  const Eigen::Matrix3d rotation =
      Eigen::Quaterniond::FromTwoVectors(geometry.face_n[g], geometry.face_n[f]).toRotationMatrix();
  const Eigen::Vector3d u = rotation * geometry.face_x[g], v = rotation * geometry.face_y[g];
  Eigen::Matrix2d Q;  // columns: g's rotated axes in f's frame
  Q << geometry.face_x[f].dot(u), geometry.face_x[f].dot(v), geometry.face_y[f].dot(u),
      geometry.face_y[f].dot(v);
  return Q * II_g * Q.transpose();
}

// Area-weighted mean of the tensors of the faces whose centroids lie within `radius` of f's,
// grown through shared edges from f. Faces turned by 90 degrees or more from f (a fold, or the
// other side of a thin part) are neither counted nor crossed.
std::vector<Eigen::Matrix2d> AverageTensors(const TriMesh& mesh, const MeshGeometry& geometry,
                                            const std::vector<Eigen::Matrix2d>& tensors,
                                            double radius) {
  const int num_faces = geometry.num_faces();
  std::vector<Eigen::Vector3d> centroid(num_faces, Eigen::Vector3d::Zero());
  for (const auto& fh : mesh.faces())
    for (const auto& vh : fh.vertices()) centroid[fh.idx()] += ToEigen(mesh.point(vh)) / 3.0;
  std::vector<Eigen::Matrix2d> averaged(num_faces);
  std::vector<int> seen_by(num_faces, -1);
  std::vector<int> queue;
  for (int f = 0; f < num_faces; ++f) {
    Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
    double weight = 0.0;
    queue.assign(1, f);
    seen_by[f] = f;
    for (size_t next = 0; next < queue.size(); ++next) {
      const int g = queue[next];
      sum += geometry.face_area[g] * TensorInFrameOf(geometry, g, f, tensors[g]);
      weight += geometry.face_area[g];
      for (const auto& heh : OpenMesh::make_smart(mesh.face_handle(g), mesh).halfedges()) {
        const auto h = heh.opp().face();
        if (!h.is_valid() || seen_by[h.idx()] == f) continue;
        seen_by[h.idx()] = f;
        if ((centroid[h.idx()] - centroid[f]).norm() > radius) continue;
        if (!(geometry.face_n[h.idx()].dot(geometry.face_n[f]) > 0.0)) continue;
        queue.push_back(h.idx());
      }
    }
    averaged[f] = sum / weight;
  }
  return averaged;
}

// Faces with a boundary vertex take the area-weighted mean (rotated onto their plane) of the
// tensors of the nearest faces without one: the nearest ring, through shared edges, that holds
// any. A boundary vertex's normal is a one-sided mean, wrong to first order in the edge length,
// which makes its faces' II wrong to zeroth order (tests/curvature_test.cc, the saddle); the
// neighbours' tensor is off by the tensor's
// change over a ring or two, first order. The search stops after kMaxBoundaryRings rings (a
// strip one face wide has no interior face, and would otherwise be searched whole from each of
// its faces): faces farther from the interior keep their own tensor.
constexpr int kMaxBoundaryRings = 3;

void ReplaceBoundaryTensors(const TriMesh& mesh, const MeshGeometry& geometry,
                            std::vector<Eigen::Matrix2d>* tensors) {
  const int num_faces = geometry.num_faces();
  std::vector<bool> touches_boundary(num_faces, false);
  for (const auto& fh : mesh.faces())
    for (const auto& vh : fh.vertices())
      touches_boundary[fh.idx()] = touches_boundary[fh.idx()] || vh.is_boundary();
  const std::vector<Eigen::Matrix2d> own = *tensors;
  std::vector<int> seen_by(num_faces, -1);
  std::vector<int> ring, next_ring;
  for (int f = 0; f < num_faces; ++f) {
    if (!touches_boundary[f]) continue;
    ring.assign(1, f);
    seen_by[f] = f;
    for (int rings = 0; rings < kMaxBoundaryRings && !ring.empty(); ++rings) {
      next_ring.clear();
      for (const int g : ring)
        for (const auto& heh : OpenMesh::make_smart(mesh.face_handle(g), mesh).halfedges()) {
          const auto h = heh.opp().face();
          if (!h.is_valid() || seen_by[h.idx()] == f) continue;
          seen_by[h.idx()] = f;
          next_ring.push_back(h.idx());
        }
      Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
      double weight = 0.0;
      for (const int g : next_ring) {
        if (touches_boundary[g] || !(geometry.face_n[g].dot(geometry.face_n[f]) > 0.0)) continue;
        sum += geometry.face_area[g] * TensorInFrameOf(geometry, g, f, own[g]);
        weight += geometry.face_area[g];
      }
      if (weight > 0.0) {
        (*tensors)[f] = sum / weight;
        break;
      }
      ring.swap(next_ring);
    }
  }
}

FaceCurvature PrincipalCurvatures(const MeshGeometry& geometry, int f, const Eigen::Matrix2d& II) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(II);
  FaceCurvature c;
  c.k1 = eigen.eigenvalues()(1);  // ascending
  c.k2 = eigen.eigenvalues()(0);
  const Eigen::Vector2d e1 = eigen.eigenvectors().col(1);
  c.d1 = (e1.x() * geometry.face_x[f] + e1.y() * geometry.face_y[f]).normalized();
  c.d2 = geometry.face_n[f].cross(c.d1);
  return c;
}

}  // namespace

std::vector<Eigen::Vector3d> VertexNormals(const TriMesh& mesh, VertexNormalWeights weights) {
  const int num_vertices = static_cast<int>(mesh.n_vertices());
  std::vector<Eigen::Vector3d> weighted(num_vertices, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> by_area(num_vertices, Eigen::Vector3d::Zero());
  std::vector<double> magnitude(num_vertices, 0.0);  // sum of the terms' lengths
  for (const auto& fh : mesh.faces()) {
    const auto vh = FaceVertices(mesh, fh);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d p = ToEigen(mesh.point(vh[i]));
      const Eigen::Vector3d a = ToEigen(mesh.point(vh[(i + 1) % 3])) - p;
      const Eigen::Vector3d b = ToEigen(mesh.point(vh[(i + 2) % 3])) - p;
      const Eigen::Vector3d cross = a.cross(b);  // twice the area, along the face normal
      Eigen::Vector3d term;
      if (weights == VertexNormalWeights::kMax) {
        term = cross / (a.squaredNorm() * b.squaredNorm());
      } else {
        const double angle = std::atan2(cross.norm(), a.dot(b));
        term = angle * cross.normalized();
      }
      const int v = vh[i].idx();
      weighted[v] += term;
      by_area[v] += cross;
      magnitude[v] += term.norm();
    }
  }
  std::vector<Eigen::Vector3d> normals(num_vertices, Eigen::Vector3d::Zero());
  for (const auto& vh : mesh.vertices()) {
    const int v = vh.idx();
    if (vh.faces().begin() == vh.faces().end()) continue;
    if (weighted[v].norm() > 1e-12 * magnitude[v]) {
      normals[v] = weighted[v].normalized();
    } else if (by_area[v].norm() > 0.0) {
      normals[v] = by_area[v].normalized();
    } else {
      const auto vertices = FaceVertices(mesh, *vh.faces().begin());
      const Eigen::Vector3d p0 = ToEigen(mesh.point(vertices[0]));
      normals[v] = (ToEigen(mesh.point(vertices[1])) - p0)
                       .cross(ToEigen(mesh.point(vertices[2])) - p0)
                       .normalized();
    }
  }
  return normals;
}

bool EstimateFaceCurvatures(const TriMesh& mesh, const MeshGeometry& geometry,
                            const CurvatureOptions& options, std::vector<FaceCurvature>* out,
                            std::string* error) {
  CHECK_EQ(static_cast<size_t>(geometry.num_faces()), mesh.n_faces());
  if (!(options.averaging_radius >= 0.0) || !std::isfinite(options.averaging_radius)) {
    std::ostringstream message;
    message << "curvature: averaging radius " << options.averaging_radius
            << " is not a finite number >= 0";
    *error = message.str();
    return false;
  }
  const std::vector<Eigen::Vector3d> normals = VertexNormals(mesh, options.normal_weights);
  std::vector<Eigen::Matrix2d> tensors(geometry.num_faces());
  for (int f = 0; f < geometry.num_faces(); ++f) {
    tensors[f] = FaceTensor(mesh, geometry, f, normals);
    if (!tensors[f].allFinite()) {
      *error = "curvature: face " + std::to_string(f) +
               " has a non-finite second fundamental form (degenerate geometry)";
      return false;
    }
  }
  ReplaceBoundaryTensors(mesh, geometry, &tensors);
  const double radius = options.averaging_radius * geometry.mean_edge_length;
  if (radius > 0.0) tensors = AverageTensors(mesh, geometry, tensors, radius);
  out->resize(geometry.num_faces());
  for (int f = 0; f < geometry.num_faces(); ++f)
    (*out)[f] = PrincipalCurvatures(geometry, f, tensors[f]);
  return true;
}

}  // namespace ipvf
