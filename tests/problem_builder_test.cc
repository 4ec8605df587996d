// The one place where the paper's weights become residual scales (src/solve/problem_builder.cc,
// docs/paper_notes.md item 7): the energies IntegrableFieldProblem reports equal the paper's
// sums, computed here from 3-D vectors without the cost functions, the edge constants or
// ResidualScale; and each term's energy scales with its paper weight as Eq. 18-23 say.
#include "solve/problem_builder.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <complex>
#include <vector>

#include "noisy_torus_problem.h"

namespace ipvf {
namespace {

using test::NoisyTorusProblem;
using Vec3 = Eigen::Vector3d;

Vec3 Point(const TriMesh& mesh, int v) {
  const auto& p = mesh.point(mesh.vertex_handle(v));
  return {p[0], p[1], p[2]};
}

// The smoothness energy of Eq. 18, w_s sum |C0_f' - C0_g|^2 + |C2_f' - C2_g|^2, with f's vectors
// carried to g's plane by the rotation about the shared edge (the discrete Levi-Civita transport)
// and expressed in g's frame; C0 = a^2 b^2 and C2 = -(a^2 + b^2) of the frame polynomial.
double PaperSmoothness(const NoisyTorusProblem& p, double w_s) {
  const MeshGeometry& geo = p.geometry;
  double sum = 0.0;
  for (const InteriorEdge& e : geo.interior_edges) {
    const Vec3 axis = (Point(p.mesh, e.v1) - Point(p.mesh, e.v0)).normalized();
    const double angle = std::atan2(geo.face_n[e.f].cross(geo.face_n[e.g]).dot(axis),
                                    geo.face_n[e.f].dot(geo.face_n[e.g]));
    const Eigen::AngleAxisd hinge(angle, axis);
    auto carried = [&](std::complex<double> v) {
      return geo.ToLocal(e.g, hinge * geo.ToWorld(e.f, v));
    };
    const std::complex<double> a = carried(p.field.alpha(e.f)), b = carried(p.field.beta(e.f));
    const std::complex<double> ag = p.field.alpha(e.g), bg = p.field.beta(e.g);
    sum +=
        std::norm(a * a * b * b - ag * ag * bg * bg) + std::norm(a * a + b * b - ag * ag - bg * bg);
  }
  return w_s * sum;
}

// The PolyCurl energy of Eq. 19: with x, y the dot products of the two vectors with the unit edge
// (Eq. 8), c0 = x^2 y^2 weighted w_p^2 and c2 = -(x^2 + y^2) weighted w_p.
double PaperPolyCurl(const NoisyTorusProblem& p, double w_p) {
  const MeshGeometry& geo = p.geometry;
  double sum = 0.0;
  for (const InteriorEdge& e : geo.interior_edges) {
    const Vec3 edge = (Point(p.mesh, e.v1) - Point(p.mesh, e.v0)).normalized();
    auto coefficients = [&](int f, double* c0, double* c2) {
      const double x = geo.ToWorld(f, p.field.alpha(f)).dot(edge);
      const double y = geo.ToWorld(f, p.field.beta(f)).dot(edge);
      *c0 = x * x * y * y;
      *c2 = -(x * x + y * y);
    };
    double c0f, c2f, c0g, c2g;
    coefficients(e.f, &c0f, &c2f);
    coefficients(e.g, &c0g, &c2g);
    sum += w_p * w_p * (c0f - c0g) * (c0f - c0g) + w_p * (c2f - c2g) * (c2f - c2g);
  }
  return sum;
}

TermEnergies Energies(NoisyTorusProblem* p, const std::vector<FaceConstraint>& constraints,
                      const SolverOptions& options) {
  IntegrableFieldProblem problem(p->geometry, constraints, options, &p->field);
  TermEnergies energies;
  EXPECT_TRUE(problem.EvaluateEnergies(&energies));
  return energies;
}

double Energy(const TermEnergies& e, Term term) { return e.energy[static_cast<int>(term)]; }

TEST(ProblemBuilderTest, SmoothnessAndPolyCurlEnergiesAreThePapersSums) {
  NoisyTorusProblem p;
  SolverOptions options;
  options.w_smooth = 0.7;
  options.w_polycurl = 3.0;  // != 1 and != w_p^2, so that w_p and w_p^2 cannot be swapped
  const TermEnergies e = Energies(&p, {}, options);
  const double smoothness = PaperSmoothness(p, 0.7), curl = PaperPolyCurl(p, 3.0);
  ASSERT_GT(smoothness, 0.0);
  ASSERT_GT(curl, 0.0);
  EXPECT_NEAR(Energy(e, Term::kSmoothness), smoothness, 1e-10 * smoothness);
  EXPECT_NEAR(Energy(e, Term::kPolyCurl), curl, 1e-10 * curl);

  // w_s changed between stages reaches the same sum.
  IntegrableFieldProblem problem(p.geometry, {}, options, &p.field);
  problem.SetSmoothnessWeight(0.3);
  TermEnergies later;
  ASSERT_TRUE(problem.EvaluateEnergies(&later));
  EXPECT_NEAR(Energy(later, Term::kSmoothness), PaperSmoothness(p, 0.3), 1e-10 * smoothness);
}

TEST(ProblemBuilderTest, EveryOtherTermScalesWithItsPaperWeight) {
  NoisyTorusProblem p;
  // One full and one partial constraint away from the field, so that both Eq. 23 terms are on.
  std::vector<FaceConstraint> constraints(2);
  constraints[0].face = 3;
  constraints[0].full = true;
  constraints[0].alpha = p.field.alpha(3) * std::polar(1.2, 0.3);
  constraints[0].beta = p.field.beta(3) * std::polar(0.9, -0.2);
  constraints[1].face = 50;
  constraints[1].alpha = p.field.alpha(50) * std::polar(1.1, 0.4);
  SolverOptions base;
  base.barrier_s = 2.0;  // the barrier acts on every face of a unit-length field
  SolverOptions doubled = base;
  doubled.w_polyquotient *= 2.0;
  doubled.w_barrier *= 2.0;
  doubled.w_constraint *= 2.0;
  doubled.w_regularization *= 2.0;
  const TermEnergies e1 = Energies(&p, constraints, base);
  const TermEnergies e2 = Energies(&p, constraints, doubled);
  for (Term term : {Term::kPolyQuotient, Term::kBarrier, Term::kConstraint}) {
    ASSERT_GT(Energy(e1, term), 0.0) << TermName(term);
    EXPECT_NEAR(Energy(e2, term), 2.0 * Energy(e1, term), 1e-12 * Energy(e1, term))
        << TermName(term);
  }

  // Regularization, w_r |z - z_prev|^2 on the free entries: zero at construction (the anchor is
  // the field), so measured after a step away from the anchor. A partial constraint leaves beta
  // to it (vector, Eq. 23), or beta and alpha's length, i.e. the whole face (direction).
  for (PartialConstraint mode : {PartialConstraint::kVector, PartialConstraint::kDirection}) {
    SCOPED_TRACE(Name(mode));
    NoisyTorusProblem q;
    SolverOptions options = base;
    options.w_regularization = 0.25;
    options.partial_constraints = mode;
    IntegrableFieldProblem problem(q.geometry, constraints, options, &q.field);
    double expected = 0.0;
    for (int f = 0; f < q.field.num_faces(); ++f) {
      const std::complex<double> da(0.01 * (f % 7), -0.02), db(0.03, 0.001 * f);
      q.field.set(f, q.field.alpha(f) + da, q.field.beta(f) + db);
      if (f == 3) continue;  // full constraint: no regularization
      const bool alpha_free = f != 50 || mode == PartialConstraint::kDirection;
      expected += 0.25 * ((alpha_free ? std::norm(da) : 0.0) + std::norm(db));
    }
    TermEnergies moved;
    ASSERT_TRUE(problem.EvaluateEnergies(&moved));
    EXPECT_NEAR(Energy(moved, Term::kRegularization), expected, 1e-12 * expected);
  }
}

// The direction-only partial constraint (the default): zero for alpha along the constraint at
// any length, w_cn (alpha x d)^2 otherwise; the vector form also pulls the length.
TEST(ProblemBuilderTest, PartialConstraintHoldsTheDirectionOrTheVector) {
  NoisyTorusProblem p;
  std::vector<FaceConstraint> constraints(1);
  constraints[0].face = 7;
  constraints[0].alpha = p.field.alpha(7) * 2.5;  // along alpha, longer
  for (PartialConstraint mode : {PartialConstraint::kVector, PartialConstraint::kDirection}) {
    SCOPED_TRACE(Name(mode));
    SolverOptions options;
    options.partial_constraints = mode;
    const TermEnergies e = Energies(&p, constraints, options);
    const double vector_energy = options.w_constraint * std::norm(p.field.alpha(7) * 1.5);
    EXPECT_NEAR(Energy(e, Term::kConstraint),
                mode == PartialConstraint::kVector ? vector_energy : 0.0, 1e-12 * vector_energy);
  }
}

// The matched curl (cost_functions/matched_curl_term.h; not in the paper, README departure 11): 0
// in the energy until it is switched on; then w_m sum over edges of the smallest, over the four
// order-preserving shifts k, max-curl pair
// (<alpha_f - V_g[k], e>, <beta_f - V_g[k+1], e>) squared, from 3-D vectors; 0 again when off.
double MatchedCurlFrom3dVectors(const NoisyTorusProblem& p, double w_m) {
  const MeshGeometry& geo = p.geometry;
  double sum = 0.0;
  for (const InteriorEdge& e : geo.interior_edges) {
    const Vec3 edge = (Point(p.mesh, e.v1) - Point(p.mesh, e.v0)).normalized();
    const double xf = geo.ToWorld(e.f, p.field.alpha(e.f)).dot(edge);
    const double yf = geo.ToWorld(e.f, p.field.beta(e.f)).dot(edge);
    const double xg = geo.ToWorld(e.g, p.field.alpha(e.g)).dot(edge);
    const double yg = geo.ToWorld(e.g, p.field.beta(e.g)).dot(edge);
    const double v[4] = {xg, yg, -xg, -yg};
    double best = INFINITY, best_sq = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double d0 = xf - v[k], d1 = yf - v[(k + 1) % 4];
      if (std::max(std::fabs(d0), std::fabs(d1)) < best)
        best = std::max(std::fabs(d0), std::fabs(d1)), best_sq = d0 * d0 + d1 * d1;
    }
    sum += best_sq;
  }
  return w_m * sum;
}

TEST(ProblemBuilderTest, MatchedCurlIsZeroUntilSwitchedOnThenTheSumFrom3dVectors) {
  NoisyTorusProblem p;
  SolverOptions options;
  options.w_matched_curl = 7.0;
  IntegrableFieldProblem problem(p.geometry, {}, options, &p.field);
  TermEnergies e;
  ASSERT_TRUE(problem.EvaluateEnergies(&e));
  EXPECT_EQ(Energy(e, Term::kMatchedCurl), 0.0);
  EXPECT_FALSE(problem.matched_curl_on());
  problem.SetMatchedCurl(true);
  EXPECT_TRUE(problem.matched_curl_on());
  ASSERT_TRUE(problem.EvaluateEnergies(&e));
  const double expected = MatchedCurlFrom3dVectors(p, 7.0);
  ASSERT_GT(expected, 0.0);
  EXPECT_NEAR(Energy(e, Term::kMatchedCurl), expected, 1e-10 * expected);
  problem.SetMatchedCurl(false);
  ASSERT_TRUE(problem.EvaluateEnergies(&e));
  EXPECT_EQ(Energy(e, Term::kMatchedCurl), 0.0);
}

TEST(ProblemBuilderDeathTest, ProgrammerErrorsStopLoudly) {
  // A field of another mesh, or a constraint on a face that does not exist, is a bug in the
  // caller: CHECK stops with the reason instead of reading out of bounds.
  NoisyTorusProblem p;
  FrameField wrong(p.field.num_faces() - 1);
  SolverOptions options;
  EXPECT_DEATH(IntegrableFieldProblem(p.geometry, {}, options, &wrong),
               "the field and the mesh differ in size");
  std::vector<FaceConstraint> constraints(1);
  constraints[0].face = p.field.num_faces();
  EXPECT_DEATH(IntegrableFieldProblem(p.geometry, constraints, options, &p.field),
               "constraint on face");
}

}  // namespace
}  // namespace ipvf
