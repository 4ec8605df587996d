#include "mesh/mesh_geometry.h"

#include <cmath>
#include <string>

namespace ipvf {
namespace {

Eigen::Vector3d ToEigen(const TriMesh::Point& p) { return {p[0], p[1], p[2]}; }

}  // namespace

bool ComputeMeshGeometry(const TriMesh& mesh, MeshGeometry* geometry, std::string* error) {
  const int num_faces = static_cast<int>(mesh.n_faces());
  geometry->face_x.resize(num_faces);
  geometry->face_y.resize(num_faces);
  geometry->face_n.resize(num_faces);
  geometry->face_area.resize(num_faces);
  for (const auto& fh : mesh.faces()) {
    // OpenMesh stores a face's halfedge as the one from its last vertex to its first, so the
    // next one runs from vertex 0 to vertex 1 (the face's vertices in file order).
    const auto heh = fh.halfedge().next();
    const Eigen::Vector3d p0 = ToEigen(mesh.point(heh.from()));
    const Eigen::Vector3d p1 = ToEigen(mesh.point(heh.to()));
    const Eigen::Vector3d p2 = ToEigen(mesh.point(heh.next().to()));
    const Eigen::Vector3d cross = (p1 - p0).cross(p2 - p0);
    const double twice_area = cross.norm();
    const double e01 = (p1 - p0).norm();
    if (!(twice_area > 0.0) || !(e01 > 0.0)) {
      *error = "face " + std::to_string(fh.idx()) + " is degenerate (zero area)";
      return false;
    }
    const int f = fh.idx();
    geometry->face_n[f] = cross / twice_area;
    geometry->face_x[f] = (p1 - p0) / e01;
    geometry->face_y[f] = geometry->face_n[f].cross(geometry->face_x[f]);
    geometry->face_area[f] = 0.5 * twice_area;
  }

  geometry->interior_edges.clear();
  geometry->interior_edges.reserve(mesh.n_edges());
  double length_sum = 0.0;
  for (const auto& eh : mesh.edges()) {
    const auto h0 = eh.h0();
    const Eigen::Vector3d d = ToEigen(mesh.point(h0.to())) - ToEigen(mesh.point(h0.from()));
    length_sum += d.norm();
    if (eh.is_boundary()) continue;
    InteriorEdge edge;
    edge.f = h0.face().idx();
    edge.g = eh.h1().face().idx();
    edge.v0 = h0.from().idx();
    edge.v1 = h0.to().idx();
    edge.edge_index = eh.idx();
    const Eigen::Vector3d e = d.normalized();
    // The same 3-D unit edge vector in each face's frame; both lie in the planes, so these
    // are unit complex numbers up to rounding; normalize to keep t_fg on the unit circle.
    std::complex<double> e_f = geometry->ToLocal(edge.f, e);
    std::complex<double> e_g = geometry->ToLocal(edge.g, e);
    e_f /= std::abs(e_f);
    e_g /= std::abs(e_g);
    edge.constants.e_f = e_f;
    edge.constants.e_g = e_g;
    edge.constants.t_fg = std::conj(e_f) * e_g;  // Eq. 18, docs/paper_notes.md item 3
    geometry->interior_edges.push_back(edge);
  }
  geometry->mean_edge_length = mesh.n_edges() > 0 ? length_sum / mesh.n_edges() : 0.0;
  return true;
}

}  // namespace ipvf
