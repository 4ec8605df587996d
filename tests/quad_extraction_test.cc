// Quad extraction: pure quad meshes from integer-grid maps, checked by
// counting (quads, valences against singularity indices, Euler characteristic).
#include "quad/quad_extraction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>

#include "mesh/mesh_validation.h"
#include "pipeline/field_pipeline.h"
#include "quad/face_walks.h"
#include "quad/integer_grid_map.h"
#include "quad/quad_mesh_cleanup.h"
#include "quad_test_util.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;

// The frame field (grad u, grad v) of u = a theta / 2 pi, v = b phi / 2 pi on a torus mesh,
// per face from its corners' angles unwrapped around the face's first corner.
FrameField AngleField(const TriMesh& mesh, const MeshGeometry& geometry, double a, double b) {
  FrameField field(static_cast<int>(mesh.n_faces()));
  for (const auto& fh : mesh.faces()) {
    const int f = fh.idx();
    Complex p[3];
    double u[3], v[3];
    int j = 0;
    Eigen::Vector3d q0;
    for (const auto& vh : fh.vertices()) {
      const auto& x = mesh.point(vh);
      const Eigen::Vector3d q(x[0], x[1], x[2]);
      if (j == 0) q0 = q;
      p[j] = geometry.ToLocal(f, q - q0);
      const double theta = std::atan2(q.y(), q.x());
      const double rho = std::hypot(q.x(), q.y());
      const double phi = std::atan2(q.z(), rho - 2.0);
      u[j] = a * theta / (2 * M_PI);
      v[j] = b * phi / (2 * M_PI);
      ++j;
    }
    for (int k = 1; k < 3; ++k) {
      u[k] += a * std::round((u[0] - u[k]) / a);
      v[k] += b * std::round((v[0] - v[k]) / b);
    }
    const double area = geometry.face_area[f];
    Complex gu = 0.0, gv = 0.0;
    for (int k = 0; k < 3; ++k) {
      const Complex G = Complex(0.0, 1.0) * (p[(k + 2) % 3] - p[(k + 1) % 3]) / (2.0 * area);
      gu += u[k] * G;
      gv += v[k] * G;
    }
    field.set(f, gu, gv);
  }
  return field;
}

using test::EulerCharacteristic;

// The torus of both tests below: u = a theta / 2 pi, v = b phi / 2 pi, rounded to about
// target_quads quads, and the quad mesh extracted from it.
struct AngleTorus {
  AngleTorus(double a, double b, long target_quads) : mesh(test::MakeTorusMesh(2.0, 0.8, 48, 20)) {
    std::string error;
    EXPECT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error));
    IntegerGridOptions grid;
    grid.target_quads = target_quads;
    igm = ComputeIntegerGridMap(mesh, geometry, AngleField(mesh, geometry, a, b), grid);
    if (igm.ok) report = ExtractQuads(mesh, igm.rounded.param, &quads);
  }
  TriMesh mesh;
  MeshGeometry geometry;
  IntegerGridMap igm;
  QuadMesh quads;
  QuadExtractionReport report;
};

// The unit square as a grid of 8 x 8 cells (test::MakeGridMesh) with the map uv = f(x, y): one
// chart, no seams.
struct PlanarPatch {
  explicit PlanarPatch(const std::function<Complex(Complex)>& f)
      : mesh(test::MakeGridMesh(8, 8, [](double, double) { return 0.0; })) {
    for (const auto& vh : mesh.vertices()) {
      const auto& x = mesh.point(vh);
      param.vertex_of.push_back(vh.idx());
      param.uv.push_back(f(Complex(x[0], x[1])));
    }
    for (const auto& fh : mesh.faces()) {
      std::array<int, 3> c{};
      int j = 0;
      for (const auto& vh : fh.vertices()) c[j++] = vh.idx();
      param.corner.push_back(c);
    }
    report = ExtractQuads(mesh, param, &quads);
  }
  TriMesh mesh;
  Parameterization param;
  QuadMesh quads;
  QuadExtractionReport report;
};

// A pure quad disk (V - E + F = 1) with these counts and nothing wrong.
void ExpectPureDisk(const PlanarPatch& p, int quads, int vertices, int boundary_vertices,
                    int boundary_crossings) {
  const QuadExtractionReport& r = p.report;
  EXPECT_TRUE(r.IsPureQuadMesh()) << r.non_quad_faces << " non-quads";
  EXPECT_EQ(r.open_lines, 0);
  EXPECT_EQ(r.unmatched_lines, 0);
  EXPECT_EQ(r.non_manifold_edges, 0);
  EXPECT_EQ(r.non_quad_faces, 0);
  EXPECT_EQ(r.irregular_vertices, 0);
  EXPECT_EQ(r.quads, quads);
  EXPECT_EQ(r.vertices, vertices);
  EXPECT_EQ(r.boundary_vertices, boundary_vertices);
  EXPECT_EQ(r.boundary_crossings, boundary_crossings);
  EXPECT_EQ(EulerCharacteristic(p.quads), 1);
}

TEST(QuadExtractionTest, PlanarPatchOnTheGridIsAnExactGrid) {
  // uv = 4 (x, y): the boundary runs on iso-lines, every other mesh vertex is an integer point.
  const PlanarPatch p([](Complex z) { return 4.0 * z; });
  ExpectPureDisk(p, 16, 25, 16, 0);
  // The vertices are the points (i, j) / 4, corners valence 2, other boundary ones 3.
  int corners = 0;
  for (size_t v = 0; v < p.quads.vertices.size(); ++v) {
    const Eigen::Vector3d& x = p.quads.vertices[v];
    EXPECT_NEAR(4 * x.x(), std::round(4 * x.x()), 1e-12);
    EXPECT_NEAR(4 * x.y(), std::round(4 * x.y()), 1e-12);
    const bool on_x = x.x() < 1e-12 || x.x() > 1 - 1e-12, on_y = x.y() < 1e-12 || x.y() > 1 - 1e-12;
    corners += on_x && on_y;
    EXPECT_EQ(p.quads.valence[v], on_x && on_y ? 2 : (on_x || on_y ? 3 : 4));
  }
  EXPECT_EQ(corners, 4);
}

TEST(QuadExtractionTest, PlanarPatchOffTheGridEndsAtBoundaryCrossings) {
  // uv = 4 (x, y) + 0.3 (1 + i): the iso-lines u, v = 1..4 cross the boundary at 16 points and
  // the square's corners (no integer points) are kept as vertices: 5 x 5 quads, 36 vertices.
  const PlanarPatch p([](Complex z) { return 4.0 * z + Complex(0.3, 0.3); });
  ExpectPureDisk(p, 25, 36, 20, 16);
  // The crossings sit on the boundary at (k - 0.3) / 4.
  for (size_t v = 0; v < p.quads.vertices.size(); ++v) {
    if (!p.quads.on_boundary[v] || p.quads.valence[v] == 2) continue;
    const Eigen::Vector3d& x = p.quads.vertices[v];
    const double t = std::min(x.x(), 1 - x.x()) < 1e-12 ? x.y() : x.x();
    EXPECT_NEAR(4 * t + 0.3, std::round(4 * t + 0.3), 1e-12) << x.transpose();
    EXPECT_EQ(p.quads.valence[v], 3);
  }
}

TEST(QuadExtractionTest, RotatedPlanarPatchIsADiskWithPolygonsOnlyAtTheBoundary) {
  // A grid at 0.3 rad to the square: every boundary face is cut by the boundary.
  const Complex rotation = std::polar(5.0, 0.3);
  const PlanarPatch p([&](Complex z) { return rotation * z + Complex(0.1, 0.2); });
  const QuadExtractionReport& r = p.report;
  EXPECT_EQ(r.open_lines, 0);
  EXPECT_EQ(r.unmatched_lines, 0);
  EXPECT_EQ(r.non_manifold_edges, 0);
  EXPECT_EQ(r.boundary_loops_without_vertices, 0);
  EXPECT_EQ(r.irregular_vertices, 0);
  EXPECT_EQ(r.non_quad_faces, r.non_quad_boundary_faces);
  EXPECT_GT(r.quads, 10);
  EXPECT_EQ(EulerCharacteristic(p.quads), 1);
  // Every interior quad is a unit square of the grid: side 1/5 in space.
  int interior = 0;
  for (const auto& f : p.quads.faces) {
    bool boundary = false;
    for (int v : f) boundary |= p.quads.on_boundary[v];
    if (boundary) continue;
    EXPECT_EQ(f.size(), 4u);
    ++interior;
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR((p.quads.vertices[f[k]] - p.quads.vertices[f[(k + 1) % 4]]).norm(), 0.2, 1e-9);
  }
  EXPECT_GE(interior, 9);
}

TEST(QuadExtractionTest, TorusGivesAPureRegularGrid) {
  // 12 x 5: the map is already an integer-grid map at scale 1.
  const AngleTorus t(12.0, 5.0, 60);
  ASSERT_TRUE(t.igm.ok) << t.igm.error;
  EXPECT_TRUE(t.igm.seamless.singularities.vertex.empty());
  EXPECT_EQ(t.igm.rounded_measures.flipped_faces, 0);
  const QuadExtractionReport& r = t.report;
  EXPECT_EQ(r.open_lines, 0);
  EXPECT_EQ(r.unmatched_lines, 0);
  EXPECT_EQ(r.non_quad_faces, 0);
  EXPECT_EQ(r.quads, 60);
  EXPECT_EQ(r.vertices, 60);
  EXPECT_EQ(r.irregular_vertices, 0);
  EXPECT_TRUE(r.IsPureQuadMesh());
}

TEST(QuadExtractionTest, TorusOffTheMeshVertices) {
  // The same torus with a field whose grid lines miss the mesh vertices: 11 x 5 quads around,
  // rounded from 10.6 x 4.7.
  const AngleTorus t(10.6, 4.7, 50);
  ASSERT_TRUE(t.igm.ok) << t.igm.error;
  ASSERT_EQ(t.igm.rounded_measures.flipped_faces, 0);
  const QuadExtractionReport& r = t.report;
  EXPECT_TRUE(r.IsPureQuadMesh()) << r.non_quad_faces << " " << r.open_lines;
  EXPECT_EQ(r.irregular_vertices, 0);
  EXPECT_EQ(EulerCharacteristic(t.quads), 0);
  EXPECT_EQ(r.quads, r.vertices);
  EXPECT_GE(r.quads, 40);
}

// The pipeline as `ipvf --quad_size / --target_quads` runs it (field, integration, rounding,
// extraction) on a closed mesh file, with the checks every closed mesh must pass: no flip,
// nothing left non-integer, a pure quad mesh with Euler characteristic `euler`, and the
// irregular vertices exactly at the singularities, of valence 4 - index.
void ExpectPureQuadMeshFromPipeline(const std::string& path, const IntegerGridOptions& grid,
                                    int euler, FieldRun* run) {
  FieldInputs inputs;
  inputs.mesh_path = path;
  std::string error;
  ASSERT_TRUE(PrepareField(inputs, run, &error)) << error;
  const SolveDomain domain = DomainOf(run->input, run->constraints, run->initial);
  run->solve = SolveField(SolverOptions(), StoppingTest(), domain, run->initial, nullptr);
  ASSERT_TRUE(run->solve.stopping_test_met);
  run->quad = ComputeQuads(grid, run->input, run->constraints.features, domain, run->solve.field);
  ASSERT_TRUE(run->quad.ok) << run->quad.error;
  ASSERT_EQ(run->quad.grid.not_integer, 0);
  ASSERT_EQ(run->quad.grid.rounded_measures.flipped_faces, 0);
  const QuadExtractionReport& r = run->quad.report;
  EXPECT_TRUE(r.IsPureQuadMesh()) << r.non_quad_faces << " non-quads, " << r.open_lines
                                  << " open lines, " << r.unmatched_lines << " unmatched";
  EXPECT_EQ(EulerCharacteristic(run->quad.quads), euler);
  EXPECT_EQ(r.boundary_vertices, 0);
  const Singularities& s = run->quad.grid.rounded.singularities;
  EXPECT_EQ(r.irregular_vertices, static_cast<int>(s.vertex.size()));
  for (size_t k = 0; k < s.vertex.size(); ++k) {
    int valence = -1;
    for (size_t i = 0; i < run->quad.quads.mesh_vertex.size(); ++i)
      if (run->quad.quads.mesh_vertex[i] == s.vertex[k]) valence = run->quad.quads.valence[i];
    EXPECT_EQ(valence, 4 - s.index[k]) << "singular vertex " << s.vertex[k];
    EXPECT_TRUE(valence == 3 || valence == 5) << valence;
  }
}

TEST(QuadExtractionTest, DefectsAreCountedAndOnlySimplePolygonsWritten) {
  // The torus map before rounding (10.6 x 4.7 around: not an integer-grid map): the lines do
  // not close up (33 quads, 58 walks that are no quad, none of them written), which must show
  // in the counts, and quads.obj must still hold only simple polygons (3 or more distinct
  // corners) that an OBJ reader takes.
  const AngleTorus t(10.6, 4.7, 50);
  ASSERT_TRUE(t.igm.ok) << t.igm.error;
  QuadMesh quads;
  const QuadExtractionReport r = ExtractQuads(t.mesh, t.igm.seamless.param, &quads);
  EXPECT_FALSE(r.IsPureQuadMesh());
  EXPECT_GT(r.non_quad_faces + r.unmatched_lines + r.open_lines, 0);
  EXPECT_LE(r.degenerate_faces, r.non_quad_faces);
  EXPECT_LE(static_cast<int>(quads.faces.size()),
            r.quads + r.non_quad_faces - r.degenerate_faces + r.hole_quads);
  for (const auto& f : quads.faces) {
    ASSERT_GE(f.size(), 3u);
    std::vector<int> sorted = f;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
  }
  const std::string path = ::testing::TempDir() + "/ipvf_defective_quads.obj";
  {
    std::ofstream out(path);
    out << FormatQuadObj(quads);
  }
  PolygonSoup soup;
  std::string error;
  ASSERT_TRUE(ReadObj(path, &soup, &error)) << error;
  EXPECT_EQ(soup.polygons.size(), quads.faces.size());
}

TEST(QuadExtractionTest, Genus0IrregularVerticesAreExactlyTheSingularities) {
  // bumpy.off (closed, genus 0): its integer-grid map at quad size 4 has no flip and every
  // rounded quantity integer (benchmarks/README.md).
  IPVF_TEST_MESH(path, "bumpy.off");
  IntegerGridOptions grid;
  grid.quad_size = 4.0;
  FieldRun run;
  ASSERT_NO_FATAL_FAILURE(ExpectPureQuadMeshFromPipeline(path, grid, 2, &run));
}

// The singularities of a polycube slab's field: at the cube corners (integer coordinates),
// `convex` of index +1 and `concave` of index -1 (quarter turns).
void ExpectSingularitiesAtCubeCorners(const FieldRun& run, int convex, int concave) {
  const Singularities& s = run.quad.grid.rounded.singularities;
  int plus = 0, minus = 0;
  for (size_t k = 0; k < s.vertex.size(); ++k) {
    const auto& x = run.input.mesh.point(run.input.mesh.vertex_handle(s.vertex[k]));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(x[c], std::round(x[c]), 1e-12) << s.vertex[k];
    plus += s.index[k] == 1;
    minus += s.index[k] == -1;
  }
  EXPECT_EQ(plus, convex);
  EXPECT_EQ(minus, concave);
  EXPECT_EQ(static_cast<int>(s.vertex.size()), convex + concave);
}

// Writes a test mesh where PrepareField reads it.
std::string WriteTestMesh(const TriMesh& mesh, const std::string& name) {
  const std::string path = ::testing::TempDir() + "/" + name + ".obj";
  EXPECT_TRUE(OpenMesh::IO::write_mesh(mesh, path, OpenMesh::IO::Options::Default, 17));
  return path;
}

TEST(QuadExtractionTest, Genus0PolycubeThroughThePipeline) {
  // The L of three cubes (test::MakeLSlabMesh), from the repository alone: valence 3 at the
  // 10 convex corners, 5 at the 2 concave ones.
  const TriMesh l = test::MakeLSlabMesh(4);
  IntegerGridOptions grid;
  grid.target_quads = 100;
  FieldRun run;
  ASSERT_NO_FATAL_FAILURE(
      ExpectPureQuadMeshFromPipeline(WriteTestMesh(l, "ipvf_l_slab"), grid, 2, &run));
  ExpectSingularitiesAtCubeCorners(run, 10, 2);
  std::printf("L slab: %d quads, %d vertices, %d irregular\n", run.quad.report.quads,
              run.quad.report.vertices, run.quad.report.irregular_vertices);
}

TEST(QuadExtractionTest, Genus2PolycubeThroughThePipeline) {
  // The two-holed slab (test::MakeTwoHoledSlabMesh): field, integration, rounding and
  // extraction as `ipvf --target_quads` runs them. The field's singularities are the 24 cube
  // corners (index +1/4 at the 8 outer ones, -1/4 at the 16 of the holes), and they must be
  // the only irregular vertices of the quad mesh.
  const TriMesh slab = test::MakeTwoHoledSlabMesh(4);
  ASSERT_EQ(static_cast<int>(slab.n_vertices()) - static_cast<int>(slab.n_edges()) +
                static_cast<int>(slab.n_faces()),
            -2);
  IntegerGridOptions grid;
  grid.target_quads = 200;
  FieldRun run;
  ASSERT_NO_FATAL_FAILURE(
      ExpectPureQuadMeshFromPipeline(WriteTestMesh(slab, "ipvf_two_holed_slab"), grid, -2, &run));
  ExpectSingularitiesAtCubeCorners(run, 8, 16);
  const QuadExtractionReport& r = run.quad.report;
  const Singularities& s = run.quad.grid.rounded.singularities;
  std::printf("two-holed slab: %d quads, %d vertices, %d irregular, %zu singularities\n", r.quads,
              r.vertices, r.irregular_vertices, s.vertex.size());
}

// An n x n grid of unit quads (vertex (i, j) = i + (n + 1) j), counter-clockwise, with the quads
// (i, j) in `missing` left out; the outer boundary is the input's boundary.
QuadMesh GridWithHoles(int n, const std::set<std::pair<int, int>>& missing) {
  QuadMesh q;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      q.vertices.emplace_back(i, j, 0.0);
      q.on_boundary.push_back(i == 0 || j == 0 || i == n || j == n);
      q.mesh_vertex.push_back(-1);
      q.mesh_face.push_back(0);
    }
  auto id = [n](int i, int j) { return i + (n + 1) * j; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (!missing.count({i, j}))
        q.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  q.valence.assign(q.vertices.size(), 0);
  std::set<std::pair<int, int>> edges;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      if (i < n) edges.insert({id(i, j), id(i + 1, j)});
      if (j < n) edges.insert({id(i, j), id(i, j + 1)});
    }
  for (const auto& [a, b] : edges) ++q.valence[a], ++q.valence[b];
  return q;
}

// Every directed edge of the faces once, and its reverse once unless on the outer boundary.
void ExpectClosedExceptTheOuterBoundary(const QuadMesh& q, int n) {
  std::map<std::pair<int, int>, int> half;
  for (const auto& f : q.faces)
    for (size_t i = 0; i < f.size(); ++i) ++half[{f[i], f[(i + 1) % f.size()]}];
  int open = 0;
  for (const auto& [e, count] : half) {
    EXPECT_EQ(count, 1);
    open += !half.count({e.second, e.first});
  }
  EXPECT_EQ(open, 4 * n);
}

TEST(QuadHoleFillingTest, TheMissingQuadIsWrittenBack) {
  QuadMesh q = GridWithHoles(4, {{1, 1}});
  const HoleFilling h = FillQuadHoles(&q);
  EXPECT_EQ(h.filled, 1);
  EXPECT_EQ(h.quads, 1);
  EXPECT_EQ(h.left, 0);
  ASSERT_EQ(q.faces.size(), 16u);
  ExpectClosedExceptTheOuterBoundary(q, 4);
  // The same four corners as the quad left out, counter-clockwise like the others.
  std::vector<int> f = q.faces.back();
  std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
  EXPECT_EQ(f, (std::vector<int>{6, 7, 12, 11}));
}

TEST(QuadHoleFillingTest, TwoAndThreeMissingQuadsInARowAreFilled) {
  for (int k : {2, 3}) {
    std::set<std::pair<int, int>> missing;
    for (int i = 0; i < k; ++i) missing.insert({1 + i, 2});
    QuadMesh q = GridWithHoles(5, missing);
    const std::vector<int> valence = q.valence;
    const HoleFilling h = FillQuadHoles(&q);
    EXPECT_EQ(h.filled, 1) << k;
    EXPECT_EQ(h.quads, k) << k;
    ExpectClosedExceptTheOuterBoundary(q, 5);
    // Each of the k - 1 diagonals adds an edge at both of its ends.
    int added = 0;
    for (size_t v = 0; v < valence.size(); ++v) added += q.valence[v] - valence[v];
    EXPECT_EQ(added, 2 * (k - 1)) << k;
  }
}

TEST(QuadWalkTest, DanglingLinesAreDroppedOneLineAtATime) {
  // A square 0 1 2 3 with a line from 3 to 4 and nothing else at 4: the walk around the square
  // goes out to 4 and back.
  std::vector<int> dropped(10, 0);
  std::vector<int> spike = {0, 1, 2, 3, 4, 3};
  EXPECT_EQ(DropDanglingLines(&spike, &dropped), 1);
  EXPECT_EQ(spike, (std::vector<int>{3, 0, 1, 2}));
  EXPECT_EQ(dropped[3], 1);
  EXPECT_EQ(dropped[4], 1);
  // A chain 3 - 5 - 6, and a spike across the walk's start (4's neighbours are the last and
  // the second corner).
  dropped.assign(10, 0);
  std::vector<int> chain = {0, 1, 2, 3, 5, 6, 5, 3};
  EXPECT_EQ(DropDanglingLines(&chain, &dropped), 2);
  std::sort(chain.begin(), chain.end());
  EXPECT_EQ(chain, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(dropped[5], 2);
  EXPECT_EQ(dropped[3] + dropped[6], 2);
  std::vector<int> across = {4, 3, 0, 1, 2, 3};
  EXPECT_EQ(DropDanglingLines(&across, &dropped), 1);
  EXPECT_EQ(across, (std::vector<int>{3, 0, 1, 2}));
  // Nothing to drop in a quad, nor in two lines between the same two vertices.
  std::vector<int> quad = {0, 1, 2, 3}, digon = {0, 1};
  EXPECT_EQ(DropDanglingLines(&quad, &dropped) + DropDanglingLines(&digon, &dropped), 0);
  EXPECT_EQ(quad, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(digon, (std::vector<int>{0, 1}));
}

TEST(QuadWalkTest, AWalkThatComesBackToAVertexIsSplitThere) {
  // A hexagon and a quad that touch at 0, walked as one; then one inside another's corner.
  EXPECT_EQ(SplitAtRepeatedVertices({0, 1, 2, 3, 4, 5, 0, 6, 7, 8}),
            (std::vector<std::vector<int>>{{0, 1, 2, 3, 4, 5}, {0, 6, 7, 8}}));
  EXPECT_EQ(SplitAtRepeatedVertices({0, 1, 2, 9, 1, 3, 0, 5, 6, 7}),
            (std::vector<std::vector<int>>{{1, 2, 9}, {0, 1, 3}, {0, 5, 6, 7}}));
  EXPECT_EQ(SplitAtRepeatedVertices({0, 1, 2, 3}), (std::vector<std::vector<int>>{{0, 1, 2, 3}}));
}

TEST(QuadWalkTest, PillowsAreDroppedInPairs) {
  // Faces 1 and 3 are one quad walked both ways (rotated); face 2 is face 0 rotated, the
  // same orientation: no pillow.
  std::vector<std::vector<int>> faces = {
      {0, 1, 2, 3}, {4, 5, 6, 7}, {1, 2, 3, 0}, {6, 5, 4, 7}, {8, 9, 10, 11, 12, 13}};
  std::vector<size_t> index;
  EXPECT_EQ(DropPillowQuads(&faces, &index), 1);
  EXPECT_EQ(faces,
            (std::vector<std::vector<int>>{{0, 1, 2, 3}, {1, 2, 3, 0}, {8, 9, 10, 11, 12, 13}}));
  EXPECT_EQ(index[0], 0u);
  EXPECT_EQ(index[2], 1u);
  EXPECT_EQ(index[4], 2u);
}

TEST(QuadHoleFillingTest, AnLIsSplitIntoItsOwnSquares) {
  // An L of four missing quads is a loop of 10 corners and no vertex inside: of the splits by
  // diagonals, the one that gives back the four unit squares is the only one with no distorted
  // quad (smallest scaled Jacobian 1), and the filling must find it.
  QuadMesh l = GridWithHoles(6, {{1, 1}, {2, 1}, {3, 1}, {1, 2}});
  const size_t before = l.faces.size();
  const HoleFilling h = FillQuadHoles(&l);
  EXPECT_EQ(h.filled, 1);
  EXPECT_EQ(h.quads, 4);
  EXPECT_EQ(h.left, 0);
  ExpectClosedExceptTheOuterBoundary(l, 6);
  for (size_t f = before; f < l.faces.size(); ++f) {
    const Eigen::Vector3d a = l.vertices[l.faces[f][0]], c = l.vertices[l.faces[f][2]];
    EXPECT_NEAR((a - c).norm(), std::sqrt(2.0), 1e-12) << "not a unit square: quad " << f;
  }
}

TEST(QuadHoleFillingTest, NoDiagonalAlongAnEdgeThatIsThere) {
  // Two missing quads side by side: the hexagon's best split is the middle edge, which gives
  // the two squares back. With that edge already on another face (here a made-up one), the
  // split must take another diagonal, or the edge would have three faces. (The made-up faces
  // are one quad both ways, so that they add no open edge.)
  for (const bool taken : {false, true}) {
    QuadMesh q = GridWithHoles(4, {{1, 1}, {2, 1}});
    const int a = 2 + 5 * 1, b = 2 + 5 * 2;  // vertices (2, 1) and (2, 2)
    if (taken) {
      q.faces.push_back({a, b, 0, 1});
      q.faces.push_back({1, 0, b, a});
    }
    const size_t before = q.faces.size();
    const HoleFilling h = FillQuadHoles(&q);
    EXPECT_EQ(h.quads, 2) << taken;
    bool middle = false;
    for (size_t f = before; f < q.faces.size(); ++f)
      for (size_t k = 0; k < 4; ++k)
        middle |= std::minmax(q.faces[f][k], q.faces[f][(k + 1) % 4]) == std::minmax(a, b);
    EXPECT_EQ(middle, !taken) << taken;
  }
}

TEST(QuadHoleFillingTest, LargerHolesAndTheInputBoundaryStayOpen) {
  // A 2 x 2 block of missing quads (a loop of 8 corners around a vertex no face has) is filled;
  // a row of six (a loop of 14) is counted, not filled; a quad missing at the outer boundary
  // is part of the input's boundary.
  QuadMesh block = GridWithHoles(6, {{1, 1}, {2, 1}, {1, 2}, {2, 2}});
  EXPECT_EQ(FillQuadHoles(&block).quads, 3);
  std::set<std::pair<int, int>> row;
  for (int i = 1; i <= 6; ++i) row.insert({i, 1});
  QuadMesh long_row = GridWithHoles(8, row);
  const HoleFilling h = FillQuadHoles(&long_row);
  EXPECT_EQ(h.filled, 0);
  EXPECT_EQ(h.left, 1);
  EXPECT_EQ(h.left_edges, 14);
  QuadMesh edge = GridWithHoles(4, {{0, 1}});
  const HoleFilling e = FillQuadHoles(&edge);
  EXPECT_EQ(e.filled + e.left, 0);
}

}  // namespace
}  // namespace ipvf
