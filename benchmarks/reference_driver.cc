// Runs the authors' public implementation of "Integrable PolyVector Fields" (Diamanti et al.
// 2015; libigl's igl::integrable_polyvector_fields, the solver path of its tutorial 510) on one
// problem with the paper's parameters, and stops it with ipvf's curl test, for
// benchmarks/reference_side_by_side.sh:
//   reference_driver --mesh=M.obj|M.off --b=B.dmat --bc=BC.dmat --out=FIELD.rawfield
//                    [--max_iterations=200] [--batch=5] [--stop_curl=1e-3] [--barrier_s=0.5]
//                    [--w_smooth=1] [--smooth_decay=0.5] [--w_curl=3.1623] [--w_quotient=10]
//                    [--w_barrier=1e-3] [--w_close_free=1e-3] [--w_close_constrained=10]
//                    [--gamma=0.1] [--verbose]
// B is #b by 1 face ids, BC #b by 6 gradient vectors (alpha, beta; world coordinates), both
// vectors constrained (libigl's constraint level 2).
//
// Not part of ipvf's CMake build, and no libigl code is copied here: the script compiles this
// file outside the repository against an unmodified libigl checkout (header-only use):
//   g++ -O3 -DNDEBUG -std=c++17 -I/usr/include/eigen3 -I<libigl>/include reference_driver.cc
// The calls follow tutorial/510_Integrable/main.cpp: n_polyvector (initial field),
// integrable_polyvector_fields_precompute, then integrable_polyvector_fields_solve in batches.
// The tutorial's post-processing (matchings, cuts, Poisson) is not used: ipvf judges the field
// (and polyvector_field_matchings.cpp has an aliasing bug with Eigen 3.4, see the reference's
// README).
//
// Output (stdout): one line per batch, `batch iterations=N seconds=S max_curl=C` (S: solver wall
// seconds so far, initial field and precompute included), then one key=value line
//   iterations= solve_seconds= cpu_seconds= curl_seconds= curl_cpu_seconds= init_seconds=
//   precompute_seconds= max_curl= met=0/1
// solve_* covers n_polyvector + precompute + the Gauss-Newton batches (wall; cpu_seconds is the
// process CPU time over the same span); curl_* the curl checks between batches, timed apart.
// The library's own per-iteration printf lines are sent to /dev/null unless --verbose.
// Errors in the input: one line on stderr, exit code 1.
#include <fcntl.h>
#include <igl/integrable_polyvector_fields.h>
#include <igl/n_polyvector.h>
#include <igl/readDMAT.h>
#include <igl/readOBJ.h>
#include <igl/readOFF.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

namespace {

// Each weight below is an energy weight (the multiplier of a squared residual in E, Eq. 16). The
// library's RJ() (integrable_polyvector_fields.cpp) returns E = r^T r and scales each residual
// by sqrt(weight), except PolyCurl: see w_curl.
struct Options {
  std::string mesh, b_path, bc_path, out_path;
  // Gauss-Newton iterations in total (the cap of the field-quality measurements).
  int max_iterations = 200;
  int batch = 5;            // iterations per solve call (params.numIter; the tutorial's 5)
  double stop_curl = 1e-3;  // stop when the largest relative curl is below this (<= 0: never)
  // Paper §5 "Parameters and smoothness dampening": w_s = 1, w_p = 10, w_q = 10, w_b = 0.001,
  // s = 0.5, w_r = 1e-3, w_cn = 10; w_s halved every 5 iterations.
  double w_smooth = 1.0;      // params.wSmooth (residual x sqrt(w): energy weight 1)
  double smooth_decay = 0.5;  // params.wSmooth *= this after each batch of `batch` iterations.
                              // The library never reads params.redFactor_wsmooth: the tutorial's
                              // key_down('A') multiplies wSmooth by it (0.8) after each
                              // 5-iteration solve call; the paper halves it every 5 iterations.
  // params.wCurl. RJ() calls RJ_Curl(sol2D, wCurl, wCurl^2, ...), which multiplies the Δc2
  // residual (d_a^2 + d_b^2 differences, the degree-2 coefficient) by wCurl and the Δc0 residual
  // (d_a^2 d_b^2 differences) by wCurl^2; in E = r^T r the energy weights are wCurl^2 on Δc2 and
  // wCurl^4 on Δc0. Eq. 19 weights Δc2 by w_p = 10 and Δc0 by w_p^2 = 100, so wCurl = sqrt(10):
  // energy weights 10 and 100 (the library's default wCurl = 10 gives 100 and 10^4,
  // docs/paper_notes.md item 9).
  double w_curl = std::sqrt(10.0);
  double w_quotient = 10.0;  // params.wQuotCurl, residual x sqrt(w): energy weight w_q = 10
  double w_barrier = 1e-3;   // params.wBarrier, residual x sqrt(w): w_b = 0.001 (library: 0.1)
  double barrier_s = 0.5;    // params.sBarrier, s of Eq. 22 on Im(beta conj(alpha)) (library: 0.9)
  // params.wCloseUnconstrained / wCloseConstrained, residual x sqrt(w). Eq. 23: w_r = 1e-3 on free
  // faces (the library anchors them to the previous iterate, as Eq. 23's z^prev), w_cn = 10 on
  // constrained faces (anchored to the initial field's values there, i.e. the constraints;
  // library default 100).
  double w_close_free = 1e-3;
  double w_close_constrained = 10.0;
  // params.gamma, the line search's step; it persists across iterations and calls (halved until
  // the energy falls, doubled after an immediate success), as the paper describes, which starts
  // it at 1 (§5 "Optimization"). The library's first value 0.1 is kept: on bumpy pc20, 1 gives
  // the same 95 iterations and 28 singularities instead of 30.
  double gamma = 0.1;
  bool verbose = false;  // keep the library's own printf lines
};

bool ParseDouble(const std::string& text, double* value) {
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(*value);
}

bool ParseInt(const std::string& text, int* value) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  *value = static_cast<int>(v);
  return !text.empty() && *end == '\0' && v >= 0 && v < (1L << 30);
}

// --name=value arguments only (and --verbose).
bool ParseArgs(int argc, char** argv, Options* o, std::string* error) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--verbose") {
      o->verbose = true;
      continue;
    }
    const size_t eq = arg.find('=');
    if (arg.compare(0, 2, "--") != 0 || eq == std::string::npos) {
      *error = "expected --name=value, got '" + arg + "'";
      return false;
    }
    const std::string name = arg.substr(2, eq - 2), value = arg.substr(eq + 1);
    std::string* text = name == "mesh"  ? &o->mesh
                        : name == "b"   ? &o->b_path
                        : name == "bc"  ? &o->bc_path
                        : name == "out" ? &o->out_path
                                        : nullptr;
    double* number = name == "stop_curl"             ? &o->stop_curl
                     : name == "barrier_s"           ? &o->barrier_s
                     : name == "w_smooth"            ? &o->w_smooth
                     : name == "smooth_decay"        ? &o->smooth_decay
                     : name == "w_curl"              ? &o->w_curl
                     : name == "w_quotient"          ? &o->w_quotient
                     : name == "w_barrier"           ? &o->w_barrier
                     : name == "w_close_free"        ? &o->w_close_free
                     : name == "w_close_constrained" ? &o->w_close_constrained
                     : name == "gamma"               ? &o->gamma
                                                     : nullptr;
    int* count = name == "max_iterations" ? &o->max_iterations
                 : name == "batch"        ? &o->batch
                                          : nullptr;
    if (text != nullptr) {
      *text = value;
    } else if (number != nullptr) {
      if (!ParseDouble(value, number)) {
        *error = "--" + name + ": not a finite number: '" + value + "'";
        return false;
      }
    } else if (count != nullptr) {
      if (!ParseInt(value, count)) {
        *error = "--" + name + ": not a non-negative integer: '" + value + "'";
        return false;
      }
    } else {
      *error = "unknown flag --" + name;
      return false;
    }
  }
  if (o->mesh.empty() || o->b_path.empty() || o->bc_path.empty() || o->out_path.empty()) {
    *error = "--mesh, --b, --bc and --out are required";
    return false;
  }
  if (o->batch < 1) {
    *error = "--batch must be at least 1";
    return false;
  }
  if (!(o->barrier_s > 0.0)) {
    *error = "--barrier_s must be positive";
    return false;
  }
  return true;
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  std::string tail = s.substr(s.size() - suffix.size());
  std::transform(tail.begin(), tail.end(), tail.begin(), ::tolower);
  return tail == suffix;
}

bool ReadMesh(const std::string& path, Eigen::MatrixXd* V, Eigen::MatrixXi* F, std::string* error) {
  bool ok = false;
  if (EndsWith(path, ".off")) {
    ok = igl::readOFF(path, *V, *F);
  } else if (EndsWith(path, ".obj")) {
    ok = igl::readOBJ(path, *V, *F);
  } else {
    *error = path + ": not an .off or .obj file";
    return false;
  }
  if (!ok || V->rows() == 0 || F->rows() == 0 || F->cols() != 3) {
    *error = path + ": could not read a triangle mesh";
    return false;
  }
  return true;
}

// B: #b by 1 face ids (integers in range, each once); BC: #b by 6.
bool ReadConstraints(const Options& o, int num_faces, Eigen::VectorXi* b, Eigen::MatrixXd* bc,
                     std::string* error) {
  Eigen::MatrixXd b_values;
  if (!igl::readDMAT(o.b_path, b_values) || b_values.cols() != 1) {
    *error = o.b_path + ": expected a #b by 1 DMAT of face ids";
    return false;
  }
  if (!igl::readDMAT(o.bc_path, *bc) || bc->cols() != 6 || bc->rows() != b_values.rows()) {
    *error = o.bc_path + ": expected a " + std::to_string(b_values.rows()) + " by 6 DMAT";
    return false;
  }
  std::vector<bool> seen(num_faces, false);
  b->resize(b_values.rows());
  for (int i = 0; i < b_values.rows(); ++i) {
    const double id = b_values(i, 0);
    if (!(id >= 0 && id < num_faces && id == std::floor(id)) || seen[static_cast<int>(id)]) {
      *error = o.b_path + ": entry " + std::to_string(i) + " is not a new face id in [0, " +
               std::to_string(num_faces) + ")";
      return false;
    }
    seen[static_cast<int>(id)] = true;
    (*b)[i] = static_cast<int>(id);
  }
  return true;
}

// An interior edge: faces f and g, vertices v0 -> v1.
struct Edge {
  int f, g, v0, v1;
};

// Edges shared by exactly two faces (manifold interior edges), found by sorting the faces'
// corner pairs; boundary and non-manifold edges are left out.
std::vector<Edge> InteriorEdges(const Eigen::MatrixXi& F) {
  std::vector<std::array<int, 3>> halves;  // (min vertex, max vertex, face)
  halves.reserve(3 * F.rows());
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), c = F(f, (k + 1) % 3);
      halves.push_back({std::min(a, c), std::max(a, c), f});
    }
  std::sort(halves.begin(), halves.end());
  std::vector<Edge> edges;
  for (size_t i = 0; i < halves.size();) {
    size_t j = i;
    while (j < halves.size() && halves[j][0] == halves[i][0] && halves[j][1] == halves[i][1]) ++j;
    if (j - i == 2) edges.push_back({halves[i][2], halves[i + 1][2], halves[i][0], halves[i][1]});
    i = j;
  }
  return edges;
}

// The largest order-preserving curl over the interior edges that do not join two constrained
// faces, relative to the field's mean vector length, as ipvf defines it
// (src/field/curl_measure.h): for edge e (unit 3-D vector) between faces f and g, the minimum
// over the 4 cyclic shifts k of v_g = (alpha_g, beta_g, -alpha_g, -beta_g) of
// max(|<alpha_f - v_g[k], e>|, |<beta_f - v_g[k+1], e>|), divided by the mean of |alpha| and
// |beta| over all faces. `field` is #F by 6 (alpha, beta) in world coordinates.
double MaxRelativeCurl(const Eigen::MatrixXd& V, const std::vector<Edge>& edges,
                       const std::vector<bool>& constrained, const Eigen::MatrixXd& field) {
  double length_sum = 0.0;
  for (int f = 0; f < field.rows(); ++f)
    length_sum += field.row(f).segment<3>(0).norm() + field.row(f).segment<3>(3).norm();
  const double mean_length = length_sum / (2.0 * field.rows());
  double max_curl = 0.0;
  for (const Edge& edge : edges) {
    if (constrained[edge.f] && constrained[edge.g]) continue;
    const Eigen::RowVector3d e = (V.row(edge.v1) - V.row(edge.v0)).normalized();
    const double xf[2] = {field.row(edge.f).segment<3>(0).dot(e),
                          field.row(edge.f).segment<3>(3).dot(e)};
    const double ag = field.row(edge.g).segment<3>(0).dot(e);
    const double bg = field.row(edge.g).segment<3>(3).dot(e);
    const double xg[4] = {ag, bg, -ag, -bg};
    double best = INFINITY;
    for (int k = 0; k < 4; ++k)
      best = std::min(best, std::max(std::fabs(xf[0] - xg[k]), std::fabs(xf[1] - xg[(k + 1) % 4])));
    max_curl = std::max(max_curl, best);
  }
  return mean_length > 0.0 ? max_curl / mean_length : max_curl;
}

// Directional .rawfield, N = 4: `4 #F`, then per face alpha, beta, -alpha, -beta (world
// coordinates, gradient convention), as ipvf reads it (src/field/field_io.h).
bool WriteRawField(const std::string& path, const Eigen::MatrixXd& field, std::string* error) {
  FILE* out = std::fopen(path.c_str(), "w");
  if (out == nullptr) {
    *error = path + ": cannot write";
    return false;
  }
  std::fprintf(out, "4 %ld\n", static_cast<long>(field.rows()));
  for (int f = 0; f < field.rows(); ++f) {
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 3; ++c) {
        const double sign = k < 2 ? 1.0 : -1.0;
        std::fprintf(out, "%.17g%c", sign * field(f, 3 * (k % 2) + c),
                     (k == 3 && c == 2) ? '\n' : ' ');
      }
  }
  const bool ok = std::fclose(out) == 0;
  if (!ok) *error = path + ": write failed";
  return ok;
}

// Wall and process CPU seconds.
struct Clock {
  double wall = 0.0, cpu = 0.0;
  static Clock Now() {
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    Clock c;
    c.wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    c.cpu = ts.tv_sec + 1e-9 * ts.tv_nsec;
    return c;
  }
};

// Accumulates the wall and CPU time of the spans between Start() and Stop().
struct Stopwatch {
  double wall = 0.0, cpu = 0.0;
  Clock start;
  void Start() { start = Clock::Now(); }
  void Stop() {
    const Clock now = Clock::Now();
    wall += now.wall - start.wall;
    cpu += now.cpu - start.cpu;
  }
};

// While alive, the process's stdout goes to /dev/null (the library prints one line per
// iteration); does nothing when `active` is false.
class StdoutSilencer {
 public:
  explicit StdoutSilencer(bool active) {
    if (!active) return;
    std::fflush(stdout);
    saved_ = dup(STDOUT_FILENO);
    const int null_fd = open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null_fd >= 0) dup2(null_fd, STDOUT_FILENO);
    if (null_fd >= 0) close(null_fd);
  }
  ~StdoutSilencer() {
    if (saved_ < 0) return;
    std::fflush(stdout);
    dup2(saved_, STDOUT_FILENO);
    close(saved_);
  }
  StdoutSilencer(const StdoutSilencer&) = delete;
  StdoutSilencer& operator=(const StdoutSilencer&) = delete;

 private:
  int saved_ = -1;
};

igl::integrable_polyvector_fields_parameters PaperParameters(const Options& o) {
  igl::integrable_polyvector_fields_parameters params;  // library defaults, then:
  params.numIter = o.batch;
  params.wSmooth = o.w_smooth;
  params.redFactor_wsmooth = o.smooth_decay;  // applied by us between calls, as the tutorial
  params.wCurl = o.w_curl;
  params.wQuotCurl = o.w_quotient;
  params.wBarrier = o.w_barrier;
  params.sBarrier = o.barrier_s;
  params.wCloseUnconstrained = o.w_close_free;
  params.wCloseConstrained = o.w_close_constrained;
  params.gamma = o.gamma;
  return params;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::string error;
  Eigen::MatrixXd V, bc;
  Eigen::MatrixXi F;
  Eigen::VectorXi b;
  if (!ParseArgs(argc, argv, &o, &error) || !ReadMesh(o.mesh, &V, &F, &error) ||
      !ReadConstraints(o, static_cast<int>(F.rows()), &b, &bc, &error)) {
    std::fprintf(stderr, "reference_driver: %s\n", error.c_str());
    return 1;
  }
  std::vector<bool> constrained(F.rows(), false);
  for (int i = 0; i < b.size(); ++i) constrained[b[i]] = true;
  const std::vector<Edge> edges = InteriorEdges(F);
  const Eigen::VectorXi level = Eigen::VectorXi::Constant(b.size(), 2);  // both vectors
  igl::integrable_polyvector_fields_parameters params = PaperParameters(o);

  Stopwatch solve, curl_check;
  Eigen::MatrixXd field;  // #F by 6: alpha, beta (world, gradient convention)
  igl::IntegrableFieldSolverData<Eigen::MatrixXd, Eigen::MatrixXi, Eigen::MatrixXd, Eigen::MatrixXd>
      data;
  solve.Start();
  {
    StdoutSilencer quiet(!o.verbose);
    igl::n_polyvector(V, F, b, bc, field);  // tutorial 510: the initial field
  }
  solve.Stop();
  const double init_seconds = solve.wall;
  solve.Start();
  igl::integrable_polyvector_fields_precompute(V, F, b, bc, level, field, data);
  solve.Stop();
  const double precompute_seconds = solve.wall - init_seconds;

  curl_check.Start();
  double max_curl = MaxRelativeCurl(V, edges, constrained, field);
  curl_check.Stop();
  std::printf("batch iterations=0 seconds=%.3f max_curl=%.4g\n", solve.wall, max_curl);
  std::fflush(stdout);

  int iterations = 0;
  const auto met = [&] { return o.stop_curl > 0.0 && max_curl < o.stop_curl; };
  while (iterations < o.max_iterations && !met()) {
    // The last batch may be shorter so that --max_iterations is exact. A call can also end
    // early when the line search fails ("Converged"); it is counted as a full batch.
    params.numIter = std::min(o.batch, o.max_iterations - iterations);
    solve.Start();
    {
      StdoutSilencer quiet(!o.verbose);
      // The first call puts the vectors in counter-clockwise order (tutorial: iter == 0).
      igl::integrable_polyvector_fields_solve(data, params, field, iterations == 0);
    }
    solve.Stop();
    iterations += params.numIter;
    params.wSmooth *= params.redFactor_wsmooth;
    curl_check.Start();
    max_curl = MaxRelativeCurl(V, edges, constrained, field);
    curl_check.Stop();
    std::printf("batch iterations=%d seconds=%.3f max_curl=%.4g\n", iterations, solve.wall,
                max_curl);
    std::fflush(stdout);
  }
  if (!WriteRawField(o.out_path, field, &error)) {
    std::fprintf(stderr, "reference_driver: %s\n", error.c_str());
    return 1;
  }
  std::printf(
      "iterations=%d solve_seconds=%.3f cpu_seconds=%.3f curl_seconds=%.3f "
      "curl_cpu_seconds=%.3f init_seconds=%.3f precompute_seconds=%.3f max_curl=%.4g met=%d\n",
      iterations, solve.wall, solve.cpu, curl_check.wall, curl_check.cpu, init_seconds,
      precompute_seconds, max_curl, met() ? 1 : 0);
  return 0;
}
