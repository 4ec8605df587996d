#include "mesh/mesh_validation.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace ipvf {
namespace {

std::string Line(int line) { return line > 0 ? " (line " + std::to_string(line) + ")" : ""; }

uint64_t EdgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

int Find(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// The checks and repairs of BuildValidatedMesh, one method per defect, in the order they run;
// each defect has its file in tests/data/bad/ (named in the method's comment). A method returns
// false with *error set when the defect is an error.
struct MeshChecker {
  MeshChecker(const std::string& name, PolygonSoup soup, const MeshRepair& repair,
              std::vector<std::string>* warnings, std::string* error)
      : name(name), soup(std::move(soup)), repair(repair), warnings(warnings), error(error) {}

  bool Run(TriMesh* mesh) {
    if (soup.polygons.empty()) return fail("the mesh has no faces");
    if (!CheckFinite() || !CheckScale() || !CheckRepeatedVertices()) return false;
    Triangulate();
    if (!CheckZeroArea() || !CheckDuplicates() || !CheckNonManifoldEdges() ||
        !OrientConsistently() || !CheckNonManifoldVertices() || !DropSmallComponents())
      return false;
    if (removed_faces > 0)
      repaired("face ids in constraint and field files refer to the repaired mesh (" +
               std::to_string(nf) + " faces, " + std::to_string(removed_faces) + " removed)");
    DropUnreferencedVertices();
    return Build(mesh);
  }

  bool fail(const std::string& what) {
    *error = name + ": " + what;
    return false;
  }
  void repaired(const std::string& what) { warnings->push_back(name + ": --repair: " + what); }
  std::string face_ref(int f) const { return "face " + std::to_string(f) + Line(tri_line[f]); }
  // --repair: keeps the triangles `keep` marks, in order.
  void keep_triangles(const std::vector<bool>& keep) {
    size_t k = 0;
    for (int f = 0; f < nf; ++f)
      if (keep[f]) {
        tris[k] = tris[f];
        tri_line[k++] = tri_line[f];
      }
    removed_faces += nf - static_cast<int>(k);
    tris.resize(k);
    tri_line.resize(k);
    nf = static_cast<int>(k);
  }

  // NaN or Inf coordinates (nan_coordinate.obj).
  bool CheckFinite() {
    for (size_t v = 0; v < soup.points.size(); ++v) {
      const auto& p = soup.points[v];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        return fail("vertex " + std::to_string(v) + Line(soup.point_line[v]) +
                    " has a NaN or Inf coordinate");
    }
    return true;
  }

  // A bounding box far from unit size (huge_coordinates.obj).
  bool CheckScale() {
    // Scale: areas and squared lengths enter the initial field and the energies, so a mesh far
    // from unit size overflows or underflows. Measured on the sample scaled by powers of ten:
    // 1e-80 to 1e60 run; at 1e80 the initial field's power iteration overflows and at 1e-100
    // every face is "zero-area". The accepted bounding-box range keeps a margin on both sides.
    {
      double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
      for (const std::vector<int>& polygon : soup.polygons)
        for (int v : polygon)
          if (v >= 0 && v < static_cast<int>(soup.points.size()))
            for (int k = 0; k < 3; ++k) {
              lo[k] = std::min(lo[k], soup.points[v][k]);
              hi[k] = std::max(hi[k], soup.points[v][k]);
            }
      const double diagonal = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
      if (!(diagonal >= 1e-50 && diagonal <= 1e50)) {
        char text[160];
        std::snprintf(text, sizeof(text),
                      "the bounding box diagonal is %.3g; ipvf needs it between 1e-50 and 1e50 "
                      "(rescale the mesh)",
                      diagonal);
        return fail(text);
      }
    }
    return true;
  }

  // Faces that repeat a vertex (repeated_vertex.obj); --repair removes them.
  bool CheckRepeatedVertices() {
    // Faces that repeat a vertex.
    int repeated = 0, first_repeated = -1;
    std::vector<bool> repeats(soup.polygons.size(), false);
    for (size_t f = 0; f < soup.polygons.size(); ++f) {
      std::vector<int> sorted = soup.polygons[f];
      std::sort(sorted.begin(), sorted.end());
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
        repeats[f] = true;
        if (repeated++ == 0) first_repeated = static_cast<int>(f);
      }
    }
    if (repeated > 0 && !repair.enabled)
      return fail(std::to_string(repeated) +
                  " degenerate faces that repeat a vertex (first: face " +
                  std::to_string(first_repeated) + Line(soup.polygon_line[first_repeated]) + ")" +
                  kRepairHint);
    if (repeated > 0) {
      const int first_line = soup.polygon_line[first_repeated];
      size_t k = 0;
      for (size_t f = 0; f < soup.polygons.size(); ++f)
        if (!repeats[f]) {
          if (k != f) soup.polygons[k] = std::move(soup.polygons[f]);  // no self-move
          soup.polygon_line[k++] = soup.polygon_line[f];
        }
      soup.polygons.resize(k);
      soup.polygon_line.resize(k);
      removed_faces += repeated;
      repaired("removed " + std::to_string(repeated) +
               " faces that repeat a vertex (first: input face " + std::to_string(first_repeated) +
               Line(first_line) + ")");
      if (soup.polygons.empty()) return fail("the mesh has no faces left after --repair");
    }
    return true;
  }

  // Polygons fan-triangulated in place (quads.obj), with a warning.
  void Triangulate() {
    // Fan-triangulate polygons in place (face ids are those of the triangulated mesh).
    int polygons = 0;
    for (size_t f = 0; f < soup.polygons.size(); ++f) {
      const std::vector<int>& p = soup.polygons[f];
      if (p.size() > 3) ++polygons;
      for (size_t k = 1; k + 1 < p.size(); ++k) {
        tris.push_back({p[0], p[k], p[k + 1]});
        tri_line.push_back(soup.polygon_line[f]);
      }
    }
    if (polygons > 0)
      warnings->push_back(
          name + ": triangulated " + std::to_string(polygons) +
          " faces with more than 3 vertices (fan); face ids in constraint and field "
          "files refer to the " +
          std::to_string(tris.size()) + " triangles");
    nf = static_cast<int>(tris.size());
  }

  // Zero-area faces (zero_area.obj); --repair removes them.
  bool CheckZeroArea() {
    // Zero-area faces: twice the area <= 1e-12 times the longest edge squared (height / edge
    // below 1e-12, so no face frame can be built).
    int zero_area = 0, first_zero = -1;
    std::vector<bool> keep(nf, true);
    for (int f = 0; f < nf; ++f) {
      const auto& a = soup.points[tris[f][0]];
      const auto& b = soup.points[tris[f][1]];
      const auto& c = soup.points[tris[f][2]];
      double e1[3], e2[3], e3[3];
      for (int k = 0; k < 3; ++k) {
        e1[k] = b[k] - a[k];
        e2[k] = c[k] - a[k];
        e3[k] = c[k] - b[k];
      }
      const double cx = e1[1] * e2[2] - e1[2] * e2[1];
      const double cy = e1[2] * e2[0] - e1[0] * e2[2];
      const double cz = e1[0] * e2[1] - e1[1] * e2[0];
      const double twice_area = std::sqrt(cx * cx + cy * cy + cz * cz);
      auto sq = [](const double* e) { return e[0] * e[0] + e[1] * e[1] + e[2] * e[2]; };
      const double longest = std::max({sq(e1), sq(e2), sq(e3)});
      if (!(twice_area > 1e-12 * longest)) {
        keep[f] = false;
        if (zero_area++ == 0) first_zero = f;
      }
    }
    if (zero_area > 0 && !repair.enabled)
      return fail(std::to_string(zero_area) + " zero-area faces (first: " + face_ref(first_zero) +
                  ")" + kRepairHint);
    if (zero_area > 0) {
      repaired("removed " + std::to_string(zero_area) +
               " zero-area faces (first: " + face_ref(first_zero) + ")");
      keep_triangles(keep);
      if (nf == 0) return fail("the mesh has no faces left after --repair");
    }
    return true;
  }

  // Duplicate faces (duplicate_face.obj); --repair keeps the first copy.
  bool CheckDuplicates() {
    // Duplicate faces (the same three vertices, in any order).
    {
      std::map<std::array<int, 3>, int> seen;
      int duplicates = 0, first_a = -1, first_b = -1;
      std::vector<bool> first_copy(nf, true);
      for (int f = 0; f < nf; ++f) {
        std::array<int, 3> key = tris[f];
        std::sort(key.begin(), key.end());
        auto [it, inserted] = seen.insert({key, f});
        if (inserted) continue;
        first_copy[f] = false;
        if (duplicates++ == 0) {
          first_a = it->second;
          first_b = f;
        }
      }
      if (duplicates > 0 && !repair.enabled)
        return fail(std::to_string(duplicates) + " duplicate faces (first: " + face_ref(first_a) +
                    " and " + face_ref(first_b) + ")" + kRepairHint);
      if (duplicates > 0) {
        repaired("removed " + std::to_string(duplicates) + " duplicate faces (first: " +
                 face_ref(first_b) + ", a copy of " + face_ref(first_a) + ")");
        keep_triangles(first_copy);
      }
    }
    return true;
  }

  // Edges of more than two faces (nonmanifold_edge.obj): always an error.
  bool CheckNonManifoldEdges() {
    // Non-manifold edges: used by more than two faces.
    edge_faces.reserve(size_t(nf) * 2);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k)
        edge_faces[EdgeKey(tris[f][k], tris[f][(k + 1) % 3])].push_back(f);
    {
      int bad = 0;
      uint64_t first = 0;
      for (const auto& [key, faces] : edge_faces)
        if (faces.size() > 2 && (bad++ == 0 || key < first)) first = key;
      if (bad > 0)
        return fail(std::to_string(bad) + " non-manifold edges (first: vertices " +
                    std::to_string(first >> 32) + "-" + std::to_string(first & 0xffffffffu) +
                    "); ipvf needs a 2-manifold mesh");
    }
    return true;
  }

  // Orientation repaired per component (inconsistent_orientation.obj); non-orientable (moebius.obj)
  // is an error.
  bool OrientConsistently() {
    // Orientation: flip faces so that every interior edge is traversed in opposite directions,
    // keeping the majority orientation of each component; a conflict means non-orientable.
    {
      auto has_directed = [&](int f, int a, int b) {
        for (int k = 0; k < 3; ++k)
          if (tris[f][k] == a && tris[f][(k + 1) % 3] == b) return true;
        return false;
      };
      std::vector<int> flip(nf, -1);
      std::vector<int> stack;
      int flipped_total = 0;
      for (int seed = 0; seed < nf; ++seed) {
        if (flip[seed] >= 0) continue;
        std::vector<int> members;
        flip[seed] = 0;
        stack.push_back(seed);
        while (!stack.empty()) {
          const int f = stack.back();
          stack.pop_back();
          members.push_back(f);
          for (int k = 0; k < 3; ++k) {
            const int a = tris[f][k], b = tris[f][(k + 1) % 3];
            for (int g : edge_faces[EdgeKey(a, b)]) {
              if (g == f) continue;
              // Same direction in both faces (as stored) means they disagree.
              const int relative = has_directed(g, a, b) ? 1 : 0;
              const int want = flip[f] ^ relative;
              if (flip[g] < 0) {
                flip[g] = want;
                stack.push_back(g);
              } else if (flip[g] != want) {
                return fail(
                    "the mesh is not orientable (first conflict at the edge between vertices " +
                    std::to_string(std::min(a, b)) + "-" + std::to_string(std::max(a, b)) + ", " +
                    face_ref(f) + ")");
              }
            }
          }
        }
        int ones = 0;
        for (int f : members) ones += flip[f];
        const bool invert = 2 * ones > static_cast<int>(members.size());
        for (int f : members) {
          if (invert) flip[f] ^= 1;
          if (flip[f]) {
            std::swap(tris[f][1], tris[f][2]);
            ++flipped_total;
          }
        }
      }
      if (flipped_total > 0)
        warnings->push_back(name + ": re-oriented " + std::to_string(flipped_total) +
                            " faces to agree with their neighbours");
    }
    return true;
  }

  // Vertices whose faces form several fans (nonmanifold_vertex.obj); --repair splits them.
  bool CheckNonManifoldVertices() {
    // Non-manifold vertices: the faces around a vertex must form one fan (connected through
    // edges that contain the vertex). --repair splits such a vertex: each fan after the first gets
    // its own copy of it.
    {
      const int nv = static_cast<int>(soup.points.size());
      std::vector<int> start(nv + 1, 0);
      for (const auto& t : tris)
        for (int v : t) ++start[v + 1];
      for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
      std::vector<int> incident(start[nv]), fill(start.begin(), start.end() - 1);
      for (int f = 0; f < nf; ++f)
        for (int v : tris[f]) incident[fill[v]++] = f;
      std::vector<int> parent(nf);
      std::iota(parent.begin(), parent.end(), 0);
      int bad = 0, first = -1, copies = 0;
      std::vector<std::pair<int, int>> moves;  // (face, vertex) corners to give a new vertex
      std::vector<int> new_vertex_of;          // per move, the new vertex
      for (int v = 0; v < nv; ++v) {
        const int begin = start[v], end = start[v + 1];
        if (end - begin < 2) continue;
        for (int i = begin; i < end; ++i) parent[incident[i]] = incident[i];
        for (int i = begin; i < end; ++i) {
          const int f = incident[i];
          for (int k = 0; k < 3; ++k) {
            const int w = tris[f][k];
            if (w == v) continue;
            for (int g : edge_faces[EdgeKey(v, w)]) parent[Find(parent, g)] = Find(parent, f);
          }
        }
        const int root = Find(parent, incident[begin]);
        bool split = false;
        std::map<int, int> copy_of_fan;  // fan root -> new vertex
        for (int i = begin + 1; i < end; ++i) {
          const int fan = Find(parent, incident[i]);
          if (fan == root) continue;
          if (!split && bad++ == 0) first = v;
          split = true;
          if (!repair.enabled) break;
          auto [it, inserted] = copy_of_fan.insert({fan, nv + copies});
          if (inserted) {
            soup.points.push_back(soup.points[v]);
            soup.point_line.push_back(soup.point_line[v]);
            ++copies;
          }
          moves.emplace_back(incident[i], v);
          new_vertex_of.push_back(it->second);
        }
      }
      if (bad > 0 && !repair.enabled)
        return fail(std::to_string(bad) + " non-manifold vertices (first: vertex " +
                    std::to_string(first) + Line(soup.point_line[first]) +
                    "); ipvf needs a 2-manifold mesh; --repair splits them");
      for (size_t m = 0; m < moves.size(); ++m)
        for (int& corner : tris[moves[m].first])
          if (corner == moves[m].second) corner = new_vertex_of[m];
      if (bad > 0)
        repaired("split " + std::to_string(bad) + " non-manifold vertices into " +
                 std::to_string(bad + copies) + " (first: vertex " + std::to_string(first) +
                 Line(soup.point_line[first]) + ")");
    }
    return true;
  }

  // --repair: components below min_component_faces.
  bool DropSmallComponents() {
    // --repair: components (through shared edges) with fewer than min_component_faces faces.
    if (!repair.enabled || repair.min_component_faces <= 0) return true;
    {
      std::unordered_map<uint64_t, std::vector<int>> by_edge;
      for (int f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k) by_edge[EdgeKey(tris[f][k], tris[f][(k + 1) % 3])].push_back(f);
      std::vector<int> parent(nf);
      std::iota(parent.begin(), parent.end(), 0);
      for (const auto& [key, faces] : by_edge)
        for (size_t i = 1; i < faces.size(); ++i)
          parent[Find(parent, faces[i])] = Find(parent, faces[0]);
      std::map<int, int> size_of;
      for (int f = 0; f < nf; ++f) ++size_of[Find(parent, f)];
      std::vector<bool> keep_face(nf, true);
      int small = 0, small_faces = 0;
      for (const auto& [root, size] : size_of)
        if (size < repair.min_component_faces) ++small, small_faces += size;
      if (small > 0) {
        for (int f = 0; f < nf; ++f)
          keep_face[f] = size_of[Find(parent, f)] >= repair.min_component_faces;
        if (small == static_cast<int>(size_of.size()))
          return fail("every component has fewer than " +
                      std::to_string(repair.min_component_faces) +
                      " faces; nothing is left after --repair");
        repaired("dropped " + std::to_string(small) + " components with fewer than " +
                 std::to_string(repair.min_component_faces) + " faces (" +
                 std::to_string(small_faces) + " faces)");
        keep_triangles(keep_face);
      }
    }
    return true;
  }

  // Unreferenced vertices dropped (unreferenced_vertex.obj), with a warning.
  void DropUnreferencedVertices() {
    new_index.assign(soup.points.size(), -1);
    for (const auto& t : tris)
      for (int v : t) new_index[v] = 0;
    int kept = 0;
    for (int& i : new_index)
      if (i == 0) i = kept++;
    const int dropped = static_cast<int>(soup.points.size()) - kept;
    if (dropped > 0)
      warnings->push_back(name + ": dropped " + std::to_string(dropped) + " unreferenced vertices");
  }

  // The OpenMesh mesh, where every add_face must succeed now.
  bool Build(TriMesh* mesh) {
    mesh->clear();
    std::vector<TriMesh::VertexHandle> handles(soup.points.size());
    for (size_t v = 0; v < soup.points.size(); ++v)
      if (new_index[v] >= 0)
        handles[v] = mesh->add_vertex({soup.points[v][0], soup.points[v][1], soup.points[v][2]});
    omerr().disable();
    for (int f = 0; f < nf; ++f) {
      const auto fh = mesh->add_face(handles[tris[f][0]], handles[tris[f][1]], handles[tris[f][2]]);
      if (!fh.is_valid()) {
        omerr().enable();
        return fail("OpenMesh could not add " + face_ref(f) + " after validation");
      }
    }
    omerr().enable();
    return true;
  }

  const std::string& name;
  PolygonSoup soup;
  const MeshRepair& repair;
  std::vector<std::string>* warnings;
  std::string* error;
  std::vector<std::array<int, 3>> tris;                       // the triangles, after Triangulate
  std::vector<int> tri_line;                                  // the source line of each triangle
  int nf = 0;                                                 // tris.size()
  std::unordered_map<uint64_t, std::vector<int>> edge_faces;  // from CheckNonManifoldEdges
  std::vector<int> new_index;  // vertex -> index in the mesh, -1 unreferenced
  int removed_faces = 0;       // by --repair
  static constexpr char kRepairHint[] = "; --repair removes them";
};

}  // namespace

bool BuildValidatedMesh(const std::string& name, PolygonSoup soup, TriMesh* mesh,
                        std::vector<std::string>* warnings, std::string* error,
                        const MeshRepair& repair) {
  return MeshChecker(name, std::move(soup), repair, warnings, error).Run(mesh);
}

}  // namespace ipvf
