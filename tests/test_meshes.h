// Meshes for tests: small procedural ones and real meshes
// (tests/data/meshes, with their provenance in its README).
#ifndef IPVF_TESTS_TEST_MESHES_H_
#define IPVF_TESTS_TEST_MESHES_H_

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "field/frame_field.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"

namespace ipvf::test {

// An nx by ny grid on [0,1]^2 lifted to z = height(x, y) (curved when height is not affine).
TriMesh MakeGridMesh(int nx, int ny, const std::function<double(double, double)>& height);
// A closed torus with major radius R, minor radius r, nu x nv quads split into triangles.
TriMesh MakeTorusMesh(double R, double r, int nu, int nv);
// The surface of a union of unit cubes (one layer, z in [0, 1]; solid(x, y) says which of the
// cubes [x, x + 1] x [y, y + 1] are there), every cube face split into n x n squares of two
// triangles. Convex corners have 3 faces (index +1/4), concave ones 5 (index -1/4).
TriMesh MakePolycubeSlabMesh(int nx, int ny, const std::function<bool(int, int)>& solid, int n);
// The unit cube [0, 1]^3 (closed, shared vertices, normals outward), every face split into
// n x n squares of two triangles: MakePolycubeSlabMesh of one cube. 12 edges of length 1.
TriMesh MakeCubeMesh(int n);
// Genus 2: a 5 x 3 slab with the cubes (1, 1) and (3, 1) removed (two square holes); 8 convex
// corners, 16 concave.
TriMesh MakeTwoHoledSlabMesh(int n);
// Genus 0: an L of three cubes (a 2 x 2 slab without (1, 1)); 10 convex corners, 2 concave.
TriMesh MakeLSlabMesh(int n);

// An open cylinder x^2 + y^2 = R^2, z in [-H/2, H/2]: n_around x n_along quads, split along
// alternating diagonals, faces counter-clockwise seen from outside (normals outward).
TriMesh MakeCylinderMesh(double R, double H, int n_around, int n_along);
// The unit disk in the plane z = 0, normals +z: a center vertex and `rings` rings of `sectors`
// vertices (ring k at radius k / rings, vertex j at angle 2 pi j / sectors); a fan of triangles
// around the center, the quads between rings split into two. Boundary: the outer ring.
TriMesh MakeDiskMesh(int rings, int sectors);
// A unit icosphere: `subdivisions` rounds of 4-to-1 splits of an icosahedron (new vertices at
// the edge midpoints, projected to the sphere), 20 * 4^n faces.
TriMesh MakeIcosphereMesh(int subdivisions);
// The icosphere with radial bumps r = 1 + amplitude sin(k x) sin(k y) sin(k z): detail of
// wavelength 2 pi / k.
TriMesh MakeBumpySphereMesh(int subdivisions, double amplitude, double k);

// Gradients of piecewise-linear functions u, v (values per vertex) as a frame field:
// alpha_f = grad u, beta_f = grad v in each face's local frame.
FrameField GradientField(const TriMesh& mesh, const MeshGeometry& geometry,
                         const std::function<double(const Eigen::Vector3d&)>& u,
                         const std::function<double(const Eigen::Vector3d&)>& v);

// Smooth functions of the 3-D position, for gradient fields of piecewise-linear u, v.
double SmoothU(const Eigen::Vector3d& p);
double SmoothV(const Eigen::Vector3d& p);

// Curved test meshes: a height-field grid z = 0.3 sin(3x) cos(2y) and a torus.
struct NamedMesh {
  std::string name;
  TriMesh mesh;
};
std::vector<NamedMesh> CurvedMeshes();

// Runs `binary args` through the shell, output (stdout and stderr) into *output, one log file
// per test (ctest runs tests in parallel). Returns the exit code, or -1 if it did not exit.
int RunCommand(const std::string& binary, const std::string& args, std::string* output);

// Path of a file of tests/data/meshes, or "" when it is not there.
std::string TestMesh(const std::string& name);

}  // namespace ipvf::test

// Skips the current test when the shared mesh is absent.
// The path of a file of tests/data/meshes (real meshes, with their provenance in its README); the
// test fails when it is missing, so every test runs in any clone.
#define IPVF_TEST_MESH(var, name)                       \
  const std::string var = ::ipvf::test::TestMesh(name); \
  ASSERT_FALSE(var.empty()) << "tests/data/meshes/" << name << " missing"

#endif  // IPVF_TESTS_TEST_MESHES_H_
