// Batch bookkeeping: one batch_status.json per mesh folder (how its ipvf process ended), and
// the batch summary (summary.csv, summary.md) built from those and each mesh's report.json,
// with the aggregate statistics the paper reports (§6 "Benchmark and timings": success count,
// mean / median / max time, the fraction under four minutes).
#ifndef IPVF_REPORT_BATCH_SUMMARY_H_
#define IPVF_REPORT_BATCH_SUMMARY_H_

#include <string>
#include <vector>

namespace ipvf {

struct BatchMesh {
  std::string name;     // file stem
  std::string path;     // the mesh
  std::string sidecar;  // .ffield, .rawfield or .constraints of the same stem, or ""
};

struct BatchStatus {
  // ExitCodeName of ipvf's exit code (ok, bad input, solver fault, not converged, time limit,
  // quad defects, failed), or timeout, crashed (signal ...)
  std::string status;
  int exit_code = 0;  // ipvf's, or -signal
  double seconds = 0.0;
  double peak_memory_mb = 0.0;  // the process's maximum resident set size
};

bool WriteBatchStatus(const std::string& mesh_dir, const BatchMesh& mesh, const BatchStatus& status,
                      std::string* error);

struct BatchRow {
  std::string name, status, input;
  double seconds = 0.0, peak_memory_mb = 0.0;
  bool has_report = false;
  long faces = 0;
  int iterations = 0, flips = -1, singularities = -1;
  double poisson_mean = -1.0, poisson_max = -1.0;
  std::string thumbnail;  // mesh_dir/thumbnail.png when ipvf ran with --render, else ""
};

// Whether a mesh with this status met the field's stopping test: ok, and the quad outcomes
// that come after it (time limit, quad defects: ExitCode in src/pipeline/run_pipeline.h).
bool MetStoppingTest(const std::string& status);
// "ok 18, quad defects 2": how many meshes have each status, in the order first seen.
std::string StatusCounts(const std::vector<std::string>& statuses);

// Reads mesh_dir/batch_status.json and, when present, mesh_dir/report.json.
BatchRow ReadBatchRow(const std::string& mesh_dir);

// Writes out_dir/summary.csv and out_dir/summary.md (atomically). When a row has a thumbnail,
// summary.md gets a picture column (an <img> with a path relative to out_dir).
bool WriteBatchSummary(const std::string& out_dir, std::vector<BatchRow> rows, std::string* error);

}  // namespace ipvf

#endif  // IPVF_REPORT_BATCH_SUMMARY_H_
