#include "quad/integer_relations.h"

#include <algorithm>
#include <cstdlib>
#include <tuple>
#include <utility>

#include "integrate/substitution_table.h"

namespace ipvf {
namespace {

// A Gaussian integer.
struct GaussianInt {
  long long re = 0, im = 0;
  bool zero() const { return re == 0 && im == 0; }
  long long norm() const { return re * re + im * im; }
};
GaussianInt operator+(GaussianInt a, GaussianInt b) { return {a.re + b.re, a.im + b.im}; }
GaussianInt operator*(GaussianInt a, GaussianInt b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
GaussianInt Negate(GaussianInt a) { return {-a.re, -a.im}; }
// b / a when a divides b in Z[i].
bool Divide(GaussianInt b, GaussianInt a, GaussianInt* q) {
  const long long n = a.norm();
  if (n == 0) return false;
  const long long re = b.re * a.re + b.im * a.im, im = b.im * a.re - b.re * a.im;  // b conj(a)
  if (re % n != 0 || im % n != 0) return false;
  *q = {re / n, im / n};
  return true;
}
GaussianInt PowerOfI(int k) {
  static const GaussianInt p[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  return p[((k % 4) + 4) % 4];
}
// Beyond this the relations are not the small ones the seams give: left unresolved.
constexpr long long kLargest = 1LL << 30;

using Table = SubstitutionTable<GaussianInt>;
using Row = Table::Row;

// Exact elimination over Z[i] (src/integrate/substitution_table.h keeps the expressions; the
// integration's Eliminator does the same over complex doubles).
class GaussianEliminator {
 public:
  explicit GaussianEliminator(int num_variables) : table_(num_variables) {}

  // The row with every eliminated variable replaced by its expression; false on overflow.
  bool Reduce(const Row& row, Row* out) const {
    *out = table_.Reduce(row);
    out->erase(
        std::remove_if(out->begin(), out->end(), [](const auto& t) { return t.second.zero(); }),
        out->end());
    for (const auto& t : *out)
      if (std::llabs(t.second.re) > kLargest || std::llabs(t.second.im) > kLargest) return false;
    return true;
  }

  // Eliminates `pivot` from the (reduced) row; its coefficient must divide all others.
  void Eliminate(const Row& row, int pivot) {
    GaussianInt a;
    for (const auto& [w, c] : row)
      if (w == pivot) a = c;
    Row e;
    for (const auto& [w, c] : row) {
      if (w == pivot) continue;
      GaussianInt q;
      Divide(c, a, &q);
      e.emplace_back(w, Negate(q));
    }
    table_.Eliminate(pivot, std::move(e));
  }

  bool eliminated(int var) const { return table_.eliminated(var); }

 private:
  Table table_;
};

}  // namespace

IntegerRelations ComputeIntegerRelations(const Parameterization& param,
                                         const std::vector<bool>& integral_copy,
                                         const std::vector<bool>& preferred_free_copy,
                                         const std::vector<bool>& preferred_free_translation) {
  const int num_copies = static_cast<int>(param.uv.size());
  const int num_seams = static_cast<int>(param.seams.size());
  IntegerRelations out;
  out.copy_determined.assign(num_copies, false);
  out.translation_determined.assign(num_seams, false);
  GaussianEliminator eliminator(num_copies + num_seams);
  auto integral = [&](int var) { return var >= num_copies || integral_copy[var]; };

  // Stage 1: eliminate the real copies (pivots with a unit coefficient keep the expressions in
  // Z[i]); rows left with integer quantities only are the relations among them.
  std::vector<Row> relations;
  Row reduced;
  for (int i = 0; i < num_seams; ++i) {
    const SeamEdge& s = param.seams[i];
    for (int j = 0; j < 2; ++j) {
      // psi_g - i^k psi_f - t = 0
      const Row row = {{s.g_side[j], {1, 0}},
                       {s.f_side[j], Negate(PowerOfI(s.shift))},
                       {num_copies + i, {-1, 0}}};
      if (!eliminator.Reduce(row, &reduced)) {
        ++out.unresolved;
        continue;
      }
      if (reduced.empty()) continue;
      int pivot = -1;
      bool has_real = false;
      for (const auto& [w, c] : reduced) {
        if (integral(w)) continue;
        has_real = true;
        if (c.norm() == 1) {
          pivot = w;
          break;
        }
      }
      if (pivot >= 0) {
        eliminator.Eliminate(reduced, pivot);
      } else if (has_real) {
        ++out.unresolved;  // a real copy with no unit coefficient: not expected from seams
      } else {
        relations.push_back(reduced);
      }
    }
  }

  // Stage 2: in each relation, eliminate the quantity whose coefficient divides all others,
  // translations before copies, the preferred free ones last, small coefficients first.
  out.relations = static_cast<int>(relations.size());
  for (const Row& relation : relations) {
    if (!eliminator.Reduce(relation, &reduced)) {
      ++out.unresolved;
      continue;
    }
    if (reduced.empty()) continue;
    std::vector<std::tuple<int, long long, int>> order;  // (priority, norm, variable)
    for (const auto& [w, c] : reduced) {
      const bool translation = w >= num_copies;
      const bool preferred =
          translation ? preferred_free_translation[w - num_copies] : preferred_free_copy[w];
      order.emplace_back((translation ? 0 : 2) + (preferred ? 1 : 0), c.norm(), w);
    }
    std::sort(order.begin(), order.end());
    int pivot = -1;
    for (const auto& [priority, norm, w] : order) {
      GaussianInt a;
      for (const auto& t : reduced)
        if (t.first == w) a = t.second;
      bool divides_all = true;
      for (const auto& [v, c] : reduced) {
        GaussianInt q;
        if (v != w && !Divide(c, a, &q)) divides_all = false;
      }
      if (divides_all) {
        pivot = w;
        break;
      }
    }
    if (pivot < 0) {
      ++out.unresolved;
      continue;
    }
    eliminator.Eliminate(reduced, pivot);
  }
  for (int c = 0; c < num_copies; ++c)
    out.copy_determined[c] = integral_copy[c] && eliminator.eliminated(c);
  for (int i = 0; i < num_seams; ++i)
    out.translation_determined[i] = eliminator.eliminated(num_copies + i);
  return out;
}

}  // namespace ipvf
