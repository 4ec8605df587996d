#include "field/field_transfer.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <string>
#include <vector>

#include "integrate/matchings.h"
#include "mesh/mesh_smoothing.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;

Eigen::Vector3d Point(const TriMesh& mesh, int v) {
  const auto& p = mesh.point(mesh.vertex_handle(v));
  return {p[0], p[1], p[2]};
}

// A curved mesh A and its smoothed copy B (same connectivity, every face moved and reshaped).
struct MeshPair {
  std::string name;
  TriMesh a, b;
  MeshGeometry ga, gb;
};

std::vector<MeshPair> CurvedMeshPairs() {
  std::vector<MeshPair> pairs;
  for (auto& [name, mesh] : test::CurvedMeshes()) {
    MeshPair p;
    p.name = name;
    p.a = mesh;
    std::string error;
    EXPECT_TRUE(ImplicitSmoothing(p.a, 0.01, &p.b, &error)) << error;
    EXPECT_TRUE(ComputeMeshGeometry(p.a, &p.ga, &error)) << error;
    EXPECT_TRUE(ComputeMeshGeometry(p.b, &p.gb, &error)) << error;
    pairs.push_back(std::move(p));
  }
  return pairs;
}

// Per face, the three vertex positions in the face's order.
void FacePoints(const TriMesh& mesh, int f, Eigen::Vector3d p[3]) {
  int k = 0;
  for (const auto& vh : mesh.fv_range(mesh.face_handle(f))) p[k++] = Point(mesh, vh.idx());
}

// The gradient of the piecewise-linear function with the given vertex values, per face in the
// face's local frame: grad h = sum_i h_i (n x e_i) / (2 area), e_i the edge opposite vertex i.
std::vector<Complex> PiecewiseLinearGradient(const TriMesh& mesh, const MeshGeometry& geometry,
                                             const std::vector<double>& h) {
  std::vector<Complex> grad(mesh.n_faces());
  for (const auto& fh : mesh.faces()) {
    const int f = fh.idx();
    int v[3], k = 0;
    for (const auto& vh : fh.vertices()) v[k++] = vh.idx();
    Eigen::Vector3d p[3];
    FacePoints(mesh, f, p);
    const Eigen::Vector3d normal = (p[1] - p[0]).cross(p[2] - p[0]);
    const double twice_area = normal.norm();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
      g += h[v[i]] * (normal / twice_area).cross(p[(i + 2) % 3] - p[(i + 1) % 3]) / twice_area;
    grad[f] = geometry.ToLocal(f, g);
  }
  return grad;
}

FrameField RandomField(int num_faces, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  FrameField field(num_faces);
  for (int f = 0; f < num_faces; ++f) {
    const Complex alpha(u(*rng), u(*rng)), beta(u(*rng), u(*rng));
    field.set(f, alpha, beta);
  }
  return field;
}

// The gradient of piecewise-linear u, v on A becomes the gradient of the same vertex values on
// B: a parameterization's UVs carry over unchanged.
TEST(FieldTransferTest, GradientOfVertexValuesStaysTheGradientOfTheSameValues) {
  for (const MeshPair& p : CurvedMeshPairs()) {
    SCOPED_TRACE(p.name);
    const FaceTransfer transfer(p.a, p.ga, p.b, p.gb);
    const FrameField on_a = test::GradientField(p.a, p.ga, test::SmoothU, test::SmoothV);
    std::vector<double> u, v;
    for (const auto& vh : p.a.vertices()) {
      u.push_back(test::SmoothU(Point(p.a, vh.idx())));
      v.push_back(test::SmoothV(Point(p.a, vh.idx())));
    }
    const std::vector<Complex> grad_u = PiecewiseLinearGradient(p.b, p.gb, u);
    const std::vector<Complex> grad_v = PiecewiseLinearGradient(p.b, p.gb, v);
    const FrameField on_b = transfer.Gradients(on_a);
    ASSERT_EQ(on_b.num_faces(), on_a.num_faces());
    double worst = 0.0, changed = 0.0;
    for (int f = 0; f < on_b.num_faces(); ++f) {
      const double scale = std::abs(grad_u[f]) + std::abs(grad_v[f]);
      worst = std::max(
          worst,
          (std::abs(on_b.alpha(f) - grad_u[f]) + std::abs(on_b.beta(f) - grad_v[f])) / scale);
      // The same field on A, read in B's frames, is not the answer: the transfer did something.
      changed = std::max(
          changed,
          (std::abs(on_a.alpha(f) - grad_u[f]) + std::abs(on_a.beta(f) - grad_v[f])) / scale);
    }
    // Observed: 6e-15 (grid), 3e-15 (torus); the untransferred field is off by 0.56 / 0.07.
    EXPECT_LT(worst, 1e-12);
    EXPECT_GT(changed, 1e-3);
  }
}

// <x_f - x_g, e> with the unnormalized edge vector e (v0 -> v1): the same number on A and B for
// every interior edge, both frame vectors and every shift; so the matchings (chosen by curl)
// agree.
TEST(FieldTransferTest, EdgeCurlIsTheSameNumberOnBothMeshes) {
  std::mt19937 rng(3);
  for (const MeshPair& p : CurvedMeshPairs()) {
    SCOPED_TRACE(p.name);
    const FaceTransfer transfer(p.a, p.ga, p.b, p.gb);
    const FrameField on_a = RandomField(p.ga.num_faces(), &rng);
    const FrameField on_b = transfer.Gradients(on_a);
    double worst = 0.0, length_change = 0.0;
    for (const InteriorEdge& e : p.ga.interior_edges) {
      const Eigen::Vector3d e_a = Point(p.a, e.v1) - Point(p.a, e.v0);
      const Eigen::Vector3d e_b = Point(p.b, e.v1) - Point(p.b, e.v0);
      length_change = std::max(length_change, std::abs(e_b.norm() / e_a.norm() - 1.0));
      for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 2; ++j) {
          auto curl = [&](const MeshGeometry& g, const FrameField& field, const Eigen::Vector3d& ev,
                          double* scale) {
            const Eigen::Vector3d x_f = g.ToWorld(e.f, FrameVector(field, e.f, j));
            const Eigen::Vector3d x_g = g.ToWorld(e.g, FrameVector(field, e.g, (j + k) % 4));
            *scale = (x_f.norm() + x_g.norm()) * ev.norm();
            return (x_f - x_g).dot(ev);
          };
          double scale_a, scale_b;
          const double c_a = curl(p.ga, on_a, e_a, &scale_a);
          const double c_b = curl(p.gb, on_b, e_b, &scale_b);
          worst = std::max(worst, std::abs(c_a - c_b) / std::max(scale_a, scale_b));
        }
    }
    // Observed: 1.2e-15 (grid), 1.4e-15 (torus); edge lengths change by up to 54% / 7%.
    EXPECT_LT(worst, 1e-12);
    EXPECT_GT(length_change, 1e-3);  // the edges did change
    const Matchings m_a = ComputeMatchings(p.a, p.ga, on_a);
    const Matchings m_b = ComputeMatchings(p.b, p.gb, on_b);
    EXPECT_EQ(m_a.shift, m_b.shift);
  }
}

// Both maps keep the order Im(beta conj(alpha)) > 0 (and < 0) of every face.
TEST(FieldTransferTest, OrientationSignIsKept) {
  std::mt19937 rng(5);
  for (const MeshPair& p : CurvedMeshPairs()) {
    SCOPED_TRACE(p.name);
    const FaceTransfer transfer(p.a, p.ga, p.b, p.gb);
    const FrameField on_a = RandomField(p.ga.num_faces(), &rng);
    const FrameField on_b = transfer.Gradients(on_a);
    int positive = 0, negative = 0;
    for (int f = 0; f < on_a.num_faces(); ++f) {
      (on_a.orientation(f) > 0 ? positive : negative)++;
      EXPECT_EQ(on_b.orientation(f) > 0, on_a.orientation(f) > 0) << "face " << f;
      const Complex alpha = p.gb.ToLocal(f, transfer.Tangent(f, p.ga.ToWorld(f, on_a.alpha(f))));
      const Complex beta = p.gb.ToLocal(f, transfer.Tangent(f, p.ga.ToWorld(f, on_a.beta(f))));
      EXPECT_EQ((beta * std::conj(alpha)).imag() > 0, on_a.orientation(f) > 0) << "face " << f;
    }
    EXPECT_GT(positive, 0);  // both signs were tried
    EXPECT_GT(negative, 0);
  }
}

// Tangent() maps each face's edge vectors on A to the same edges on B (and ignores the normal
// part); Gradients() is its inverse transpose: <g', t'> = <g, t>, so a gradient perpendicular to
// a tangent stays perpendicular although the angles between tangents change. A -> B -> A is the
// identity for both.
TEST(FieldTransferTest, TangentsAndGradientsAreDualAndTheRoundTripIsTheIdentity) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const MeshPair& p : CurvedMeshPairs()) {
    SCOPED_TRACE(p.name);
    const FaceTransfer there(p.a, p.ga, p.b, p.gb), back(p.b, p.gb, p.a, p.ga);
    const int nf = p.ga.num_faces();
    double edge_error = 0.0, normal_error = 0.0, dual_error = 0.0, perpendicular_error = 0.0;
    double angle_change = 0.0, tangent_round_trip = 0.0;
    FrameField gradients(nf);
    std::vector<Eigen::Vector3d> tangent(nf);
    for (int f = 0; f < nf; ++f) {
      Eigen::Vector3d pa[3], pb[3];
      FacePoints(p.a, f, pa);
      FacePoints(p.b, f, pb);
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d ea = pa[(i + 1) % 3] - pa[i], eb = pb[(i + 1) % 3] - pb[i];
        edge_error = std::max(edge_error, (there.Tangent(f, ea) - eb).norm() / eb.norm());
      }
      const Eigen::Vector3d t = p.ga.ToWorld(f, Complex(u(rng), u(rng)));
      const Eigen::Vector3d n = p.ga.face_n[f];
      normal_error = std::max(
          normal_error, (there.Tangent(f, t + 0.7 * n) - there.Tangent(f, t)).norm() / t.norm());
      // g perpendicular to t, and a second gradient h at random.
      const Complex g = Complex(0, u(rng)) * p.ga.ToLocal(f, t), h(u(rng), u(rng));
      gradients.set(f, g, h);
      tangent[f] = t;
      const Eigen::Vector3d t2 = p.ga.ToWorld(f, Complex(u(rng), u(rng)));
      const Eigen::Vector3d tb = there.Tangent(f, t), t2b = there.Tangent(f, t2);
      angle_change = std::max(angle_change, std::abs(tb.normalized().dot(t2b.normalized()) -
                                                     t.normalized().dot(t2.normalized())));
      tangent_round_trip =
          std::max(tangent_round_trip, (back.Tangent(f, tb) - t).norm() / t.norm());
    }
    const FrameField on_b = there.Gradients(gradients);
    for (int f = 0; f < nf; ++f) {
      const Eigen::Vector3d tb = there.Tangent(f, tangent[f]);
      const Eigen::Vector3d gb = p.gb.ToWorld(f, on_b.alpha(f));
      const Eigen::Vector3d hb = p.gb.ToWorld(f, on_b.beta(f));
      perpendicular_error =
          std::max(perpendicular_error, std::abs(gb.dot(tb)) / (gb.norm() * tb.norm()));
      const Eigen::Vector3d h = p.ga.ToWorld(f, gradients.beta(f));
      dual_error = std::max(
          dual_error, std::abs(hb.dot(tb) - h.dot(tangent[f])) / (h.norm() * tangent[f].norm()));
    }
    const FrameField round_trip = back.Gradients(on_b);
    double gradient_round_trip = 0.0;
    for (int f = 0; f < nf; ++f)
      gradient_round_trip = std::max(
          gradient_round_trip, (std::abs(round_trip.alpha(f) - gradients.alpha(f)) +
                                std::abs(round_trip.beta(f) - gradients.beta(f))) /
                                   (std::abs(gradients.alpha(f)) + std::abs(gradients.beta(f))));
    // Observed: every error below 3.1e-15; cosines between tangents change by up to 0.64 (grid)
    // and 0.06 (torus).
    EXPECT_LT(edge_error, 1e-12);
    EXPECT_LT(normal_error, 1e-12);
    EXPECT_LT(perpendicular_error, 1e-12);
    EXPECT_LT(dual_error, 1e-12);
    EXPECT_GT(angle_change, 1e-3);  // the map is not a rotation
    EXPECT_LT(tangent_round_trip, 1e-12);
    EXPECT_LT(gradient_round_trip, 1e-12);
  }
}

}  // namespace
}  // namespace ipvf
