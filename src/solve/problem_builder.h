// Builds the Ceres problem of Eq. 16 on the mesh's halfedge adjacency: the one place that
// walks the interior edges and faces and adds a residual block per term, and the one place
// that converts the paper's weights to residual scale.
#ifndef IPVF_SOLVE_PROBLEM_BUILDER_H_
#define IPVF_SOLVE_PROBLEM_BUILDER_H_

#include <cmath>
#include <memory>
#include <vector>

#include "ceres/cost_function.h"
#include "ceres/loss_function.h"
#include "ceres/problem.h"
#include "field/constraints.h"
#include "field/frame_field.h"
#include "mesh/mesh_geometry.h"
#include "solve/solver_options.h"

namespace ipvf {

enum class Term {
  kSmoothness = 0,
  kPolyCurl,
  kPolyQuotient,
  kBarrier,
  kConstraint,
  kRegularization,
  kMatchedCurl  // only with SolverOptions::w_matched_curl > 0, and 0 until switched on
};
inline constexpr int kNumTerms = 7;
const char* TermName(Term term);

// Ceres minimizes 1/2 sum ||r||^2, the paper sum w ||.||^2: a paper weight w scales a residual
// by sqrt(w). The common factor 1/2 changes nothing. (docs/paper_notes.md item 7.)
inline double ResidualScale(double paper_weight) { return std::sqrt(paper_weight); }

struct TermEnergies {
  double energy[kNumTerms] = {};  // paper energy E_term = 2 x Ceres cost of its blocks
  double Total() const {
    double t = 0.0;
    for (double e : energy) t += e;
    return t;
  }
};

class IntegrableFieldProblem {
 public:
  // `field` is the variable (its 4-blocks are the parameter blocks) and must outlive this.
  IntegrableFieldProblem(const MeshGeometry& geometry,
                         const std::vector<FaceConstraint>& constraints,
                         const SolverOptions& options, FrameField* field);

  ceres::Problem& problem() { return *problem_; }
  // Changes w_s without rebuilding (LossFunctionWrapper::Reset). Between Solves only.
  void SetSmoothnessWeight(double w_s);
  double smoothness_weight() const { return w_s_; }
  // Moves the regularization anchor z_prev of Eq. 23 to the current field. Between Solves only.
  void ResetAnchorToCurrentField();
  // Switches the matched-curl term (cost_functions/matched_curl_term.h) on, with the
  // order-preserving matchings of the current field, or off. Between Solves only; a no-op
  // unless the problem was built with w_matched_curl > 0.
  void SetMatchedCurl(bool on);
  bool matched_curl_on() const { return matched_on_; }
  // False if some residual cannot be evaluated (a face with Im(beta conj(alpha)) <= 0).
  bool EvaluateEnergies(TermEnergies* energies);
  bool any_constraint() const { return any_constraint_; }
  double w_regularization() const { return w_r_; }

 private:
  // What Eq. 23 pulls a face to: nothing but the anchor (free), the constraint's alpha
  // (partial; only its direction with PartialConstraint::kDirection), or alpha and beta (full).
  enum class FaceKind { kFree, kPartial, kPartialDirection, kFull };

  // The constructor's steps, in the order of the residual blocks.
  void CreateProblem(const std::vector<FaceConstraint>& constraints);
  void AddEdgeTerms(const SolverOptions& options);
  void AddSmoothness(const InteriorEdge& edge);
  void AddPolyCurl(const InteriorEdge& edge, double scale0, double scale2);
  void AddPolyQuotient(const InteriorEdge& edge, double scale);
  void AddBarriers(const SolverOptions& options);
  void AddMatchedCurl();
  void AddConstraintsAndRegularization(const std::vector<FaceConstraint>& constraints,
                                       const SolverOptions& options);
  // Face f's constraint and regularization blocks, with residual scales cn and r.
  void AddCloseness(int f, FaceKind kind, double cn, double r);
  // Takes ownership of `cost` unless `owned` is false (a cost function shared by many blocks,
  // already in costs_).
  void AddBlock(Term term, ceres::CostFunction* cost, ceres::LossFunction* loss, double* z0,
                double* z1 = nullptr, bool owned = true);

  FrameField* field_;
  const MeshGeometry& geometry_;
  // The cost functions, owned here (declared before problem_, so destroyed after it): a Problem
  // that owns them keeps a map node per cost function to count references (benchmarks/README.md,
  // "Peak memory").
  std::vector<std::unique_ptr<ceres::CostFunction>> costs_;
  std::unique_ptr<ceres::Problem> problem_;
  std::unique_ptr<ceres::LossFunctionWrapper> smoothness_loss_;  // shared by all S blocks
  std::vector<double> anchor_;                                   // z_prev, 4 per face
  std::vector<double> target_;                                   // z_cn, 4 per face
  // Term and residual count of every residual block, in insertion order (the order of
  // Problem::Evaluate's residual vector).
  std::vector<std::pair<Term, int>> block_terms_;
  std::vector<int> matched_shift_;  // per interior edge; the matched-curl blocks point here
  // Their loss, shared: ScaledLoss(0) while the term is off, ScaledLoss(1) while it is on.
  std::unique_ptr<ceres::LossFunctionWrapper> matched_loss_;
  bool matched_on_ = false;
  bool hand_coded_ = true;  // SolverOptions::hand_coded_jacobians
  bool six_ = false;        // SolverOptions::n == 6: the 6-field edge terms
  double w_matched_ = 0.0;
  double w_s_ = 1.0;
  double w_r_ = 1.0;
  bool any_constraint_ = false;
};

}  // namespace ipvf

namespace ipvf {

// Unweighted per-edge PolyCurl sqrt(dc0^2 + dc2^2) (Eq. 10) and |PolyQuotient| (Eq. 21 with
// the sign of docs/paper_notes.md item 1), max and mean over interior edges: the report's view of
// the two integrability terms, from the same templated residuals the solver uses.
struct TermMeasures {
  double polycurl_max = 0.0, polycurl_mean = 0.0;
  double polyquotient_max = 0.0, polyquotient_mean = 0.0;
};
TermMeasures ComputeTermMeasures(const MeshGeometry& geometry, const FrameField& field);

}  // namespace ipvf

#endif  // IPVF_SOLVE_PROBLEM_BUILDER_H_
