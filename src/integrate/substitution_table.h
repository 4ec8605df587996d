// The bookkeeping of an exact elimination of linear equalities sum_j c_j x_j = 0 with eager
// substitution: every eliminated variable is kept as a combination of the variables still
// free, and when a variable is eliminated its expression is substituted at once into every
// expression that used it, so expressions only ever refer to free variables.
//
// Shared by the seamless integration's elimination of the seam equalities (complex doubles,
// src/integrate/seamless_integration.cc) and the integer relations between rounded
// quantities (Gaussian integers, src/quad/integer_relations.cc); each keeps its own choice of
// pivot and its own test for a vanishing coefficient. Coefficient needs + and *.
#ifndef IPVF_INTEGRATE_SUBSTITUTION_TABLE_H_
#define IPVF_INTEGRATE_SUBSTITUTION_TABLE_H_

#include <utility>
#include <vector>

namespace ipvf {

template <typename Coefficient>
class SubstitutionTable {
 public:
  using Term = std::pair<int, Coefficient>;  // variable, coefficient
  using Row = std::vector<Term>;

  explicit SubstitutionTable(int num_variables)
      : expr_(num_variables), eliminated_(num_variables, false), users_(num_variables) {}

  // Adds c to var's coefficient in *row (appending the term if var is not there yet).
  static void Accumulate(Row* row, int var, const Coefficient& c) {
    for (auto& t : *row)
      if (t.first == var) {
        t.second = t.second + c;
        return;
      }
    row->emplace_back(var, c);
  }

  // `row` with every eliminated variable replaced by its expression, like terms summed (terms
  // whose coefficients cancel are kept: the caller decides what vanishes).
  Row Reduce(const Row& row) const {
    Row out;
    for (const auto& [var, c] : row) {
      if (!eliminated_[var]) {
        Accumulate(&out, var, c);
      } else {
        for (const auto& [w, d] : expr_[var]) Accumulate(&out, w, c * d);
      }
    }
    return out;
  }

  // Records pivot = expression (in free variables only, pivot not among them) and substitutes
  // it into every expression that used the pivot.
  void Eliminate(int pivot, Row expression) {
    eliminated_[pivot] = true;
    expr_[pivot] = std::move(expression);
    for (int x : users_[pivot]) Substitute(x, pivot);
    users_[pivot].clear();
    for (const auto& t : expr_[pivot]) users_[t.first].push_back(pivot);
  }

  bool eliminated(int var) const { return eliminated_[var]; }
  const Row& expression(int var) const { return expr_[var]; }

 private:
  // Replaces the (now eliminated) variable p in x's expression by p's expression.
  void Substitute(int x, int p) {
    Row& ex = expr_[x];
    Coefficient c{};
    bool found = false;
    for (size_t i = 0; i < ex.size(); ++i)
      if (ex[i].first == p) {
        c = ex[i].second;
        ex.erase(ex.begin() + static_cast<long>(i));
        found = true;
        break;
      }
    if (!found) return;
    for (const auto& [w, d] : expr_[p]) {
      Accumulate(&ex, w, c * d);
      users_[w].push_back(x);
    }
  }

  std::vector<Row> expr_;
  std::vector<bool> eliminated_;
  std::vector<std::vector<int>> users_;
};

}  // namespace ipvf

#endif  // IPVF_INTEGRATE_SUBSTITUTION_TABLE_H_
