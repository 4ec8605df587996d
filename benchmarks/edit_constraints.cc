// Derives the constraint files of the paper's experiments (benchmarks/paper_figures.sh) from a
// constraint file in ipvf's text format (e.g. the constraints.txt an --curvature_constraints
// run writes: full frames along the principal directions):
//   --beta_angle=DEG  every full constraint's b becomes a turned by DEG about the face normal,
//                     with b's length kept: 45 gives the paper's Fig. 7 input ("a principal
//                     direction and a direction at 45 degrees to it"), 60 a skewed frame (Fig. 9).
//   --partial         only a is kept (Fig. 9: partial constraints, one direction per face).
//   --transfer_to=M2  the constraints of --mesh carried to another mesh of the same shape (the
//                     decimated and noisy copies of Fig. 8): each goes to the face of M2 closest
//                     to its face's centroid (brute force over M2's faces), its vectors projected
//                     to that face's plane; two landing on one face: the first is kept.
//   edit_constraints --mesh=M --constraints=C [--beta_angle=DEG] [--partial] [--transfer_to=M2]
//                    --output=OUT
// Writes OUT (ids of M2 with --transfer_to) and one line: constraints read, written, dropped.
#include <gflags/gflags.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "field/constraints.h"
#include "mesh/closest_point.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"
#include "util/atomic_file.h"

DEFINE_string(mesh, "", "Mesh the constraints belong to (obj, off, ply, stl).");
DEFINE_string(constraints, "", "Constraints of --mesh, ipvf's text format.");
DEFINE_double(beta_angle, 0.0, "Degrees: b := a turned by this about the normal (0: b kept).");
DEFINE_bool(partial, false, "Write a only.");
DEFINE_string(transfer_to, "", "Carry the constraints to this mesh (closest face).");
DEFINE_string(output, "", "Output constraints file.");

namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "edit_constraints: %s\n", message.c_str());
  return 1;
}

Eigen::Vector3d Normal(const ipvf::Triangle3& t) {
  return (t[1] - t[0]).cross(t[2] - t[0]).normalized();
}

Eigen::Vector3d Project(const Eigen::Vector3d& v, const Eigen::Vector3d& n) {
  return v - v.dot(n) * n;
}

}  // namespace

int main(int argc, char** argv) {
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  if (FLAGS_mesh.empty() || FLAGS_constraints.empty() || FLAGS_output.empty())
    return Fail("--mesh, --constraints and --output are required");
  if (!std::isfinite(FLAGS_beta_angle)) return Fail("--beta_angle must be finite");
  ipvf::TriMesh mesh, target;
  std::string error;
  if (!ipvf::ReadTriMesh(FLAGS_mesh, &mesh, &error)) return Fail(error);
  std::vector<ipvf::RawConstraint> raw;
  if (!ipvf::ParseConstraintsText(FLAGS_constraints, &raw, &error)) return Fail(error);
  for (const ipvf::RawConstraint& c : raw)
    if (c.face < 0 || c.face >= static_cast<int>(mesh.n_faces()))
      return Fail(FLAGS_constraints + ": line " + std::to_string(c.line) + ": face " +
                  std::to_string(c.face) + " is not a face of " + FLAGS_mesh);
  const bool transfer = !FLAGS_transfer_to.empty();
  if (transfer && !ipvf::ReadTriMesh(FLAGS_transfer_to, &target, &error)) return Fail(error);

  std::vector<ipvf::RawConstraint> out;
  std::vector<bool> taken(transfer ? target.n_faces() : mesh.n_faces(), false);
  int dropped = 0;
  for (ipvf::RawConstraint c : raw) {
    const ipvf::Triangle3 t = ipvf::FaceTriangle(mesh, c.face);
    Eigen::Vector3d n = Normal(t);
    if (transfer) {
      const Eigen::Vector3d centroid = (t[0] + t[1] + t[2]) / 3.0;
      double best = std::numeric_limits<double>::infinity();
      int best_face = -1;
      for (int g = 0; g < static_cast<int>(target.n_faces()); ++g) {
        const double d =
            (ipvf::ClosestPoint(centroid, ipvf::FaceTriangle(target, g)) - centroid).squaredNorm();
        if (d < best) best = d, best_face = g;
      }
      c.face = best_face;
      n = Normal(ipvf::FaceTriangle(target, best_face));
      c.a = Project(c.a, n);
      c.b = Project(c.b, n);
    }
    if (FLAGS_beta_angle != 0.0 && c.full)
      c.b = Eigen::AngleAxisd(FLAGS_beta_angle * M_PI / 180.0, n) * Project(c.a, n).normalized() *
            c.b.norm();
    if (FLAGS_partial) c.full = false;
    if (taken[c.face] || c.a.norm() == 0.0 || (c.full && c.b.norm() == 0.0)) {
      ++dropped;
      continue;
    }
    taken[c.face] = true;
    out.push_back(c);
  }
  if (!ipvf::WriteFileAtomically(FLAGS_output, ipvf::FormatConstraintsText(out), &error))
    return Fail(error);
  std::printf("edit_constraints: %zu read, %zu written to %s, %d dropped\n", raw.size(), out.size(),
              FLAGS_output.c_str(), dropped);
  return 0;
}
