#include "field/stroke_tracer.h"

#include <algorithm>
#include <limits>

namespace ipvf {
namespace {

using Vec3 = Eigen::Vector3d;

constexpr int kMaxWalkSteps = 10000;     // face crossings between two samples before a jump
constexpr double kMinSampleStep = 1e-6;  // of the chord: at most a million samples per segment

// Barycentric coordinates of the projection of q onto the triangle's plane.
Vec3 PlaneBarycentric(const Vec3& q, const Triangle3& t) {
  const Vec3 e0 = t[1] - t[0], e1 = t[2] - t[0], r = q - t[0];
  const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1);
  const double d20 = r.dot(e0), d21 = r.dot(e1);
  const double denom = d00 * d11 - d01 * d01;
  const double v = (d11 * d20 - d01 * d21) / denom, w = (d00 * d21 - d01 * d20) / denom;
  return {1.0 - v - w, v, w};
}

// The edge (as the index of the vertex opposite it) through which the path x + t d, t > 0, in
// barycentric coordinates leaves the face first, without turning back through the edge opposite
// `entry`; -1 if it leaves through none. *t_exit is its t.
int ExitEdge(const Vec3& x, const Vec3& d, int entry, double* t_exit) {
  int exit = -1;
  *t_exit = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (!(d[i] < -1e-14)) continue;
    const double t = x[i] / -d[i];
    if (i == entry && t <= 1e-12) continue;  // no turning back through the same edge
    if (t < *t_exit) {
      *t_exit = t;
      exit = i;
    }
  }
  return exit;
}

}  // namespace

void StrokeTracer::Segment(const SurfacePoint& a, const SurfacePoint& b, int line,
                           std::vector<StrokePiece>* pieces) const {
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

Vec3 StrokeTracer::Project(int f, const Vec3& v) const {
  return v - geometry_.face_n[f] * geometry_.face_n[f].dot(v);
}

bool StrokeTracer::Cross(int i, int* f, Vec3* bary, int* entry) const {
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
  *bary = NormalizedWeights(moved);
  return true;
}

int StrokeTracer::SharedEdge(int f, int g) const {
  for (int i = 0; i < 3; ++i) {
    const auto gh = OpenMesh::make_smart(index_.corners(f).opposite[i], mesh_).opp().face();
    if (gh.is_valid() && gh.idx() == g) return i;
  }
  return -1;
}

Vec3 StrokeTracer::Unfold(int f, int i, int g, const Vec3& p) const {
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

void StrokeTracer::Walk(const SurfacePoint& from, const SurfacePoint& to, int line,
                        std::vector<StrokePiece>* pieces) const {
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
    double t_exit = 0;
    const int exit = ExitEdge(x, d, entry, &t_exit);
    // The aim's projection lies inside this face (beyond a fold sharper than a right angle,
    // towards a target that is not a neighbour): jump. A projection on an edge (a right
    // angle, up to rounding) still crosses it.
    if (exit < 0 || t_exit > 1 + 1e-9) break;
    Vec3 y = x + t_exit * d;
    y[exit] = 0;
    y = NormalizedWeights(y);
    pieces->push_back({f, index_.Position(f, y) - px, line});
    x = y;
    if (!Cross(exit, &f, &x, &entry)) break;  // a boundary edge
  }
  // Jump: the chord from here to the target, projected to both faces.
  const Vec3 chord = target - index_.Position(f, x);
  pieces->push_back({f, Project(f, chord), line});
  pieces->push_back({to.face, Project(to.face, chord), line});
}

}  // namespace ipvf
