// Fixed values on top of a built SeamlessSystem (rounding in bounded time): the
// integer-grid map fixes seam translations and singular copies to integers batch by batch,
// and every batch needs the least-squares map under all values fixed so far. Instead of a
// new integration per batch (topology, elimination, assembly, factorization; docs/quads.md
// section 2), the fixed values are Lagrange constraints C y = d on the
// system's unknowns y, solved against the kept Cholesky factor of N:
//   y = y0 - N^-1 C^T lambda,   S lambda = C y0 - d,   S = C N^-1 C^T,
// with S's dense Cholesky factor grown by one bordered row per new constraint row (one
// triangular solve with N's factor and O(m^2) for m rows so far). Changing only the values
// (the flip check's alternatives) costs O(m^2) and one solve; forgetting the last quantities
// (a rejected batch) truncates the factor.
//
// Translation gauge: the system fixes one copy per component at 0. When a component's first
// fixed quantity is a copy c1 = d1, the component is translated instead (psi = phi + sigma,
// sigma = d1 - phi(c1)), so that c1 costs nothing; every later quantity of that component is
// written relative to c1. This gives the same map as IntegrateField with the same fixed values,
// which releases the gauge of a component that has a fixed copy (seamless_integration.cc; a
// test checks the two agree). If translations of a component are fixed before any of its
// copies, its gauge stays fixed (the rounding always fixes copies first).
//
// A row that the fixed ones already determine is not added: Fix() says whether its value
// agrees (kImplied) or not (kContradicts), e.g. the other copies of a fixed singular vertex.
#ifndef IPVF_INTEGRATE_FIXED_VALUE_SOLVER_H_
#define IPVF_INTEGRATE_FIXED_VALUE_SOLVER_H_

#include <Eigen/Core>
#include <complex>
#include <utility>
#include <vector>

#include "integrate/seamless_integration.h"

namespace ipvf {

class FixedValueSolver {
 public:
  using Complex = std::complex<double>;
  // A cut-mesh copy's value psi_c (translation = false, index = copy), the translation t of a
  // seam edge, psi_g = i^k psi_f + t (translation = true, index into Parameterization::seams), or
  // the difference psi_index - psi_other of two copies (other >= 0). part: -1 the complex value;
  // 0 its real part u, 1 its imaginary part v (one real row; such a quantity's value is given
  // and returned as the real number x, as Complex(x, 0)).
  struct Quantity {
    bool translation = false;
    int index = -1;
    int other = -1;
    int part = -1;
  };
  enum class Added { kAdded, kImplied, kContradicts };

  // `system` must outlive the solver and be built without fixed values; the field is taken
  // times `scale` (the solution scales with it).
  FixedValueSolver(const SeamlessSystem& system, double scale);

  // Fixes q = value. kImplied / kContradicts: q is already determined by the fixed quantities
  // and equals / differs from value; nothing is added then.
  Added Fix(const Quantity& q, Complex value);
  // Changes the value of fixed quantity i (an index in fixing order, kAdded ones only count).
  void SetValue(int i, Complex value);
  int num_fixed() const { return static_cast<int>(fixed_.size()); }
  // Forgets the quantities fixed after the first n.
  void Truncate(int n);
  // uv per cut-mesh copy under the values fixed so far.
  void Solve(std::vector<Complex>* uv) const;
  int num_rows() const { return static_cast<int>(rows_.size()); }
  // Watching a quantity keeps track of whether the fixed values determine it, and at which
  // value (O(rows) per watched quantity and fixed row; two triangular solves to start). The
  // rounding watches the translations so that it never fixes one to a value that forces
  // another off the integers (a junction of two handle loops with rotations i and -1 gives
  // 2 t_a = (1 - i) t_b: t_b must have an even coordinate sum). Watch after the component's
  // first copy is fixed; Fix() of a watched quantity leaves it watched.
  int Watch(const Quantity& q);
  void Unwatch(int id);
  bool Determined(int id, Complex* value) const;
  // The value of q in a solution (uv per copy).
  static Complex Value(const Parameterization& param, const std::vector<Complex>& uv,
                       const Quantity& q);

 private:
  using SparseRow = std::vector<std::pair<int, double>>;  // (index into y, coefficient)
  struct Fixed {
    Quantity quantity;
    int component = -1;
    bool anchor = false;  // the component's translation is set by it (no rows)
    Complex value;        // as given
    Complex kappa;        // value' = value - kappa * (anchor's value) (0 without an anchor)
    Complex constant;     // value' also less the copies' constant parts
    int first_row = 0, num_rows = 0;             // its real rows in rows_
    int real_part_row = -1, imag_part_row = -1;  // which of them, or -1
  };

  // The complex row of q in the unknowns (anchored to its component's anchor, if any).
  void ComplexRow(const Quantity& q, int* component, SeamlessSystem::Terms* row, Complex* kappa,
                  Complex* constant) const;
  double ReducedValue(const Fixed& f, bool imaginary) const;
  // Tries to append a real row; false when it is dependent on the rows so far (*implied then
  // gets the value the fixed ones give it).
  bool AppendRow(const SparseRow& row, double value, double* implied);
  void RecomputeForward();  // h_ from q after a value change
  void TruncateRows(int m);

  struct Watched {
    bool active = false;
    int component = -1;
    int part = -1;
    Complex kappa, constant;
    SparseRow row[2];
    Eigen::VectorXd z[2];  // N^-1 c
    double s[2] = {0.0, 0.0}, g[2] = {0.0, 0.0};
    std::vector<double> w[2];  // L^-1 C N^-1 c, one entry per row of C
  };
  void ExtendWatched(Watched* watched, int row) const;

  const SeamlessSystem& system_;
  double scale_;
  Eigen::VectorXd y0_;  // scale * N^-1 r
  std::vector<Fixed> fixed_;
  std::vector<int> anchor_of_component_;  // index into fixed_, or -1
  std::vector<SparseRow> rows_;
  std::vector<double> values_;          // d' per row
  std::vector<double> g_;               // c_i . y0
  std::vector<std::vector<double>> L_;  // S = L L^T, row i has i + 1 entries
  std::vector<double> h_;               // L^-1 (g - d')
  std::vector<Watched> watched_;
};

}  // namespace ipvf

#endif  // IPVF_INTEGRATE_FIXED_VALUE_SOLVER_H_
