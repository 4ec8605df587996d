// The floor under one Gauss-Newton iteration: a bare CHOLMOD supernodal factorization of the
// normal matrix J^T J of ipvf's own problem (the initial field's Jacobian), formed once as a
// symmetric matrix (as Ceres' SPARSE_NORMAL_CHOLESKY does before it calls CHOLMOD), analyzed
// once and factorized --repeats times.
//   factorization_floor --mesh=M [--repeats=5] [--ordering=amd|nesdis]
// Prints one markdown table row: faces, unknowns, nnz(J), forming J^T J s, analyze s,
// factorize s (median), solve s (median), nnz(L).
#include <cholmod.h>
#include <gflags/gflags.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "ceres/crs_matrix.h"
#include "pipeline/field_pipeline.h"
#include "solve/problem_builder.h"
#include "util/blas_threads.h"

DEFINE_string(mesh, "", "Input mesh.");
DEFINE_int32(repeats, 5, "Factorizations to time (median reported).");
DEFINE_string(ordering, "amd",
              "amd (CHOLMOD's default, as Ceres uses), nesdis (CHOLMOD's nested dissection) or "
              "metis (METIS_NodeND).");
DEFINE_string(relax, "",
              "Supernode relaxation nrelax0,nrelax1,nrelax2,zrelax0,zrelax1,zrelax2 (empty: "
              "CHOLMOD's defaults 4,16,48,0.8,0.1,0.05; 'none' = 0,0,0,0,0,0: only fundamental "
              "supernodes, no explicit zeros).");
DEFINE_bool(header, false, "Print the table header first.");
DEFINE_int32(blas_threads, 1, "OpenBLAS threads (0 = OpenBLAS default).");

namespace {
double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  ipvf::SetBlasThreads(FLAGS_blas_threads);
  ipvf::FieldInputs inputs;
  inputs.mesh_path = FLAGS_mesh;
  ipvf::FieldRun run;
  std::string error;
  if (!ipvf::PrepareField(inputs, &run, &error)) {
    std::fprintf(stderr, "factorization_floor: %s\n", error.c_str());
    return 1;
  }
  ipvf::FrameField field = run.initial.field;
  ipvf::SolverOptions options;
  ipvf::IntegrableFieldProblem problem(run.input.geometry, run.initial.solve_constraints, options,
                                       &field);
  ceres::CRSMatrix J;
  problem.problem().Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &J);

  cholmod_common common;
  cholmod_start(&common);
  common.supernodal = CHOLMOD_SUPERNODAL;
  if (FLAGS_ordering == "nesdis" || FLAGS_ordering == "metis") {
    common.nmethods = 1;
    common.method[0].ordering = FLAGS_ordering == "nesdis" ? CHOLMOD_NESDIS : CHOLMOD_METIS;
  } else {
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_AMD;
  }
  if (!FLAGS_relax.empty()) {
    double r[6] = {0, 0, 0, 0, 0, 0};
    if (FLAGS_relax != "none" && std::sscanf(FLAGS_relax.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &r[0],
                                             &r[1], &r[2], &r[3], &r[4], &r[5]) != 6) {
      std::fprintf(stderr, "factorization_floor: --relax needs 6 numbers or 'none'\n");
      return 1;
    }
    for (int k = 0; k < 3; ++k) {
      common.nrelax[k] = static_cast<size_t>(r[k]);
      common.zrelax[k] = r[3 + k];
    }
  }
  // J is m x n in CRS; its arrays are J^T (n x m) in CSC, the form CHOLMOD factors as A A^T.
  cholmod_sparse At;
  At.nrow = J.num_cols;
  At.ncol = J.num_rows;
  At.nzmax = J.values.size();
  At.p = J.rows.data();
  At.i = J.cols.data();
  At.x = J.values.data();
  At.z = nullptr;
  At.nz = nullptr;
  At.stype = 0;
  At.itype = CHOLMOD_INT;
  At.xtype = CHOLMOD_REAL;
  At.dtype = CHOLMOD_DOUBLE;
  At.sorted = 1;
  At.packed = 1;

  // N = J^T J as a symmetric matrix (upper triangle), as Ceres forms it before CHOLMOD.
  const double tn = Now();
  cholmod_sparse* full = cholmod_aat(&At, nullptr, 0, 1, &common);
  cholmod_sparse* N = cholmod_copy(full, 1, 1, &common);
  cholmod_free_sparse(&full, &common);
  const double form_normal = Now() - tn;
  const double t0 = Now();
  cholmod_factor* L = cholmod_analyze(N, &common);
  const double analyze = Now() - t0;
  std::vector<double> factor_times, solve_times;
  cholmod_dense* b = cholmod_ones(J.num_cols, 1, CHOLMOD_REAL, &common);
  for (int r = 0; r < FLAGS_repeats; ++r) {
    const double t1 = Now();
    cholmod_factorize(N, L, &common);
    factor_times.push_back(Now() - t1);
    const double t2 = Now();
    cholmod_dense* x = cholmod_solve(CHOLMOD_A, L, b, &common);
    solve_times.push_back(Now() - t2);
    cholmod_free_dense(&x, &common);
  }
  const double nnz_l = common.lnz;
  if (common.status != CHOLMOD_OK)
    std::fprintf(stderr, "factorization_floor: CHOLMOD status %d\n", common.status);
  if (FLAGS_header)
    std::printf(
        "| mesh | faces | unknowns | nnz(J) | ordering | J^T J s | analyze s | factorize s | solve "
        "s | nnz(L) | factor values MB | relax |\n"
        "|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---|\n");
  // The supernodal factor stores xsize values (nnz(L) plus the explicit zeros of relaxed
  // supernodes) and ssize row indices.
  const double factor_mb = (L->xsize * sizeof(double) + L->ssize * sizeof(int)) / 1e6;
  std::printf("| %s | %zu | %d | %zu | %s | %.3f | %.3f | %.3f | %.3f | %.3g | %.1f | %s |\n",
              FLAGS_mesh.c_str(), run.input.mesh.n_faces(), J.num_cols, J.values.size(),
              FLAGS_ordering.c_str(), form_normal, analyze, Median(factor_times),
              Median(solve_times), nnz_l, factor_mb,
              FLAGS_relax.empty() ? "default" : FLAGS_relax.c_str());
  cholmod_free_dense(&b, &common);
  cholmod_free_factor(&L, &common);
  cholmod_free_sparse(&N, &common);
  cholmod_finish(&common);
  return 0;
}
