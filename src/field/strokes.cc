#include "field/strokes.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include "field/stroke_tracer.h"
#include "util/string_format.h"
#include "util/text_reader.h"

namespace ipvf {
namespace {

using Vec3 = Eigen::Vector3d;

constexpr double kMinPiece = 1e-9;  // of the face's mean edge length

// The unit tangent of one visit (consecutive pieces in face f): the length-weighted mean of the
// pieces' directions as lines (doubled angles), signed along the stroke. False if undefined.
bool VisitTangent(const MeshGeometry& geometry, int f, const StrokePiece* begin,
                  const StrokePiece* end, Vec3* tangent) {
  std::complex<double> doubled = 0, net = 0, first = 0;
  double length = 0;
  for (const StrokePiece* p = begin; p != end; ++p) {
    const std::complex<double> z = geometry.ToLocal(f, p->v);
    const double r = std::abs(z);
    if (!(r > 0)) continue;
    doubled += z * z / r;
    net += z;
    if (first == 0.0) first = z;
    length += r;
  }
  if (!(std::abs(doubled) > 1e-9 * length)) return false;
  std::complex<double> t = std::sqrt(doubled);
  t /= std::abs(t);
  const std::complex<double> reference = std::abs(net) > 1e-9 * length ? net : first;
  if (std::real(t * std::conj(reference)) < 0) t = -t;
  *tangent = geometry.ToWorld(f, t);
  return true;
}

// False (and a one-line message) if a point of the stroke is not on the mesh: its face out of
// range, or its weights not finite or off the triangle.
bool CheckStroke(const Stroke& stroke, int num_faces, std::string* error) {
  for (const SurfacePoint& p : stroke.points) {
    if (p.face < 0 || p.face >= num_faces || !p.bary.allFinite() ||
        !(p.bary.minCoeff() >= -kBarycentricTolerance) ||
        !(std::fabs(p.bary.sum() - 1.0) <= 3 * kBarycentricTolerance)) {
      *error = FileLine(stroke.source, p.line) +
               Format(": point (face %d, weights %.6g %.6g %.6g) is not on the mesh (%d faces)",
                      p.face, p.bary[0], p.bary[1], p.bary[2], num_faces);
      return false;
    }
  }
  return true;
}

// The stroke's path as pieces, without those too short to carry a direction (a stroke through a
// vertex): they make no visit.
std::vector<StrokePiece> TraceStroke(const Stroke& stroke, const StrokeTracer& tracer,
                                     const SurfaceIndex& index) {
  std::vector<StrokePiece> pieces;
  for (size_t k = 0; k + 1 < stroke.points.size(); ++k)
    tracer.Segment(stroke.points[k], stroke.points[k + 1], stroke.points[k].line, &pieces);
  pieces.erase(std::remove_if(pieces.begin(), pieces.end(),
                              [&](const StrokePiece& p) {
                                return !(p.v.norm() > kMinPiece * index.mean_edge(p.face));
                              }),
               pieces.end());
  return pieces;
}

// One visit of face f with unit tangent t (header: the first visit makes a partial constraint, a
// later one in another direction makes it full). constraint_of_face[f]: f's index in *out or -1.
void AddVisit(int f, const Vec3& t, int line, double same_line,
              std::vector<int>* constraint_of_face, std::vector<RawConstraint>* out) {
  int& c = (*constraint_of_face)[f];
  if (c < 0) {
    RawConstraint raw;
    raw.face = f;
    raw.a = t;
    raw.line = line;
    c = static_cast<int>(out->size());
    out->push_back(raw);
    return;
  }
  RawConstraint& raw = (*out)[c];
  if (std::fabs(raw.a.dot(t)) >= same_line) return;  // the same direction again
  if (raw.full) return;                              // b taken: the same as b, or a third direction
  raw.full = true;
  raw.b = t;
}

}  // namespace

bool StrokeConstraints(const TriMesh& mesh, const MeshGeometry& geometry,
                       const std::vector<Stroke>& strokes, std::vector<RawConstraint>* out,
                       std::string* error) {
  const int num_faces = static_cast<int>(mesh.n_faces());
  CHECK_EQ(geometry.num_faces(), num_faces);
  for (const Stroke& stroke : strokes)
    if (!CheckStroke(stroke, num_faces, error)) return false;
  const SurfaceIndex index(mesh);
  const StrokeTracer tracer(mesh, geometry, index);
  const double same_line = std::cos(kCrossingAngleDegrees * M_PI / 180.0);
  std::vector<int> constraint_of_face(num_faces, -1);
  out->clear();
  for (const Stroke& stroke : strokes) {
    const std::vector<StrokePiece> pieces = TraceStroke(stroke, tracer, index);
    if (pieces.empty()) {
      *error = FileLine(stroke.source, stroke.line) + ": stroke has zero length";
      return false;
    }
    // The visits: maximal runs of pieces in one face.
    for (size_t begin = 0; begin < pieces.size();) {
      const int f = pieces[begin].face;
      size_t end = begin + 1;
      while (end < pieces.size() && pieces[end].face == f) ++end;
      Vec3 t;
      if (VisitTangent(geometry, f, pieces.data() + begin, pieces.data() + end, &t))
        AddVisit(f, t, pieces[begin].line, same_line, &constraint_of_face, out);
      begin = end;
    }
  }
  return true;
}

}  // namespace ipvf
