#include "field/strokes_io.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "field/surface_index.h"
#include "util/string_format.h"
#include "util/text_reader.h"

namespace ipvf {
namespace {

using Vec3 = Eigen::Vector3d;

// The diagonal of the bounding box of the mesh's vertices (0 without vertices).
double BoundingBoxDiagonal(const TriMesh& mesh) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& vh : mesh.vertices()) {
    const TriMesh::Point& p = mesh.point(vh);
    lo = lo.cwiseMin(Vec3(p[0], p[1], p[2]));
    hi = hi.cwiseMax(Vec3(p[0], p[1], p[2]));
  }
  return mesh.n_vertices() > 0 ? (hi - lo).norm() : 0.0;
}

// Reads one strokes file, line by line (format: strokes_io.h).
class StrokeReader {
 public:
  StrokeReader(const std::string& path, const TriMesh& mesh, std::vector<Stroke>* out,
               std::string* error)
      : path_(path), index_(mesh), out_(out), error_(error), diagonal_(BoundingBoxDiagonal(mesh)) {}

  bool Read() {
    TextReader reader(path_);
    if (!reader.ok()) return Fail(reader.OpenError());
    if (index_.num_faces() == 0) return Fail(reader.FileError("the mesh has no faces"));
    out_->clear();
    std::vector<std::string> tokens;
    while (reader.NextLine(&tokens)) {
      line_ = reader.line();
      if (!ReadLine(tokens)) return false;
    }
    line_ = reader.line();
    if (!FinishStroke()) return false;
    if (out_->empty())
      return Fail(FileLine(path_, std::max(line_, 1)) + ": no strokes in the file");
    return true;
  }

 private:
  bool Fail(const std::string& message) {
    *error_ = message;
    return false;
  }
  bool FailHere(const std::string& problem) {
    return Fail(FileLine(path_, line_) + ": " + problem);
  }

  bool ReadLine(const std::vector<std::string>& tokens) {
    const std::string& key = tokens[0];
    if (key == "stroke") {
      if (tokens.size() != 1) return FailHere("expected 'stroke' alone on its line");
      if (!FinishStroke()) return false;
      open_ = true;
      current_.line = line_;
      return true;
    }
    if (key != "p" && key != "b")
      return FailHere("unknown line '" + key + "' (expected 'stroke', 'p x y z' or 'b face u v')");
    const char* form = key == "p" ? "'p x y z'" : "'b face u v'";
    if (tokens.size() != 4)
      return FailHere(std::string("expected ") + form + ", got " +
                      std::to_string(tokens.size() - 1) + " values after '" + key + "'");
    double values[3];
    for (int k = 0; k < 3; ++k) {
      if (!ParseNumber(tokens[k + 1], &values[k]))
        return FailHere("'" + tokens[k + 1] + "' is not a number");
      if (!std::isfinite(values[k])) return FailHere("NaN or Inf value");
    }
    SurfacePoint point;
    point.line = line_;
    if (key == "p" ? !SnapPoint(values, &point) : !BarycentricPoint(tokens[1], values, &point))
      return false;
    if (!open_) {
      open_ = true;
      current_.line = line_;
    }
    current_.points.push_back(point);
    return true;
  }

  bool SnapPoint(const double* xyz, SurfacePoint* point) {
    const Vec3 q(xyz[0], xyz[1], xyz[2]);
    double distance = 0;
    const SurfacePoint snapped = index_.Closest(q, &distance);
    if (!(distance <= kMaxSnapDistance * diagonal_))
      return FailHere(
          Format("point (%.6g, %.6g, %.6g) is %.6g from the surface, more than %.6g%% "
                 "of the mesh's bounding-box diagonal (%.6g)",
                 q.x(), q.y(), q.z(), distance, 100 * kMaxSnapDistance, diagonal_));
    point->face = snapped.face;
    point->bary = snapped.bary;
    return true;
  }

  bool BarycentricPoint(const std::string& face_token, const double* values, SurfacePoint* point) {
    const double id = values[0];
    if (id != std::floor(id) || id < 0)
      return FailHere("face id '" + face_token + "' is not a non-negative integer");
    if (id >= index_.num_faces())
      return FailHere("face id " + face_token + " is out of range (the mesh has " +
                      std::to_string(index_.num_faces()) + " faces)");
    const double u = values[1], v = values[2], w = 1.0 - u - v;
    if (!(w >= -kBarycentricTolerance && u >= -kBarycentricTolerance &&
          v >= -kBarycentricTolerance))
      return FailHere(
          Format("barycentric coordinates (1 - u - v, u, v) = (%.6g, %.6g, %.6g) lie outside face ",
                 w, u, v) +
          face_token);
    point->face = static_cast<int>(id);
    point->bary = NormalizedWeights(Vec3(w, u, v));
    return true;
  }

  // Closes the stroke being read, if any.
  bool FinishStroke() {
    if (!open_) return true;
    open_ = false;
    const int n = static_cast<int>(current_.points.size());
    if (n < 2)
      return Fail(FileLine(path_, current_.line) + ": stroke has " + std::to_string(n) +
                  (n == 1 ? " point" : " points") + "; a stroke needs at least 2");
    const Vec3 first = index_.Position(current_.points[0]);
    double extent = 0;
    for (const SurfacePoint& p : current_.points)
      extent = std::max(extent, (index_.Position(p) - first).norm());
    if (!(extent > 1e-12 * diagonal_))
      return Fail(FileLine(path_, current_.line) +
                  ": stroke has zero length (its points coincide)");
    current_.source = path_;
    out_->push_back(std::move(current_));
    current_ = Stroke();
    return true;
  }

  const std::string& path_;
  SurfaceIndex index_;
  std::vector<Stroke>* out_;
  std::string* error_;
  double diagonal_ = 0;
  int line_ = 0;
  bool open_ = false;  // a stroke has been started (by 'stroke' or its first point)
  Stroke current_;
};

}  // namespace

bool ReadStrokes(const std::string& path, const TriMesh& mesh, std::vector<Stroke>* out,
                 std::string* error) {
  return StrokeReader(path, mesh, out, error).Read();
}

}  // namespace ipvf
