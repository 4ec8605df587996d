#include "solve/gauss_newton.h"

#include <cholmod.h>
#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "ceres/cost_function.h"
#include "ceres/loss_function.h"
#include "solve/metis_ordering.h"

namespace ipvf {
namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

constexpr double kArmijo = 1e-4;
constexpr int kMaxBacktracks = 40;  // t down to 2^-40
constexpr int kMaxDampingRetries = 8;
constexpr int kMaxBlockParams = 8;

}  // namespace

struct GaussNewtonMinimizer::Impl {
  static constexpr size_t kMaxLosses = 127;  // Block::loss is an int8_t
  // 24 bytes per residual block (koala: 650k blocks): the loss as an index into `losses`.
  struct Block {
    ceres::CostFunction* cost = nullptr;
    int row = 0;          // first row of the block in r
    int first_param = 0;  // into faces
    int16_t num_residuals = 0;
    int8_t num_params = 0;
    int8_t loss = -1;  // index into losses, or -1
  };
  ceres::Problem* problem;
  FrameField* field;
  SolverOptions options;
  std::vector<Block> blocks;
  std::vector<const ceres::LossFunction*> losses;  // the distinct loss functions of the blocks
  std::vector<int> faces;  // the faces of every block's parameter blocks, in the problem's order
  // For every block, the face pair (index into pairs) of each of its (j < k) parameter pairs,
  // row-major over j < k: num_params (num_params - 1) / 2 entries from pair_start[block].
  std::vector<int> pair_start, pair_of;
  std::vector<std::pair<int, int>> pairs;  // (lower face, upper face)
  std::vector<int> pair_offset;            // per pair: where its 4 rows start in column 4 * upper
  int num_rows = 0, num_cols = 0, num_faces = 0;
  std::vector<double> residuals, step, gradient, saved;
  std::vector<double> jacobian_scratch;

  cholmod_common common;
  cholmod_sparse* normal = nullptr;  // J^T J, upper triangle (stype 1), pattern fixed at Build
  cholmod_factor* factor = nullptr;

  Impl(ceres::Problem* p, FrameField* f, const SolverOptions& o)
      : problem(p), field(f), options(o) {
    cholmod_start(&common);
    common.supernodal = CHOLMOD_SUPERNODAL;
    common.nmethods = 1;
    // "metis": a METIS nested-dissection order of the face graph, expanded to the 4 unknowns
    // of each face and given to CHOLMOD (as the Ceres path gives it to Ceres).
    common.method[0].ordering = o.ordering == Ordering::kMetis ? CHOLMOD_GIVEN : CHOLMOD_AMD;
    common.print = 0;
    common.error_handler = nullptr;
  }
  ~Impl() {
    if (factor) cholmod_free_factor(&factor, &common);
    if (normal) cholmod_free_sparse(&normal, &common);
    cholmod_finish(&common);
  }

  bool Build(std::string* error);
  // The fixed CSC pattern of J^T J's upper triangle in `normal` (from the lower neighbour faces
  // of every face, with their pair indices), the step buffers, and CHOLMOD's symbolic analysis.
  bool BuildNormalPattern(std::vector<std::vector<std::pair<int, int>>>* lower, std::string* error);
  // Evaluates the cost at the field's current value, and with `with_normal_equations` also
  // g = J^T r and J^T J (into `normal`). False if some block cannot be evaluated (the barrier's
  // x <= 0) or the cost is not finite.
  bool Evaluate(bool with_normal_equations, double* cost);
  // d = -(J^T J + mu I)^{-1} g; false on a factorization failure.
  bool ComputeStep(std::string* error);
  // d ~= -(J^T J)^{-1} g by conjugate gradients preconditioned with the last factorization;
  // false if it does not reach the tolerance within the iteration limit.
  bool ComputeStepByCg(int* cg_iterations);
  bool Precondition(const std::vector<double>& in, std::vector<double>* out);
  void MultiplyNormal(const std::vector<double>& in, std::vector<double>* out);
  bool have_factor = false;
  int factorizations = 0;
  std::vector<double> cg_r, cg_z, cg_p, cg_q;
};

bool GaussNewtonMinimizer::Impl::Build(std::string* error) {
  std::vector<ceres::ResidualBlockId> ids;
  problem->GetResidualBlocks(&ids);
  double* base = field->data().data();
  const size_t size = field->data().size();
  num_cols = static_cast<int>(size);
  CHECK_EQ(num_cols % kFaceBlockSize, 0) << "the field is not a whole number of face blocks";
  num_faces = num_cols / kFaceBlockSize;
  std::vector<double*> block_params;
  std::vector<std::vector<std::pair<int, int>>> lower(num_faces);  // (lower face, pair) per face
  size_t max_scratch = 0;
  blocks.reserve(ids.size());
  pair_start.reserve(ids.size() + 1);
  for (ceres::ResidualBlockId id : ids) {
    Block b;
    b.cost = const_cast<ceres::CostFunction*>(problem->GetCostFunctionForResidualBlock(id));
    const ceres::LossFunction* loss = problem->GetLossFunctionForResidualBlock(id);
    if (b.cost->num_residuals() > 32767) {
      *error = "gauss_newton: a residual block has more than 32767 residuals";
      return false;
    }
    b.num_residuals = static_cast<int16_t>(b.cost->num_residuals());
    b.row = num_rows;
    problem->GetParameterBlocksForResidualBlock(id, &block_params);
    b.first_param = static_cast<int>(faces.size());
    if (block_params.size() > kMaxBlockParams) {
      *error = "gauss_newton: a residual block has more than 8 parameter blocks";
      return false;
    }
    b.num_params = static_cast<int8_t>(block_params.size());
    if (loss) {
      double rho[3];
      loss->Evaluate(1.0, rho);
      if (rho[2] != 0.0) {
        *error =
            "gauss_newton: a loss function with rho'' != 0 (only scaled losses are exact here)";
        return false;
      }
      const auto known = std::find(losses.begin(), losses.end(), loss);
      if (known == losses.end() && losses.size() == kMaxLosses) {
        *error =
            "gauss_newton: more than " + std::to_string(kMaxLosses) + " distinct loss functions";
        return false;
      }
      b.loss = static_cast<int8_t>(known - losses.begin());
      if (known == losses.end()) losses.push_back(loss);
    }
    for (size_t j = 0; j < block_params.size(); ++j) {
      double* p = block_params[j];
      if (p < base || p >= base + size || (p - base) % kFaceBlockSize != 0 ||
          b.cost->parameter_block_sizes()[j] != kFaceBlockSize) {
        *error = "gauss_newton: a parameter block is not one face of the field";
        return false;
      }
      faces.push_back(static_cast<int>((p - base) / kFaceBlockSize));
    }
    pair_start.push_back(static_cast<int>(pair_of.size()));
    for (int j = 0; j < b.num_params; ++j) {
      for (int k = j + 1; k < b.num_params; ++k) {
        int fa = faces[b.first_param + j], fb = faces[b.first_param + k];
        if (fa == fb) {
          *error = "gauss_newton: a residual block uses one face twice";
          return false;
        }
        if (fa > fb) std::swap(fa, fb);
        int pair = -1;
        for (const auto& [face, index] : lower[fb])
          if (face == fa) pair = index;
        if (pair < 0) {
          pair = static_cast<int>(pairs.size());
          pairs.push_back({fa, fb});
          lower[fb].push_back({fa, pair});
        }
        pair_of.push_back(pair);
      }
    }
    max_scratch = std::max(max_scratch, size_t(b.num_residuals) * kFaceBlockSize * b.num_params);
    num_rows += b.num_residuals;
    blocks.push_back(b);
  }
  pair_start.push_back(static_cast<int>(pair_of.size()));

  jacobian_scratch.assign(max_scratch, 0.0);
  return BuildNormalPattern(&lower, error);
}

bool GaussNewtonMinimizer::Impl::BuildNormalPattern(
    std::vector<std::vector<std::pair<int, int>>>* lower_faces, std::string* error) {
  std::vector<std::vector<std::pair<int, int>>>& lower = *lower_faces;
  // Pattern of the upper triangle, column 4f + c: the 4 rows of every lower neighbour face
  // (ascending), then rows 4f .. 4f + c.
  size_t nnz = 0;
  for (int f = 0; f < num_faces; ++f) nnz += 16 * lower[f].size() + 10;
  normal = cholmod_allocate_sparse(num_cols, num_cols, nnz, /*sorted=*/1, /*packed=*/1,
                                   /*stype=*/1, CHOLMOD_REAL, &common);
  if (!normal) {
    *error = "gauss_newton: CHOLMOD could not allocate J^T J (" + std::to_string(nnz) + " entries)";
    return false;
  }
  int* cp = static_cast<int*>(normal->p);
  int* ri = static_cast<int*>(normal->i);
  pair_offset.assign(pairs.size(), 0);
  int e = 0;
  for (int f = 0; f < num_faces; ++f) {
    std::sort(lower[f].begin(), lower[f].end());
    for (int c = 0; c < kFaceBlockSize; ++c) {
      const int col = kFaceBlockSize * f + c;
      cp[col] = e;
      for (size_t k = 0; k < lower[f].size(); ++k) {
        if (c == 0) pair_offset[lower[f][k].second] = e;
        for (int r = 0; r < kFaceBlockSize; ++r) ri[e++] = kFaceBlockSize * lower[f][k].first + r;
      }
      for (int r = 0; r <= c; ++r) ri[e++] = kFaceBlockSize * f + r;
    }
  }
  cp[num_cols] = e;
  std::fill_n(static_cast<double*>(normal->x), nnz, 0.0);
  residuals.assign(num_rows, 0.0);
  step.assign(num_cols, 0.0);
  gradient.assign(num_cols, 0.0);
  if (options.ordering == Ordering::kMetis) {
    std::vector<int> position;
    if (!NestedDissectionOrder(num_faces, pairs, &position, error)) return false;
    std::vector<int> perm(num_cols);
    for (int f = 0; f < num_faces; ++f)
      for (int c = 0; c < kFaceBlockSize; ++c)
        perm[kFaceBlockSize * position[f] + c] = kFaceBlockSize * f + c;
    factor = cholmod_analyze_p(normal, perm.data(), nullptr, 0, &common);
  } else {
    factor = cholmod_analyze(normal, &common);
  }
  if (!factor || common.status < CHOLMOD_OK) {
    *error = "gauss_newton: CHOLMOD's symbolic analysis failed (status " +
             std::to_string(common.status) + ")";
    return false;
  }
  return true;
}

bool GaussNewtonMinimizer::Impl::Evaluate(bool with_normal_equations, double* cost) {
  constexpr int n = kFaceBlockSize;
  double total = 0.0;
  double* jac_ptrs[kMaxBlockParams];
  double* param_ptrs[kMaxBlockParams];
  double* base = field->data().data();
  // J^T J goes straight into the fixed CSC pattern of `normal`: column 4f + d holds the pair
  // blocks' column d (4 rows each, consecutive columns 4 entries + 1 diagonal row apart) and
  // then rows 4f .. 4f + d of the diagonal block.
  double* x = static_cast<double*>(normal->x);
  const int* cp = static_cast<const int*>(normal->p);
  if (with_normal_equations) {
    std::fill(gradient.begin(), gradient.end(), 0.0);
    std::fill(x, x + cp[num_cols], 0.0);
  }
  // A block whose (scaled) loss weighs it 0 adds nothing to the cost, the gradient or J^T J, so
  // it is not evaluated at all (the matched curl before it is switched on; w_s = 0). The losses
  // are scaled ones (Build checks rho'' = 0): rho' is the same at every s.
  bool loss_off[kMaxLosses];
  for (size_t i = 0; i < losses.size(); ++i) {
    double rho[3];
    losses[i]->Evaluate(1.0, rho);
    loss_off[i] = rho[1] == 0.0;
  }
  for (size_t bi = 0; bi < blocks.size(); ++bi) {
    const Block& b = blocks[bi];
    if (b.loss >= 0 && loss_off[b.loss]) continue;
    double* r = residuals.data() + b.row;
    const int* fs = faces.data() + b.first_param;
    for (int j = 0; j < b.num_params; ++j) param_ptrs[j] = base + size_t(fs[j]) * n;
    if (with_normal_equations) {
      for (int j = 0; j < b.num_params; ++j)
        jac_ptrs[j] = jacobian_scratch.data() + j * b.num_residuals * n;
    }
    if (!b.cost->Evaluate(param_ptrs, r, with_normal_equations ? jac_ptrs : nullptr)) return false;
    double sq = 0.0;
    for (int k = 0; k < b.num_residuals; ++k) sq += r[k] * r[k];
    double scale = 1.0;
    if (b.loss >= 0) {
      double rho[3];
      losses[b.loss]->Evaluate(sq, rho);
      total += 0.5 * rho[0];
      scale = std::sqrt(rho[1]);
    } else {
      total += 0.5 * sq;
    }
    if (!with_normal_equations) continue;
    // With the loss folded in, the block's rows are scale * (r, J); J^T J and J^T r pick up
    // scale^2.
    const double s2 = scale * scale;
    for (int j = 0; j < b.num_params; ++j) {
      const double* Jj = jac_ptrs[j];
      const int col0 = n * fs[j];
      double* g = gradient.data() + col0;
      for (int k = 0; k < b.num_residuals; ++k) {
        const double* row = Jj + k * n;
        for (int c = 0; c < n; ++c) g[c] += s2 * row[c] * r[k];
        for (int d = 0; d < n; ++d) {
          double* D = x + cp[col0 + d + 1] - (d + 1);  // rows 4f .. 4f + d of column 4f + d
          for (int c = 0; c <= d; ++c) D[c] += s2 * row[c] * row[d];
        }
      }
    }
    int q = pair_start[bi];
    for (int j = 0; j < b.num_params; ++j) {
      for (int l = j + 1; l < b.num_params; ++l, ++q) {
        // Block (lower face, upper face): rows of the lower face's Jacobian, columns of the
        // upper face's.
        const bool j_lower = fs[j] < fs[l];
        const double* Ja = jac_ptrs[j_lower ? j : l];
        const double* Jb = jac_ptrs[j_lower ? l : j];
        const int pi = pair_of[q];
        const int col0 = n * pairs[pi].second;
        const int offset0 = pair_offset[pi] - cp[col0];
        for (int k = 0; k < b.num_residuals; ++k) {
          const double* ra = Ja + k * n;
          const double* rb = Jb + k * n;
          for (int d = 0; d < n; ++d) {
            double* P = x + cp[col0 + d] + offset0;
            for (int c = 0; c < n; ++c) P[c] += s2 * ra[c] * rb[d];
          }
        }
      }
    }
  }
  *cost = total;
  return std::isfinite(total);
}

bool GaussNewtonMinimizer::Impl::ComputeStep(std::string* error) {
  double mu = 0.0;
  for (int attempt = 0;; ++attempt) {
    double beta[2] = {mu, 0.0};
    cholmod_factorize_p(normal, beta, nullptr, 0, factor, &common);
    if (common.status == CHOLMOD_OK && factor->minor == factor->n) break;
    if (common.status != CHOLMOD_NOT_POSDEF || attempt == kMaxDampingRetries) {
      *error = "CHOLMOD could not factorize J^T J (status " + std::to_string(common.status) +
               (mu > 0.0 ? ", damping " + std::to_string(mu) : std::string()) + ")";
      return false;
    }
    if (mu == 0.0) {
      double max_diag = 1e-300;
      const double* x = static_cast<const double*>(normal->x);
      const int* cp = static_cast<const int*>(normal->p);
      for (int col = 0; col < num_cols; ++col) max_diag = std::max(max_diag, x[cp[col + 1] - 1]);
      mu = 1e-8 * max_diag;
    } else {
      mu *= 100.0;
    }
  }
  cholmod_dense g;
  g.nrow = g.nzmax = g.d = gradient.size();
  g.ncol = 1;
  g.x = gradient.data();
  g.z = nullptr;
  g.xtype = CHOLMOD_REAL;
  g.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* d = cholmod_solve(CHOLMOD_A, factor, &g, &common);
  if (!d) {
    *error = "CHOLMOD's triangular solve failed (status " + std::to_string(common.status) + ")";
    return false;
  }
  const double* dx = static_cast<const double*>(d->x);
  for (int c = 0; c < num_cols; ++c) step[c] = -dx[c];
  cholmod_free_dense(&d, &common);
  have_factor = true;
  ++factorizations;
  return true;
}

namespace {
cholmod_dense Wrap(const std::vector<double>& v) {
  cholmod_dense d;
  d.nrow = d.nzmax = d.d = v.size();
  d.ncol = 1;
  d.x = const_cast<double*>(v.data());
  d.z = nullptr;
  d.xtype = CHOLMOD_REAL;
  d.dtype = CHOLMOD_DOUBLE;
  return d;
}
double Dot(const std::vector<double>& a, const std::vector<double>& b) {
  return std::inner_product(a.begin(), a.end(), b.begin(), 0.0);
}
}  // namespace

bool GaussNewtonMinimizer::Impl::Precondition(const std::vector<double>& in,
                                              std::vector<double>* out) {
  cholmod_dense b = Wrap(in);
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, factor, &b, &common);
  if (!x) return false;
  const double* v = static_cast<const double*>(x->x);
  std::copy(v, v + num_cols, out->begin());
  cholmod_free_dense(&x, &common);
  return true;
}

void GaussNewtonMinimizer::Impl::MultiplyNormal(const std::vector<double>& in,
                                                std::vector<double>* out) {
  cholmod_dense x = Wrap(in), y = Wrap(*out);
  double one[2] = {1.0, 0.0}, zero[2] = {0.0, 0.0};
  cholmod_sdmult(normal, 0, one, zero, &x, &y, &common);
}

bool GaussNewtonMinimizer::Impl::ComputeStepByCg(int* cg_iterations) {
  *cg_iterations = 0;
  if (!have_factor || options.max_cg_iterations <= 0) return false;
  cg_r.resize(num_cols);
  cg_z.resize(num_cols);
  cg_p.resize(num_cols);
  cg_q.resize(num_cols);
  // Solve N d = -g from d = 0.
  std::fill(step.begin(), step.end(), 0.0);
  for (int c = 0; c < num_cols; ++c) cg_r[c] = -gradient[c];
  const double target = options.cg_tolerance * std::sqrt(Dot(cg_r, cg_r));
  if (!(target > 0.0)) return false;
  if (!Precondition(cg_r, &cg_z)) return false;
  cg_p = cg_z;
  double rz = Dot(cg_r, cg_z);
  for (int it = 1; it <= options.max_cg_iterations; ++it) {
    *cg_iterations = it;
    MultiplyNormal(cg_p, &cg_q);
    const double pq = Dot(cg_p, cg_q);
    if (!(pq > 0.0)) return false;
    const double a = rz / pq;
    for (int c = 0; c < num_cols; ++c) {
      step[c] += a * cg_p[c];
      cg_r[c] -= a * cg_q[c];
    }
    if (std::sqrt(Dot(cg_r, cg_r)) <= target) return true;
    if (!Precondition(cg_r, &cg_z)) return false;
    const double rz_new = Dot(cg_r, cg_z);
    const double b = rz_new / rz;
    rz = rz_new;
    for (int c = 0; c < num_cols; ++c) cg_p[c] = cg_z[c] + b * cg_p[c];
  }
  return false;
}

GaussNewtonMinimizer::GaussNewtonMinimizer(ceres::Problem* problem, FrameField* field,
                                           const SolverOptions& options)
    : impl_(std::make_unique<Impl>(problem, field, options)) {}

GaussNewtonMinimizer::~GaussNewtonMinimizer() = default;

bool GaussNewtonMinimizer::Initialize(std::string* error) {
  const double t0 = Now();
  const bool ok = impl_->Build(error);
  setup_seconds_ = Now() - t0;
  return ok;
}

void GaussNewtonMinimizer::ReleaseFactor() {
  Impl& m = *impl_;
  if (!m.have_factor) return;
  // Numeric supernodal -> symbolic supernodal: L->x is freed, the analysis kept.
  cholmod_change_factor(CHOLMOD_PATTERN, /*to_ll=*/m.factor->is_ll, /*to_super=*/1,
                        /*to_packed=*/1, /*to_monotonic=*/1, m.factor, &m.common);
  m.have_factor = false;
}

bool GaussNewtonMinimizer::Linearize(Eigen::SparseMatrix<double>* normal_upper,
                                     Eigen::VectorXd* gradient, double* cost) {
  Impl& m = *impl_;
  if (!m.Evaluate(/*with_normal_equations=*/true, cost)) return false;
  const int* cp = static_cast<const int*>(m.normal->p);
  const int* ri = static_cast<const int*>(m.normal->i);
  const double* x = static_cast<const double*>(m.normal->x);
  std::vector<Eigen::Triplet<double>> entries;
  for (int c = 0; c < m.num_cols; ++c)
    for (int e = cp[c]; e < cp[c + 1]; ++e) entries.emplace_back(ri[e], c, x[e]);
  normal_upper->resize(m.num_cols, m.num_cols);
  normal_upper->setFromTriplets(entries.begin(), entries.end());
  *gradient = Eigen::Map<const Eigen::VectorXd>(m.gradient.data(), m.num_cols);
  return true;
}

MinimizerStage GaussNewtonMinimizer::RunStage(int budget) {
  Impl& m = *impl_;
  MinimizerStage s;
  s.factorizations = 0;
  const double stage_start = Now();
  std::vector<double>& x = m.field->data();
  double cost = 0.0;
  double t0 = Now();
  if (!m.Evaluate(/*with_normal_equations=*/true, &cost)) {
    s.failed = true;
    s.termination = "the cost cannot be evaluated at the stage's start";
    s.seconds = Now() - stage_start;
    return s;
  }
  s.jacobian_seconds += Now() - t0;
  s.initial_cost = s.final_cost = cost;
  while (s.accepted_steps < budget) {
    ++s.iterations;
    // A step by CG with the reused factor first; if it is not a descent direction or the line
    // search finds no acceptable point along it, the same iteration retries with an exact step.
    bool exact = !m.options.reuse_factorization;
    bool accepted = false, stop = false;
    double slope = 0.0, t = 1.0, trial_cost = 0.0;
    for (;;) {
      t0 = Now();
      std::string error;
      int cg = 0;
      const bool by_cg = !exact && m.ComputeStepByCg(&cg);
      s.cg_iterations += cg;
      if (!by_cg) {
        exact = true;
        if (!m.ComputeStep(&error)) {
          s.failed = stop = true;
          s.termination = error;
          break;
        }
        ++s.factorizations;
      }
      s.linear_solver_seconds += Now() - t0;
      slope = std::inner_product(m.gradient.begin(), m.gradient.end(), m.step.begin(), 0.0);
      if (!std::isfinite(slope)) {
        // NaN or Inf in J^T J or g: stop with the field of the last accepted step.
        s.failed = stop = true;
        s.termination = "the Gauss-Newton step is not finite (NaN or Inf in the Jacobian)";
        break;
      }
      if (slope < 0.0) {
        m.saved = x;
        t = 1.0;
        t0 = Now();
        for (int k = 0; k <= kMaxBacktracks; ++k, t *= 0.5) {
          for (size_t c = 0; c < x.size(); ++c) x[c] = m.saved[c] + t * m.step[c];
          if (m.Evaluate(/*with_normal_equations=*/false, &trial_cost) &&
              trial_cost <= cost + kArmijo * t * slope) {
            accepted = true;
            break;
          }
          ++s.backtracks;
        }
        if (accepted && t == 1.0 && m.options.max_step_growth > 1.0) {
          // The full step was accepted at once: go further while the cost keeps falling.
          double best_t = 1.0, best_cost = trial_cost;
          for (double t2 = 2.0; t2 <= m.options.max_step_growth; t2 *= 2.0) {
            for (size_t c = 0; c < x.size(); ++c) x[c] = m.saved[c] + t2 * m.step[c];
            double c2 = 0.0;
            if (!m.Evaluate(/*with_normal_equations=*/false, &c2) || !(c2 < best_cost)) break;
            best_t = t2;
            best_cost = c2;
          }
          if (best_t != 1.0) ++s.grown_steps;
          t = best_t;
          trial_cost = best_cost;
          for (size_t c = 0; c < x.size(); ++c) x[c] = m.saved[c] + t * m.step[c];
        }
        s.residual_seconds += Now() - t0;
        if (!accepted) x = m.saved;
      }
      if (accepted || exact) break;
      exact = true;  // retry this iteration with an exact step
    }
    if (stop) break;
    if (!(slope < 0.0)) {
      s.termination = "converged: the Gauss-Newton step is not a descent direction (g^T d = " +
                      std::to_string(slope) + ")";
      break;
    }
    if (!accepted) {
      s.termination =
          "line search failed: no step along the Gauss-Newton direction lowers the cost";
      break;
    }
    const double decrease = cost - trial_cost;
    if (decrease <= m.options.function_tolerance * cost) {
      x = m.saved;  // as Ceres' function tolerance: the negligible step is not taken
      s.termination = "converged: relative cost change below function_tolerance";
      break;
    }
    // The Gauss-Newton model predicts a decrease of -t (1 - t/2) g^T d along t d.
    // (A grown step, t > 1, is compared with the model's decrease at t = 1.)
    const double tm = std::min(t, 1.0);
    const double predicted = -tm * (1.0 - 0.5 * tm) * slope;
    s.max_step_ratio = std::max(s.max_step_ratio, decrease / predicted);
    ++s.accepted_steps;
    t0 = Now();
    m.Evaluate(/*with_normal_equations=*/true, &cost);
    s.jacobian_seconds += Now() - t0;
    s.final_cost = cost;
  }
  if (s.accepted_steps >= budget) {
    s.ended_by_budget = true;
    s.termination = "stage budget reached";
  }
  s.seconds = Now() - stage_start;
  return s;
}

}  // namespace ipvf
