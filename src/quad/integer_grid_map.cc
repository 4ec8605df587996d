#include "quad/integer_grid_map.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace ipvf {
namespace {

using Complex = std::complex<double>;

Complex RoundGaussian(Complex z) { return {std::round(z.real()), std::round(z.imag())}; }

double Fraction(Complex z) { return std::abs(z - RoundGaussian(z)); }

// Disjoint sets over seam edges: two seam edges that share an endpoint with the same pair of
// cut-mesh copies lie on one cut arc and carry the same translation.
int Find(std::vector<int>* parent, int i) {
  while ((*parent)[i] != i) i = (*parent)[i] = (*parent)[(*parent)[i]];
  return i;
}

// What the rounding makes integer: a seam arc's translation (index of one of its seam edges)
// or one copy of a singular vertex.
struct Candidate {
  bool translation = false;
  int index = -1;
};

Complex Value(const Parameterization& p, const Candidate& c) {
  if (!c.translation) return p.uv[c.index];
  const SeamEdge& s = p.seams[c.index];
  return p.uv[s.g_side[0]] - PowI(s.shift) * p.uv[s.f_side[0]];
}

}  // namespace

IntegerGridMap ComputeIntegerGridMap(const TriMesh& mesh, const MeshGeometry& geometry,
                                     const FrameField& field, const IntegerGridOptions& options,
                                     const IntegrationResult* unscaled) {
  const auto start = std::chrono::steady_clock::now();
  IntegerGridMap out;
  if (!(options.batch_fraction > 0.0 && options.batch_fraction <= 1.0)) {
    out.error = "integer grid: batch_fraction must be in (0, 1]";
    return out;
  }
  // Scale from the unscaled parameterization: g = UV length per unit of 3D length (RMS).
  IntegrationResult computed;
  if (!unscaled) {
    computed = IntegrateField(mesh, geometry, field);
    ++out.solves;
  }
  const IntegrationResult& unit = unscaled ? *unscaled : computed;
  if (!unit.ok) {
    out.error = unit.error;
    return out;
  }
  double uv_area = 0.0, area = 0.0;
  for (size_t f = 0; f < unit.param.corner.size(); ++f) {
    const auto& c = unit.param.corner[f];
    const Complex a = unit.param.uv[c[1]] - unit.param.uv[c[0]];
    const Complex b = unit.param.uv[c[2]] - unit.param.uv[c[0]];
    uv_area += 0.5 * std::abs(a.real() * b.imag() - a.imag() * b.real());
    area += geometry.face_area[f];
  }
  if (!(uv_area > 0.0)) {
    out.error = "integer grid: the parameterization has zero area";
    return out;
  }
  const double g = std::sqrt(uv_area / area);
  if (options.target_quads > 0) {
    out.scale = std::sqrt(static_cast<double>(options.target_quads) / uv_area);
  } else if (options.quad_size > 0.0) {
    out.scale = 1.0 / (g * options.quad_size * geometry.mean_edge_length);
  } else {
    out.error = "integer grid: quad_size must be > 0 or target_quads given";
    return out;
  }
  out.quads_per_length = out.scale * g;

  // The scaled seamless map is the unit one times the scale: the least-squares problem is
  // linear in the field, its seam equalities are homogeneous and its gauge vertex sits at 0.
  IntegrationOptions base;
  base.scale = out.scale;
  out.seamless = unit;
  for (Complex& z : out.seamless.param.uv) z *= out.scale;
  FrameField& combed = out.seamless.param.combed;
  for (int f = 0; f < combed.num_faces(); ++f)
    combed.set(f, out.scale * combed.alpha(f), out.scale * combed.beta(f));
  const Parameterization& p0 = out.seamless.param;

  // Candidates: one seam edge per cut arc, every copy of every singular vertex.
  std::vector<int> parent(p0.seams.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::unordered_map<long long, int> by_copy_pair;
  const long long n = static_cast<long long>(p0.uv.size());
  for (size_t i = 0; i < p0.seams.size(); ++i)
    for (int j = 0; j < 2; ++j) {
      const long long a = p0.seams[i].f_side[j], b = p0.seams[i].g_side[j];
      const long long key = std::min(a, b) * n + std::max(a, b);
      auto [it, inserted] = by_copy_pair.emplace(key, static_cast<int>(i));
      if (!inserted) parent[Find(&parent, static_cast<int>(i))] = Find(&parent, it->second);
    }
  std::vector<Candidate> candidates;
  for (size_t i = 0; i < p0.seams.size(); ++i)
    if (Find(&parent, static_cast<int>(i)) == static_cast<int>(i))
      candidates.push_back({true, static_cast<int>(i)});
  out.integer_translations = static_cast<int>(candidates.size());
  std::vector<bool> singular(mesh.n_vertices(), false);
  for (int v : out.seamless.singularities.vertex) singular[v] = true;
  for (size_t c = 0; c < p0.vertex_of.size(); ++c)
    if (singular[p0.vertex_of[c]]) candidates.push_back({false, static_cast<int>(c)});
  out.integer_vertices = static_cast<int>(candidates.size()) - out.integer_translations;

  // Greedy rounding: fix the nearest-to-integer batch, re-solve, repeat. Singular vertices
  // come first: a seam arc that ends at a singularity has t = (1 - i^k) psi(singularity), so
  // an integer singular vertex makes that translation integer, while an integer t first may
  // force the vertex to a half-integer point; the translations left afterwards are those of
  // arcs between boundaries or around handles, which nothing else constrains.
  // One greedy pass; candidates marked in `first` are fixed before all others of their phase.
  // *failed gets the candidates left non-integer (no integer value of theirs has a solution
  // once the earlier ones are fixed), *alternatives the count rounded to a farther point.
  //
  // Flips (the "keeping flips at zero where possible"): when a batch adds flipped
  // faces, its members are fixed one at a time instead, each to the nearest of the four
  // integer points around its value that adds no flip (nearest first; if all four add flips,
  // the one with the fewest). A batch that contradicts earlier fixes (no solution) goes the
  // same way, and a member with no feasible value is left non-integer.
  auto flips = [&](const IntegrationResult& r) {
    return options.avoid_flips ? MeasureParameterization(mesh, geometry, r.param).flipped_faces : 0;
  };
  // The flip check costs up to 4 solves per quantity where batches add flips; on meshes where
  // flips cannot be avoided that is most of them, in every pass (demosthenes at quad size 2,
  // uncapped: over 12 minutes instead of 80 s). Its solves are capped at the number of
  // quantities over the whole rounding; past that, batches are kept as they come.
  long flip_budget = static_cast<long>(candidates.size());
  auto greedy = [&](const std::vector<bool>& first, IntegrationResult* result,
                    std::vector<bool>* failed, int* alternatives) {
    IntegrationOptions io = base;
    IntegrationResult current = out.seamless;
    int current_flips = flips(current);
    failed->assign(candidates.size(), false);
    *alternatives = 0;
    std::vector<bool> done(candidates.size(), false);
    auto fix = [](IntegrationOptions* o, const Candidate& c, Complex value) {
      (c.translation ? o->fixed_translations : o->fixed_vertices).emplace_back(c.index, value);
    };
    for (int phase = 0; phase < 2; ++phase) {
      const bool translations = phase == 1;
      size_t remaining = 0;
      for (size_t k = 0; k < candidates.size(); ++k)
        remaining += !done[k] && candidates[k].translation == translations;
      while (remaining > 0) {
        std::vector<std::pair<double, size_t>> order;
        for (size_t k = 0; k < candidates.size(); ++k)
          if (!done[k] && candidates[k].translation == translations)
            order.emplace_back(
                Fraction(Value(current.param, candidates[k])) - (first[k] ? 10.0 : 0.0), k);
        std::sort(order.begin(), order.end());
        size_t batch =
            std::max<size_t>(1, static_cast<size_t>(std::ceil(options.batch_fraction *
                                                              static_cast<double>(remaining))));
        // Values already integer (implied by earlier fixes, e.g. the other copies of a
        // singular vertex) are fixed with the batch at no cost.
        while (batch < order.size() && std::abs(order[batch].first) < 1e-9) ++batch;
        IntegrationOptions trial = io;
        for (size_t b = 0; b < batch; ++b) {
          const Candidate& c = candidates[order[b].second];
          fix(&trial, c, RoundGaussian(Value(current.param, c)));
          done[order[b].second] = true;
        }
        remaining -= batch;
        IntegrationResult next = IntegrateField(mesh, geometry, field, trial);
        ++out.solves;
        const int next_flips = next.ok && flip_budget > 0 ? flips(next) : 0;
        if (next.ok && next_flips <= current_flips) {
          io = std::move(trial);
          current = std::move(next);
          current_flips = next_flips;
          continue;
        }
        // One at a time, each to its best integer point.
        for (size_t b = 0; b < batch; ++b) {
          const Candidate& c = candidates[order[b].second];
          const Complex z = Value(current.param, c);
          std::vector<Complex> values;
          const bool check = options.avoid_flips && flip_budget > 0;
          if (Fraction(z) < 1e-9 || !check) {
            values.push_back(RoundGaussian(z));
          } else {
            const double u0 = std::floor(z.real()), v0 = std::floor(z.imag());
            for (int du = 0; du < 2; ++du)
              for (int dv = 0; dv < 2; ++dv) values.emplace_back(u0 + du, v0 + dv);
            std::sort(values.begin(), values.end(),
                      [&](Complex x, Complex y) { return std::abs(x - z) < std::abs(y - z); });
          }
          bool found = false;
          int best_flips = 0;
          size_t best_value = 0;
          IntegrationOptions best_io;
          IntegrationResult best;
          for (size_t i = 0; i < values.size(); ++i) {
            IntegrationOptions o = io;
            fix(&o, c, values[i]);
            IntegrationResult r = IntegrateField(mesh, geometry, field, o);
            ++out.solves;
            flip_budget -= check;
            if (!r.ok) continue;
            const int f = check ? flips(r) : 0;
            if (!found || f < best_flips) {
              found = true;
              best_flips = f;
              best_value = i;
              best_io = std::move(o);
              best = std::move(r);
            }
            if (best_flips <= current_flips) break;
          }
          if (!found) {
            (*failed)[order[b].second] = true;
            continue;
          }
          *alternatives += best_value > 0;
          io = std::move(best_io);
          current = std::move(best);
          current_flips = best_flips;
        }
      }
    }
    *result = std::move(current);
  };

  // Up to four passes: a candidate left non-integer goes first in the next pass (its value
  // is then free when it is fixed); the pass with the fewest non-integer quantities, then the
  // fewest flips, is kept.
  std::vector<bool> first(candidates.size(), false), failed;
  IntegrationResult current;
  out.not_integer = -1;
  int best_flips = 0;
  for (int pass = 0; pass < 4; ++pass) {
    IntegrationResult result;
    int alternatives = 0;
    greedy(first, &result, &failed, &alternatives);
    const int left = static_cast<int>(std::count(failed.begin(), failed.end(), true));
    const int result_flips = MeasureParameterization(mesh, geometry, result.param).flipped_faces;
    if (out.not_integer < 0 || left < out.not_integer ||
        (left == out.not_integer && result_flips < best_flips)) {
      out.not_integer = left;
      best_flips = result_flips;
      out.alternative_roundings = alternatives;
      current = std::move(result);
    }
    if (left == 0) break;
    for (size_t k = 0; k < failed.size(); ++k)
      if (failed[k]) first[k] = true;
    ++out.passes;
  }
  out.rounded = std::move(current);
  for (const Candidate& c : candidates)
    out.max_integer_residual =
        std::max(out.max_integer_residual, Fraction(Value(out.rounded.param, c)));
  out.seamless_measures = MeasureParameterization(mesh, geometry, out.seamless.param);
  out.rounded_measures = MeasureParameterization(mesh, geometry, out.rounded.param);
  // Corner changes up to one translation per component (a translated grid is the same grid).
  std::vector<int> component;
  const int num_components = FaceComponents(mesh, &component);
  std::vector<Complex> shift(num_components, 0.0);
  std::vector<long> count(num_components, 0);
  auto change = [&](size_t f, int j) {
    return out.rounded.param.uv[out.rounded.param.corner[f][j]] - p0.uv[p0.corner[f][j]];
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
      out.corner_change_max = std::max(out.corner_change_max, d);
      ++corners;
    }
  out.corner_change_mean = corners ? sum / corners : 0.0;
  out.avoid_flips = options.avoid_flips;
  out.ok = true;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace ipvf
