// The only geometry precompute: per-face local complex frames and per-interior-edge constants
// (paper §4 "Vector fields as complex numbers", Eq. 6 and 18).
#ifndef IPVF_MESH_MESH_GEOMETRY_H_
#define IPVF_MESH_MESH_GEOMETRY_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <complex>
#include <vector>

#include "common/edge_constants.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

struct InteriorEdge {
  int f = -1, g = -1;    // the two faces; f = face of the edge's halfedge 0
  int v0 = -1, v1 = -1;  // endpoints, the edge direction v0 -> v1 (halfedge 0)
  int edge_index = -1;   // OpenMesh edge index
  EdgeConstants constants;
};

struct MeshGeometry {
  // Per face: local frame. The real axis is the face's first edge (vertex 0 -> 1 in the
  // face's own vertex order); imaginary axis = normal x real axis.
  std::vector<Eigen::Vector3d> face_x, face_y, face_n;
  std::vector<double> face_area;
  std::vector<InteriorEdge> interior_edges;  // boundary edges carry no edge terms
  double mean_edge_length = 0.0;

  int num_faces() const { return static_cast<int>(face_area.size()); }

  // Tangent vector of face f, local complex <-> world coordinates.
  std::complex<double> ToLocal(int f, const Eigen::Vector3d& v) const {
    return {v.dot(face_x[f]), v.dot(face_y[f])};
  }
  Eigen::Vector3d ToWorld(int f, const std::complex<double>& c) const {
    return c.real() * face_x[f] + c.imag() * face_y[f];
  }
};

// Fails (false + message) only on degenerate faces whose frame cannot be built.
bool ComputeMeshGeometry(const TriMesh& mesh, MeshGeometry* geometry, std::string* error);

}  // namespace ipvf

#endif  // IPVF_MESH_MESH_GEOMETRY_H_
