// Per-face figures of a frame field and its parameterization (Diamanti et al. 2015, Fig. 7 and
// 11), one line of key=value:
//   field_stats --mesh=M --field=F.rawfield [--reference=R.rawfield] [--param=param.obj]
//               [--faces=LIST]
//   faces=N                  faces measured (all, or those listed in --faces)
//   frame_angle_dev_mean/_p95  per face |angle(alpha, beta) - 90| in degrees, the angle between
//                            the field's two directions as lines (Fig. 11: how far the frames
//                            are from orthogonal)
//   angle_change_mean/_max   with --reference: per face, for each of the reference's two
//                            directions, the angle in degrees to the nearer of the field's two
//                            directions, as lines (+-); the mean over both directions and the
//                            faces, and the largest (Fig. 7: how far the projection to an
//                            integrable field moved it, --reference=initial_field.rawfield)
//   isoline_angle_mean, isoline_angle_dev_p95, param_degenerate_faces
//                            with --param: per face the gradients of u and v from the triangle's
//                            3-D positions and its corners' (u, v); the angle between them as
//                            lines (= between the u and v iso-lines) in degrees, its mean, and
//                            the 95th percentile of |angle - 90|; faces where either gradient is
//                            zero are left out and counted
// Means are per face, unweighted; percentiles nearest-rank. The angles are taken between the 3-D
// world vectors (all tangent to their face), so no local frames are involved.
// --mesh goes through ipvf's reader (validated, faces in file order). The fields are Directional
// .rawfield files (`N #F`, then per face N 3-D vectors) read with ipvf's reader and converted as
// ipvf converts them (N = 4: alpha beta -alpha -beta in any order; N = 2: alpha beta); #F must be
// the mesh's. --param is an OBJ with `v`, `vt` and `f v/vt v/vt v/vt` lines (as ipvf writes
// param.obj) whose faces are the mesh's, in the same order (corners may be rotated). --faces is a
// text file whose lines start with a 0-based face id (e.g. an ipvf constraints file, `face_id ax
// ay az [bx by bz]`); blank lines and `#` comments are skipped, repeated ids count once.
#include <gflags/gflags.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "field/field_io.h"
#include "integrate/param_io.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"

DEFINE_string(mesh, "", "The mesh the fields live on (OBJ, OFF, PLY or STL).");
DEFINE_string(field, "", "The field to measure (.rawfield, N = 4 or 2).");
DEFINE_string(reference, "", "Optional field to measure the angle change against (.rawfield).");
DEFINE_string(param, "",
              "Optional parameterization (OBJ with vt per face corner, ipvf's param.obj).");
DEFINE_string(faces, "", "Optional text file: restrict the averages to the face ids in column 1.");

namespace {

constexpr double kDegrees = 180.0 / M_PI;

// Angle between two vectors as lines, in [0, 90] degrees.
double LineAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double angle = std::atan2(a.cross(b).norm(), a.dot(b)) * kDegrees;  // [0, 180]
  return std::min(angle, 180.0 - angle);
}

double Mean(const std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v;
  return x.empty() ? NAN : sum / x.size();
}

// Nearest rank: the smallest value with at least fraction p of the values at or below it.
double Percentile(std::vector<double> x, double p) {
  if (x.empty()) return NAN;
  const size_t rank = static_cast<size_t>(std::ceil(p * x.size())) - 1;
  std::nth_element(x.begin(), x.begin() + rank, x.end());
  return x[rank];
}

std::string Number(double x) {
  if (std::isnan(x)) return "nan";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.6g", x);
  return buffer;
}

// Per face alpha and beta in world coordinates, read and converted by ipvf's own readers.
bool ReadFrames(const std::string& path, const ipvf::MeshGeometry& geometry,
                std::vector<std::array<Eigen::Vector3d, 2>>* frames, std::string* error) {
  ipvf::RawField raw;
  ipvf::FrameField field;
  if (!ipvf::ReadRawField(path, &raw, error) ||
      !ipvf::RawFieldToFrameField(raw, geometry, path, &field, error))
    return false;
  frames->resize(field.num_faces());
  for (int f = 0; f < field.num_faces(); ++f)
    (*frames)[f] = {geometry.ToWorld(f, field.alpha(f)), geometry.ToWorld(f, field.beta(f))};
  return true;
}

// The face ids on the first column of a text file, as a per-face mask.
bool ReadFaceList(const std::string& path, int num_faces, std::vector<bool>* selected,
                  std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open";
    return false;
  }
  selected->assign(num_faces, false);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    std::istringstream fields(line);
    std::string token;
    if (!(fields >> token)) continue;
    char* end = nullptr;
    errno = 0;
    const long id = std::strtol(token.c_str(), &end, 10);
    if (errno != 0 || *end != '\0') {
      *error = path + ":" + std::to_string(number) + ": '" + token + "' is not a face id";
      return false;
    }
    if (id < 0 || id >= num_faces) {
      *error = path + ":" + std::to_string(number) + ": face " + token + " out of range (" +
               std::to_string(num_faces) + " faces)";
      return false;
    }
    (*selected)[id] = true;
  }
  return true;
}

// ipvf's param.obj (ReadParamObj, src/integrate/param_io.h), checked against the mesh: per
// mesh face its corner (u, v), rotated to the mesh face's corner order.
bool ReadParamUv(const std::string& path, const ipvf::TriMesh& mesh,
                 std::vector<std::array<Eigen::Vector2d, 3>>* corner_uv, std::string* error) {
  ipvf::ParamObj param;
  if (!ipvf::ReadParamObj(path, &param, error)) return false;
  if (param.faces.size() != mesh.n_faces()) {
    *error = path + ": has " + std::to_string(param.faces.size()) + " faces, the mesh has " +
             std::to_string(mesh.n_faces());
    return false;
  }
  for (int f = 0; f < static_cast<int>(param.faces.size()); ++f) {
    const std::array<int, 3>& v = param.faces[f];
    std::array<int, 3> m{};
    int k = 0;
    for (const auto& vh : mesh.fv_range(mesh.face_handle(f))) m[k++] = vh.idx();
    int shift = -1;
    for (int s = 0; s < 3 && shift < 0; ++s)
      if (v[s] == m[0] && v[(s + 1) % 3] == m[1] && v[(s + 2) % 3] == m[2]) shift = s;
    if (shift < 0) {
      *error = path + ": face " + std::to_string(f) + " is not the mesh's face " +
               std::to_string(f) + " (" + std::to_string(m[0]) + " " + std::to_string(m[1]) + " " +
               std::to_string(m[2]) + ", 0-based)";
      return false;
    }
    const auto& t = param.corner_uv[f];
    corner_uv->push_back({t[shift], t[(shift + 1) % 3], t[(shift + 2) % 3]});
  }
  return true;
}

// Gradient of the linear function with values s[k] at the corners p[k] of a triangle:
// sum_k s[k] n x (p[k+2] - p[k+1]) / (2 area), n the unit normal.
Eigen::Vector3d Gradient(const std::array<Eigen::Vector3d, 3>& p, const std::array<double, 3>& s) {
  const Eigen::Vector3d twice_area_n = (p[1] - p[0]).cross(p[2] - p[0]);
  const double twice_area = twice_area_n.norm();
  const Eigen::Vector3d n = twice_area_n / twice_area;
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) g += s[k] * n.cross(p[(k + 2) % 3] - p[(k + 1) % 3]);
  return g / twice_area;
}

}  // namespace

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "field_stats --mesh=M --field=F.rawfield [--reference=R.rawfield] [--param=param.obj] "
      "[--faces=LIST]");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  if (FLAGS_mesh.empty() || FLAGS_field.empty()) {
    std::fprintf(stderr, "field_stats: --mesh and --field are required\n");
    return 1;
  }
  ipvf::TriMesh mesh;
  ipvf::MeshGeometry geometry;
  std::string error;
  if (!ipvf::ReadTriMesh(FLAGS_mesh, &mesh, &error)) {
    std::fprintf(stderr, "field_stats: %s\n", error.c_str());
    return 1;
  }
  if (!ipvf::ComputeMeshGeometry(mesh, &geometry, &error)) {
    std::fprintf(stderr, "field_stats: %s: %s\n", FLAGS_mesh.c_str(), error.c_str());
    return 1;
  }
  const int num_faces = geometry.num_faces();
  std::vector<std::array<Eigen::Vector3d, 2>> field, reference;
  std::vector<std::array<Eigen::Vector2d, 3>> corner_uv;
  std::vector<bool> selected(num_faces, true);
  if (!ReadFrames(FLAGS_field, geometry, &field, &error) ||
      (!FLAGS_reference.empty() && !ReadFrames(FLAGS_reference, geometry, &reference, &error)) ||
      (!FLAGS_param.empty() && !ReadParamUv(FLAGS_param, mesh, &corner_uv, &error)) ||
      (!FLAGS_faces.empty() && !ReadFaceList(FLAGS_faces, num_faces, &selected, &error))) {
    std::fprintf(stderr, "field_stats: %s\n", error.c_str());
    return 1;
  }

  std::vector<double> frame_dev, change, isoline, isoline_dev;
  int measured = 0, degenerate = 0;
  for (int f = 0; f < num_faces; ++f) {
    if (!selected[f]) continue;
    ++measured;
    const auto& [alpha, beta] = field[f];
    frame_dev.push_back(std::abs(LineAngle(alpha, beta) - 90.0));
    if (!reference.empty())
      for (const Eigen::Vector3d& r : reference[f])
        change.push_back(std::min(LineAngle(r, alpha), LineAngle(r, beta)));
    if (!corner_uv.empty()) {
      std::array<Eigen::Vector3d, 3> p;
      std::array<double, 3> u{}, v{};
      int k = 0;
      for (const auto& vh : mesh.fv_range(mesh.face_handle(f))) {
        const auto& q = mesh.point(vh);
        p[k] = Eigen::Vector3d(q[0], q[1], q[2]);
        u[k] = corner_uv[f][k].x();
        v[k] = corner_uv[f][k].y();
        ++k;
      }
      const Eigen::Vector3d gu = Gradient(p, u), gv = Gradient(p, v);
      if (!(gu.norm() > 0.0 && gv.norm() > 0.0) || !gu.allFinite() || !gv.allFinite()) {
        ++degenerate;
        continue;
      }
      const double angle = LineAngle(gu, gv);
      isoline.push_back(angle);
      isoline_dev.push_back(std::abs(angle - 90.0));
    }
  }
  if (measured == 0) {
    std::fprintf(stderr, "field_stats: %s: lists no faces\n", FLAGS_faces.c_str());
    return 1;
  }

  std::printf("faces=%d frame_angle_dev_mean=%s frame_angle_dev_p95=%s", measured,
              Number(Mean(frame_dev)).c_str(), Number(Percentile(frame_dev, 0.95)).c_str());
  if (!reference.empty())
    std::printf(" angle_change_mean=%s angle_change_max=%s", Number(Mean(change)).c_str(),
                Number(*std::max_element(change.begin(), change.end())).c_str());
  if (!corner_uv.empty())
    std::printf(" isoline_angle_mean=%s isoline_angle_dev_p95=%s param_degenerate_faces=%d",
                Number(Mean(isoline)).c_str(), Number(Percentile(isoline_dev, 0.95)).c_str(),
                degenerate);
  std::printf("\n");
  return 0;
}
