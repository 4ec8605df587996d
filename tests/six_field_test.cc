// The smoothest 6-field and its singularities (SmoothestSixField, src/field/initial_field.h;
// ComputeSixFieldSingularities, src/integrate/matchings.h; docs/n_polyvectors.md section 6):
// a regular unit 6-set on every face (alpha + beta + gamma = 0 with gamma = omega^4 alpha, in
// counter-clockwise order), indices in sixths summing to 6 chi (Poincare-Hopf) with matchings
// that agree with the index, and the generic counts: 12 x +1/6 on spheres.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "ceres/problem.h"
#include "ceres/solver.h"
#include "cost_functions/barrier_term.h"
#include "cost_functions/closeness_term.h"
#include "cost_functions/six_order_term.h"
#include "cost_functions/six_polycurl_term.h"
#include "cost_functions/six_smoothness_term.h"
#include "field/constraints.h"
#include "field/initial_field.h"
#include "integrate/matchings.h"
#include "integrate/param_measures.h"
#include "integrate/seamless_integration.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"
#include "solve/staged_solver.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

struct SixRun {
  MeshGeometry geometry;
  FrameField field;
  Singularities singularities;
};

SixRun SmoothestOn(const TriMesh& mesh) {
  SixRun run;
  std::string error;
  EXPECT_TRUE(ComputeMeshGeometry(mesh, &run.geometry, &error)) << error;
  const std::vector<int> one_component(mesh.n_faces(), 0);
  InitialFieldInfo info;
  EXPECT_TRUE(SmoothestSixField(run.geometry, one_component, 1, &run.field, &info, &error))
      << error;
  run.singularities = ComputeSixFieldSingularities(mesh, run.geometry, run.field);
  return run;
}

// An independent index: from the sixth powers u = alpha^6 alone (no matching, no vector
// labels): per interior vertex, (sum over its ring of arg(u_g / (u_f t_fg^6)) + 6 defect) / 2 pi,
// the ring walked counter-clockwise (face(h), then face(opp(prev(h)))).
std::vector<int> IndicesFromSixthPowers(const TriMesh& mesh, const MeshGeometry& geometry,
                                        const FrameField& field) {
  std::map<std::pair<int, int>, std::complex<double>> transport;  // (from, to) -> t
  for (const InteriorEdge& e : geometry.interior_edges) {
    transport[{e.f, e.g}] = e.constants.t_fg;
    transport[{e.g, e.f}] = std::conj(e.constants.t_fg);
  }
  std::vector<int> index(mesh.n_vertices(), 0);
  for (const auto& vh : mesh.vertices()) {
    if (vh.is_boundary()) continue;
    double turn = 0.0, angles = 0.0;
    for (const auto& h : mesh.voh_range(vh)) {
      const int from = h.face().idx(), to = h.prev().opp().face().idx();
      const std::complex<double> t = transport.at({from, to});
      turn += std::arg(std::pow(field.alpha(to), 6) /
                       (std::pow(field.alpha(from), 6) * std::pow(t, 6)));
      const auto p = mesh.point(vh), a = mesh.point(h.to()), b = mesh.point(h.prev().from());
      angles += std::acos(OpenMesh::dot((a - p).normalized(), (b - p).normalized()));
    }
    index[vh.idx()] =
        static_cast<int>(std::lround((turn + 6.0 * (2.0 * M_PI - angles)) / (2.0 * M_PI)));
  }
  return index;
}

void ExpectIndicesAgree(const TriMesh& mesh, const SixRun& run) {
  const std::vector<int> expected = IndicesFromSixthPowers(mesh, run.geometry, run.field);
  std::vector<int> got(mesh.n_vertices(), 0);
  for (size_t k = 0; k < run.singularities.vertex.size(); ++k)
    got[run.singularities.vertex[k]] = run.singularities.index[k];
  EXPECT_EQ(got, expected);
}

void ExpectRegularSixSets(const FrameField& field) {
  const std::complex<double> w2 = std::polar(1.0, 2.0 * M_PI / 3.0);
  for (int f = 0; f < field.num_faces(); ++f) {
    const std::complex<double> a = field.alpha(f), b = field.beta(f);
    ASSERT_NEAR(std::abs(a), 1.0, 1e-12) << "face " << f;
    ASSERT_LT(std::abs(b - w2 * a), 1e-12) << "face " << f;
    // gamma = -alpha - beta = omega^4 alpha: the set is regular, and counter-clockwise.
    ASSERT_LT(std::abs(-a - b - w2 * w2 * a), 1e-12) << "face " << f;
    ASSERT_GT((b * std::conj(a)).imag(), 0.0) << "face " << f;
  }
}

TEST(SixFieldTest, OnSpheresTwelveSingularitiesOfIndexOneSixth) {
  for (const auto& [name, mesh] :
       {std::pair<std::string, TriMesh>{"icosphere", test::MakeIcosphereMesh(3)},
        {"bumpy sphere", test::MakeBumpySphereMesh(3, 0.15, 3.0)}}) {
    SCOPED_TRACE(name);
    const SixRun run = SmoothestOn(mesh);
    ExpectRegularSixSets(run.field);
    ExpectIndicesAgree(mesh, run);
    EXPECT_EQ(run.singularities.index_sum, 12);  // 6 chi, chi = 2
    EXPECT_EQ(run.singularities.inconsistent, 0);
    EXPECT_EQ(run.singularities.vertex.size(), 12u);
    for (int index : run.singularities.index) EXPECT_EQ(index, 1);
  }
}

// Poincare-Hopf on other genera: a cube (chi = 2, its curvature at 8 corners), a torus (0) and
// a genus-2 slab (chi = -2: -12 sixths).
TEST(SixFieldTest, TheIndicesSumToSixTimesTheEulerCharacteristic) {
  for (const auto& [name, mesh, chi] :
       {std::tuple<std::string, TriMesh, int>{"cube", test::MakeCubeMesh(6), 2},
        {"torus", test::MakeTorusMesh(1.0, 0.4, 40, 16), 0},
        {"genus-2 slab", test::MakeTwoHoledSlabMesh(4), -2}}) {
    SCOPED_TRACE(name);
    const SixRun run = SmoothestOn(mesh);
    ExpectRegularSixSets(run.field);
    ExpectIndicesAgree(mesh, run);
    EXPECT_EQ(run.singularities.index_sum, 6 * chi);
    EXPECT_EQ(run.singularities.inconsistent, 0);
  }
}

// A random regular 6-field (seeded): many singularities of every index, each the same as from
// the sixth powers, and still 6 chi in all.
TEST(SixFieldTest, ARandomSixFieldsIndicesMatchTheSixthPowersOnes) {
  const TriMesh mesh = test::MakeIcosphereMesh(2);
  SixRun run;
  std::string error;
  ASSERT_TRUE(ComputeMeshGeometry(mesh, &run.geometry, &error)) << error;
  run.field = FrameField(run.geometry.num_faces());
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int f = 0; f < run.field.num_faces(); ++f) {
    const std::complex<double> a = std::polar(1.0, angle(rng));
    run.field.set(f, a, std::polar(1.0, 2.0 * M_PI / 3.0) * a);
  }
  run.singularities = ComputeSixFieldSingularities(mesh, run.geometry, run.field);
  ExpectIndicesAgree(mesh, run);
  EXPECT_EQ(run.singularities.index_sum, 12);
  EXPECT_EQ(run.singularities.inconsistent, 0);
  EXPECT_GT(run.singularities.vertex.size(), 50u);
}

TEST(SixFieldTest, AFlatDiskHasAConstantFieldAndNoSingularity) {
  const TriMesh disk = test::MakeGridMesh(8, 8, [](double, double) { return 0.0; });
  const SixRun run = SmoothestOn(disk);
  ExpectRegularSixSets(run.field);
  EXPECT_TRUE(run.singularities.vertex.empty());
  // Constant: the same 6-set on every face, in the plane's own coordinates (the faces' frames
  // differ), i.e. the same sixth power of alpha's world direction.
  auto sixth = [&](int f) {
    const Eigen::Vector3d a = run.geometry.ToWorld(f, run.field.alpha(f));
    return std::pow(std::complex<double>(a.x(), a.y()), 6);
  };
  for (int f = 1; f < run.field.num_faces(); ++f)
    EXPECT_LT(std::abs(sixth(f) - sixth(0)), 1e-9) << "face " << f;
}

// With constraints (SmoothestSixField's constrained path): on a flat disk one partial constraint
// (alpha only, at length 2) makes the whole field the regular 6-set of its direction; the
// constrained face keeps the constraint, every other face is a regular unit 6-set before the
// length scaling, and ScaleToConstraints leaves the field at the constraint's length (partial
// holding it). A full constraint keeps its beta on its face.
TEST(SixFieldTest, ConstrainedSixFieldFollowsItsConstraints) {
  const TriMesh disk = test::MakeGridMesh(8, 8, [](double, double) { return 0.0; });
  MeshGeometry geometry;
  std::string error;
  ASSERT_TRUE(ComputeMeshGeometry(disk, &geometry, &error)) << error;
  const Eigen::Vector3d world(std::cos(0.35), std::sin(0.35), 0.0);
  FaceConstraint partial;
  partial.face = 17;
  partial.alpha = 2.0 * geometry.ToLocal(17, world);
  const std::vector<int> one(geometry.num_faces(), 0);
  FrameField field;
  InitialFieldInfo info;
  ASSERT_TRUE(SmoothestSixField(geometry, one, 1, &field, &info, &error, {partial}, true)) << error;
  EXPECT_EQ(info.constrained_components, 1);
  EXPECT_EQ(field.alpha(17), partial.alpha);
  const std::complex<double> w2 = std::polar(1.0, 2.0 * M_PI / 3.0);
  const std::complex<double> sixth = std::pow(std::complex<double>(world.x(), world.y()), 6);
  for (int f = 0; f < field.num_faces(); ++f) {
    const std::complex<double> a = field.alpha(f);
    EXPECT_NEAR(std::abs(a), 2.0, 1e-9) << f;
    EXPECT_LT(std::abs(field.beta(f) - w2 * a), 1e-9) << f;
    const Eigen::Vector3d aw = geometry.ToWorld(f, a) / 2.0;
    EXPECT_LT(std::abs(std::pow(std::complex<double>(aw.x(), aw.y()), 6) - sixth), 1e-6) << f;
  }
  FaceConstraint full = partial;
  full.full = true;
  full.beta = partial.alpha * std::polar(1.0, M_PI / 2.0);  // a frame's pair: lines 90 apart
  ASSERT_TRUE(SmoothestSixField(geometry, one, 1, &field, &info, &error, {full}, true)) << error;
  EXPECT_EQ(field.alpha(17), full.alpha);
  EXPECT_EQ(field.beta(17), full.beta);
}

// The 6-field terms in a solve (docs/n_polyvectors.md's weights, the paper's w_s schedule; Ceres'
// Levenberg-Marquardt over a ceres::Problem built here, not the frame pipeline's builder): from the
// smoothest 6-field on a bumpy sphere, the largest PolyCurl residual over the edges falls by 100x
// or more, every face keeps Im(beta conj(alpha)) > 0 (the barrier), and the indices still sum to
// 12 sixths.
double MaxCurl(const MeshGeometry& geometry, const FrameField& field) {
  double worst = 0.0;
  for (const InteriorEdge& e : geometry.interior_edges) {
    const SixPolyCurlCost curl(e.constants, 1.0, 1.0);
    const std::array<double, 4> z_f = {field.alpha(e.f).real(), field.alpha(e.f).imag(),
                                       field.beta(e.f).real(), field.beta(e.f).imag()};
    const std::array<double, 4> z_g = {field.alpha(e.g).real(), field.alpha(e.g).imag(),
                                       field.beta(e.g).real(), field.beta(e.g).imag()};
    const double* params[2] = {z_f.data(), z_g.data()};
    double r[2];
    curl.Evaluate(params, r, nullptr);
    worst = std::max({worst, std::abs(r[0]), std::abs(r[1])});
  }
  return worst;
}

TEST(SixFieldTest, TheSixFieldTermsMakeTheSmoothestFieldCurlFree) {
  const TriMesh mesh = test::MakeBumpySphereMesh(2, 0.15, 3.0);
  SixRun run = SmoothestOn(mesh);
  const double curl_before = MaxCurl(run.geometry, run.field);
  const int nf = run.field.num_faces();
  std::vector<std::array<double, 4>> z(nf), anchor(nf);
  for (int f = 0; f < nf; ++f)
    z[f] = {run.field.alpha(f).real(), run.field.alpha(f).imag(), run.field.beta(f).real(),
            run.field.beta(f).imag()};
  const double w_p = 10.0, w_q = 10.0, w_b = 1e-3, w_r = 1e-5, s = 0.43;
  double w_s = 1.0;
  for (int stage = 0; stage < 12; ++stage, w_s *= 0.5) {
    anchor = z;
    ceres::Problem::Options problem_options;
    problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    for (const InteriorEdge& e : run.geometry.interior_edges) {
      double* zf = z[e.f].data();
      double* zg = z[e.g].data();
      problem.AddResidualBlock(new SixSmoothnessCost(e.constants, std::sqrt(w_s), std::sqrt(w_s)),
                               nullptr, zf, zg);
      problem.AddResidualBlock(new SixPolyCurlCost(e.constants, std::sqrt(w_p), std::pow(w_p, 1.5)),
                               nullptr, zf, zg);
      problem.AddResidualBlock(new SixOrderCost(e.constants, std::sqrt(w_q)), nullptr, zf, zg);
    }
    for (int f = 0; f < nf; ++f) {
      problem.AddResidualBlock(new BarrierCost(s, std::sqrt(w_b)), nullptr, z[f].data());
      problem.AddResidualBlock(ClosenessFunctor<4>::Create(anchor[f].data(), 0, std::sqrt(w_r)),
                               nullptr, z[f].data());
    }
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    options.max_num_iterations = 5;
    options.num_threads = 1;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    ASSERT_TRUE(summary.IsSolutionUsable()) << summary.BriefReport();
  }
  FrameField solved(nf);
  for (int f = 0; f < nf; ++f) solved.set(f, {z[f][0], z[f][1]}, {z[f][2], z[f][3]});
  const double curl_after = MaxCurl(run.geometry, solved);
  EXPECT_LT(curl_after, curl_before / 100.0) << curl_before << " -> " << curl_after;
  for (int f = 0; f < nf; ++f)
    ASSERT_GT((solved.beta(f) * std::conj(solved.alpha(f))).imag(), 0.0) << "face " << f;
  const Singularities after = ComputeSixFieldSingularities(mesh, run.geometry, solved);
  EXPECT_EQ(after.index_sum, 12);
  EXPECT_EQ(after.inconsistent, 0);

  // Integrated with 6-fold transitions (IntegrationOptions::n = 6): seamless (psi_g = omega^k
  // psi_f + t on every seam edge), no flipped face, and the curl-free field is integrable: its
  // Poisson error is a fraction of the smoothest field's (measured 0.031 against 0.0995; with
  // the transitions' rotation the wrong way round, 0.48 and 64 flipped faces).
  IntegrationOptions six;
  six.n = 6;
  auto integrate = [&](const FrameField& field) {
    const IntegrationResult r = IntegrateField(mesh, run.geometry, field, six);
    EXPECT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.param.n, 6);
    EXPECT_EQ(r.param.comb_mismatches, 0);
    EXPECT_EQ(r.singularities.index_sum, 12);
    EXPECT_FALSE(r.param.seams.empty());
    return MeasureParameterization(mesh, run.geometry, r.param);
  };
  const ParamMeasures smoothest = integrate(run.field);
  const ParamMeasures curl_free = integrate(solved);
  std::printf(
      "6-field integration: Poisson error mean %.3g (smoothest field %.3g), seam mismatch "
      "%.2g, %d flipped faces\n",
      curl_free.poisson_mean, smoothest.poisson_mean, curl_free.seam_mismatch,
      curl_free.flipped_faces);
  EXPECT_LT(curl_free.seam_mismatch, 1e-9);
  EXPECT_EQ(curl_free.flipped_faces, 0);
  EXPECT_LT(curl_free.poisson_mean, 0.5 * smoothest.poisson_mean);
  EXPECT_LT(curl_free.poisson_mean, 0.1);
}

// A planar gradient 6-field, alpha = grad a and beta = grad b of the lattice coordinates of a
// linear map psi = a + omega b (rotated and scaled): no singularity, no seam, and the integration
// gives back psi up to a translation, exactly.
TEST(SixFieldTest, APlanarGradientSixFieldIntegratesToItsMap) {
  const TriMesh mesh = test::MakeGridMesh(6, 5, [](double, double) { return 0.0; });
  MeshGeometry geometry;
  std::string error;
  ASSERT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error)) << error;
  const std::complex<double> c = std::polar(3.0, 0.4);  // psi = c (x + i y)
  const double h = std::sqrt(3.0) / 2.0;
  // psi = a + omega b: b = Im(psi) / h, a = Re(psi) - b / 2; their gradients in world xy.
  const Eigen::Vector3d grad_b(c.imag() / h, c.real() / h, 0.0);
  const Eigen::Vector3d grad_a = Eigen::Vector3d(c.real(), -c.imag(), 0.0) - 0.5 * grad_b;
  FrameField field(geometry.num_faces());
  for (int f = 0; f < field.num_faces(); ++f)
    field.set(f, geometry.ToLocal(f, grad_a), geometry.ToLocal(f, grad_b));
  IntegrationOptions six;
  six.n = 6;
  const IntegrationResult r = IntegrateField(mesh, geometry, field, six);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.singularities.vertex.empty());
  EXPECT_TRUE(r.param.seams.empty());
  const ParamMeasures m = MeasureParameterization(mesh, geometry, r.param);
  EXPECT_LT(m.poisson_max, 1e-9);
  const auto p0 = mesh.point(mesh.vertex_handle(r.param.vertex_of[0]));
  for (size_t k = 0; k < r.param.uv.size(); ++k) {
    const auto p = mesh.point(mesh.vertex_handle(r.param.vertex_of[k]));
    const std::complex<double> psi = c * std::complex<double>(p[0] - p0[0], p[1] - p0[1]);
    EXPECT_LT(std::abs(r.param.uv[k] - r.param.uv[0] - psi), 1e-9) << k;
  }
}

// The pipeline's own solver on a 6-field (SolverOptions::n = 6: the builder's 6-field edge terms,
// the paper's schedule, the default Gauss-Newton on CHOLMOD): from the smoothest 6-field on the
// bumpy sphere, 60 iterations bring the largest PolyCurl residual down by 100x or more, keep every
// face's Im(beta conj(alpha)) > 0 and the 12 x +1/6, and the field integrates with 6-fold
// transitions without a flipped face. Hand-coded and autodiff Jacobians give the same run.
TEST(SixFieldTest, TheStagedSolverSolvesASixField) {
  const TriMesh mesh = test::MakeBumpySphereMesh(2, 0.15, 3.0);
  const SixRun run = SmoothestOn(mesh);
  SolverOptions options;
  options.n = 6;
  options.barrier_s = 0.43;  // s = 0.5 scaled by a regular 6-set's Im(beta conj(alpha)), sin 120
  options.max_iterations = 60;
  options.num_threads = 1;
  std::string error;
  ASSERT_TRUE(options.IsValid(&error)) << error;
  FrameField solved = run.field;
  const SolveReport report = StagedSolver(options).Solve(run.geometry, {}, &solved);
  ASSERT_TRUE(report.ok) << report.error;
  EXPECT_EQ(report.total_accepted_steps, 60);
  const double before = MaxCurl(run.geometry, run.field), after = MaxCurl(run.geometry, solved);
  std::printf("6-field staged solve: max PolyCurl %.3g -> %.3g in %d stages\n", before, after,
              static_cast<int>(report.stages.size()));
  EXPECT_LT(after, before / 100.0);
  for (int f = 0; f < solved.num_faces(); ++f)
    ASSERT_GT(solved.orientation(f), 0.0) << "face " << f;
  IntegrationOptions six;
  six.n = 6;
  const IntegrationResult r = IntegrateField(mesh, run.geometry, solved, six);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.singularities.index_sum, 12);
  EXPECT_EQ(MeasureParameterization(mesh, run.geometry, r.param).flipped_faces, 0);

  options.hand_coded_jacobians = false;
  options.max_iterations = 10;
  FrameField autodiff = run.field, hand = run.field;
  StagedSolver(options).Solve(run.geometry, {}, &autodiff);
  options.hand_coded_jacobians = true;
  StagedSolver(options).Solve(run.geometry, {}, &hand);
  for (size_t k = 0; k < hand.data().size(); ++k)
    EXPECT_NEAR(hand.data()[k], autodiff.data()[k], 1e-9) << k;
  SolverOptions five;
  five.n = 5;
  EXPECT_FALSE(five.IsValid(&error));
  EXPECT_EQ(error, "n must be 4 or 6 (got 5)");
}

}  // namespace
}  // namespace ipvf
