// Points of the surface as a face and barycentric weights, and the mesh's faces as triangles for
// the positions of such points and the closest surface point to a point in space: what the
// strokes' reader (src/field/strokes_io.h) snaps to and the tracer (src/field/stroke_tracer.h)
// walks on.
#ifndef IPVF_FIELD_SURFACE_INDEX_H_
#define IPVF_FIELD_SURFACE_INDEX_H_

#include <Eigen/Core>
#include <vector>

#include "mesh/closest_point.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

// A point of the surface: a face and the weights of its vertices 0, 1, 2 in the face's own
// order (the order of MeshGeometry's frame: vertex 0 -> 1 is the real axis); each >= 0, sum 1.
struct SurfacePoint {
  int face = -1;
  Eigen::Vector3d bary = Eigen::Vector3d(1.0, 0.0, 0.0);
  int line = 0;  // of the strokes file, for messages
};

// The 3-D position of a surface point.
Eigen::Vector3d SurfacePosition(const TriMesh& mesh, const SurfacePoint& point);

// Non-negative weights summing to 1 (negative ones clamped to 0; all 0: vertex 0).
Eigen::Vector3d NormalizedWeights(Eigen::Vector3d bary);

// A face's vertices in its own order (MeshGeometry's: OpenMesh stores the halfedge from the
// last vertex to the first, so the next one runs from vertex 0 to vertex 1), and the halfedge
// of the face opposite each vertex: opposite[i] runs v[i + 1] -> v[i + 2].
struct FaceCorners {
  int v[3];
  TriMesh::HalfedgeHandle opposite[3];
};

// The mesh's faces as triangles, for positions and closest-point queries.
class SurfaceIndex {
 public:
  // `mesh` must outlive the index.
  explicit SurfaceIndex(const TriMesh& mesh);

  int num_faces() const { return static_cast<int>(triangles_.size()); }
  const FaceCorners& corners(int f) const { return corners_[f]; }
  const Triangle3& triangle(int f) const { return triangles_[f]; }
  double mean_edge(int f) const { return mean_edge_[f]; }

  Eigen::Vector3d Position(int f, const Eigen::Vector3d& bary) const {
    const Triangle3& t = triangles_[f];
    return bary[0] * t[0] + bary[1] * t[1] + bary[2] * t[2];
  }
  Eigen::Vector3d Position(const SurfacePoint& p) const { return Position(p.face, p.bary); }

  // The closest point over all faces (brute force, faces culled by their bounding spheres;
  // ties: the lowest face id), and its distance from q.
  SurfacePoint Closest(const Eigen::Vector3d& q, double* distance) const;
  // The closest point near `face`: the best over the faces that share a vertex with the
  // current face, moving there, until the face does not change (a descent that follows one
  // sheet of the surface).
  SurfacePoint ClosestNear(const Eigen::Vector3d& q, int face, double* distance) const;

 private:
  // Keeps face f's closest point to q in *best if it is closer than *best_d2 (squared).
  void Consider(const Eigen::Vector3d& q, int f, SurfacePoint* best, double* best_d2) const;

  const TriMesh& mesh_;
  std::vector<FaceCorners> corners_;
  std::vector<Triangle3> triangles_;
  std::vector<Eigen::Vector3d> center_;
  std::vector<double> radius_, mean_edge_;
};

}  // namespace ipvf

#endif  // IPVF_FIELD_SURFACE_INDEX_H_
