#include "mesh/mesh_io.h"

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "util/text_reader.h"

namespace ipvf {
bool ReadObj(const std::string& path, PolygonSoup* soup, std::string* error) {
  TextReader reader(path);
  if (!reader.ok()) {
    *error = reader.OpenError();
    return false;
  }
  auto fail = [&](const std::string& what) {
    *error = reader.Error(what);
    return false;
  };
  std::vector<std::string> t;
  while (reader.NextLine(&t)) {
    if (t[0] == "v") {
      std::array<double, 3> p;
      if (!ParseNumbers(t, 1, 3, p.data())) return fail("a vertex needs 3 numbers");
      soup->points.push_back(p);
      soup->point_line.push_back(reader.line());
    } else if (t[0] == "f") {
      std::vector<int> polygon;
      for (size_t k = 1; k < t.size(); ++k) {
        long index = 0;
        if (!ParseInteger(t[k].substr(0, t[k].find('/')), &index) || index == 0)
          return fail("unparsable face index '" + t[k] + "'");
        // OBJ counts from 1; negative indices count back from the last vertex read.
        const long n = static_cast<long>(soup->points.size());
        const long zero_based = index > 0 ? index - 1 : n + index;
        if (zero_based < 0 || zero_based >= n)
          return fail("face index " + t[k] + " is out of range (" + std::to_string(n) +
                      " vertices so far)");
        polygon.push_back(static_cast<int>(zero_based));
      }
      if (polygon.size() < 3) return fail("a face needs at least 3 vertices");
      soup->polygons.push_back(std::move(polygon));
      soup->polygon_line.push_back(reader.line());
    }
  }
  return true;
}

bool ReadOff(const std::string& path, PolygonSoup* soup, std::string* error) {
  TextReader reader(path);  // comments (#) and blank lines skipped
  if (!reader.ok()) {
    *error = reader.OpenError();
    return false;
  }
  auto fail = [&](const std::string& what) {
    *error = reader.Error(what);
    return false;
  };
  std::vector<std::string> t;
  if (!reader.NextLine(&t) || t[0].size() < 3 || t[0].compare(t[0].size() - 3, 3, "OFF") != 0)
    return fail("expected an OFF header");
  if (t.size() > 1 && t[1] == "BINARY") return fail("binary OFF is not supported");
  std::vector<std::string> counts(t.begin() + 1, t.end());
  if (counts.empty() && !reader.NextLine(&counts)) return fail("missing vertex and face counts");
  long nv = 0, nf = 0;
  if (counts.size() < 2 || !ParseInteger(counts[0], &nv) || !ParseInteger(counts[1], &nf) ||
      nv < 0 || nf < 0)
    return fail("expected vertex and face counts");
  for (long v = 0; v < nv; ++v) {
    if (!reader.NextLine(&t))
      return fail("the file ends after " + std::to_string(v) + " of " + std::to_string(nv) +
                  " vertices");
    std::array<double, 3> p;
    if (!ParseNumbers(t, 0, 3, p.data())) return fail("a vertex needs 3 numbers");
    soup->points.push_back(p);
    soup->point_line.push_back(reader.line());
  }
  for (long f = 0; f < nf; ++f) {
    if (!reader.NextLine(&t))
      return fail("the file ends after " + std::to_string(f) + " of " + std::to_string(nf) +
                  " faces");
    long n = 0;
    if (!ParseInteger(t[0], &n) || n < 3 || static_cast<long>(t.size()) < n + 1)
      return fail("a face needs a vertex count >= 3 and that many indices");
    std::vector<int> polygon;
    for (long k = 1; k <= n; ++k) {
      long index = 0;
      if (!ParseInteger(t[k], &index)) return fail("unparsable face index '" + t[k] + "'");
      if (index < 0 || index >= nv)
        return fail("face index " + t[k] + " is out of range (" + std::to_string(nv) +
                    " vertices)");
      polygon.push_back(static_cast<int>(index));
    }
    soup->polygons.push_back(std::move(polygon));
    soup->polygon_line.push_back(reader.line());
  }
  return true;
}

PlyMesh ToPlyMesh(const TriMesh& mesh) {
  PlyMesh ply;
  for (const auto& vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    ply.vertices.emplace_back(p[0], p[1], p[2]);
  }
  for (const auto& fh : mesh.faces()) {
    std::vector<int>& face = ply.faces.emplace_back();
    for (const auto& vh : fh.vertices()) face.push_back(vh.idx());
  }
  return ply;
}

// ---- PLY ----------------------------------------------------------------------------------

namespace {

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

// The PLY 1.0 type names and their aliases (int8, uint8, ..., float32, float64).
bool ParsePlyType(const std::string& name, PlyType* type) {
  static const std::pair<const char*, PlyType> kNames[] = {
      {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},       {"uchar", PlyType::kUint8},
      {"uint8", PlyType::kUint8},    {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16},  {"uint16", PlyType::kUint16},   {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},    {"uint", PlyType::kUint32},     {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const auto& [n, t] : kNames)
    if (name == n) {
      *type = t;
      return true;
    }
  return false;
}

int PlyTypeSize(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 0;
}

bool IsIntegerType(PlyType type) { return type != PlyType::kFloat32 && type != PlyType::kFloat64; }

struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType count_type = PlyType::kUint8;  // lists only
  PlyType type = PlyType::kFloat32;      // the value (or list item) type
};

struct PlyElement {
  std::string name;
  long count = 0;
  std::vector<PlyProperty> properties;
};

// What PlyBody::Read says at the end of the file (ReadPly words that message itself).
constexpr char kFileEnds[] = "the file ends";

// A list longer than this is taken as a corrupt file, not allocated.
constexpr long kMaxPlyListLength = 1 << 20;

// The body of a PLY file, value by value: whitespace-separated numbers (ASCII, with the line
// number for messages) or raw binary values of the header's types.
class PlyBody {
 public:
  enum class Format { kAscii, kBinaryLittleEndian, kBinaryBigEndian };
  PlyBody(std::istream* in, Format format, int line) : in_(in), format_(format), line_(line) {}

  // False at the end of the file or on a malformed number (`what` says which).
  bool Read(PlyType type, double* value, std::string* what) {
    if (format_ == Format::kAscii) return ReadAscii(type, value, what);
    unsigned char bytes[8];
    const int size = PlyTypeSize(type);
    if (in_->read(reinterpret_cast<char*>(bytes), size).gcount() != size) {
      *what = kFileEnds;
      return false;
    }
    const bool big = format_ == Format::kBinaryBigEndian;
    uint64_t bits = 0;  // the value's bytes as an unsigned integer, in the file's byte order
    for (int k = 0; k < size; ++k)
      bits |= static_cast<uint64_t>(bytes[big ? size - 1 - k : k]) << (8 * k);
    switch (type) {
      case PlyType::kInt8:
        *value = static_cast<int8_t>(bits);
        break;
      case PlyType::kUint8:
        *value = static_cast<uint8_t>(bits);
        break;
      case PlyType::kInt16:
        *value = static_cast<int16_t>(bits);
        break;
      case PlyType::kUint16:
        *value = static_cast<uint16_t>(bits);
        break;
      case PlyType::kInt32:
        *value = static_cast<int32_t>(bits);
        break;
      case PlyType::kUint32:
        *value = static_cast<uint32_t>(bits);
        break;
      case PlyType::kFloat32: {
        const uint32_t b32 = static_cast<uint32_t>(bits);
        float f;
        std::memcpy(&f, &b32, sizeof(f));
        *value = f;
        break;
      }
      case PlyType::kFloat64: {
        double d;
        std::memcpy(&d, &bits, sizeof(d));
        *value = d;
        break;
      }
    }
    return true;
  }
  // The line of the next value in an ASCII file (1-based; blank space before it counted only
  // once it is read), 0 for binary files.
  int line() const { return format_ == Format::kAscii ? line_ : 0; }

 private:
  bool ReadAscii(PlyType type, double* value, std::string* what) {
    std::string token;
    std::streambuf* buf = in_->rdbuf();
    for (int c = buf->sgetc();; c = buf->snextc()) {
      if (c == std::char_traits<char>::eof()) break;
      const bool space = c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
      if (space && !token.empty()) break;
      if (c == '\n') ++line_;
      if (!space) token += static_cast<char>(c);
    }
    if (token.empty()) {
      *what = kFileEnds;
      return false;
    }
    if (IsIntegerType(type)) {
      long v = 0;
      if (!ParseInteger(token, &v)) {
        *what = "unparsable integer '" + token + "'";
        return false;
      }
      *value = static_cast<double>(v);
    } else if (!ParseNumber(token, value)) {
      *what = "unparsable number '" + token + "'";
      return false;
    }
    return true;
  }

  std::istream* in_;
  Format format_;
  int line_;  // ASCII: the line of the next character
};

// What the header says: the body's format, the elements in order, and the header's last line.
struct PlyHeader {
  PlyBody::Format format = PlyBody::Format::kAscii;
  std::vector<PlyElement> elements;
  int lines = 0;
};

bool ReadPlyHeader(TextReader* reader, PlyHeader* header, std::string* error) {
  auto fail_header = [&](const std::string& what) {
    *error = reader->Error("PLY header: " + what);
    return false;
  };
  std::string first;
  if (!reader->NextRawLine(&first) || first != "ply") {
    *error = reader->FileError("not a PLY file (the first line is not 'ply')");
    return false;
  }
  bool has_format = false;
  std::vector<PlyElement>& elements = header->elements;
  for (;;) {
    std::vector<std::string> t;
    if (!reader->NextLine(&t)) return fail_header("the file ends before 'end_header'");
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") break;
    if (t[0] == "format") {
      if (t.size() != 3 || t[2] != "1.0") return fail_header("expected 'format <type> 1.0'");
      if (t[1] == "ascii") {
        header->format = PlyBody::Format::kAscii;
      } else if (t[1] == "binary_little_endian") {
        header->format = PlyBody::Format::kBinaryLittleEndian;
      } else if (t[1] == "binary_big_endian") {
        header->format = PlyBody::Format::kBinaryBigEndian;
      } else {
        return fail_header("unknown format '" + t[1] + "'");
      }
      has_format = true;
    } else if (t[0] == "element") {
      long count = 0;
      if (t.size() != 3 || !ParseInteger(t[2], &count) || count < 0)
        return fail_header("expected 'element <name> <count>'");
      elements.push_back({t[1], count, {}});
    } else if (t[0] == "property") {
      if (elements.empty()) return fail_header("a property before any element");
      PlyProperty p;
      bool ok = false;
      if (t.size() == 5 && t[1] == "list") {
        p.list = true;
        ok = ParsePlyType(t[2], &p.count_type) && IsIntegerType(p.count_type) &&
             ParsePlyType(t[3], &p.type);
        p.name = t[4];
      } else if (t.size() == 3) {
        ok = ParsePlyType(t[1], &p.type);
        p.name = t[2];
      }
      if (!ok)
        return fail_header(
            "expected 'property <type> <name>' or 'property list <integer type> "
            "<type> <name>'");
      elements.back().properties.push_back(p);
    } else {
      return fail_header("unknown keyword '" + t[0] + "'");
    }
  }
  if (!has_format) return fail_header("no 'format' line");
  header->lines = reader->line();
  return true;
}

// Which properties hold the positions and the face corners.
struct PlyLayout {
  long num_vertices = -1;
  int xyz[3] = {-1, -1, -1}, corners = -1;
};

bool FindPlyLayout(const std::string& path, const std::vector<PlyElement>& elements,
                   PlyLayout* layout, std::string* error) {
  for (const PlyElement& e : elements) {
    if (e.name == "vertex") {
      layout->num_vertices = e.count;
      for (size_t k = 0; k < e.properties.size(); ++k)
        for (int d = 0; d < 3; ++d)
          if (e.properties[k].name == std::string(1, "xyz"[d]) && !e.properties[k].list)
            layout->xyz[d] = static_cast<int>(k);
      if (layout->xyz[0] < 0 || layout->xyz[1] < 0 || layout->xyz[2] < 0) {
        *error = path + ": PLY: the vertex element has no x, y and z properties";
        return false;
      }
    } else if (e.name == "face") {
      for (size_t k = 0; k < e.properties.size(); ++k)
        if ((e.properties[k].name == "vertex_indices" || e.properties[k].name == "vertex_index") &&
            e.properties[k].list && IsIntegerType(e.properties[k].type))
          layout->corners = static_cast<int>(k);
      if (layout->corners < 0) {
        *error = path + ": PLY: the face element has no integer list 'vertex_indices'";
        return false;
      }
    }
  }
  if (layout->num_vertices < 0) {
    *error = path + ": PLY: no vertex element";
    return false;
  }
  return true;
}

// The body, element by element in the header's order: vertex positions and face corners into
// the soup, every other property read and dropped.
bool ReadPlyBody(const std::string& path, const PlyHeader& header, const PlyLayout& layout,
                 std::istream& in, PolygonSoup* soup, std::string* error) {
  PlyBody body(&in, header.format, header.lines + 1);
  std::string what;
  for (const PlyElement& e : header.elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    for (long i = 0; i < e.count; ++i) {
      int item_line = 0;  // ASCII: the line of the item's first value
      auto fail = [&](const std::string& problem) {
        if (problem == kFileEnds) {
          *error = path + ": PLY: the file ends after " + std::to_string(i) + " of " +
                   std::to_string(e.count) + " " + e.name + " items";
        } else {
          // ASCII: "path:line: ..." as every text reader says it; binary: no line.
          *error = (item_line > 0 ? FileLine(path, item_line) : path) + ": PLY " + e.name + " " +
                   std::to_string(i) + ": " + problem;
        }
        return false;
      };
      std::array<double, 3> p{};
      std::vector<int> polygon;
      for (size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& prop = e.properties[k];
        double value = 0.0;
        if (!prop.list) {
          if (!body.Read(prop.type, &value, &what)) return fail(what);
          if (k == 0) item_line = body.line();
          if (is_vertex)
            for (int d = 0; d < 3; ++d)
              if (static_cast<int>(k) == layout.xyz[d]) p[d] = value;
          continue;
        }
        double length = 0.0;
        if (!body.Read(prop.count_type, &length, &what)) return fail(what);
        if (k == 0) item_line = body.line();
        if (length < 0 || length > kMaxPlyListLength)
          return fail("a list of " + std::to_string(static_cast<long>(length)) + " values");
        const bool wanted = is_face && static_cast<int>(k) == layout.corners;
        for (long j = 0; j < static_cast<long>(length); ++j) {
          if (!body.Read(prop.type, &value, &what)) return fail(what);
          if (!wanted) continue;
          if (value < 0 || value >= static_cast<double>(layout.num_vertices))
            return fail("vertex index " + std::to_string(static_cast<long>(value)) +
                        " is out of range (" + std::to_string(layout.num_vertices) + " vertices)");
          polygon.push_back(static_cast<int>(value));
        }
        if (wanted && polygon.size() < 3) return fail("a face needs at least 3 vertices");
      }
      if (is_vertex) {
        soup->points.push_back(p);
        soup->point_line.push_back(item_line);
      } else if (is_face) {
        soup->polygons.push_back(std::move(polygon));
        soup->polygon_line.push_back(item_line);
      }
    }
  }
  return true;
}

}  // namespace

bool ReadPly(const std::string& path, PolygonSoup* soup, std::string* error) {
  // The header as text (no comments: PLY has its own 'comment' lines), the body from the same
  // stream, ASCII or binary.
  TextReader::Options options;
  options.hash_comments = false;
  options.binary = true;
  TextReader reader(path, options);
  if (!reader.ok()) {
    *error = reader.OpenError();
    return false;
  }
  PlyHeader header;
  PlyLayout layout;
  return ReadPlyHeader(&reader, &header, error) &&
         FindPlyLayout(path, header.elements, &layout, error) &&
         ReadPlyBody(path, header, layout, reader.stream(), soup, error);
}

}  // namespace ipvf
