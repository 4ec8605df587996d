#include "solve/normal_equations.h"

#include <cholmod.h>
#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "ceres/cost_function.h"
#include "ceres/loss_function.h"
#include "solve/metis_ordering.h"

namespace ipvf {
namespace {

constexpr int kMaxDampingRetries = 8;
constexpr int kMaxBlockParams = 8;

// A vector as a CHOLMOD dense column, without copying.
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

struct NormalEquations::Impl {
  static constexpr size_t kMaxLosses = 127;  // Block::loss is an int8_t
  // One residual block in 24 bytes (there are several per edge and per face): the loss as an
  // index into `losses`, the counts in small integers.
  struct Block {
    ceres::CostFunction* cost = nullptr;
    int row = 0;          // first row of the block in r
    int first_param = 0;  // into faces
    int16_t num_residuals = 0;
    int8_t num_params = 0;
    int8_t loss = -1;  // index into losses, or -1
  };
  // Per face, its lower neighbours in J^T J: (lower face, index into pairs).
  using LowerFaces = std::vector<std::vector<std::pair<int, int>>>;

  ceres::Problem* problem;
  FrameField* field;
  Ordering ordering;
  std::vector<Block> blocks;
  std::vector<const ceres::LossFunction*> losses;  // the distinct loss functions of the blocks
  std::vector<int> faces;  // the faces of every block's parameter blocks, in the problem's order
  // For every block, the face pair (index into pairs) of each of its (j < k) parameter pairs,
  // row-major over j < k: num_params (num_params - 1) / 2 entries from pair_start[block].
  std::vector<int> pair_start, pair_of;
  std::vector<std::pair<int, int>> pairs;  // (lower face, upper face)
  std::vector<int> pair_offset;            // per pair: where its 4 rows start in column 4 * upper
  int num_rows = 0, num_cols = 0, num_faces = 0;
  std::vector<double> residuals, gradient;
  std::vector<double> jacobian_scratch;
  std::vector<double*> block_params;  // scratch of Build
  std::vector<double> cg_r, cg_z, cg_p, cg_q;

  cholmod_common common;
  cholmod_sparse* normal = nullptr;  // J^T J, upper triangle (stype 1), pattern fixed at Build
  cholmod_factor* factor = nullptr;
  bool have_factor = false;

  Impl(ceres::Problem* p, FrameField* f, Ordering o) : problem(p), field(f), ordering(o) {
    cholmod_start(&common);
    common.supernodal = CHOLMOD_SUPERNODAL;
    common.nmethods = 1;
    // "metis": a METIS nested-dissection order of the face graph, expanded to the 4 unknowns
    // of each face and given to CHOLMOD (as the Ceres path gives it to Ceres).
    common.method[0].ordering = ordering == Ordering::kMetis ? CHOLMOD_GIVEN : CHOLMOD_AMD;
    common.print = 0;
    common.error_handler = nullptr;
  }
  ~Impl() {
    if (factor) cholmod_free_factor(&factor, &common);
    if (normal) cholmod_free_sparse(&normal, &common);
    cholmod_finish(&common);
  }

  // The structure of J from the problem's residual blocks, then BuildPattern and Analyze.
  bool Build(std::string* error);
  // One residual block: its cost, loss and faces, and the face pairs it couples in J^T J.
  bool AddBlock(ceres::ResidualBlockId id, LowerFaces* lower, std::string* error);
  bool AssignLoss(const ceres::LossFunction* loss, Block* b, std::string* error);
  bool AddFaces(const Block& b, std::string* error);
  bool AddFacePairs(const Block& b, LowerFaces* lower, std::string* error);
  // The fixed CSC pattern of J^T J's upper triangle in `normal` (from the lower neighbour
  // faces of every face, with their pair indices) and the buffers of r and g.
  bool BuildPattern(LowerFaces* lower, std::string* error);
  // CHOLMOD's symbolic analysis of the pattern, in the fill-reducing `ordering`.
  bool Analyze(std::string* error);

  bool Evaluate(bool with_normal_equations, double* cost);
  // Marks the losses that weigh their blocks 0 (rho' = 0).
  void FindSilentLosses(bool* silent) const;
  // r of block b (and its Jacobian into jacobian_scratch), its cost 1/2 rho(|r|^2) and the
  // factor sqrt(rho') that the loss puts on its rows; false if the block cannot be evaluated.
  bool EvaluateBlock(const Block& b, bool with_jacobian, double* cost, double* scale);
  double* Jacobian(const Block& b, int j) {
    return jacobian_scratch.data() + j * b.num_residuals * kFaceBlockSize;
  }
  // Adds s2 J_j^T r to g and s2 J_j^T J_j to the diagonal face blocks of J^T J.
  void AddDiagonalBlocks(const Block& b, double s2);
  // Adds s2 J_a^T J_b to the off-diagonal blocks of the face pairs of block bi.
  void AddPairBlocks(size_t bi, double s2);

  // A Cholesky factorization of J^T J (+ mu I when not positive definite) into `factor`.
  bool Factorize(std::string* error);
  double MaxDiagonal() const;
  // out = (J^T J)^{-1} in by the two triangular solves of the last factorization.
  bool SolveWithFactor(const std::vector<double>& in, std::vector<double>* out);
  void MultiplyNormal(const std::vector<double>& in, std::vector<double>* out);
  bool SolveByCg(double tolerance, int max_iterations, std::vector<double>* step,
                 int* cg_iterations);
};

bool NormalEquations::Impl::Build(std::string* error) {
  num_cols = static_cast<int>(field->data().size());
  CHECK_EQ(num_cols % kFaceBlockSize, 0) << "the field is not a whole number of face blocks";
  num_faces = num_cols / kFaceBlockSize;
  std::vector<ceres::ResidualBlockId> ids;
  problem->GetResidualBlocks(&ids);
  LowerFaces lower(num_faces);
  blocks.reserve(ids.size());
  pair_start.reserve(ids.size() + 1);
  for (ceres::ResidualBlockId id : ids)
    if (!AddBlock(id, &lower, error)) return false;
  pair_start.push_back(static_cast<int>(pair_of.size()));
  size_t max_scratch = 0;
  for (const Block& b : blocks)
    max_scratch = std::max(max_scratch, size_t(b.num_residuals) * kFaceBlockSize * b.num_params);
  jacobian_scratch.assign(max_scratch, 0.0);
  return BuildPattern(&lower, error) && Analyze(error);
}

bool NormalEquations::Impl::AddBlock(ceres::ResidualBlockId id, LowerFaces* lower,
                                     std::string* error) {
  Block b;
  b.cost = const_cast<ceres::CostFunction*>(problem->GetCostFunctionForResidualBlock(id));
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
  if (!AssignLoss(problem->GetLossFunctionForResidualBlock(id), &b, error) || !AddFaces(b, error) ||
      !AddFacePairs(b, lower, error))
    return false;
  num_rows += b.num_residuals;
  blocks.push_back(b);
  return true;
}

bool NormalEquations::Impl::AssignLoss(const ceres::LossFunction* loss, Block* b,
                                       std::string* error) {
  if (!loss) return true;
  double rho[3];
  loss->Evaluate(1.0, rho);
  if (rho[2] != 0.0) {
    *error = "gauss_newton: a loss function with rho'' != 0 (only scaled losses are exact here)";
    return false;
  }
  const auto known = std::find(losses.begin(), losses.end(), loss);
  if (known == losses.end() && losses.size() == kMaxLosses) {
    *error = "gauss_newton: more than " + std::to_string(kMaxLosses) + " distinct loss functions";
    return false;
  }
  b->loss = static_cast<int8_t>(known - losses.begin());
  if (known == losses.end()) losses.push_back(loss);
  return true;
}

// The faces of the block's parameter blocks (in block_params), appended to `faces`.
bool NormalEquations::Impl::AddFaces(const Block& b, std::string* error) {
  const double* base = field->data().data();
  const size_t size = field->data().size();
  for (size_t j = 0; j < block_params.size(); ++j) {
    const double* p = block_params[j];
    if (p < base || p >= base + size || (p - base) % kFaceBlockSize != 0 ||
        b.cost->parameter_block_sizes()[j] != kFaceBlockSize) {
      *error = "gauss_newton: a parameter block is not one face of the field";
      return false;
    }
    faces.push_back(static_cast<int>((p - base) / kFaceBlockSize));
  }
  return true;
}

bool NormalEquations::Impl::AddFacePairs(const Block& b, LowerFaces* lower, std::string* error) {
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
      for (const auto& [face, index] : (*lower)[fb])
        if (face == fa) pair = index;
      if (pair < 0) {
        pair = static_cast<int>(pairs.size());
        pairs.push_back({fa, fb});
        (*lower)[fb].push_back({fa, pair});
      }
      pair_of.push_back(pair);
    }
  }
  return true;
}

bool NormalEquations::Impl::BuildPattern(LowerFaces* lower_faces, std::string* error) {
  LowerFaces& lower = *lower_faces;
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
  gradient.assign(num_cols, 0.0);
  return true;
}

bool NormalEquations::Impl::Analyze(std::string* error) {
  if (ordering == Ordering::kMetis) {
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

bool NormalEquations::Impl::Evaluate(bool with_normal_equations, double* cost) {
  if (with_normal_equations) {
    std::fill(gradient.begin(), gradient.end(), 0.0);
    std::fill_n(static_cast<double*>(normal->x), static_cast<const int*>(normal->p)[num_cols], 0.0);
  }
  // A block whose (scaled) loss weighs it 0 adds nothing to the cost, the gradient or J^T J, so
  // it is not evaluated at all (the matched curl before it is switched on; w_s = 0).
  bool silent[kMaxLosses];
  FindSilentLosses(silent);
  double total = 0.0;
  for (size_t bi = 0; bi < blocks.size(); ++bi) {
    const Block& b = blocks[bi];
    if (b.loss >= 0 && silent[b.loss]) continue;
    double block_cost = 0.0, scale = 1.0;
    if (!EvaluateBlock(b, with_normal_equations, &block_cost, &scale)) return false;
    total += block_cost;
    if (!with_normal_equations) continue;
    // With the loss folded in, the block's rows are scale * (r, J); J^T J and J^T r pick up
    // scale^2.
    const double s2 = scale * scale;
    AddDiagonalBlocks(b, s2);
    AddPairBlocks(bi, s2);
  }
  *cost = total;
  return std::isfinite(total);
}

// The losses are scaled ones (Build checks rho'' = 0): rho' is the same at every s.
void NormalEquations::Impl::FindSilentLosses(bool* silent) const {
  for (size_t i = 0; i < losses.size(); ++i) {
    double rho[3];
    losses[i]->Evaluate(1.0, rho);
    silent[i] = rho[1] == 0.0;
  }
}

bool NormalEquations::Impl::EvaluateBlock(const Block& b, bool with_jacobian, double* cost,
                                          double* scale) {
  double* param_ptrs[kMaxBlockParams];
  double* jac_ptrs[kMaxBlockParams];
  double* base = field->data().data();
  double* r = residuals.data() + b.row;
  const int* fs = faces.data() + b.first_param;
  for (int j = 0; j < b.num_params; ++j) param_ptrs[j] = base + size_t(fs[j]) * kFaceBlockSize;
  if (with_jacobian) {
    for (int j = 0; j < b.num_params; ++j) jac_ptrs[j] = Jacobian(b, j);
  }
  if (!b.cost->Evaluate(param_ptrs, r, with_jacobian ? jac_ptrs : nullptr)) return false;
  double sq = 0.0;
  for (int k = 0; k < b.num_residuals; ++k) sq += r[k] * r[k];
  if (b.loss >= 0) {
    double rho[3];
    losses[b.loss]->Evaluate(sq, rho);
    *cost = 0.5 * rho[0];
    *scale = std::sqrt(rho[1]);
  } else {
    *cost = 0.5 * sq;
  }
  return true;
}

// J^T J goes straight into the fixed CSC pattern of `normal`: column 4f + d holds the pair
// blocks' column d (4 rows each, consecutive columns 4 entries + 1 diagonal row apart) and then
// rows 4f .. 4f + d of the diagonal block.
void NormalEquations::Impl::AddDiagonalBlocks(const Block& b, double s2) {
  constexpr int n = kFaceBlockSize;
  double* x = static_cast<double*>(normal->x);
  const int* cp = static_cast<const int*>(normal->p);
  const double* r = residuals.data() + b.row;
  const int* fs = faces.data() + b.first_param;
  for (int j = 0; j < b.num_params; ++j) {
    const double* Jj = Jacobian(b, j);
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
}

void NormalEquations::Impl::AddPairBlocks(size_t bi, double s2) {
  constexpr int n = kFaceBlockSize;
  const Block& b = blocks[bi];
  double* x = static_cast<double*>(normal->x);
  const int* cp = static_cast<const int*>(normal->p);
  const int* fs = faces.data() + b.first_param;
  int q = pair_start[bi];
  for (int j = 0; j < b.num_params; ++j) {
    for (int l = j + 1; l < b.num_params; ++l, ++q) {
      // Block (lower face, upper face): rows of the lower face's Jacobian, columns of the
      // upper face's.
      const bool j_lower = fs[j] < fs[l];
      const double* Ja = Jacobian(b, j_lower ? j : l);
      const double* Jb = Jacobian(b, j_lower ? l : j);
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

bool NormalEquations::Impl::Factorize(std::string* error) {
  double mu = 0.0;
  for (int attempt = 0;; ++attempt) {
    double beta[2] = {mu, 0.0};
    cholmod_factorize_p(normal, beta, nullptr, 0, factor, &common);
    if (common.status == CHOLMOD_OK && factor->minor == factor->n) return true;
    if (common.status != CHOLMOD_NOT_POSDEF || attempt == kMaxDampingRetries) {
      *error = "CHOLMOD could not factorize J^T J (status " + std::to_string(common.status) +
               (mu > 0.0 ? ", damping " + std::to_string(mu) : std::string()) + ")";
      return false;
    }
    if (mu == 0.0) {
      mu = 1e-8 * MaxDiagonal();
    } else {
      mu *= 100.0;
    }
  }
}

double NormalEquations::Impl::MaxDiagonal() const {
  double max_diag = 1e-300;
  const double* x = static_cast<const double*>(normal->x);
  const int* cp = static_cast<const int*>(normal->p);
  for (int col = 0; col < num_cols; ++col) max_diag = std::max(max_diag, x[cp[col + 1] - 1]);
  return max_diag;
}

bool NormalEquations::Impl::SolveWithFactor(const std::vector<double>& in,
                                            std::vector<double>* out) {
  cholmod_dense b = Wrap(in);
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, factor, &b, &common);
  if (!x) return false;
  const double* v = static_cast<const double*>(x->x);
  std::copy(v, v + num_cols, out->begin());
  cholmod_free_dense(&x, &common);
  return true;
}

void NormalEquations::Impl::MultiplyNormal(const std::vector<double>& in,
                                           std::vector<double>* out) {
  cholmod_dense x = Wrap(in), y = Wrap(*out);
  double one[2] = {1.0, 0.0}, zero[2] = {0.0, 0.0};
  cholmod_sdmult(normal, 0, one, zero, &x, &y, &common);
}

bool NormalEquations::Impl::SolveByCg(double tolerance, int max_iterations,
                                      std::vector<double>* step, int* cg_iterations) {
  *cg_iterations = 0;
  if (!have_factor || max_iterations <= 0) return false;
  std::vector<double>& d = *step;
  d.resize(num_cols);
  cg_r.resize(num_cols);
  cg_z.resize(num_cols);
  cg_p.resize(num_cols);
  cg_q.resize(num_cols);
  // Solve N d = -g from d = 0.
  std::fill(d.begin(), d.end(), 0.0);
  for (int c = 0; c < num_cols; ++c) cg_r[c] = -gradient[c];
  const double target = tolerance * std::sqrt(Dot(cg_r, cg_r));
  if (!(target > 0.0)) return false;
  if (!SolveWithFactor(cg_r, &cg_z)) return false;
  cg_p = cg_z;
  double rz = Dot(cg_r, cg_z);
  for (int it = 1; it <= max_iterations; ++it) {
    *cg_iterations = it;
    MultiplyNormal(cg_p, &cg_q);
    const double pq = Dot(cg_p, cg_q);
    if (!(pq > 0.0)) return false;
    const double a = rz / pq;
    for (int c = 0; c < num_cols; ++c) {
      d[c] += a * cg_p[c];
      cg_r[c] -= a * cg_q[c];
    }
    if (std::sqrt(Dot(cg_r, cg_r)) <= target) return true;
    if (!SolveWithFactor(cg_r, &cg_z)) return false;
    const double rz_new = Dot(cg_r, cg_z);
    const double b = rz_new / rz;
    rz = rz_new;
    for (int c = 0; c < num_cols; ++c) cg_p[c] = cg_z[c] + b * cg_p[c];
  }
  return false;
}

NormalEquations::NormalEquations(ceres::Problem* problem, FrameField* field, Ordering ordering)
    : impl_(std::make_unique<Impl>(problem, field, ordering)) {}

NormalEquations::~NormalEquations() = default;

bool NormalEquations::Initialize(std::string* error) { return impl_->Build(error); }

int NormalEquations::num_unknowns() const { return impl_->num_cols; }

bool NormalEquations::Evaluate(bool with_normal_equations, double* cost) {
  return impl_->Evaluate(with_normal_equations, cost);
}

const std::vector<double>& NormalEquations::gradient() const { return impl_->gradient; }

Eigen::SparseMatrix<double> NormalEquations::UpperTriangle() const {
  const cholmod_sparse* normal = impl_->normal;
  const int* cp = static_cast<const int*>(normal->p);
  const int* ri = static_cast<const int*>(normal->i);
  const double* x = static_cast<const double*>(normal->x);
  std::vector<Eigen::Triplet<double>> entries;
  for (int c = 0; c < impl_->num_cols; ++c)
    for (int e = cp[c]; e < cp[c + 1]; ++e) entries.emplace_back(ri[e], c, x[e]);
  Eigen::SparseMatrix<double> upper(impl_->num_cols, impl_->num_cols);
  upper.setFromTriplets(entries.begin(), entries.end());
  return upper;
}

bool NormalEquations::SolveByFactorization(std::vector<double>* step, std::string* error) {
  Impl& m = *impl_;
  if (!m.Factorize(error)) return false;
  step->resize(m.num_cols);
  if (!m.SolveWithFactor(m.gradient, step)) {
    *error = "CHOLMOD's triangular solve failed (status " + std::to_string(m.common.status) + ")";
    return false;
  }
  for (double& d : *step) d = -d;
  m.have_factor = true;
  return true;
}

bool NormalEquations::SolveByCg(double tolerance, int max_iterations, std::vector<double>* step,
                                int* iterations) {
  return impl_->SolveByCg(tolerance, max_iterations, step, iterations);
}

void NormalEquations::ReleaseFactor() {
  Impl& m = *impl_;
  if (!m.have_factor) return;
  // Numeric supernodal -> symbolic supernodal: L->x is freed, the analysis kept.
  cholmod_change_factor(CHOLMOD_PATTERN, /*to_ll=*/m.factor->is_ll, /*to_super=*/1,
                        /*to_packed=*/1, /*to_monotonic=*/1, m.factor, &m.common);
  m.have_factor = false;
}

}  // namespace ipvf
