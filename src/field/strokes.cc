#include "field/strokes.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "mesh/closest_point.h"
#include "util/text_reader.h"

namespace ipvf {
namespace {

using Vec3 = Eigen::Vector3d;

constexpr int kMaxWalkSteps = 10000;     // face crossings between two samples before a jump
constexpr double kMinPiece = 1e-9;       // of the face's mean edge length
constexpr double kMinSampleStep = 1e-6;  // of the chord: at most a million samples per segment

Vec3 ToEigen(const TriMesh::Point& p) { return {p[0], p[1], p[2]}; }

std::string Fmt(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", x);
  return buffer;
}

// A face's vertices in its own order (MeshGeometry's: OpenMesh stores the halfedge from the
// last vertex to the first, so the next one runs from vertex 0 to vertex 1), and the halfedge
// of the face opposite each vertex: opposite[i] runs v[i + 1] -> v[i + 2].
struct FaceCorners {
  int v[3];
  TriMesh::HalfedgeHandle opposite[3];
};

// Barycentric coordinates of the projection of q onto the triangle's plane.
Vec3 PlaneBarycentric(const Vec3& q, const Triangle3& t) {
  const Vec3 e0 = t[1] - t[0], e1 = t[2] - t[0], r = q - t[0];
  const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1);
  const double d20 = r.dot(e0), d21 = r.dot(e1);
  const double denom = d00 * d11 - d01 * d01;
  const double v = (d11 * d20 - d01 * d21) / denom, w = (d00 * d21 - d01 * d20) / denom;
  return {1.0 - v - w, v, w};
}

// Non-negative weights summing to 1.
Vec3 Normalized(Vec3 b) {
  b = b.cwiseMax(0.0);
  const double sum = b.sum();
  return sum > 0 ? Vec3(b / sum) : Vec3(1, 0, 0);
}

// The mesh's faces as triangles, for positions and closest-point queries.
class SurfaceIndex {
 public:
  explicit SurfaceIndex(const TriMesh& mesh) : mesh_(mesh) {
    const int n = static_cast<int>(mesh.n_faces());
    corners_.resize(n);
    triangles_.resize(n);
    center_.resize(n);
    radius_.resize(n);
    mean_edge_.resize(n);
    for (const auto& fh : mesh.faces()) {
      const int f = fh.idx();
      auto heh = fh.halfedge().next();
      for (int i = 0; i < 3; ++i) {
        corners_[f].v[i] = heh.from().idx();
        corners_[f].opposite[(i + 2) % 3] = heh;
        triangles_[f][i] = ToEigen(mesh.point(heh.from()));
        heh = heh.next();
      }
      const Triangle3& t = triangles_[f];
      center_[f] = (t[0] + t[1] + t[2]) / 3.0;
      radius_[f] = 0;
      for (const Vec3& p : t) radius_[f] = std::max(radius_[f], (p - center_[f]).norm());
      mean_edge_[f] = ((t[1] - t[0]).norm() + (t[2] - t[1]).norm() + (t[0] - t[2]).norm()) / 3.0;
    }
  }

  int num_faces() const { return static_cast<int>(triangles_.size()); }
  const FaceCorners& corners(int f) const { return corners_[f]; }
  const Triangle3& triangle(int f) const { return triangles_[f]; }
  double mean_edge(int f) const { return mean_edge_[f]; }

  Vec3 Position(int f, const Vec3& bary) const {
    const Triangle3& t = triangles_[f];
    return bary[0] * t[0] + bary[1] * t[1] + bary[2] * t[2];
  }
  Vec3 Position(const SurfacePoint& p) const { return Position(p.face, p.bary); }

  // The closest point over all faces (brute force, faces culled by their bounding spheres;
  // ties: the lowest face id).
  SurfacePoint Closest(const Vec3& q, double* distance) const {
    SurfacePoint best;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int f = 0; f < num_faces(); ++f) {
      const double bound = std::max(0.0, (q - center_[f]).norm() - radius_[f]);
      if (bound * bound > best_d2) continue;
      Consider(q, f, &best, &best_d2);
    }
    *distance = std::sqrt(best_d2);
    return best;
  }

  // The closest point near `face`: the best over the faces that share a vertex with the
  // current face, moving there, until the face does not change (a descent that follows one
  // sheet of the surface).
  SurfacePoint ClosestNear(const Vec3& q, int face, double* distance) const {
    SurfacePoint best;
    double best_d2 = std::numeric_limits<double>::infinity();
    Consider(q, face, &best, &best_d2);
    for (int round = 0; round < kMaxWalkSteps; ++round) {
      const int center = best.face;
      for (int v : corners_[center].v)
        for (const auto& fh : OpenMesh::make_smart(mesh_.vertex_handle(v), mesh_).faces())
          Consider(q, fh.idx(), &best, &best_d2);
      if (best.face == center) break;
    }
    *distance = std::sqrt(best_d2);
    return best;
  }

 private:
  void Consider(const Vec3& q, int f, SurfacePoint* best, double* best_d2) const {
    const Vec3 bary = ClosestBarycentric(q, triangles_[f]);
    const double d2 = (Position(f, bary) - q).squaredNorm();
    if (d2 < *best_d2) {
      *best_d2 = d2;
      best->face = f;
      best->bary = Normalized(bary);
    }
  }

  const TriMesh& mesh_;
  std::vector<FaceCorners> corners_;
  std::vector<Triangle3> triangles_;
  std::vector<Vec3> center_;
  std::vector<double> radius_, mean_edge_;
};

// Reads one strokes file, line by line (format: strokes.h).
class StrokeReader {
 public:
  StrokeReader(const std::string& path, const TriMesh& mesh, std::vector<Stroke>* out,
               std::string* error)
      : path_(path), index_(mesh), out_(out), error_(error) {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const auto& vh : mesh.vertices()) {
      lo = lo.cwiseMin(ToEigen(mesh.point(vh)));
      hi = hi.cwiseMax(ToEigen(mesh.point(vh)));
    }
    diagonal_ = mesh.n_vertices() > 0 ? (hi - lo).norm() : 0.0;
  }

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
      return FailHere("point (" + Fmt(q.x()) + ", " + Fmt(q.y()) + ", " + Fmt(q.z()) + ") is " +
                      Fmt(distance) + " from the surface, more than " +
                      Fmt(100 * kMaxSnapDistance) + "% of the mesh's bounding-box diagonal (" +
                      Fmt(diagonal_) + ")");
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
      return FailHere("barycentric coordinates (1 - u - v, u, v) = (" + Fmt(w) + ", " + Fmt(u) +
                      ", " + Fmt(v) + ") lie outside face " + face_token);
    point->face = static_cast<int>(id);
    point->bary = Normalized(Vec3(w, u, v));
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

// A straight piece of the path inside one face: its displacement (in the face plane).
struct Piece {
  int face;
  Vec3 v;
  int line;  // of the stroke point that starts the segment
};

class Tracer {
 public:
  Tracer(const TriMesh& mesh, const MeshGeometry& geometry, const SurfaceIndex& index)
      : mesh_(mesh), geometry_(geometry), index_(index) {}

  // The path from a to b (header: the chord sampled, snapped, the samples joined by walks).
  void Segment(const SurfacePoint& a, const SurfacePoint& b, int line,
               std::vector<Piece>* pieces) const {
    const Vec3 pa = index_.Position(a), pb = index_.Position(b);
    const double length = (pb - pa).norm();
    if (!(length > 0)) return;
    SurfacePoint x = a;
    double s = 0;
    for (;;) {
      const double ds = std::max(0.5 * index_.mean_edge(x.face) / length, kMinSampleStep);
      if (s + ds >= 1) break;
      s += ds;
      const Vec3 q = pa + s * (pb - pa);
      double near_distance = 0, far_distance = 0;
      SurfacePoint y = index_.ClosestNear(q, x.face, &near_distance);
      // The descent stops on the sheet it started on. Where the chord is farther from it than
      // a sample step (across a gap in the mesh, inside a fold), the closest point of the whole
      // surface is taken when it is closer.
      if (near_distance > ds * length) {
        const SurfacePoint z = index_.Closest(q, &far_distance);
        if (far_distance < near_distance) y = z;
      }
      Walk(x, y, line, pieces);
      x = y;
    }
    Walk(x, b, line, pieces);
  }

 private:
  Vec3 Project(int f, const Vec3& v) const {
    return v - geometry_.face_n[f] * geometry_.face_n[f].dot(v);
  }

  // Moves the point with weights *bary on face *f across the edge opposite its vertex `i`;
  // *entry becomes the index of the new face's vertex opposite the crossed edge. False at a
  // boundary edge.
  bool Cross(int i, int* f, Vec3* bary, int* entry) const {
    const FaceCorners& c = index_.corners(*f);
    const auto heh = OpenMesh::make_smart(c.opposite[i], mesh_);
    const auto gh = heh.opp().face();
    if (!gh.is_valid()) return false;
    const int va = c.v[(i + 1) % 3], vb = c.v[(i + 2) % 3];
    const double wa = (*bary)[(i + 1) % 3], wb = (*bary)[(i + 2) % 3];
    const FaceCorners& d = index_.corners(gh.idx());
    Vec3 moved = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      if (d.v[k] == va)
        moved[k] = wa;
      else if (d.v[k] == vb)
        moved[k] = wb;
      else
        *entry = k;
    }
    *f = gh.idx();
    *bary = Normalized(moved);
    return true;
  }

  // The vertex of face f opposite the edge it shares with face g, or -1.
  int SharedEdge(int f, int g) const {
    for (int i = 0; i < 3; ++i) {
      const auto gh = OpenMesh::make_smart(index_.corners(f).opposite[i], mesh_).opp().face();
      if (gh.is_valid() && gh.idx() == g) return i;
    }
    return -1;
  }

  // Point p of face g rotated about the edge g shares with face f (the edge opposite f's vertex
  // i) into f's plane, on the far side of the edge.
  Vec3 Unfold(int f, int i, int g, const Vec3& p) const {
    const Triangle3& t = index_.triangle(f);
    const Vec3 &p0 = t[(i + 1) % 3], &p1 = t[(i + 2) % 3];
    const Vec3 e = (p1 - p0).normalized();
    auto across = [&](const Vec3& v) { return Vec3(v - e * e.dot(v)); };  // normal to the edge
    Vec3 g_apex = Vec3::Zero();
    const FaceCorners& c = index_.corners(g);
    for (int k = 0; k < 3; ++k)
      if (c.v[k] != index_.corners(f).v[(i + 1) % 3] && c.v[k] != index_.corners(f).v[(i + 2) % 3])
        g_apex = index_.triangle(g)[k];
    const Vec3 into_g = across(g_apex - p0).normalized();
    const Vec3 away_from_f = -across(t[i] - p0).normalized();
    return p0 + e * e.dot(p - p0) + away_from_f * into_g.dot(p - p0);
  }

  // From one sample to the next, face by face: in each face straight towards the next sample
  // projected to the face plane, out through the first edge met.
  void Walk(const SurfacePoint& from, const SurfacePoint& to, int line,
            std::vector<Piece>* pieces) const {
    const Vec3 target = index_.Position(to);
    int f = from.face;
    Vec3 x = from.bary;
    int entry = -1;  // the vertex opposite the edge the walk came in by
    for (int step = 0; step < kMaxWalkSteps; ++step) {
      const Vec3 px = index_.Position(f, x);
      if (f == to.face) {
        pieces->push_back({f, target - px, line});
        return;
      }
      // Head for the target, unfolded into this face's plane when its face is a neighbour
      // (the straight path over the shared edge, whatever the dihedral angle).
      const int shared = SharedEdge(f, to.face);
      const Vec3 aim = shared < 0 ? target : Unfold(f, shared, to.face, target);
      const Vec3 d = PlaneBarycentric(aim, index_.triangle(f)) - x;
      int exit = -1;
      double t_exit = std::numeric_limits<double>::infinity();
      for (int i = 0; i < 3; ++i) {
        if (!(d[i] < -1e-14)) continue;
        const double t = x[i] / -d[i];
        if (i == entry && t <= 1e-12) continue;  // no turning back through the same edge
        if (t < t_exit) {
          t_exit = t;
          exit = i;
        }
      }
      // The aim's projection lies inside this face (beyond a fold sharper than a right angle,
      // towards a target that is not a neighbour): jump. A projection on an edge (a right
      // angle, up to rounding) still crosses it.
      if (exit < 0 || t_exit > 1 + 1e-9) break;
      Vec3 y = x + t_exit * d;
      y[exit] = 0;
      y = Normalized(y);
      pieces->push_back({f, index_.Position(f, y) - px, line});
      x = y;
      if (!Cross(exit, &f, &x, &entry)) break;  // a boundary edge
    }
    // Jump: the chord from here to the target, projected to both faces.
    const Vec3 chord = target - index_.Position(f, x);
    pieces->push_back({f, Project(f, chord), line});
    pieces->push_back({to.face, Project(to.face, chord), line});
  }

  const TriMesh& mesh_;
  const MeshGeometry& geometry_;
  const SurfaceIndex& index_;
};

// The unit tangent of one visit (consecutive pieces in face f): the length-weighted mean of the
// pieces' directions as lines (doubled angles), signed along the stroke. False if undefined.
bool VisitTangent(const MeshGeometry& geometry, int f, const Piece* begin, const Piece* end,
                  Vec3* tangent) {
  std::complex<double> doubled = 0, net = 0, first = 0;
  double length = 0;
  for (const Piece* p = begin; p != end; ++p) {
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

bool CheckStroke(const Stroke& stroke, int num_faces, std::string* error) {
  for (const SurfacePoint& p : stroke.points) {
    if (p.face < 0 || p.face >= num_faces || !p.bary.allFinite() ||
        !(p.bary.minCoeff() >= -kBarycentricTolerance) ||
        !(std::fabs(p.bary.sum() - 1.0) <= 3 * kBarycentricTolerance)) {
      *error = FileLine(stroke.source, p.line) + ": point (face " + std::to_string(p.face) +
               ", weights " + Fmt(p.bary[0]) + " " + Fmt(p.bary[1]) + " " + Fmt(p.bary[2]) +
               ") is not on the mesh (" + std::to_string(num_faces) + " faces)";
      return false;
    }
  }
  return true;
}

}  // namespace

Eigen::Vector3d SurfacePosition(const TriMesh& mesh, const SurfacePoint& point) {
  auto heh = OpenMesh::make_smart(mesh.face_handle(point.face), mesh).halfedge().next();
  Vec3 p = Vec3::Zero();
  for (int i = 0; i < 3; ++i, heh = heh.next())
    p += point.bary[i] * ToEigen(mesh.point(heh.from()));
  return p;
}

bool ReadStrokes(const std::string& path, const TriMesh& mesh, std::vector<Stroke>* out,
                 std::string* error) {
  return StrokeReader(path, mesh, out, error).Read();
}

bool StrokeConstraints(const TriMesh& mesh, const MeshGeometry& geometry,
                       const std::vector<Stroke>& strokes, std::vector<RawConstraint>* out,
                       std::string* error) {
  const int num_faces = static_cast<int>(mesh.n_faces());
  CHECK_EQ(geometry.num_faces(), num_faces);
  for (const Stroke& stroke : strokes)
    if (!CheckStroke(stroke, num_faces, error)) return false;
  const SurfaceIndex index(mesh);
  const Tracer tracer(mesh, geometry, index);
  const double same_line = std::cos(kCrossingAngleDegrees * M_PI / 180.0);
  std::vector<int> constraint_of_face(num_faces, -1);
  out->clear();
  for (const Stroke& stroke : strokes) {
    std::vector<Piece> pieces;
    for (size_t k = 0; k + 1 < stroke.points.size(); ++k)
      tracer.Segment(stroke.points[k], stroke.points[k + 1], stroke.points[k].line, &pieces);
    // Pieces too short to carry a direction (a stroke through a vertex) are no visit.
    pieces.erase(std::remove_if(pieces.begin(), pieces.end(),
                                [&](const Piece& p) {
                                  return !(p.v.norm() > kMinPiece * index.mean_edge(p.face));
                                }),
                 pieces.end());
    if (pieces.empty()) {
      *error = FileLine(stroke.source, stroke.line) + ": stroke has zero length";
      return false;
    }
    for (size_t begin = 0; begin < pieces.size();) {
      const int f = pieces[begin].face;
      size_t end = begin + 1;
      while (end < pieces.size() && pieces[end].face == f) ++end;
      Vec3 t;
      const bool defined =
          VisitTangent(geometry, f, pieces.data() + begin, pieces.data() + end, &t);
      const int line = pieces[begin].line;
      begin = end;
      if (!defined) continue;
      int& c = constraint_of_face[f];
      if (c < 0) {
        RawConstraint raw;
        raw.face = f;
        raw.a = t;
        raw.line = line;
        c = static_cast<int>(out->size());
        out->push_back(raw);
        continue;
      }
      RawConstraint& raw = (*out)[c];
      if (std::fabs(raw.a.dot(t)) >= same_line) continue;  // the same direction again
      if (raw.full) continue;  // b taken: the same as b, or a third direction
      raw.full = true;
      raw.b = t;
    }
  }
  return true;
}

}  // namespace ipvf
