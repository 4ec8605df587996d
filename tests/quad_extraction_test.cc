// Quad extraction (quad issue, item 2): pure quad meshes from integer-grid maps, checked by
// counting (quads, valences against singularity indices, Euler characteristic).
#include "quad/quad_extraction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "pipeline/field_pipeline.h"
#include "quad/integer_grid_map.h"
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

// Counts of a quad mesh: V - E + F, and the valence of the vertex on each singular vertex.
int EulerCharacteristic(const QuadMesh& q) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& f : q.faces)
    for (size_t k = 0; k < f.size(); ++k) ++edges[std::minmax(f[k], f[(k + 1) % f.size()])];
  return static_cast<int>(q.vertices.size()) - static_cast<int>(edges.size()) +
         static_cast<int>(q.faces.size());
}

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

TEST(QuadExtractionTest, Genus0IrregularVerticesAreExactlyTheSingularities) {
  // bumpy.off (closed, genus 0): its integer-grid map at quad size 4 has no flip and every
  // rounded quantity integer (benchmarks/README.md).
  IPVF_REQUIRE_SHARED_MESH(path, "bumpy.off");
  FieldInputs inputs;
  inputs.mesh_path = path;
  FieldState state;
  std::string error;
  ASSERT_TRUE(PrepareField(inputs, &state, &error)) << error;
  SolveField(SolverOptions(), StoppingTest(), &state, nullptr);
  ASSERT_TRUE(state.stopping_test_met);
  IntegerGridOptions grid;
  grid.quad_size = 4.0;
  ASSERT_TRUE(ComputeIntegerGrid(grid, &state, &error)) << error;
  ASSERT_EQ(state.integer_grid.not_integer, 0);
  ASSERT_EQ(state.integer_grid.rounded_measures.flipped_faces, 0);
  const QuadExtractionReport& r = state.quad_report;
  EXPECT_TRUE(r.IsPureQuadMesh()) << r.non_quad_faces << " non-quads, " << r.open_lines
                                  << " open lines";
  EXPECT_EQ(EulerCharacteristic(state.quads), 2);
  const Singularities& s = state.integer_grid.rounded.singularities;
  EXPECT_EQ(r.irregular_vertices, static_cast<int>(s.vertex.size()));
  for (size_t k = 0; k < s.vertex.size(); ++k) {
    int valence = -1;
    for (size_t i = 0; i < state.quads.mesh_vertex.size(); ++i)
      if (state.quads.mesh_vertex[i] == s.vertex[k]) valence = state.quads.valence[i];
    EXPECT_EQ(valence, 4 - s.index[k]) << "singular vertex " << s.vertex[k];
    EXPECT_TRUE(valence == 3 || valence == 5) << valence;
  }
}

}  // namespace
}  // namespace ipvf
