#include "integrate/fixed_value_solver.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>

namespace ipvf {
namespace {

// A new row whose Schur pivot is below this fraction of c N^-1 c^T is taken as dependent on
// the rows so far (round-off in a dependent row leaves ~1e-13 here; two fixed copies on
// neighbouring vertices, the closest independent rows, leave ~1e-2).
constexpr double kDependentPivot = 1e-9;
// A dependent row agrees with the fixed ones when its implied value is this close (UV units).
constexpr double kConsistent = 1e-6;

double Dot(const std::vector<std::pair<int, double>>& row, const Eigen::VectorXd& x) {
  double s = 0.0;
  for (const auto& [i, c] : row) s += c * x[i];
  return s;
}

// Real rows of a complex row: Re(a (u + i v)) = Re a u - Im a v, Im(a (u + i v)) = Im a u +
// Re a v; repeated unknowns merged.
void RealRows(const SeamlessSystem::Terms& terms, std::vector<std::pair<int, double>>* re,
              std::vector<std::pair<int, double>>* im) {
  re->clear();
  im->clear();
  for (const auto& [k, a] : terms) {
    re->emplace_back(2 * k, a.real());
    re->emplace_back(2 * k + 1, -a.imag());
    im->emplace_back(2 * k, a.imag());
    im->emplace_back(2 * k + 1, a.real());
  }
  auto merge = [](std::vector<std::pair<int, double>>* row) {
    std::sort(row->begin(), row->end());
    std::vector<std::pair<int, double>> out;
    for (const auto& [i, a] : *row) {
      if (!out.empty() && out.back().first == i)
        out.back().second += a;
      else
        out.emplace_back(i, a);
    }
    out.erase(std::remove_if(out.begin(), out.end(), [](const auto& t) { return t.second == 0.0; }),
              out.end());
    *row = std::move(out);
  };
  merge(re);
  merge(im);
}

}  // namespace

FixedValueSolver::FixedValueSolver(const SeamlessSystem& system, double scale)
    : system_(system),
      scale_(scale),
      y0_(scale * system.solution()),
      anchor_of_component_(system.num_components(), -1) {}

void FixedValueSolver::ComplexRow(const Quantity& q, int* component, SeamlessSystem::Terms* row,
                                  Complex* kappa, Complex* constant) const {
  row->clear();
  const Parameterization& param = system_.result().param;
  if (q.other >= 0) {
    // A difference: a translation of the component changes nothing.
    *component = system_.component_of_copy(q.index);
    *row = system_.terms(q.index);
    for (const auto& [k, a] : system_.terms(q.other)) row->emplace_back(k, -a);
    *constant = system_.constant(q.index) - system_.constant(q.other);
    *kappa = 0.0;
    return;
  }
  if (!q.translation) {
    *component = system_.component_of_copy(q.index);
    *row = system_.terms(q.index);
    *constant = system_.constant(q.index);
    *kappa = 1.0;
  } else {
    // t = psi_g - R psi_f at the seam edge's first endpoint.
    const SeamEdge& s = param.seams[q.index];
    const Complex R = PowI(s.shift);
    *component = system_.component_of_copy(s.g_side[0]);
    *row = system_.terms(s.g_side[0]);
    for (const auto& [k, a] : system_.terms(s.f_side[0])) row->emplace_back(k, -R * a);
    *constant = system_.constant(s.g_side[0]) - R * system_.constant(s.f_side[0]);
    *kappa = 1.0 - R;  // a translation of the component by sigma changes t by (1 - R) sigma
  }
  const int a = anchor_of_component_[*component];
  if (a < 0) {
    *kappa = 0.0;
    return;
  }
  // psi = phi + sigma with sigma = d_a - phi(anchor): subtract kappa phi(anchor).
  const int anchor_copy = fixed_[a].quantity.index;
  for (const auto& [k, c] : system_.terms(anchor_copy)) row->emplace_back(k, -*kappa * c);
  *constant -= *kappa * system_.constant(anchor_copy);
}

double FixedValueSolver::ReducedValue(const Fixed& f, bool imaginary) const {
  Complex anchor_value = 0.0;
  const int a = anchor_of_component_[f.component];
  if (a >= 0 && f.kappa != 0.0) anchor_value = fixed_[a].value;
  const Complex d = f.value - f.kappa * anchor_value - f.constant;
  return imaginary ? d.imag() : d.real();
}

bool FixedValueSolver::AppendRow(const SparseRow& row, double value, double* implied) {
  const int m = static_cast<int>(rows_.size());
  Eigen::VectorXd c = Eigen::VectorXd::Zero(y0_.size());
  for (const auto& [i, a] : row) c[i] += a;
  const Eigen::VectorXd z = system_.Solve(c);
  const double s_rr = Dot(row, z);
  std::vector<double> w(m);
  double ww = 0.0, wh = 0.0;
  for (int j = 0; j < m; ++j) {
    double x = Dot(rows_[j], z);
    const std::vector<double>& Lj = L_[j];
    for (int k = 0; k < j; ++k) x -= Lj[k] * w[k];
    w[j] = x / Lj[j];
    ww += w[j] * w[j];
    wh += w[j] * h_[j];
  }
  const double g = Dot(row, y0_);
  const double delta = s_rr - ww;
  if (!(s_rr > 0.0) || delta <= kDependentPivot * s_rr) {
    *implied = g - wh;  // c . y for the solution under the rows so far
    return false;
  }
  const double pivot = std::sqrt(delta);
  w.push_back(pivot);
  L_.push_back(std::move(w));
  rows_.push_back(row);
  values_.push_back(value);
  g_.push_back(g);
  h_.push_back((g - value - wh) / pivot);
  for (Watched& watched : watched_)
    if (watched.active) ExtendWatched(&watched, m);
  return true;
}

void FixedValueSolver::ExtendWatched(Watched* watched, int row) const {
  const std::vector<double>& Lr = L_[row];
  for (int part = 0; part < 2; ++part) {
    std::vector<double>& w = watched->w[part];
    double x = Dot(rows_[row], watched->z[part]);
    for (int k = 0; k < row; ++k) x -= Lr[k] * w[k];
    w.push_back(x / Lr[row]);
  }
}

int FixedValueSolver::Watch(const Quantity& q) {
  Watched watched;
  watched.active = true;
  watched.part = q.part;
  SeamlessSystem::Terms terms;
  ComplexRow(q, &watched.component, &terms, &watched.kappa, &watched.constant);
  RealRows(terms, &watched.row[0], &watched.row[1]);
  for (int part = 0; part < 2; ++part) {
    Eigen::VectorXd c = Eigen::VectorXd::Zero(y0_.size());
    for (const auto& [i, a] : watched.row[part]) c[i] += a;
    watched.z[part] = system_.Solve(c);
    watched.s[part] = Dot(watched.row[part], watched.z[part]);
    watched.g[part] = Dot(watched.row[part], y0_);
  }
  const int m = static_cast<int>(rows_.size());
  for (int row = 0; row < m; ++row) ExtendWatched(&watched, row);
  watched_.push_back(std::move(watched));
  return static_cast<int>(watched_.size()) - 1;
}

void FixedValueSolver::Unwatch(int id) { watched_[id] = Watched(); }

bool FixedValueSolver::Determined(int id, Complex* value) const {
  const Watched& watched = watched_[id];
  double d[2] = {0.0, 0.0};
  for (int part = 0; part < 2; ++part) {
    if (watched.part >= 0 && part != watched.part) continue;
    const std::vector<double>& w = watched.w[part];
    double ww = 0.0, wh = 0.0;
    for (size_t k = 0; k < w.size(); ++k) ww += w[k] * w[k], wh += w[k] * h_[k];
    if (!(watched.s[part] > 0.0)) {
      d[part] = watched.g[part];  // a zero row: 0 = its constant part
      continue;
    }
    if (watched.s[part] - ww > kDependentPivot * watched.s[part]) return false;
    d[part] = watched.g[part] - wh;
  }
  Complex anchor_value = 0.0;
  const int a = anchor_of_component_[watched.component];
  if (a >= 0 && watched.kappa != 0.0) anchor_value = fixed_[a].value;
  const Complex z = Complex(d[0], d[1]) + watched.kappa * anchor_value + watched.constant;
  *value = watched.part == 0   ? Complex(z.real(), 0.0)
           : watched.part == 1 ? Complex(z.imag(), 0.0)
                               : z;
  return true;
}

FixedValueSolver::Added FixedValueSolver::Fix(const Quantity& q, Complex value) {
  Fixed f;
  f.quantity = q;
  f.value = q.part == 1   ? Complex(0.0, value.real())
            : q.part == 0 ? Complex(value.real(), 0.0)
                          : value;
  SeamlessSystem::Terms terms;
  ComplexRow(q, &f.component, &terms, &f.kappa, &f.constant);
  f.first_row = static_cast<int>(rows_.size());
  // The first copy of a component with nothing fixed yet sets its translation.
  if (!q.translation && q.other < 0 && q.part < 0 && anchor_of_component_[f.component] < 0) {
    bool component_has_rows = false;
    for (const Fixed& other : fixed_) component_has_rows |= other.component == f.component;
    if (!component_has_rows) {
      f.anchor = true;
      f.kappa = 0.0;
      anchor_of_component_[f.component] = static_cast<int>(fixed_.size());
      fixed_.push_back(f);
      return Added::kAdded;
    }
  }
  SparseRow re, im;
  RealRows(terms, &re, &im);
  bool contradicts = false;
  for (int part = 0; part < 2; ++part) {
    if (q.part >= 0 && part != q.part) continue;
    const double d = ReducedValue(f, part == 1);
    double implied = 0.0;
    if (AppendRow(part == 0 ? re : im, d, &implied)) {
      (part == 0 ? f.real_part_row : f.imag_part_row) = static_cast<int>(rows_.size()) - 1;
      ++f.num_rows;
    } else if (std::abs(implied - d) > kConsistent) {
      contradicts = true;
    }
  }
  if (contradicts) {
    TruncateRows(f.first_row);
    return Added::kContradicts;
  }
  if (f.num_rows == 0) return Added::kImplied;
  fixed_.push_back(f);
  return Added::kAdded;
}

void FixedValueSolver::SetValue(int i, Complex value) {
  CHECK(i >= 0 && i < num_fixed()) << "fixed value " << i << " of " << num_fixed();
  DCHECK(std::isfinite(value.real()) && std::isfinite(value.imag()));
  const int part = fixed_[i].quantity.part;
  fixed_[i].value = part == 1   ? Complex(0.0, value.real())
                    : part == 0 ? Complex(value.real(), 0.0)
                                : value;
  for (const Fixed& f : fixed_) {
    if (f.real_part_row >= 0) values_[f.real_part_row] = ReducedValue(f, false);
    if (f.imag_part_row >= 0) values_[f.imag_part_row] = ReducedValue(f, true);
  }
  RecomputeForward();
}

void FixedValueSolver::RecomputeForward() {
  const size_t m = rows_.size();
  for (size_t j = 0; j < m; ++j) {
    double x = g_[j] - values_[j];
    const std::vector<double>& Lj = L_[j];
    for (size_t k = 0; k < j; ++k) x -= Lj[k] * h_[k];
    h_[j] = x / Lj[j];
  }
}

void FixedValueSolver::Truncate(int n) {
  if (n >= num_fixed()) return;
  int first_row = static_cast<int>(rows_.size());
  for (int i = n; i < num_fixed(); ++i) {
    first_row = std::min(first_row, fixed_[i].first_row);
    if (fixed_[i].anchor) anchor_of_component_[fixed_[i].component] = -1;
  }
  fixed_.resize(n);
  TruncateRows(first_row);
}

void FixedValueSolver::TruncateRows(int m) {
  rows_.resize(m);
  values_.resize(m);
  g_.resize(m);
  h_.resize(m);
  L_.resize(m);
  for (Watched& watched : watched_)
    if (watched.active)
      for (auto& w : watched.w) w.resize(std::min<size_t>(w.size(), m));
}

void FixedValueSolver::Solve(std::vector<Complex>* uv) const {
  const int m = static_cast<int>(rows_.size());
  DCHECK(values_.size() == rows_.size() && h_.size() == rows_.size() && L_.size() == rows_.size());
  // lambda = L^-T h, row by row from the last.
  std::vector<double> lambda(h_.begin(), h_.end());
  for (int k = m - 1; k >= 0; --k) {
    lambda[k] /= L_[k][k];
    for (int j = 0; j < k; ++j) lambda[j] -= L_[k][j] * lambda[k];
  }
  Eigen::VectorXd y = y0_;
  if (m > 0) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(y0_.size());
    for (int i = 0; i < m; ++i)
      for (const auto& [k, a] : rows_[i]) v[k] += a * lambda[i];
    y -= system_.Solve(v);
  }
  std::vector<Complex> shift(system_.num_components(), Complex(0.0, 0.0));
  for (int K = 0; K < system_.num_components(); ++K) {
    const int a = anchor_of_component_[K];
    if (a < 0) continue;
    const int copy = fixed_[a].quantity.index;
    Complex phi = system_.constant(copy);
    for (const auto& [k, c] : system_.terms(copy)) phi += c * Complex(y[2 * k], y[2 * k + 1]);
    shift[K] = fixed_[a].value - phi;
  }
  system_.Evaluate(y, shift, uv);
}

FixedValueSolver::Complex FixedValueSolver::Value(const Parameterization& param,
                                                  const std::vector<Complex>& uv,
                                                  const Quantity& q) {
  Complex z;
  if (q.other >= 0) {
    z = uv[q.index] - uv[q.other];
  } else if (!q.translation) {
    z = uv[q.index];
  } else {
    const SeamEdge& s = param.seams[q.index];
    z = uv[s.g_side[0]] - PowI(s.shift) * uv[s.f_side[0]];
  }
  if (q.part == 0) return {z.real(), 0.0};
  if (q.part == 1) return {z.imag(), 0.0};
  return z;
}

}  // namespace ipvf
