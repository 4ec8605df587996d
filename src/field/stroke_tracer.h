// Tracing a stroke on the surface. Between two consecutive points A, B of a stroke the path is
// the 3-D chord AB projected onto the surface (closest points):
//  - the chord is sampled at steps of at most half the mean edge length of the face the previous
//    sample lies in; each sample is snapped to the closest surface point near the previous one
//    (a descent over vertex 1-rings, which stays on the sheet the stroke is on); where that is
//    farther from the sample than a step (the chord crosses a gap in the mesh, or cuts under a
//    fold), the closest point of the whole surface is taken instead when it is closer;
//  - consecutive samples are joined by a walk across the faces between them: inside a face the
//    walk heads straight for the next sample, projected to the face plane (or unfolded into it
//    about the shared edge when the sample's face is a neighbour, so a crease of any angle is
//    crossed), and leaves through the first edge it meets.
// On a plane this is exactly the straight segment AB with every face it crosses visited; on a
// curved surface the path bends towards the chord, so give points every few edge lengths where
// the surface curves. Where a walk cannot reach the next sample (it leaves the mesh at a
// boundary, the sample's projection falls inside the current face behind a crease sharper than
// a right angle, or it takes more than 10,000 face crossings) it jumps: the two faces get the
// chord projected to their planes, the faces between them nothing (a stroke across a notch in
// the boundary constrains the faces on both sides, none in the gap).
#ifndef IPVF_FIELD_STROKE_TRACER_H_
#define IPVF_FIELD_STROKE_TRACER_H_

#include <Eigen/Core>
#include <vector>

#include "field/surface_index.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

// A straight piece of the path inside one face: its displacement (in the face plane).
struct StrokePiece {
  int face;
  Eigen::Vector3d v;
  int line;  // of the stroke point that starts the segment
};

class StrokeTracer {
 public:
  // All three must outlive the tracer; `index` is the index of `mesh`.
  StrokeTracer(const TriMesh& mesh, const MeshGeometry& geometry, const SurfaceIndex& index)
      : mesh_(mesh), geometry_(geometry), index_(index) {}

  // Appends the pieces of the path from a to b (above: the chord sampled, snapped, the samples
  // joined by walks), each with `line`.
  void Segment(const SurfacePoint& a, const SurfacePoint& b, int line,
               std::vector<StrokePiece>* pieces) const;

 private:
  // v projected to face f's plane.
  Eigen::Vector3d Project(int f, const Eigen::Vector3d& v) const;
  // Moves the point with weights *bary on face *f across the edge opposite its vertex `i`;
  // *entry becomes the index of the new face's vertex opposite the crossed edge. False at a
  // boundary edge.
  bool Cross(int i, int* f, Eigen::Vector3d* bary, int* entry) const;
  // The vertex of face f opposite the edge it shares with face g, or -1.
  int SharedEdge(int f, int g) const;
  // Point p of face g rotated about the edge g shares with face f (the edge opposite f's vertex
  // i) into f's plane, on the far side of the edge.
  Eigen::Vector3d Unfold(int f, int i, int g, const Eigen::Vector3d& p) const;
  // From one sample to the next, face by face: in each face straight towards the next sample
  // projected to the face plane, out through the first edge met; a jump where that fails.
  void Walk(const SurfacePoint& from, const SurfacePoint& to, int line,
            std::vector<StrokePiece>* pieces) const;

  const TriMesh& mesh_;
  const MeshGeometry& geometry_;
  const SurfaceIndex& index_;
};

}  // namespace ipvf

#endif  // IPVF_FIELD_STROKE_TRACER_H_
