#include "quad/integer_grid_map.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <numeric>
#include <unordered_map>
#include <vector>

#include "integrate/fixed_value_solver.h"
#include "quad/integer_relations.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;
using Quantity = FixedValueSolver::Quantity;
using Clock = std::chrono::steady_clock;

Complex RoundGaussian(Complex z) { return {std::round(z.real()), std::round(z.imag())}; }

double Fraction(Complex z) { return std::abs(z - RoundGaussian(z)); }

// Disjoint sets over seam edges: two seam edges that share an endpoint with the same pair of
// cut-mesh copies lie on one cut arc and carry the same translation.
int Find(std::vector<int>* parent, int i) {
  while ((*parent)[i] != i) i = (*parent)[i] = (*parent)[(*parent)[i]];
  return i;
}

// The quantities to make integer, in the order of the phases: 0 the free copies of singular
// vertices, 1 the free translations, 2 the ones that follow from those (integer_relations.h).
struct Candidates {
  std::vector<Quantity> quantity;
  std::vector<int> phase;
  int translations = 0, copies = 0, chains = 0, chain_pieces = 0;
  IntegerRelations relations;
  // Feature alignment: per aligned edge, its endpoints' copies in
  // one of its faces and the coordinate constant along it, fixed to zero difference first.
  std::vector<Quantity> alignments;
};

// The feature edges as iso-lines: per edge, the coordinate whose gradient is most
// perpendicular to it in one of its faces (u when grad u = alpha~ is, else v), skipped when
// the field is more than 25 degrees off the edge there. Per piece of a chain, the iso-value of
// its first aligned edge becomes a candidate (a real quantity: one coordinate of a copy); a new
// piece starts where the aligned coordinate changes (the field turns by a quarter along the
// chain: a corner of the map where the mesh has none, e.g. around a small round hole) or where
// consecutive aligned edges share no copy (a seam, or a skipped edge, between them). One
// candidate per chain left the later pieces iso-lines at non-integer values.
void AddAlignments(const TriMesh& mesh, const MeshGeometry& geometry, const Parameterization& p,
                   const std::vector<std::vector<int>>& chains, Candidates* out,
                   int* skipped_edges) {
  const double max_off = std::sin(25.0 * M_PI / 180.0);
  for (const std::vector<int>& chain : chains) {
    bool first = true;
    int last_part = -1, last_a = -1, last_b = -1;  // the previous aligned edge's
    for (int e : chain) {
      const auto eh = mesh.edge_handle(e);
      auto h = mesh.halfedge_handle(eh, 0);
      if (!mesh.face_handle(h).is_valid()) h = mesh.halfedge_handle(eh, 1);
      const int f = mesh.face_handle(h).idx();
      const int a = mesh.from_vertex_handle(h).idx(), b = mesh.to_vertex_handle(h).idx();
      int ca = -1, cb = -1, j = 0;
      for (const auto& vh : mesh.fv_range(mesh.face_handle(h))) {
        if (vh.idx() == a) ca = p.corner[f][j];
        if (vh.idx() == b) cb = p.corner[f][j];
        ++j;
      }
      const auto pa = mesh.point(mesh.vertex_handle(a)), pb = mesh.point(mesh.vertex_handle(b));
      const Complex edge =
          geometry.ToLocal(f, Eigen::Vector3d(pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]));
      const Complex alpha = p.combed.alpha(f), beta = p.combed.beta(f);
      const double off_u =
          std::abs((alpha * std::conj(edge)).real()) / (std::abs(alpha) * std::abs(edge));
      const double off_v =
          std::abs((beta * std::conj(edge)).real()) / (std::abs(beta) * std::abs(edge));
      const int part = off_u <= off_v ? 0 : 1;
      if (std::min(off_u, off_v) > max_off || ca < 0 || cb < 0) {
        ++*skipped_edges;
        continue;
      }
      out->alignments.push_back({false, cb, ca, part});
      const bool joined =
          part == last_part && (ca == last_a || ca == last_b || cb == last_a || cb == last_b);
      if (!joined) {
        out->quantity.push_back({false, ca, -1, part});
        out->phase.push_back(1);
        if (first) ++out->chains;
        ++out->chain_pieces;
        first = false;
      }
      last_part = part, last_a = ca, last_b = cb;
    }
  }
}

Candidates FindCandidates(const TriMesh& mesh, const Parameterization& p,
                          const Singularities& singularities) {
  Candidates out;
  std::vector<bool> singular(mesh.n_vertices(), false);
  for (int v : singularities.vertex) singular[v] = true;
  std::vector<bool> first_seen(mesh.n_vertices(), false);
  for (size_t c = 0; c < p.vertex_of.size(); ++c) {
    const int v = p.vertex_of[c];
    if (!singular[v]) continue;
    out.quantity.push_back({false, static_cast<int>(c)});
    out.phase.push_back(first_seen[v] ? 2 : 0);
    first_seen[v] = true;
    ++out.copies;
  }
  std::vector<int> parent(p.seams.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::unordered_map<long long, int> by_copy_pair;
  const long long n = static_cast<long long>(p.uv.size());
  for (size_t i = 0; i < p.seams.size(); ++i)
    for (int j = 0; j < 2; ++j) {
      const long long a = p.seams[i].f_side[j], b = p.seams[i].g_side[j];
      const long long key = std::min(a, b) * n + std::max(a, b);
      auto [it, inserted] = by_copy_pair.emplace(key, static_cast<int>(i));
      if (!inserted) parent[Find(&parent, static_cast<int>(i))] = Find(&parent, it->second);
    }
  std::vector<bool> representative(p.seams.size(), false);
  for (size_t i = 0; i < p.seams.size(); ++i)
    if (Find(&parent, static_cast<int>(i)) == static_cast<int>(i)) {
      representative[i] = true;
      out.quantity.push_back({true, static_cast<int>(i)});
      out.phase.push_back(1);
      ++out.translations;
    }
  std::vector<bool> integral(p.uv.size(), false), first_copy(p.uv.size(), false);
  for (size_t k = 0; k < out.quantity.size(); ++k)
    if (!out.quantity[k].translation) {
      integral[out.quantity[k].index] = true;
      first_copy[out.quantity[k].index] = out.phase[k] == 0;
    }
  out.relations = ComputeIntegerRelations(p, integral, first_copy, representative);
  for (size_t k = 0; k < out.quantity.size(); ++k) {
    const Quantity& q = out.quantity[k];
    const bool determined = q.translation ? out.relations.translation_determined[q.index]
                                          : out.relations.copy_determined[q.index];
    out.phase[k] = determined ? 2 : (q.translation ? 1 : 0);
  }
  return out;
}

// One greedy pass over the candidates: fix the nearest-to-integer batch, re-solve, repeat,
// phase by phase; candidates marked in `first` go before the others of their phase.
//
// Flips (keeping them at zero where possible): when a batch adds flipped faces, its members
// are fixed one at a time instead, each to the nearest of the integer points around its value
// that adds no flip (nearest first; if all add flips, the one with the fewest).
// Translations are watched (FixedValueSolver::Watch): a value that forces a translation not
// yet fixed off the integers is never taken, and a translation that the fixed values
// determine is not fixed again. A candidate determined at a non-integer value anyway is left
// so (*failed). Past the deadline, everything left is rounded to the nearest in one batch.
struct PassResult {
  std::vector<Complex> uv;
  std::vector<bool> failed;
  int alternatives = 0, rows = 0;
  int misaligned = 0;  // alignment edges the others contradicted (not imposed)
  bool time_limit_hit = false;
};

struct PassSettings {
  double scale = 1.0, batch_fraction = 0.125;
  bool avoid_flips = true, has_deadline = false;
  Clock::time_point deadline;
};

class GreedyPass {
 public:
  GreedyPass(const SeamlessSystem& system, const Candidates& candidates, const PassSettings& s)
      : p_(system.result().param),
        candidates_(candidates),
        settings_(s),
        solver_(system, s.scale),
        n_(candidates.quantity.size()),
        done_(n_, false),
        watch_(n_, -1) {
    out_.failed.assign(n_, false);
  }

  PassResult Run(const std::vector<bool>& first, int* solves) {
    solves_ = solves;
    for (const Quantity& q : candidates_.alignments)
      out_.misaligned += solver_.Fix(q, 0.0) == FixedValueSolver::Added::kContradicts;
    Solve(&out_.uv);
    flips_ = settings_.avoid_flips ? CountFlippedFaces(p_, out_.uv) : 0;
    for (int phase = 0; phase < 3; ++phase) {
      // With every relation resolved the free quantities take any integer values; otherwise,
      // and with feature alignment (which the relations do not know), the free translations and
      // the chains' iso-values are watched for values that force others off the integers.
      if (phase == 1 && (candidates_.relations.unresolved > 0 || !candidates_.alignments.empty()))
        for (size_t k = 0; k < n_; ++k)
          if (candidates_.phase[k] == 1) watch_[k] = solver_.Watch(candidates_.quantity[k]);
      while (true) {
        SettleDetermined();
        std::vector<std::pair<double, size_t>> order;
        for (size_t k = 0; k < n_; ++k)
          if (!done_[k] && candidates_.phase[k] == phase)
            order.emplace_back(Fraction(Value(k)) - (first[k] ? 10.0 : 0.0), k);
        if (order.empty()) break;
        std::sort(order.begin(), order.end());
        Batch(order);
      }
    }
    out_.rows = solver_.num_rows();
    return std::move(out_);
  }

 private:
  Complex Value(size_t k) const {
    return FixedValueSolver::Value(p_, out_.uv, candidates_.quantity[k]);
  }
  void Solve(std::vector<Complex>* uv) {
    solver_.Solve(uv);
    ++*solves_;
  }
  void Done(size_t k) {
    done_[k] = true;
    if (watch_[k] >= 0) solver_.Unwatch(watch_[k]), watch_[k] = -1;
  }
  // Watched candidates that the fixed values determine are done (failed when non-integer).
  void SettleDetermined() {
    Complex v;
    for (size_t k = 0; k < n_; ++k)
      if (!done_[k] && watch_[k] >= 0 && solver_.Determined(watch_[k], &v)) {
        out_.failed[k] = Fraction(v) > 1e-6;
        Done(k);
      }
  }
  // Whether the fixed values force a watched candidate not yet fixed off the integers.
  bool ForcesOff() const {
    Complex v;
    for (size_t k = 0; k < n_; ++k)
      if (!done_[k] && watch_[k] >= 0 && solver_.Determined(watch_[k], &v) && Fraction(v) > 1e-6)
        return true;
    return false;
  }

  void Batch(const std::vector<std::pair<double, size_t>>& order) {
    const bool late = settings_.has_deadline && Clock::now() > settings_.deadline;
    out_.time_limit_hit |= late;
    size_t remaining = order.size();
    size_t batch =
        late ? remaining
             : std::max<size_t>(
                   1, static_cast<size_t>(std::ceil(settings_.batch_fraction * remaining)));
    // Values already integer (implied by earlier fixes) go with the batch at no cost.
    while (batch < order.size() && std::abs(order[batch].first) < 1e-9) ++batch;
    const int mark = solver_.num_fixed();
    bool contradiction = false;
    for (size_t b = 0; b < batch; ++b) {
      const size_t k = order[b].second;
      Done(k);
      // A contradiction: determined by the earlier fixes (its value is then final) or by
      // others of this batch (redo the batch one at a time).
      contradiction |= solver_.Fix(candidates_.quantity[k], RoundGaussian(Value(k))) ==
                       FixedValueSolver::Added::kContradicts;
    }
    std::vector<Complex> next;
    Solve(&next);
    if (late) {
      for (size_t b = 0; b < batch; ++b) {
        const size_t k = order[b].second;
        out_.failed[k] =
            Fraction(FixedValueSolver::Value(p_, next, candidates_.quantity[k])) > 1e-6;
      }
      out_.uv.swap(next);
      return;
    }
    const int next_flips = settings_.avoid_flips ? CountFlippedFaces(p_, next) : 0;
    if (!contradiction && next_flips <= flips_ && !ForcesOff()) {
      out_.uv.swap(next);
      flips_ = next_flips;
      return;
    }
    solver_.Truncate(mark);
    for (size_t b = 0; b < batch; ++b) One(order[b].second);
  }

  // Fixes candidate k alone, to its best integer point.
  void One(size_t k) {
    const Quantity& q = candidates_.quantity[k];
    const Complex z = Value(k);
    // The integer points around z, nearest first: the four of the unit square; for a
    // translation the sixteen of the 4 x 4 block (a junction can require an even coordinate
    // sum, or both coordinates even). Without the flip check only the nearest one that
    // forces nothing off the integers is taken.
    std::vector<Complex> values;
    if (Fraction(z) < 1e-9 || (!settings_.avoid_flips && !q.translation)) {
      values.push_back(RoundGaussian(z));
    } else if (q.part >= 0) {  // a real quantity: the two integers around it
      values = {std::floor(z.real()), std::ceil(z.real())};
      if (std::abs(values[1] - z) < std::abs(values[0] - z)) std::swap(values[0], values[1]);
    } else {
      const int radius = q.translation ? 2 : 1;
      const double u0 = std::floor(z.real()), v0 = std::floor(z.imag());
      for (int du = 1 - radius; du <= radius; ++du)
        for (int dv = 1 - radius; dv <= radius; ++dv) values.emplace_back(u0 + du, v0 + dv);
      std::sort(values.begin(), values.end(),
                [&](Complex x, Complex y) { return std::abs(x - z) < std::abs(y - z); });
    }
    const auto added = solver_.Fix(q, values[0]);
    if (added == FixedValueSolver::Added::kContradicts) {
      out_.failed[k] = true;  // determined at a non-integer value
      return;
    }
    if (added == FixedValueSolver::Added::kImplied) return;
    const int index = solver_.num_fixed() - 1;
    int best = -1, best_flips = 0;
    std::vector<Complex> next, best_uv;
    for (size_t i = 0; i < values.size(); ++i) {
      if (i > 0) solver_.SetValue(index, values[i]);
      if (ForcesOff()) continue;
      Solve(&next);
      const int f = settings_.avoid_flips ? CountFlippedFaces(p_, next) : 0;
      if (best < 0 || f < best_flips) {
        best = static_cast<int>(i);
        best_flips = f;
        best_uv.swap(next);
      }
      if (best_flips <= flips_) break;
    }
    if (best < 0) {  // every value forces another translation off the integers
      best = 0;
      solver_.SetValue(index, values[0]);
      Solve(&best_uv);
      best_flips = settings_.avoid_flips ? CountFlippedFaces(p_, best_uv) : 0;
    } else {
      solver_.SetValue(index, values[best]);
    }
    out_.alternatives += best > 0;
    out_.uv.swap(best_uv);
    flips_ = best_flips;
  }

  const Parameterization& p_;
  const Candidates& candidates_;
  PassSettings settings_;
  FixedValueSolver solver_;
  size_t n_;
  std::vector<bool> done_;
  std::vector<int> watch_;
  PassResult out_;
  int flips_ = 0;
  int* solves_ = nullptr;
};

}  // namespace

namespace {

// The scale of the map from the unscaled parameterization (out->scale, quads_per_length): g =
// UV length per unit of 3D length (RMS). False with out->error set if no scale can be chosen.
bool ChooseScale(const MeshGeometry& geometry, const Parameterization& unit,
                 const IntegerGridOptions& options, IntegerGridMap* out) {
  double uv_area = 0.0, area = 0.0;
  for (size_t f = 0; f < unit.corner.size(); ++f) {
    const auto& c = unit.corner[f];
    const Complex a = unit.uv[c[1]] - unit.uv[c[0]];
    const Complex b = unit.uv[c[2]] - unit.uv[c[0]];
    uv_area += 0.5 * std::abs(a.real() * b.imag() - a.imag() * b.real());
    area += geometry.face_area[f];
  }
  if (!(uv_area > 0.0)) {
    out->error = "integer grid: the parameterization has zero area";
    return false;
  }
  if (options.surface_area > 0.0) area = options.surface_area;
  const double mean_edge =
      options.mean_edge_length > 0.0 ? options.mean_edge_length : geometry.mean_edge_length;
  const double g = std::sqrt(uv_area / area);
  if (options.target_quads > 0) {
    out->scale = std::sqrt(static_cast<double>(options.target_quads) / uv_area);
  } else if (options.quad_size > 0.0) {
    out->scale = 1.0 / (g * options.quad_size * mean_edge);
  } else {
    out->error = "integer grid: quad_size must be > 0 or target_quads given";
    return false;
  }
  out->scale *= options.scale_factor;
  out->scale_factor = options.scale_factor;
  out->quads_per_length = out->scale * g;
  return true;
}

// Up to four greedy passes: a candidate left non-integer goes first in the next pass (its value
// is then free when it is fixed); the pass with the fewest non-integer quantities, then the
// fewest flips, is kept and returned. Fills the passes' counts in `out`.
PassResult RoundInPasses(const SeamlessSystem& system, const Candidates& candidates,
                         const Parameterization& p0, const IntegerGridOptions& options,
                         Clock::time_point start, IntegerGridMap* out) {
  const bool has_deadline = options.time_limit_s > 0.0;
  const auto deadline =
      start + std::chrono::duration_cast<Clock::duration>(
                  std::chrono::duration<double>(has_deadline ? options.time_limit_s : 0.0));
  std::vector<bool> first(candidates.quantity.size(), false);
  PassResult best;
  out->not_integer = -1;
  int best_flips = 0;
  PassSettings settings;
  settings.scale = out->scale;
  settings.batch_fraction = options.batch_fraction;
  settings.avoid_flips = options.avoid_flips;
  settings.has_deadline = has_deadline;
  settings.deadline = deadline;
  for (int pass = 0; pass < 4; ++pass) {
    PassResult result = GreedyPass(system, candidates, settings).Run(first, &out->solves);
    const int left = static_cast<int>(std::count(result.failed.begin(), result.failed.end(), true));
    const int result_flips = CountFlippedFaces(p0, result.uv);
    out->time_limit_hit |= result.time_limit_hit;
    if (out->not_integer < 0 || left < out->not_integer ||
        (left == out->not_integer && result_flips < best_flips)) {
      out->not_integer = left;
      best_flips = result_flips;
      out->alternative_roundings = result.alternatives;
      out->constraint_rows = result.rows;
      out->unaligned_edges_contradicted = result.misaligned;
      best = std::move(result);
    }
    if (left == 0 || out->time_limit_hit) break;
    for (size_t k = 0; k < first.size(); ++k)
      if (best.failed[k]) first[k] = true;
    ++out->passes;
  }
  return best;
}

// How far the rounding moved the corners, up to one translation per component (a translated
// grid is the same grid): out->corner_change_mean and corner_change_max.
void MeasureCornerChange(const TriMesh& mesh, const Parameterization& p0, IntegerGridMap* out) {
  std::vector<int> component;
  const int num_components = FaceComponents(mesh, &component);
  std::vector<Complex> shift(num_components, 0.0);
  std::vector<long> count(num_components, 0);
  auto change = [&](size_t f, int j) {
    return out->rounded.param.uv[out->rounded.param.corner[f][j]] - p0.uv[p0.corner[f][j]];
  };
  for (size_t f = 0; f < p0.corner.size(); ++f)
    for (int j = 0; j < 3; ++j) shift[component[f]] += change(f, j), ++count[component[f]];
  for (int c = 0; c < num_components; ++c)
    if (count[c] > 0) shift[c] /= static_cast<double>(count[c]);
  double sum = 0.0;
  long corners = 0;
  for (size_t f = 0; f < p0.corner.size(); ++f)
    for (int j = 0; j < 3; ++j) {
      const double d = std::abs(change(f, j) - shift[component[f]]);
      sum += d;
      out->corner_change_max = std::max(out->corner_change_max, d);
      ++corners;
    }
  out->corner_change_mean = corners ? sum / corners : 0.0;
}

}  // namespace

IntegerGridMap ComputeIntegerGridMap(const TriMesh& mesh, const MeshGeometry& geometry,
                                     const FrameField& field, const IntegerGridOptions& options) {
  const auto start = Clock::now();
  IntegerGridMap out;
  if (!(options.batch_fraction > 0.0 && options.batch_fraction <= 1.0)) {
    out.error = "integer grid: batch_fraction must be in (0, 1]";
    return out;
  }
  // The integration as a reusable system: built and factorized once.
  const SeamlessSystem system(mesh, geometry, field);
  const IntegrationResult& unit = system.result();
  if (!unit.ok) {
    out.error = unit.error;
    return out;
  }
  if (!ChooseScale(geometry, unit.param, options, &out)) return out;

  // The scaled seamless map is the unit one times the scale: the least-squares problem is
  // linear in the field, its seam equalities are homogeneous and its gauge vertex sits at 0.
  out.seamless = unit;
  for (Complex& z : out.seamless.param.uv) z *= out.scale;
  FrameField& combed = out.seamless.param.combed;
  for (int f = 0; f < combed.num_faces(); ++f)
    combed.set(f, out.scale * combed.alpha(f), out.scale * combed.beta(f));
  const Parameterization& p0 = out.seamless.param;

  Candidates candidates = FindCandidates(mesh, p0, out.seamless.singularities);
  AddAlignments(mesh, geometry, p0, options.aligned_chains, &candidates, &out.unaligned_edges);
  out.aligned_edges = static_cast<int>(candidates.alignments.size());
  out.integer_chains = candidates.chains;
  out.integer_chain_pieces = candidates.chain_pieces;
  out.integer_translations = candidates.translations;
  out.integer_relations = candidates.relations.relations;
  out.unresolved_relations = candidates.relations.unresolved;
  out.integer_vertices = candidates.copies;

  PassResult best = RoundInPasses(system, candidates, p0, options, start, &out);
  out.rounded = out.seamless;
  out.rounded.param.uv = std::move(best.uv);
  for (const Quantity& q : candidates.quantity)
    out.max_integer_residual = std::max(
        out.max_integer_residual, Fraction(FixedValueSolver::Value(p0, out.rounded.param.uv, q)));
  if (options.repair_flips) {
    std::vector<bool> singular(mesh.n_vertices(), false);
    for (int v : out.rounded.singularities.vertex) singular[v] = true;
    out.flip_repair =
        RepairFlips(mesh, geometry, singular, FlipRepairOptions(), &out.rounded.param);
  }
  out.seamless_measures = MeasureParameterization(mesh, geometry, out.seamless.param);
  out.rounded_measures = MeasureParameterization(mesh, geometry, out.rounded.param);
  MeasureCornerChange(mesh, p0, &out);
  out.avoid_flips = options.avoid_flips;
  out.ok = true;
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

}  // namespace ipvf
