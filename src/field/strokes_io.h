// The strokes file (--strokes), text, one item per line:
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
#ifndef IPVF_FIELD_STROKES_IO_H_
#define IPVF_FIELD_STROKES_IO_H_

#include <string>
#include <vector>

#include "field/strokes.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

// Reads a strokes file (format above) for `mesh`, snapping `p` points to the closest point over
// all faces. False and a one-line message `path:line: problem` on any error.
bool ReadStrokes(const std::string& path, const TriMesh& mesh, std::vector<Stroke>* out,
                 std::string* error);

}  // namespace ipvf

#endif  // IPVF_FIELD_STROKES_IO_H_
