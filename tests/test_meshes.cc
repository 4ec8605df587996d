#include "test_meshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

namespace ipvf::test {
namespace {

// The quad a, b, c, d (counter-clockwise) as two triangles, split along a-c or along b-d
// (alternating splits keep grids free of a preferred diagonal).
void AddCell(TriMesh* mesh, TriMesh::VertexHandle a, TriMesh::VertexHandle b,
             TriMesh::VertexHandle c, TriMesh::VertexHandle d, bool split_ac) {
  if (split_ac) {
    mesh->add_face(a, b, c);
    mesh->add_face(a, c, d);
  } else {
    mesh->add_face(a, b, d);
    mesh->add_face(b, c, d);
  }
}

}  // namespace

TriMesh MakeGridMesh(int nx, int ny, const std::function<double(double, double)>& height) {
  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> v((nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double x = double(i) / nx, y = double(j) / ny;
      v[j * (nx + 1) + i] = mesh.add_vertex(TriMesh::Point(x, y, height(x, y)));
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      AddCell(&mesh, v[j * (nx + 1) + i], v[j * (nx + 1) + i + 1], v[(j + 1) * (nx + 1) + i + 1],
              v[(j + 1) * (nx + 1) + i], (i + j) % 2 == 0);
    }
  return mesh;
}

TriMesh MakeTorusMesh(double R, double r, int nu, int nv) {
  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> v(nu * nv);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double a = 2 * M_PI * i / nu, b = 2 * M_PI * j / nv;
      v[i * nv + j] =
          mesh.add_vertex(TriMesh::Point((R + r * std::cos(b)) * std::cos(a),
                                         (R + r * std::cos(b)) * std::sin(a), r * std::sin(b)));
    }
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const auto p = v[i * nv + j], q = v[((i + 1) % nu) * nv + j];
      const auto s = v[((i + 1) % nu) * nv + (j + 1) % nv], t = v[i * nv + (j + 1) % nv];
      mesh.add_face(p, q, s);
      mesh.add_face(p, s, t);
    }
  return mesh;
}

TriMesh MakeCylinderMesh(double R, double H, int n_around, int n_along) {
  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> v(n_around * (n_along + 1));
  for (int j = 0; j <= n_along; ++j)
    for (int i = 0; i < n_around; ++i) {
      const double t = 2 * M_PI * i / n_around;
      v[j * n_around + i] = mesh.add_vertex(
          TriMesh::Point(R * std::cos(t), R * std::sin(t), H * j / n_along - 0.5 * H));
    }
  for (int j = 0; j < n_along; ++j)
    for (int i = 0; i < n_around; ++i) {
      AddCell(&mesh, v[j * n_around + i], v[j * n_around + (i + 1) % n_around],
              v[(j + 1) * n_around + (i + 1) % n_around], v[(j + 1) * n_around + i],
              (i + j) % 2 == 0);
    }
  return mesh;
}

TriMesh MakeDiskMesh(int rings, int sectors) {
  TriMesh mesh;
  const auto center = mesh.add_vertex(TriMesh::Point(0, 0, 0));
  // ring[k - 1][j]: ring k, vertex j.
  std::vector<std::vector<TriMesh::VertexHandle>> ring(rings);
  for (int k = 1; k <= rings; ++k)
    for (int j = 0; j < sectors; ++j) {
      const double r = double(k) / rings, t = 2 * M_PI * j / sectors;
      ring[k - 1].push_back(mesh.add_vertex(TriMesh::Point(r * std::cos(t), r * std::sin(t), 0)));
    }
  for (int j = 0; j < sectors; ++j) mesh.add_face(center, ring[0][j], ring[0][(j + 1) % sectors]);
  for (int k = 0; k + 1 < rings; ++k)
    for (int j = 0; j < sectors; ++j) {
      const int jn = (j + 1) % sectors;
      mesh.add_face(ring[k][j], ring[k + 1][j], ring[k + 1][jn]);
      mesh.add_face(ring[k][j], ring[k + 1][jn], ring[k][jn]);
    }
  return mesh;
}

TriMesh MakeIcosphereMesh(int subdivisions) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> points = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                                         {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                                         {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  std::vector<std::array<int, 3>> faces = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& p : points) p.normalize();
  for (int round = 0; round < subdivisions; ++round) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      points.push_back((points[a] + points[b]).normalized());
      return midpoint[key] = static_cast<int>(points.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& f : faces) {
      const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    faces = std::move(next);
  }
  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> v;
  for (const auto& p : points) v.push_back(mesh.add_vertex(TriMesh::Point(p.x(), p.y(), p.z())));
  for (const auto& f : faces) mesh.add_face(v[f[0]], v[f[1]], v[f[2]]);
  return mesh;
}

TriMesh MakeBumpySphereMesh(int subdivisions, double amplitude, double k) {
  TriMesh mesh = MakeIcosphereMesh(subdivisions);
  for (const auto& vh : mesh.vertices()) {
    const auto p = mesh.point(vh);
    const double r = 1.0 + amplitude * std::sin(k * p[0]) * std::sin(k * p[1]) * std::sin(k * p[2]);
    mesh.set_point(vh, r * p);
  }
  return mesh;
}

TriMesh MakePolycubeSlabMesh(int kX, int kY, const std::function<bool(int, int)>& in, int n) {
  auto solid = [&](int x, int y, int z) {
    return x >= 0 && x < kX && y >= 0 && y < kY && z == 0 && in(x, y);
  };
  TriMesh mesh;
  std::map<std::array<int, 3>, TriMesh::VertexHandle> vertex;  // at integer points / n
  auto at = [&](const std::array<int, 3>& p) {
    auto it = vertex.find(p);
    if (it == vertex.end())
      it = vertex
               .emplace(p, mesh.add_vertex(TriMesh::Point(double(p[0]) / n, double(p[1]) / n,
                                                          double(p[2]) / n)))
               .first;
    return it->second;
  };
  for (int x = 0; x < kX; ++x)
    for (int y = 0; y < kY; ++y) {
      if (!solid(x, y, 0)) continue;
      const int cube[3] = {x, y, 0};
      for (int a = 0; a < 3; ++a)
        for (int side = 0; side < 2; ++side) {
          int next[3] = {x, y, 0};
          next[a] += side ? 1 : -1;
          if (solid(next[0], next[1], next[2])) continue;
          // Tangent axes b, c with (b, c, outward normal) right-handed.
          int b = (a + 1) % 3, c = (a + 2) % 3;
          if (!side) std::swap(b, c);
          for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
              auto corner = [&](int di, int dj) {
                std::array<int, 3> p{};
                for (int k = 0; k < 3; ++k) p[k] = cube[k] * n;
                p[a] += side * n;
                p[b] += i + di;
                p[c] += j + dj;
                return at(p);
              };
              const auto p00 = corner(0, 0), p10 = corner(1, 0), p11 = corner(1, 1),
                         p01 = corner(0, 1);
              mesh.add_face(p00, p10, p11);
              mesh.add_face(p00, p11, p01);
            }
        }
    }
  return mesh;
}

TriMesh MakeCubeMesh(int n) {
  return MakePolycubeSlabMesh(
      1, 1, [](int, int) { return true; }, n);
}

TriMesh MakeTwoHoledSlabMesh(int n) {
  return MakePolycubeSlabMesh(
      5, 3, [](int x, int y) { return !(y == 1 && (x == 1 || x == 3)); }, n);
}

TriMesh MakeLSlabMesh(int n) {
  return MakePolycubeSlabMesh(
      2, 2, [](int x, int y) { return !(x == 1 && y == 1); }, n);
}

FrameField GradientField(const TriMesh& mesh, const MeshGeometry& geometry,
                         const std::function<double(const Eigen::Vector3d&)>& u,
                         const std::function<double(const Eigen::Vector3d&)>& v) {
  FrameField field(static_cast<int>(mesh.n_faces()));
  for (const auto& fh : mesh.faces()) {
    Eigen::Vector3d p[3];
    int k = 0;
    for (const auto& vh : fh.vertices()) {
      const auto& q = mesh.point(vh);
      p[k++] = Eigen::Vector3d(q[0], q[1], q[2]);
    }
    const int f = fh.idx();
    const Eigen::Vector3d n = geometry.face_n[f];
    const double twice_area = 2.0 * geometry.face_area[f];
    // grad h = sum_i h_i (n x e_i) / (2A), e_i the edge opposite vertex i (ccw).
    auto grad = [&](const std::function<double(const Eigen::Vector3d&)>& h) {
      Eigen::Vector3d g = Eigen::Vector3d::Zero();
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d e = p[(i + 2) % 3] - p[(i + 1) % 3];
        g += h(p[i]) * n.cross(e) / twice_area;
      }
      return g;
    };
    field.set(f, geometry.ToLocal(f, grad(u)), geometry.ToLocal(f, grad(v)));
  }
  return field;
}

double SmoothU(const Eigen::Vector3d& p) {
  return std::sin(2.0 * p.x()) + p.y() * p.z() + 0.5 * p.z();
}
double SmoothV(const Eigen::Vector3d& p) {
  return std::cos(1.5 * p.y() + 0.3 * p.x()) + p.x() * p.x() - p.z();
}

std::vector<NamedMesh> CurvedMeshes() {
  std::vector<NamedMesh> meshes;
  meshes.push_back(
      {"grid z = 0.3 sin(3x) cos(2y)", test::MakeGridMesh(8, 8, [](double x, double y) {
         return 0.3 * std::sin(3 * x) * std::cos(2 * y);
       })});
  meshes.push_back({"torus", test::MakeTorusMesh(1.0, 0.4, 16, 10)});
  return meshes;
}

int RunCommand(const std::string& binary, const std::string& args, std::string* output) {
  const std::string log = testing::TempDir() + "/" +
                          testing::UnitTest::GetInstance()->current_test_info()->name() + ".log";
  const int status = std::system((binary + " " + args + " > " + log + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  *output = ss.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string TestMesh(const std::string& name) {
  const std::string path = std::string(IPVF_TEST_MESHES_DIR) + "/" + name;
  return std::filesystem::exists(path) ? path : std::string();
}

}  // namespace ipvf::test
