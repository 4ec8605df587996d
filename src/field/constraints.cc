#include "field/constraints.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "field/field_io.h"
#include "util/text_reader.h"

namespace ipvf {
namespace {

// One DMAT row as a raw constraint (level 2: both vectors; 1: the first only). False if `id` is
// not a non-negative integer face id; the caller names the file and row.
bool DmatRowConstraint(double id, const Eigen::Vector3d& a, const Eigen::Vector3d& b, int level,
                       int row, RawConstraint* c) {
  if (id != std::floor(id) || id < 0 || id > 2e9) return false;
  c->face = static_cast<int>(id);
  c->a = a;
  c->b = b;
  c->full = level >= 2;
  c->line = row;
  return true;
}

}  // namespace

bool ParseConstraintsText(const std::string& path, std::vector<RawConstraint>* out,
                          std::string* error) {
  TextReader reader(path);
  if (!reader.ok()) {
    *error = reader.OpenError();
    return false;
  }
  out->clear();
  std::vector<std::string> tokens;
  while (reader.NextLine(&tokens)) {
    const int line_number = reader.line();
    if (tokens.size() != 4 && tokens.size() != 7) {
      *error = reader.Error("expected 'face_id ax ay az' or 'face_id ax ay az bx by bz', got " +
                            std::to_string(tokens.size()) + " columns");
      return false;
    }
    double values[7];
    for (size_t k = 0; k < tokens.size(); ++k) {
      if (!ParseNumber(tokens[k], &values[k])) {
        *error = reader.Error("'" + tokens[k] + "' is not a number");
        return false;
      }
      if (!std::isfinite(values[k])) {
        *error = reader.Error("NaN or Inf value");
        return false;
      }
    }
    if (values[0] != std::floor(values[0]) || values[0] < 0 || values[0] > 2e9) {
      *error = reader.Error("face id '" + tokens[0] + "' is not a non-negative integer");
      return false;
    }
    RawConstraint c;
    c.face = static_cast<int>(values[0]);
    c.a = {values[1], values[2], values[3]};
    c.full = tokens.size() == 7;
    if (c.full) c.b = {values[4], values[5], values[6]};
    c.line = line_number;
    out->push_back(c);
  }
  return true;
}

bool ReadConstraintsDmat(const std::string& b_path, const std::string& bc_path, int level,
                         std::vector<RawConstraint>* out, std::string* error) {
  Eigen::MatrixXd b, bc;
  if (!ReadDmat(b_path, &b, error) || !ReadDmat(bc_path, &bc, error)) return false;
  if (b.cols() != 1) {
    *error = b_path + ": expected #b by 1 face ids, got " + std::to_string(b.rows()) + " by " +
             std::to_string(b.cols());
    return false;
  }
  if (bc.cols() != 6 || bc.rows() != b.rows()) {
    *error = bc_path + ": expected " + std::to_string(b.rows()) + " by 6 constraint vectors, got " +
             std::to_string(bc.rows()) + " by " + std::to_string(bc.cols());
    return false;
  }
  out->clear();
  for (int i = 0; i < b.rows(); ++i) {
    RawConstraint c;
    if (!DmatRowConstraint(b(i, 0), bc.row(i).segment<3>(0).transpose(),
                           bc.row(i).segment<3>(3).transpose(), level, i + 1, &c)) {
      *error = b_path + ": entry " + std::to_string(i) + " is not a non-negative integer face id";
      return false;
    }
    out->push_back(c);
  }
  return true;
}

bool ReadConstraintsDmatTable(const std::string& path, int num_faces, int level,
                              std::vector<RawConstraint>* out, std::string* error) {
  Eigen::MatrixXd m;
  if (!ReadDmat(path, &m, error)) return false;
  if (m.cols() != 7) {
    *error = path + ": expected #b by 7 rows [face id, a, b], got " + std::to_string(m.rows()) +
             " by " + std::to_string(m.cols());
    return false;
  }
  bool flags = m.rows() == num_faces;
  for (int i = 0; flags && i < m.rows(); ++i) flags = m(i, 0) == 0.0 || m(i, 0) == 1.0;
  out->clear();
  for (int i = 0; i < m.rows(); ++i) {
    if (flags && m(i, 0) == 0.0) continue;
    RawConstraint c;
    if (!DmatRowConstraint(flags ? i : m(i, 0), m.row(i).segment<3>(1).transpose(),
                           m.row(i).segment<3>(4).transpose(), level, i + 1, &c)) {
      *error = path + ": row " + std::to_string(i + 1) + " has no non-negative integer face id";
      return false;
    }
    out->push_back(c);
  }
  return true;
}

bool PrepareConstraints(const std::vector<RawConstraint>& raw, const MeshGeometry& geometry,
                        const std::string& source, std::vector<FaceConstraint>* out,
                        std::string* error) {
  const int num_faces = geometry.num_faces();
  std::vector<int> seen(num_faces, 0);
  out->clear();
  double length_sum = 0.0;
  int length_count = 0;
  for (const RawConstraint& c : raw) {
    const std::string where = FileLine(source, c.line);
    if (c.face < 0 || c.face >= num_faces) {
      *error = where + ": face id " + std::to_string(c.face) + " is out of range (the mesh has " +
               std::to_string(num_faces) + " faces)";
      return false;
    }
    if (seen[c.face]) {
      *error = where + ": face " + std::to_string(c.face) +
               " is constrained twice (first at line " + std::to_string(seen[c.face]) + ")";
      return false;
    }
    seen[c.face] = c.line;
    FaceConstraint fc;
    fc.face = c.face;
    fc.full = c.full;
    const Eigen::Vector3d* vectors[2] = {&c.a, &c.b};
    std::complex<double> local[2];
    for (int k = 0; k < (c.full ? 2 : 1); ++k) {
      const Eigen::Vector3d& v = *vectors[k];
      const double len = v.norm();
      if (!(len > 0.0) || !std::isfinite(len)) {
        *error = where + ": face " + std::to_string(c.face) + ": constraint vector " +
                 (k == 0 ? "a" : "b") + " has zero length";
        return false;
      }
      local[k] = geometry.ToLocal(c.face, v);  // projection to the face plane
      if (std::abs(local[k]) < 1e-6 * len) {
        *error = where + ": face " + std::to_string(c.face) + ": constraint vector " +
                 (k == 0 ? "a" : "b") + " is along the face normal";
        return false;
      }
      // Paper §5 "Note": iso-line direction -> gradient direction, rotate by +pi/2.
      local[k] *= std::complex<double>(0.0, 1.0);
      length_sum += std::abs(local[k]);
      ++length_count;
    }
    fc.alpha = local[0];
    if (c.full) {
      double orientation = std::imag(local[1] * std::conj(local[0]));
      if (std::fabs(orientation) < 1e-6 * std::abs(local[0]) * std::abs(local[1])) {
        *error = where + ": face " + std::to_string(c.face) +
                 ": constraint vectors a and b are parallel";
        return false;
      }
      // Keep the geometric order of Eq. 15: {a, b, -a, -b} counter-clockwise.
      fc.beta = orientation > 0 ? local[1] : -local[1];
    }
    out->push_back(fc);
  }
  if (length_count > 0) {
    const double scale = length_count / length_sum;
    for (FaceConstraint& fc : *out) {
      fc.alpha *= scale;
      fc.beta *= scale;
    }
  }
  return true;
}

std::string FormatConstraintsText(const std::vector<RawConstraint>& raw) {
  std::string out =
      "# face_id ax ay az [bx by bz]: iso-line directions, world coordinates (ipvf "
      "--constraints)\n";
  char line[512];
  for (const RawConstraint& c : raw) {
    int n =
        std::snprintf(line, sizeof line, "%d %.17g %.17g %.17g", c.face, c.a.x(), c.a.y(), c.a.z());
    if (c.full)
      n +=
          std::snprintf(line + n, sizeof line - n, " %.17g %.17g %.17g", c.b.x(), c.b.y(), c.b.z());
    out.append(line, n).push_back('\n');
  }
  return out;
}

}  // namespace ipvf
