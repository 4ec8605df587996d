// Mesh file parsers: OBJ, OFF and PLY into a polygon soup, which src/mesh/mesh_validation.h then
// checks and turns into the OpenMesh mesh. ipvf parses these itself instead of using OpenMesh's
// readers: those drop or detach faces they cannot add without saying so, and OpenMesh 9's PLY
// reader loses faces of files with a per-corner texture list (`property list uchar float
// texcoord`, what MeshLab writes and ipvf's own param.ply holds; benchmarks/README.md, "MeshLab
// opens param.ply and quads.ply").
// Every error is one line, "path: line N: problem" (ASCII) or "path: PLY ...: problem".
#ifndef IPVF_MESH_MESH_IO_H_
#define IPVF_MESH_MESH_IO_H_

#include <array>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"
#include "util/ply_format.h"

namespace ipvf {

struct PolygonSoup {
  std::vector<std::array<double, 3>> points;
  std::vector<int> point_line;             // 1-based source line of each point (0: unknown)
  std::vector<std::vector<int>> polygons;  // 0-based vertex indices
  std::vector<int> polygon_line;           // 1-based source line of each polygon (0: unknown)
};

// Parses an OBJ (v and f records; f indices may be negative or carry /vt/vn) or an ASCII OFF.
// On a syntax error: false and "file: line N: ...".
bool ReadObj(const std::string& path, PolygonSoup* soup, std::string* error);
bool ReadOff(const std::string& path, PolygonSoup* soup, std::string* error);

// Parses an OBJ (v and f records; f indices may be negative or carry /vt/vn) or an ASCII OFF.
// On a syntax error: false and "file: line N: ...".
bool ReadObj(const std::string& path, PolygonSoup* soup, std::string* error);
bool ReadOff(const std::string& path, PolygonSoup* soup, std::string* error);

// Parses a PLY file, ASCII or binary (little or big endian): the x, y, z properties of the
// `vertex` element (any numeric type) and the `vertex_indices` (or `vertex_index`) list of the
// `face` element; every other element and property, lists included, is read past by the header's
// description. Line numbers are kept for ASCII files.
bool ReadPly(const std::string& path, PolygonSoup* soup, std::string* error);

// The mesh's vertices and faces in their order, for FormatPly (no texture coordinates).
PlyMesh ToPlyMesh(const TriMesh& mesh);

}  // namespace ipvf

#endif  // IPVF_MESH_MESH_IO_H_
