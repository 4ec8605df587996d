// Strokes drawn on the surface as partial constraints (paper §6 "Partial constraints", Fig. 9:
// "each stroke is converted into ... constraints on the faces which intersect the stroke").
//
// The strokes file and its reader: src/field/strokes_io.h. How a stroke's path on the surface is
// traced between its points: src/field/stroke_tracer.h.
//
// Tangents. A visit is a maximal run of the path inside one face; pieces shorter than 1e-9 of
// the face's mean edge length (a stroke through a vertex) are left out. A visit's tangent is the
// length-weighted mean of the directions of its pieces as lines (doubled angles in the face's
// local complex frame; for a straight crossing this is the chord from the entry to the exit
// point; at a polyline corner it averages both sides), unit length, signed along the stroke. Visits
// are taken in file order: strokes first, then along each stroke. The first visit of a face makes a
// partial constraint (a = its tangent); a later visit whose line makes more than
// kCrossingAngleDegrees with a makes it full (b = its tangent: two crossing strokes, or a stroke
// crossing itself, Fig. 9's fourth column); a visit within that angle of a is dropped, and so is
// any visit once b is set (the same as b, or a third direction: a frame holds two). The constraints
// are in iso-line convention, world coordinates, as users give them (PrepareConstraints rotates
// them by pi/2 and checks them); each face appears once; `line` is the line of the stroke point
// that starts the segment of the face's first visit.
//
// Departure from the paper: §6 converts each stroke into a curl-free vector field on the faces
// it intersects (a Helmholtz decomposition); here each face gets the stroke's unit tangent
// direction, as a partial constraint whose matching is free, and the PolyCurl term (Eq. 19)
// does the rest. Unit tangents along a bending stroke are not exactly curl-free between
// neighbouring constrained faces (README, curl_max_excluding_constrained_pairs).
#ifndef IPVF_FIELD_STROKES_H_
#define IPVF_FIELD_STROKES_H_

#include <string>
#include <vector>

#include "field/constraints.h"
#include "field/surface_index.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

// Barycentric coordinates may leave the triangle by this much (then they are clamped).
inline constexpr double kBarycentricTolerance = 1e-6;
// A `p` point may lie at most this fraction of the bounding-box diagonal from the surface.
inline constexpr double kMaxSnapDistance = 0.02;
// Two directions in a face (as lines) count as different beyond this angle.
inline constexpr double kCrossingAngleDegrees = 20.0;

struct Stroke {
  std::vector<SurfacePoint> points;  // at least 2
  std::string source;                // the file, for messages
  int line = 0;                      // where the stroke starts
};

// One RawConstraint per face the strokes cross (tracing and tangents above), in the order of the
// faces' first visits: partial, or full where two different directions cross. False and a
// one-line message (naming the stroke's source and line) when a point is not on the mesh (face
// out of range, weights not finite) or a stroke constrains no face.
bool StrokeConstraints(const TriMesh& mesh, const MeshGeometry& geometry,
                       const std::vector<Stroke>& strokes, std::vector<RawConstraint>* out,
                       std::string* error);

}  // namespace ipvf

#endif  // IPVF_FIELD_STROKES_H_
