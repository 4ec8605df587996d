#include "solve/problem_builder.h"

#include <glog/logging.h>

#include <algorithm>
#include <complex>

#include "cost_functions/barrier_term.h"
#include "cost_functions/closeness_term.h"
#include "cost_functions/matched_curl_term.h"
#include "cost_functions/polycurl_term.h"
#include "cost_functions/polyquotient_term.h"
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

IntegrableFieldProblem::IntegrableFieldProblem(const MeshGeometry& geometry,
                                               const std::vector<FaceConstraint>& constraints,
                                               const SolverOptions& options, FrameField* field)
    : field_(field),
      geometry_(geometry),
      w_matched_(options.w_matched_curl),
      w_s_(options.w_smooth) {
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // we own the wrapper
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // costs_ owns them
  problem_ = std::make_unique<ceres::Problem>(problem_options);
  const int num_faces = field->num_faces();
  CHECK_EQ(num_faces, geometry.num_faces()) << "the field and the mesh differ in size";
  for (const FaceConstraint& fc : constraints)
    CHECK(fc.face >= 0 && fc.face < num_faces) << "constraint on face " << fc.face;
  for (const InteriorEdge& e : geometry.interior_edges)
    DCHECK(e.f >= 0 && e.f < num_faces && e.g >= 0 && e.g < num_faces && e.f != e.g);
  anchor_ = field->data();
  // At most 3 blocks per interior edge (4 with the matched curl) and 3 per face (barrier,
  // constraint, regularization).
  const size_t max_blocks =
      (w_matched_ > 0.0 ? 4 : 3) * geometry.interior_edges.size() + 3 * size_t(num_faces);
  costs_.reserve(max_blocks);
  block_terms_.reserve(max_blocks);
  target_.assign(field->data().size(), 0.0);
  for (int f = 0; f < num_faces; ++f) problem_->AddParameterBlock(field->face(f), kFaceBlockSize);

  const bool hand = options.hand_coded_jacobians;
  // Eq. 18: unit residual scale; w_s enters as ScaledLoss(w_s) so that it can change between
  // stages without rebuilding the problem (rho(s) = w_s s is the same as scaling r by sqrt(w_s)).
  smoothness_loss_ = std::make_unique<ceres::LossFunctionWrapper>(
      new ceres::ScaledLoss(nullptr, w_s_, ceres::DO_NOT_TAKE_OWNERSHIP), ceres::TAKE_OWNERSHIP);
  // Eq. 19: energy w_p^2 (Delta c0)^2 + w_p (Delta c2)^2.
  const double curl_scale0 = ResidualScale(options.w_polycurl * options.w_polycurl);
  const double curl_scale2 = ResidualScale(options.w_polycurl);
  const double quotient_scale = ResidualScale(options.w_polyquotient);  // Eq. 21
  const double barrier_scale = ResidualScale(options.w_barrier);        // Eq. 22

  for (const InteriorEdge& edge : geometry.interior_edges) {
    double* zf = field->face(edge.f);
    double* zg = field->face(edge.g);
    const EdgeConstants& c = edge.constants;
    AddBlock(Term::kSmoothness,
             hand ? static_cast<ceres::CostFunction*>(new SmoothnessCost(c, 1.0))
                  : SmoothnessFunctor::Create(c, 1.0),
             smoothness_loss_.get(), zf, zg);
    AddBlock(Term::kPolyCurl,
             hand ? static_cast<ceres::CostFunction*>(new PolyCurlCost(c, curl_scale0, curl_scale2))
                  : PolyCurlFunctor::Create(c, curl_scale0, curl_scale2),
             nullptr, zf, zg);
    if (options.w_polyquotient > 0.0)
      AddBlock(Term::kPolyQuotient,
               hand ? static_cast<ceres::CostFunction*>(new PolyQuotientCost(c, quotient_scale))
                    : PolyQuotientFunctor::Create(c, quotient_scale),
               nullptr, zf, zg);
  }

  // Eq. 22 on every face. With w_b = 0 the barrier still rejects steps that reverse a frame.
  // Its cost function has no per-face data, so all faces share one (Ceres allows a cost
  // function in many residual blocks; about 100 bytes per face less: koala 10 MB).
  if (num_faces > 0) {
    costs_.emplace_back(
        hand ? static_cast<ceres::CostFunction*>(new BarrierCost(options.barrier_s, barrier_scale))
             : BarrierFunctor::Create(options.barrier_s, barrier_scale));
    ceres::CostFunction* barrier = costs_.back().get();
    for (int f = 0; f < num_faces; ++f)
      AddBlock(Term::kBarrier, barrier, nullptr, field->face(f), nullptr, /*owned=*/false);
  }

  // The matched curl (a departure, cost_functions/matched_curl_term.h), weighted 0 by its loss
  // until SetMatchedCurl(true).
  if (w_matched_ > 0.0) {
    matched_loss_ = std::make_unique<ceres::LossFunctionWrapper>(
        new ceres::ScaledLoss(nullptr, 0.0, ceres::DO_NOT_TAKE_OWNERSHIP), ceres::TAKE_OWNERSHIP);
    const double scale = ResidualScale(w_matched_);
    matched_shift_.assign(geometry.interior_edges.size(), 0);  // never resized: blocks point in
    for (size_t i = 0; i < geometry.interior_edges.size(); ++i) {
      const InteriorEdge& edge = geometry.interior_edges[i];
      const int* shift = &matched_shift_[i];
      AddBlock(Term::kMatchedCurl,
               hand ? static_cast<ceres::CostFunction*>(
                          new MatchedCurlCost(edge.constants, shift, scale))
                    : MatchedCurlFunctor::Create(edge.constants, shift, scale),
               matched_loss_.get(), field->face(edge.f), field->face(edge.g));
    }
  }
  // Eq. 23: constrained faces to z_cn (a partial constraint: alpha only; by default only alpha's
  // direction, a departure, closeness_term.h), free entries to z_prev.
  any_constraint_ = !constraints.empty();
  w_r_ = any_constraint_ ? options.w_regularization : options.w_regularization_unconstrained;
  const double cn_scale = ResidualScale(options.w_constraint);
  const double r_scale = ResidualScale(w_r_);
  std::vector<int> kind(num_faces, 0);  // 0 free, 1 partial, 2 full
  for (const FaceConstraint& fc : constraints) {
    kind[fc.face] = fc.full ? 2 : 1;
    double* t = target_.data() + static_cast<size_t>(fc.face) * kFaceBlockSize;
    t[0] = fc.alpha.real();
    t[1] = fc.alpha.imag();
    t[2] = fc.beta.real();
    t[3] = fc.beta.imag();
  }
  for (int f = 0; f < num_faces; ++f) {
    double* z = field->face(f);
    const double* anchor = anchor_.data() + static_cast<size_t>(f) * kFaceBlockSize;
    const double* target = target_.data() + static_cast<size_t>(f) * kFaceBlockSize;
    const bool direction_only =
        kind[f] == 1 && options.partial_constraints == PartialConstraint::kDirection;
    if (kind[f] == 2) {
      AddBlock(Term::kConstraint,
               hand ? static_cast<ceres::CostFunction*>(new ClosenessCost<4>(target, 0, cn_scale))
                    : ClosenessFunctor<4>::Create(target, 0, cn_scale),
               nullptr, z);
    } else if (kind[f] == 1 && !direction_only) {
      AddBlock(Term::kConstraint,
               hand ? static_cast<ceres::CostFunction*>(new ClosenessCost<2>(target, 0, cn_scale))
                    : ClosenessFunctor<2>::Create(target, 0, cn_scale),
               nullptr, z);
      AddBlock(Term::kRegularization,
               hand
                   ? static_cast<ceres::CostFunction*>(new ClosenessCost<2>(anchor + 2, 2, r_scale))
                   : ClosenessFunctor<2>::Create(anchor + 2, 2, r_scale),
               nullptr, z);
    } else {
      if (direction_only) {
        // Direction only (closeness_term.h): alpha across the constraint's direction with w_cn;
        // the whole face (alpha's length included) goes to the anchor below, as a free face.
        const std::complex<double> d(target[0], target[1]);
        const std::complex<double> u = std::abs(d) > 0.0 ? d / std::abs(d) : d;
        AddBlock(Term::kConstraint,
                 hand ? static_cast<ceres::CostFunction*>(
                            new DirectionCost(u.real(), u.imag(), cn_scale))
                      : DirectionFunctor::Create(u.real(), u.imag(), cn_scale),
                 nullptr, z);
      }
      AddBlock(Term::kRegularization,
               hand ? static_cast<ceres::CostFunction*>(new ClosenessCost<4>(anchor, 0, r_scale))
                    : ClosenessFunctor<4>::Create(anchor, 0, r_scale),
               nullptr, z);
    }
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
