#include "field/field_io.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <utility>

#include "util/text_reader.h"

namespace ipvf {
namespace {

// The entries a header announces must fit in the file: each needs at least `bytes_each` bytes
// (1 for an ASCII number, which keeps line-level parse errors first; 8 for a binary double).
// Checked before allocating, so that a corrupt count gives a message instead of an out-of-memory
// abort or a long stall (both found by fuzzing: tests/fuzz/corpus/*/crash-*). Doubles: no overflow.
bool FitsInFile(const std::string& path, double entries, double bytes_each, const std::string& what,
                std::string* error) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || entries * bytes_each <= static_cast<double>(size)) return true;
  *error = path + ": the header announces " + what + ", more than the file's " +
           std::to_string(size) + " bytes can hold (truncated or corrupt file)";
  return false;
}

// The number formats (.rawfield, .ffield, DMAT) have no comments: a '#' is a bad number.
TextReader::Options NumberFile(bool binary = false) {
  TextReader::Options options;
  options.hash_comments = false;
  options.binary = binary;
  return options;
}

// True at the end of the file; else fills *error: extra data after `num_faces` faces.
bool ExpectEndAfterFaces(TextReader* reader, long num_faces, std::string* error) {
  if (reader->AtEnd()) return true;
  *error = reader->Error("extra data after " + std::to_string(num_faces) + " faces");
  return false;
}

}  // namespace

bool ReadRawField(const std::string& path, RawField* field, std::string* error) {
  TextReader reader(path, NumberFile());
  if (!reader.ok()) {
    *error = reader.OpenError();
    return false;
  }
  long n = 0, num_faces = 0;
  if (!reader.NextInteger(&n, "N (vectors per face)", error) ||
      !reader.NextInteger(&num_faces, "the face count", error))
    return false;
  if (n < 1 || n > 64 || num_faces < 1) {
    *error = reader.Error(1, "bad header '" + std::to_string(n) + " " + std::to_string(num_faces) +
                                 "' (expected 'N #F' with N >= 1 and #F >= 1)");
    return false;
  }
  if (!FitsInFile(path, double(num_faces) * double(n) * 3, 1,
                  std::to_string(num_faces) + " faces of " + std::to_string(n) + " vectors", error))
    return false;
  field->n = static_cast<int>(n);
  field->vectors.assign(num_faces, std::vector<Eigen::Vector3d>(n));
  for (long f = 0; f < num_faces; ++f)
    for (long k = 0; k < n; ++k)
      for (int c = 0; c < 3; ++c)
        if (!reader.NextNumber(&field->vectors[f][k][c], "a vector coordinate", error))
          return false;
  return ExpectEndAfterFaces(&reader, num_faces, error);
}

bool ReadFfield(const std::string& path, RawField* field, std::string* error) {
  TextReader reader(path, NumberFile());
  if (!reader.ok()) {
    *error = reader.OpenError();
    return false;
  }
  std::string line;
  long num_faces = -1;
  // Header: comments and an optional target_frame line, then the face count, then one line
  // of column names.
  while (reader.NextRawLine(&line)) {
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#' ||
        line.compare(first, 12, "target_frame") == 0)
      continue;
    char* end = nullptr;
    num_faces = std::strtol(line.c_str() + first, &end, 10);
    if (end == line.c_str() + first || num_faces < 1) {
      *error = reader.Error("expected the face count, got '" + line + "'");
      return false;
    }
    break;
  }
  if (num_faces < 1) {
    *error = reader.FileError("no face count (not a .ffield file)");
    return false;
  }
  if (!reader.NextRawLine(&line)) {
    *error = reader.Error(reader.line() + 1, "file ends after the face count");
    return false;
  }
  if (!FitsInFile(path, double(num_faces) * 8, 1, std::to_string(num_faces) + " faces", error))
    return false;
  field->n = 2;
  field->vectors.assign(num_faces, std::vector<Eigen::Vector3d>(2));
  for (long f = 0; f < num_faces; ++f) {
    double k[2];
    if (!reader.NextNumber(&k[0], "k1", error) || !reader.NextNumber(&k[1], "k2", error))
      return false;
    for (int v = 0; v < 2; ++v)
      for (int c = 0; c < 3; ++c)
        if (!reader.NextNumber(&field->vectors[f][v][c], "a direction coordinate", error))
          return false;
  }
  return ExpectEndAfterFaces(&reader, num_faces, error);
}

namespace {

// Directional's raw field: `N #F`, then per face the N world vectors vectors(f) (an array of N),
// full precision.
template <int N, typename Vectors>
std::string FormatVectors(int num_faces, const Vectors& vectors) {
  std::string out;
  out.reserve(static_cast<size_t>(num_faces) * 3 * N * 24 + 32);
  out += std::to_string(N) + " " + std::to_string(num_faces) + "\n";
  char buffer[64];
  for (int f = 0; f < num_faces; ++f) {
    const std::array<Eigen::Vector3d, N> vs = vectors(f);
    for (int k = 0; k < N; ++k)
      for (int c = 0; c < 3; ++c) {
        std::snprintf(buffer, sizeof(buffer), "%.17g", vs[k][c]);
        out += buffer;
        out += (k == N - 1 && c == 2) ? '\n' : ' ';
      }
  }
  return out;
}

}  // namespace

std::string FormatRawField(const FrameField& field, const MeshGeometry& geometry) {
  return FormatVectors<4>(field.num_faces(), [&](int f) {
    const Eigen::Vector3d a = geometry.ToWorld(f, field.alpha(f));
    const Eigen::Vector3d b = geometry.ToWorld(f, field.beta(f));
    return std::array<Eigen::Vector3d, 4>{a, b, -a, -b};
  });
}

namespace {

// Face f's vectors of `raw` in its local frame; false (error names the file, the line and the
// face) on a zero-length vector or one not tangent to the face.
bool LocalVectors(const RawField& raw, const MeshGeometry& geometry, const std::string& path, int f,
                  std::vector<std::complex<double>>* c, std::string* error) {
  const auto& vs = raw.vectors[f];
  const std::string where = path + ":" + std::to_string(f + 2) + ": face " + std::to_string(f);
  c->resize(vs.size());
  for (size_t k = 0; k < vs.size(); ++k) {
    const double len = vs[k].norm();
    if (!(len > 0.0)) {
      *error = where + " has a zero-length vector";
      return false;
    }
    if (std::fabs(vs[k].dot(geometry.face_n[f])) > 1e-3 * len) {
      *error = where + " has a vector that is not tangent to the face";
      return false;
    }
    (*c)[k] = geometry.ToLocal(f, vs[k]);
  }
  return true;
}

bool CheckFaceCount(const RawField& raw, const MeshGeometry& geometry, const std::string& path,
                    std::string* error) {
  if (static_cast<int>(raw.vectors.size()) == geometry.num_faces()) return true;
  *error = path + ": has " + std::to_string(raw.vectors.size()) + " faces, the mesh has " +
           std::to_string(geometry.num_faces());
  return false;
}

}  // namespace

std::string FormatSixRawField(const FrameField& field, const MeshGeometry& geometry) {
  return FormatVectors<6>(field.num_faces(), [&](int f) {
    std::array<Eigen::Vector3d, 6> vs;
    for (int k = 0; k < 6; ++k) vs[k] = geometry.ToWorld(f, SixFieldVector(field, f, k));
    return vs;
  });
}

bool RawFieldToSixField(const RawField& raw, const MeshGeometry& geometry, const std::string& path,
                        FrameField* field, std::string* error) {
  if (!CheckFaceCount(raw, geometry, path, error)) return false;
  if (raw.n != 6) {
    *error = path + ": has N = " + std::to_string(raw.n) + " vectors per face; a 6-field needs 6";
    return false;
  }
  *field = FrameField(geometry.num_faces());
  std::vector<std::complex<double>> c;
  for (int f = 0; f < geometry.num_faces(); ++f) {
    if (!LocalVectors(raw, geometry, path, f, &c, error)) return false;
    // Counter-clockwise from the first vector: by the angle of c[k] / c[0] in [0, 2 pi).
    std::vector<std::pair<double, int>> order;
    for (int k = 0; k < 6; ++k) {
      double angle = std::arg(c[k] * std::conj(c[0]));
      if (angle < 0.0) angle += 2.0 * M_PI;
      order.push_back({k == 0 ? 0.0 : angle, k});
    }
    std::sort(order.begin(), order.end());
    std::complex<double> v[6];
    double length = 0.0;
    for (int k = 0; k < 6; ++k) {
      v[k] = c[order[k].second];
      length += std::abs(v[k]) / 6.0;
    }
    const std::complex<double> alpha = 0.5 * (v[0] - v[3]);
    const std::complex<double> minus_gamma = 0.5 * (v[1] - v[4]);
    const std::complex<double> beta = 0.5 * (v[2] - v[5]);
    double mismatch = std::abs(alpha + beta - minus_gamma);
    for (int k = 0; k < 3; ++k) mismatch = std::max(mismatch, std::abs(v[k] + v[k + 3]));
    if (!(mismatch <= 1e-6 * length)) {
      *error = path + ":" + std::to_string(f + 2) + ": face " + std::to_string(f) +
               " is not a 6-field with alpha + beta + gamma = 0 in three opposite pairs "
               "(off by " +
               std::to_string(mismatch / length) + " of its mean length)";
      return false;
    }
    field->set(f, alpha, beta);
  }
  return true;
}

bool RawFieldToFrameField(const RawField& raw, const MeshGeometry& geometry,
                          const std::string& path, FrameField* field, std::string* error) {
  const int num_faces = geometry.num_faces();
  if (!CheckFaceCount(raw, geometry, path, error)) return false;
  if (raw.n != 4 && raw.n != 2) {
    *error = path + ": has N = " + std::to_string(raw.n) +
             " vectors per face; a frame field needs N = 4 (alpha beta -alpha -beta) or 2";
    return false;
  }
  *field = FrameField(num_faces);
  for (int f = 0; f < num_faces; ++f) {
    const int line = f + 2;
    std::vector<std::complex<double>> c;
    if (!LocalVectors(raw, geometry, path, f, &c, error)) return false;
    std::complex<double> alpha, beta;
    if (raw.n == 2) {
      alpha = c[0];
      beta = c[1];
    } else {
      // -alpha: the vector most opposite to c[0]; beta: of the other two, the one left of alpha.
      int opp = 1;
      for (int k = 2; k < 4; ++k)
        // By angle, not by dot product: with |beta| > |alpha|, -beta has a more negative dot
        // product with alpha than -alpha has (found when ipvf could not read its own
        // field.rawfield of horsers.off).
        if (std::real(c[k] * std::conj(c[0])) / std::abs(c[k]) <
            std::real(c[opp] * std::conj(c[0])) / std::abs(c[opp]))
          opp = k;
      int rest[2], m = 0;
      for (int k = 1; k < 4; ++k)
        if (k != opp) rest[m++] = k;
      alpha = 0.5 * (c[0] - c[opp]);
      beta = 0.5 * (c[rest[0]] - c[rest[1]]);
    }
    if (std::imag(beta * std::conj(alpha)) < 0.0) beta = -beta;
    if (!(std::imag(beta * std::conj(alpha)) > 1e-9 * std::abs(alpha) * std::abs(beta))) {
      *error = path + ":" + std::to_string(line) + ": face " + std::to_string(f) +
               " has parallel vectors (not a frame)";
      return false;
    }
    field->set(f, alpha, beta);
  }
  return true;
}

namespace {

// "cols rows" from a DMAT header line (with `exact`, nothing after them).
bool DmatSize(const std::string& line, bool exact, long* cols, long* rows) {
  const std::vector<std::string> t = SplitTokens(line);
  return (exact ? t.size() == 2 : t.size() >= 2) && ParseInteger(t[0], cols) &&
         ParseInteger(t[1], rows);
}

}  // namespace

bool ReadDmat(const std::string& path, Eigen::MatrixXd* matrix, std::string* error) {
  TextReader reader(path, NumberFile(/*binary=*/true));
  if (!reader.ok()) {
    *error = reader.OpenError();
    return false;
  }
  std::string header;
  if (!reader.NextRawLine(&header)) {
    *error = reader.Error(1, "empty file (expected a DMAT header 'cols rows')");
    return false;
  }
  long cols = -1, rows = -1;
  if (!DmatSize(header, /*exact=*/true, &cols, &rows) || cols < 0 || rows < 0) {
    *error = reader.Error("bad DMAT header '" + header + "' (expected 'cols rows')");
    return false;
  }
  if (cols == 0 && rows == 0) {  // binary DMAT: second header line, then raw doubles
    std::string header2;
    reader.NextRawLine(&header2);
    if (!DmatSize(header2, /*exact=*/false, &cols, &rows) || cols <= 0 || rows <= 0 ||
        double(cols) * double(rows) > 2e9) {
      *error = reader.Error(2, "bad binary DMAT header '" + header2 + "'");
      return false;
    }
    if (!FitsInFile(path, double(cols) * double(rows), sizeof(double),
                    std::to_string(cols) + "x" + std::to_string(rows) + " doubles", error))
      return false;
    matrix->resize(rows, cols);
    std::istream& in = reader.stream();
    in.read(reinterpret_cast<char*>(matrix->data()),
            static_cast<std::streamsize>(sizeof(double) * rows * cols));
    if (in.gcount() != static_cast<std::streamsize>(sizeof(double) * rows * cols)) {
      *error = reader.FileError("binary DMAT ends early (expected " + std::to_string(rows * cols) +
                                " doubles)");
      return false;
    }
    if (!matrix->allFinite()) {
      *error = reader.FileError("binary DMAT holds NaN or Inf");
      return false;
    }
    return true;
  }
  if (double(cols) * double(rows) > 2e9 || cols > 2000000000L || rows > 2000000000L) {
    *error = reader.Error(1, "DMAT header '" + header + "' is too large");
    return false;
  }
  if (!FitsInFile(path, double(cols) * double(rows), 1,
                  std::to_string(cols) + "x" + std::to_string(rows) + " entries", error))
    return false;
  matrix->resize(rows, cols);
  // Column-major in the file and in Eigen. One loop over the entries: a header like
  // '44132132341 0' announces no entries, and nested loops would still spin over the columns
  // (a fuzz-found stall, tests/fuzz/corpus/dmat/crash-timeout-*).
  const long entries = rows * cols;
  for (long k = 0; k < entries; ++k) {
    double v;
    if (!reader.NextNumber(&v, "a matrix entry", error)) return false;
    matrix->data()[k] = v;
  }
  if (!reader.AtEnd()) {
    *error = reader.FileError("more entries than the header's " + std::to_string(cols) + "x" +
                              std::to_string(rows));
    return false;
  }
  return true;
}

}  // namespace ipvf
