#include "solve/problem_builder.h"

#include <glog/logging.h>

#include <algorithm>
#include <complex>

#include "cost_functions/barrier_term.h"
#include "cost_functions/closeness_term.h"
#include "cost_functions/matched_curl_term.h"
#include "cost_functions/polycurl_term.h"
#include "cost_functions/polyquotient_term.h"
#include "cost_functions/six_order_term.h"
#include "cost_functions/six_polycurl_term.h"
#include "cost_functions/six_smoothness_term.h"
#include "cost_functions/smoothness_term.h"

namespace ipvf {

const char* TermName(Term term) {
  switch (term) {
    case Term::kSmoothness:
      return "smoothness";
    case Term::kPolyCurl:
      return "polycurl";
    case Term::kPolyQuotient:
      return "polyquotient";
    case Term::kBarrier:
      return "barrier";
    case Term::kConstraint:
      return "constraint";
    case Term::kRegularization:
      return "regularization";
    case Term::kMatchedCurl:
      return "matched_curl";
  }
  return "?";
}

namespace {

// A term's hand-coded cost function, or its autodiff functor (the same values; the Jacobian
// tests compare the two): SolverOptions::hand_coded_jacobians.
template <typename Cost, typename Functor, typename... Args>
ceres::CostFunction* NewCost(bool hand_coded, const Args&... args) {
  if (hand_coded) return new Cost(args...);
  return Functor::Create(args...);
}

}  // namespace

// The residual blocks go in a fixed order: per interior edge its S, P and Q, then B on every
// face, the matched curl per edge, and per face its constraint and regularization. That order is
// the order of Problem::Evaluate's residuals (EvaluateEnergies) and of the minimizers' sums.
IntegrableFieldProblem::IntegrableFieldProblem(const MeshGeometry& geometry,
                                               const std::vector<FaceConstraint>& constraints,
                                               const SolverOptions& options, FrameField* field)
    : field_(field),
      geometry_(geometry),
      hand_coded_(options.hand_coded_jacobians),
      six_(options.n == 6),
      w_matched_(options.n == 6 ? 0.0 : options.w_matched_curl),
      w_s_(options.w_smooth) {
  CreateProblem(constraints);
  AddEdgeTerms(options);
  AddBarriers(options);
  if (w_matched_ > 0.0) AddMatchedCurl();
  AddConstraintsAndRegularization(constraints, options);
}

// An empty problem on the field's 4-blocks, and the storage the closeness terms point into.
void IntegrableFieldProblem::CreateProblem(const std::vector<FaceConstraint>& constraints) {
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // we own the wrapper
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // costs_ owns them
  problem_ = std::make_unique<ceres::Problem>(problem_options);
  const int num_faces = field_->num_faces();
  CHECK_EQ(num_faces, geometry_.num_faces()) << "the field and the mesh differ in size";
  for (const FaceConstraint& fc : constraints)
    CHECK(fc.face >= 0 && fc.face < num_faces) << "constraint on face " << fc.face;
  for (const InteriorEdge& e : geometry_.interior_edges)
    DCHECK(e.f >= 0 && e.f < num_faces && e.g >= 0 && e.g < num_faces && e.f != e.g);
  anchor_ = field_->data();
  // At most 3 blocks per interior edge (4 with the matched curl) and 3 per face (barrier,
  // constraint, regularization).
  const size_t max_blocks =
      (w_matched_ > 0.0 ? 4 : 3) * geometry_.interior_edges.size() + 3 * size_t(num_faces);
  costs_.reserve(max_blocks);
  block_terms_.reserve(max_blocks);
  target_.assign(field_->data().size(), 0.0);
  for (int f = 0; f < num_faces; ++f) problem_->AddParameterBlock(field_->face(f), kFaceBlockSize);
}

// Eq. 16's edge terms, edge by edge: S (Eq. 18), P (Eq. 19) and, with w_q > 0, Q (Eq. 21).
void IntegrableFieldProblem::AddEdgeTerms(const SolverOptions& options) {
  // Eq. 18: unit residual scale; w_s enters as ScaledLoss(w_s) so that it can change between
  // stages without rebuilding the problem (rho(s) = w_s s is the same as scaling r by sqrt(w_s)).
  smoothness_loss_ = std::make_unique<ceres::LossFunctionWrapper>(
      new ceres::ScaledLoss(nullptr, w_s_, ceres::DO_NOT_TAKE_OWNERSHIP), ceres::TAKE_OWNERSHIP);
  // Eq. 19: energy w_p^2 (Delta c0)^2 + w_p (Delta c2)^2.
  const double curl_scale0 = ResidualScale(options.w_polycurl * options.w_polycurl);
  const double curl_scale2 = ResidualScale(options.w_polycurl);
  const double quotient_scale = ResidualScale(options.w_polyquotient);  // Eq. 21
  for (const InteriorEdge& edge : geometry_.interior_edges) {
    AddSmoothness(edge);
    AddPolyCurl(edge, curl_scale0, curl_scale2);
    if (options.w_polyquotient > 0.0) AddPolyQuotient(edge, quotient_scale);
  }
}

// For 6-fields (SolverOptions::n = 6, docs/n_polyvectors.md §1-3): the smoothness of C4 and
// C0 at unit scale, PolyCurl's c4 and c0 at w_p^(1/2) and w_p^(3/2) (§2 "Weights", the length
// unit 1 as for frames), and the order term at w_q^(1/2) in the PolyQuotient's place.
void IntegrableFieldProblem::AddSmoothness(const InteriorEdge& edge) {
  AddBlock(
      Term::kSmoothness,
      six_ ? NewCost<SixSmoothnessCost, SixSmoothnessFunctor>(hand_coded_, edge.constants, 1.0, 1.0)
           : NewCost<SmoothnessCost, SmoothnessFunctor>(hand_coded_, edge.constants, 1.0),
      smoothness_loss_.get(), field_->face(edge.f), field_->face(edge.g));
}

void IntegrableFieldProblem::AddPolyCurl(const InteriorEdge& edge, double scale0, double scale2) {
  // scale2 = w_p^(1/2), scale0 = w_p (frames); a 6-field's c0 gets w_p^(3/2) = scale0 scale2.
  AddBlock(
      Term::kPolyCurl,
      six_ ? NewCost<SixPolyCurlCost, SixPolyCurlFunctor>(hand_coded_, edge.constants, scale2,
                                                          scale0 * scale2)
           : NewCost<PolyCurlCost, PolyCurlFunctor>(hand_coded_, edge.constants, scale0, scale2),
      nullptr, field_->face(edge.f), field_->face(edge.g));
}

void IntegrableFieldProblem::AddPolyQuotient(const InteriorEdge& edge, double scale) {
  AddBlock(Term::kPolyQuotient,
           six_
               ? NewCost<SixOrderCost, SixOrderFunctor>(hand_coded_, edge.constants, scale)
               : NewCost<PolyQuotientCost, PolyQuotientFunctor>(hand_coded_, edge.constants, scale),
           nullptr, field_->face(edge.f), field_->face(edge.g));
}

// Eq. 22 on every face. With w_b = 0 the barrier still rejects steps that reverse a frame. Its
// cost function has no per-face data, so all faces share one (Ceres allows a cost function in
// many residual blocks): one per face would only cost memory.
void IntegrableFieldProblem::AddBarriers(const SolverOptions& options) {
  const int num_faces = field_->num_faces();
  if (num_faces == 0) return;
  costs_.emplace_back(NewCost<BarrierCost, BarrierFunctor>(hand_coded_, options.barrier_s,
                                                           ResidualScale(options.w_barrier)));
  ceres::CostFunction* barrier = costs_.back().get();
  for (int f = 0; f < num_faces; ++f)
    AddBlock(Term::kBarrier, barrier, nullptr, field_->face(f), nullptr, /*owned=*/false);
}

// The matched curl (a departure, cost_functions/matched_curl_term.h), weighted 0 by its loss
// until SetMatchedCurl(true).
void IntegrableFieldProblem::AddMatchedCurl() {
  matched_loss_ = std::make_unique<ceres::LossFunctionWrapper>(
      new ceres::ScaledLoss(nullptr, 0.0, ceres::DO_NOT_TAKE_OWNERSHIP), ceres::TAKE_OWNERSHIP);
  const double scale = ResidualScale(w_matched_);
  matched_shift_.assign(geometry_.interior_edges.size(), 0);  // never resized: blocks point in
  for (size_t i = 0; i < geometry_.interior_edges.size(); ++i) {
    const InteriorEdge& edge = geometry_.interior_edges[i];
    const int* shift = &matched_shift_[i];
    AddBlock(
        Term::kMatchedCurl,
        NewCost<MatchedCurlCost, MatchedCurlFunctor>(hand_coded_, edge.constants, shift, scale),
        matched_loss_.get(), field_->face(edge.f), field_->face(edge.g));
  }
}

// Eq. 23: constrained faces to z_cn (a partial constraint: alpha only; by default only alpha's
// direction, a departure, closeness_term.h), free entries to z_prev.
void IntegrableFieldProblem::AddConstraintsAndRegularization(
    const std::vector<FaceConstraint>& constraints, const SolverOptions& options) {
  any_constraint_ = !constraints.empty();
  w_r_ = any_constraint_ ? options.w_regularization : options.w_regularization_unconstrained;
  const double cn_scale = ResidualScale(options.w_constraint);
  const double r_scale = ResidualScale(w_r_);
  const bool direction_only = options.partial_constraints == PartialConstraint::kDirection;
  std::vector<FaceKind> kind(field_->num_faces(), FaceKind::kFree);
  for (const FaceConstraint& fc : constraints) {
    kind[fc.face] = fc.full          ? FaceKind::kFull
                    : direction_only ? FaceKind::kPartialDirection
                                     : FaceKind::kPartial;
    double* t = target_.data() + static_cast<size_t>(fc.face) * kFaceBlockSize;
    t[0] = fc.alpha.real();
    t[1] = fc.alpha.imag();
    t[2] = fc.beta.real();
    t[3] = fc.beta.imag();
  }
  for (int f = 0; f < field_->num_faces(); ++f) AddCloseness(f, kind[f], cn_scale, r_scale);
}

// The closeness blocks of one face, constraint before regularization.
void IntegrableFieldProblem::AddCloseness(int f, FaceKind kind, double cn, double r) {
  double* z = field_->face(f);
  const double* anchor = anchor_.data() + static_cast<size_t>(f) * kFaceBlockSize;
  const double* target = target_.data() + static_cast<size_t>(f) * kFaceBlockSize;
  if (kind == FaceKind::kFull) {
    AddBlock(Term::kConstraint,
             NewCost<ClosenessCost<4>, ClosenessFunctor<4>>(hand_coded_, target, 0, cn), nullptr,
             z);
  } else if (kind == FaceKind::kPartial) {
    // alpha to the constraint, beta to the anchor.
    AddBlock(Term::kConstraint,
             NewCost<ClosenessCost<2>, ClosenessFunctor<2>>(hand_coded_, target, 0, cn), nullptr,
             z);
    AddBlock(Term::kRegularization,
             NewCost<ClosenessCost<2>, ClosenessFunctor<2>>(hand_coded_, anchor + 2, 2, r), nullptr,
             z);
  } else {
    if (kind == FaceKind::kPartialDirection) {
      // Direction only (closeness_term.h): alpha across the constraint's direction with w_cn;
      // the whole face (alpha's length included) goes to the anchor below, as a free face.
      const std::complex<double> d(target[0], target[1]);
      const std::complex<double> u = std::abs(d) > 0.0 ? d / std::abs(d) : d;
      AddBlock(Term::kConstraint,
               NewCost<DirectionCost, DirectionFunctor>(hand_coded_, u.real(), u.imag(), cn),
               nullptr, z);
    }
    AddBlock(Term::kRegularization,
             NewCost<ClosenessCost<4>, ClosenessFunctor<4>>(hand_coded_, anchor, 0, r), nullptr, z);
  }
}

void IntegrableFieldProblem::AddBlock(Term term, ceres::CostFunction* cost,
                                      ceres::LossFunction* loss, double* z0, double* z1,
                                      bool owned) {
  block_terms_.emplace_back(term, cost->num_residuals());
  if (owned) costs_.emplace_back(cost);
  if (z1 == nullptr) {
    problem_->AddResidualBlock(cost, loss, z0);
  } else {
    problem_->AddResidualBlock(cost, loss, z0, z1);
  }
}

void IntegrableFieldProblem::SetSmoothnessWeight(double w_s) {
  w_s_ = w_s;
  smoothness_loss_->Reset(new ceres::ScaledLoss(nullptr, w_s, ceres::DO_NOT_TAKE_OWNERSHIP),
                          ceres::TAKE_OWNERSHIP);
}

void IntegrableFieldProblem::SetMatchedCurl(bool on) {
  if (w_matched_ <= 0.0) return;
  matched_on_ = on;
  matched_loss_->Reset(new ceres::ScaledLoss(nullptr, on ? 1.0 : 0.0, ceres::DO_NOT_TAKE_OWNERSHIP),
                       ceres::TAKE_OWNERSHIP);
  if (!on) return;
  for (size_t i = 0; i < geometry_.interior_edges.size(); ++i) {
    const InteriorEdge& e = geometry_.interior_edges[i];
    matched_shift_[i] = MatchedCurlShift(field_->face(e.f), field_->face(e.g), e.constants);
  }
}

void IntegrableFieldProblem::ResetAnchorToCurrentField() {
  // Copy in place: the cost functions hold pointers into anchor_.
  std::copy(field_->data().begin(), field_->data().end(), anchor_.begin());
}

bool IntegrableFieldProblem::EvaluateEnergies(TermEnergies* energies) {
  // One evaluation of all residuals (loss functions applied, so the smoothness residuals carry
  // sqrt(w_s)), split by term in insertion order.
  std::vector<double> residuals;
  double cost = 0.0;
  if (!problem_->Evaluate(ceres::Problem::EvaluateOptions(), &cost, &residuals, nullptr, nullptr))
    return false;
  *energies = TermEnergies();
  size_t k = 0;
  for (const auto& [term, count] : block_terms_)
    for (int i = 0; i < count; ++i, ++k)
      energies->energy[static_cast<int>(term)] += residuals[k] * residuals[k];
  return true;
}

}  // namespace ipvf

namespace ipvf {

TermMeasures ComputeTermMeasures(const MeshGeometry& geometry, const FrameField& field) {
  TermMeasures m;
  for (const InteriorEdge& edge : geometry.interior_edges) {
    double r[2], q;
    PolyCurlResidual(field.face(edge.f), field.face(edge.g), edge.constants, 1.0, 1.0, r);
    PolyQuotientResidual(field.face(edge.f), field.face(edge.g), edge.constants, 1.0, &q);
    const double curl = std::hypot(r[0], r[1]);
    m.polycurl_max = std::max(m.polycurl_max, curl);
    m.polycurl_mean += curl;
    m.polyquotient_max = std::max(m.polyquotient_max, std::fabs(q));
    m.polyquotient_mean += std::fabs(q);
  }
  if (!geometry.interior_edges.empty()) {
    m.polycurl_mean /= geometry.interior_edges.size();
    m.polyquotient_mean /= geometry.interior_edges.size();
  }
  return m;
}

}  // namespace ipvf
