// Strokes drawn on the surface as partial constraints (paper §6 "Partial constraints", Fig. 9:
// "each stroke is converted into ... constraints on the faces which intersect the stroke").
//
// File format (--strokes), text, one item per line:
//   stroke          starts a new stroke (optional before the first one)
//   p x y z         a 3-D point, snapped to the closest point of the surface
//   b face u v      a surface point: 0-based face id (input order) and the barycentric
//                   coordinates of the face's vertices 1 and 2 (the face's own vertex order, as
//                   in the mesh file); vertex 0 gets 1 - u - v
//   # ...           a comment, to the end of the line; blank lines are ignored
// A stroke is the polyline through its points, in file order; `p` and `b` points may be mixed.
// Errors, each one line `path:line: problem`: an unknown keyword, a wrong number of values,
// a value that is not a number or is NaN/Inf, a face id that is not an integer or out of
// range, barycentric coordinates outside the triangle by more than kBarycentricTolerance, a
// `p` point farther from the surface than kMaxSnapDistance times the mesh's bounding-box
// diagonal (a stroke file for another mesh or another scale), a stroke with fewer than 2
// points or whose points all coincide, and a file without strokes.
//
// Tracing (StrokeConstraints). Between two consecutive points A, B of a stroke the path is the
// 3-D chord AB projected onto the surface (closest points):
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
//
// Tangents. A visit is a maximal run of the path inside one face; pieces shorter than 1e-9 of
// the face's mean edge length (a stroke through a vertex) are left out. A
// visit's tangent is the length-weighted mean of the directions of its pieces as lines (doubled
// angles in the face's local complex frame; for a straight crossing this is the chord from the
// entry to the exit point; at a polyline corner it averages both sides), unit length, signed
// along the stroke. Visits are taken in file order: strokes first, then along each stroke. The
// first visit of a face makes a partial constraint (a = its tangent); a later visit whose line
// makes more than kCrossingAngleDegrees with a makes it full (b = its tangent: two crossing
// strokes, or a stroke crossing itself, Fig. 9's fourth column); a visit within that angle of a
// is dropped, and so is any visit once b is set (the same as b, or a third direction: a frame
// holds two). The constraints are in iso-line convention, world coordinates, as users give them
// (PrepareConstraints rotates them by pi/2 and checks them); each face appears once; `line` is
// the line of the stroke point that starts the segment of the face's first visit.
//
// Departure from the paper: §6 converts each stroke into a curl-free vector field on the faces
// it intersects (a Helmholtz decomposition); here each face gets the stroke's unit tangent
// direction, as a partial constraint whose matching is free, and the PolyCurl term (Eq. 19)
// does the rest. Unit tangents along a bending stroke are not exactly curl-free between
// neighbouring constrained faces (README, curl_max_excluding_constrained_pairs).
#ifndef IPVF_FIELD_STROKES_H_
#define IPVF_FIELD_STROKES_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "field/constraints.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

// Barycentric coordinates may leave the triangle by this much (then they are clamped).
inline constexpr double kBarycentricTolerance = 1e-6;
// A `p` point may lie at most this fraction of the bounding-box diagonal from the surface.
inline constexpr double kMaxSnapDistance = 0.02;
// Two directions in a face (as lines) count as different beyond this angle.
inline constexpr double kCrossingAngleDegrees = 20.0;

// A point of the surface: a face and the weights of its vertices 0, 1, 2 in the face's own
// order (the order of MeshGeometry's frame: vertex 0 -> 1 is the real axis); each >= 0, sum 1.
struct SurfacePoint {
  int face = -1;
  Eigen::Vector3d bary = Eigen::Vector3d(1.0, 0.0, 0.0);
  int line = 0;  // of the strokes file, for messages
};

struct Stroke {
  std::vector<SurfacePoint> points;  // at least 2
  std::string source;                // the file, for messages
  int line = 0;                      // where the stroke starts
};

// The 3-D position of a surface point.
Eigen::Vector3d SurfacePosition(const TriMesh& mesh, const SurfacePoint& point);

// Reads a strokes file (format above) for `mesh`, snapping `p` points to the closest point over
// all faces. False and a one-line message `path:line: problem` on any error.
bool ReadStrokes(const std::string& path, const TriMesh& mesh, std::vector<Stroke>* out,
                 std::string* error);

// One RawConstraint per face the strokes cross (tracing and tangents above), in the order of the
// faces' first visits: partial, or full where two different directions cross. False and a
// one-line message (naming the stroke's source and line) when a point is not on the mesh (face
// out of range, weights not finite) or a stroke constrains no face.
bool StrokeConstraints(const TriMesh& mesh, const MeshGeometry& geometry,
                       const std::vector<Stroke>& strokes, std::vector<RawConstraint>* out,
                       std::string* error);

}  // namespace ipvf

#endif  // IPVF_FIELD_STROKES_H_
