// ipvf_batch: ipvf over every mesh of a folder, each in its own process, with a summary.
//   ipvf_batch --input_dir=DIR --output_dir=OUT [--flagfile=F] [--jobs=N] [--resume]
//              [--per_mesh_timeout_s=S] [--shard=K/N] [--render]
//   ipvf_batch --merge=OUT1,OUT2,... --output_dir=OUT
// Meshes: *.obj, *.off, *.ply, *.stl in DIR, in name order, each with an optional sidecar of
// the same stem: <name>.ffield (Myles et al. 2014 reference field, read as iso-line
// directions), <name>.rawfield (a start field), or <name>.constraints (ipvf constraints).
// --flagfile is not read by ipvf_batch itself: it is passed on to every ipvf run.
// Writes OUT/<name>/ as ipvf does, plus OUT/<name>/batch_status.json, and OUT/summary.csv,
// OUT/summary.md. A mesh that fails, crashes or times out never stops the batch.
#include <gflags/gflags.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "pipeline/run_pipeline.h"
#include "render/render_results.h"
#include "report/batch_summary.h"
#include "tools/flag_help.h"
#include "util/atomic_file.h"

DEFINE_string(input_dir, "", "Folder of meshes (.obj, .off, .ply, .stl) with optional sidecars.");
DEFINE_string(output_dir, "", "Folder for the per-mesh results and the summary.");
DEFINE_int32(jobs, 1, "Meshes solved at the same time (each ipvf in its own process).");
DEFINE_bool(resume, false, "Skip meshes whose batch_status.json exists (finished earlier).");
DEFINE_double(per_mesh_timeout_s, 0, "Kill a mesh's run after this many seconds (0 = no limit).");
DEFINE_string(shard, "", "K/N: only the meshes whose index in name order is K mod N (0 <= K < N).");
DEFINE_string(merge, "",
              "OUT1,OUT2,...: merge finished batch folders into --output_dir's summary.");
DEFINE_string(ipvf, "", "The ipvf binary (default: next to ipvf_batch).");
DEFINE_bool(render, false,
            "Run ipvf with --render (pictures per mesh) and put each mesh's thumbnail in "
            "summary.md.");
DEFINE_int32(render_size, 400, "--render: pixels per 3D view of the per-mesh pictures.");

namespace fs = std::filesystem;

namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "ipvf_batch: %s\n", message.c_str());
  return 1;
}

struct Job {
  ipvf::BatchMesh mesh;
  pid_t pid = -1;
  std::chrono::steady_clock::time_point start;
};

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<ipvf::BatchMesh> FindMeshes(const std::string& dir) {
  std::vector<ipvf::BatchMesh> meshes;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = Lower(entry.path().extension().string());
    if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl") continue;
    ipvf::BatchMesh m;
    m.name = entry.path().stem().string();
    m.path = fs::absolute(entry.path()).string();
    for (const char* side : {".ffield", ".rawfield", ".constraints"}) {
      const fs::path p = entry.path().parent_path() / (m.name + side);
      if (fs::exists(p)) {
        m.sidecar = fs::absolute(p).string();
        break;
      }
    }
    meshes.push_back(m);
  }
  std::sort(meshes.begin(), meshes.end(),
            [](const ipvf::BatchMesh& a, const ipvf::BatchMesh& b) { return a.name < b.name; });
  return meshes;
}

std::vector<std::string> IpvfArguments(const std::string& binary, const ipvf::BatchMesh& m,
                                       const std::string& out, const std::string& flagfile) {
  std::vector<std::string> args = {binary, "--mesh=" + m.path, "--output_dir=" + out, "--quiet"};
  if (!flagfile.empty()) args.push_back("--flagfile=" + flagfile);
  if (FLAGS_render) {
    args.push_back("--render");
    args.push_back("--render_size=" + std::to_string(FLAGS_render_size));
  }
  const std::string ext = fs::path(m.sidecar).extension().string();
  if (ext == ".ffield") {
    args.push_back("--init_field=" + m.sidecar);
    args.push_back("--init_field_convention=isoline");
  } else if (ext == ".rawfield") {
    args.push_back("--init_field=" + m.sidecar);
  } else if (ext == ".constraints") {
    args.push_back("--constraints=" + m.sidecar);
  }
  return args;
}

pid_t Launch(const std::vector<std::string>& args, const std::string& log_path) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  // Child: its own process group (so a timeout kills it whole), output to the log.
  setpgid(0, 0);
  FILE* log = std::fopen(log_path.c_str(), "w");
  if (log != nullptr) {
    dup2(fileno(log), STDOUT_FILENO);
    dup2(fileno(log), STDERR_FILENO);
  }
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  std::fprintf(stderr, "ipvf_batch: cannot run %s: %s\n", argv[0], std::strerror(errno));
  _exit(127);
}

std::string Hms(double seconds) {
  const long s = std::lround(seconds);
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buffer;
}

// --merge: the summary of several batch output folders (e.g. the shards of a cluster run).
int Merge() {
  std::vector<std::string> dirs;
  for (size_t start = 0; start <= FLAGS_merge.size();) {
    const size_t comma = std::min(FLAGS_merge.find(',', start), FLAGS_merge.size());
    if (comma > start) dirs.push_back(FLAGS_merge.substr(start, comma - start));
    start = comma + 1;
  }
  std::vector<ipvf::BatchRow> rows;
  for (const std::string& d : dirs) {
    if (!fs::is_directory(d)) return Fail(d + ": not a batch output folder");
    for (const auto& entry : fs::directory_iterator(d))
      if (entry.is_directory() && fs::exists(entry.path() / "batch_status.json"))
        rows.push_back(ipvf::ReadBatchRow(entry.path().string()));
  }
  std::error_code ec;
  fs::create_directories(FLAGS_output_dir, ec);
  std::string error;
  if (!ipvf::WriteBatchSummary(FLAGS_output_dir, rows, &error)) return Fail(error);
  std::printf("ipvf_batch: merged %zu meshes from %zu folders into %s/summary.md\n", rows.size(),
              dirs.size(), FLAGS_output_dir.c_str());
  return 0;
}

// What a finished ipvf process's wait status and resource usage say about its mesh.
ipvf::BatchStatus StatusOf(int status, const struct rusage& usage, double seconds) {
  ipvf::BatchStatus s;
  s.seconds = seconds;
  s.peak_memory_mb = usage.ru_maxrss / 1024.0;
  if (WIFEXITED(status)) {
    s.exit_code = WEXITSTATUS(status);
    s.status = ipvf::ExitCodeName(s.exit_code);
  } else {
    const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    const bool timed_out =
        sig == SIGKILL && FLAGS_per_mesh_timeout_s > 0 && s.seconds >= FLAGS_per_mesh_timeout_s;
    s.exit_code = -sig;
    s.status = timed_out ? "timeout" : std::string("crashed (signal ") + strsignal(sig) + ")";
  }
  return s;
}

// Runs ipvf on every mesh of `todo`, FLAGS_jobs at a time, each with its timeout; writes each
// mesh's batch_status.json and prints a progress line as it finishes.
void RunJobs(const std::vector<ipvf::BatchMesh>& todo, const std::string& binary,
             const std::string& flagfile) {
  const auto batch_start = std::chrono::steady_clock::now();
  std::error_code ec;
  std::vector<Job> running;
  size_t next = 0, done = 0;
  double finished_seconds = 0.0;
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < FLAGS_jobs) {
      Job job;
      job.mesh = todo[next++];
      const fs::path out = fs::path(FLAGS_output_dir) / job.mesh.name;
      fs::remove(out / "batch_status.json", ec);
      fs::create_directories(out, ec);
      job.start = std::chrono::steady_clock::now();
      job.pid = Launch(IpvfArguments(binary, job.mesh, out.string(), flagfile),
                       (out / "ipvf.log").string());
      running.push_back(job);
    }
    int status = 0;
    struct rusage usage;
    const pid_t pid = wait4(-1, &status, WNOHANG, &usage);
    const auto now = std::chrono::steady_clock::now();
    if (pid <= 0) {
      for (Job& job : running) {  // timeouts
        const double elapsed = std::chrono::duration<double>(now - job.start).count();
        if (FLAGS_per_mesh_timeout_s > 0 && elapsed > FLAGS_per_mesh_timeout_s && job.pid > 0)
          kill(-job.pid, SIGKILL);
      }
      usleep(50 * 1000);
      continue;
    }
    auto it =
        std::find_if(running.begin(), running.end(), [&](const Job& j) { return j.pid == pid; });
    if (it == running.end()) continue;
    const ipvf::BatchStatus s =
        StatusOf(status, usage, std::chrono::duration<double>(now - it->start).count());
    const fs::path out = fs::path(FLAGS_output_dir) / it->mesh.name;
    std::string error;
    if (!ipvf::WriteBatchStatus(out.string(), it->mesh, s, &error))
      std::fprintf(stderr, "ipvf_batch: %s\n", error.c_str());
    ++done;
    finished_seconds += s.seconds;
    const double elapsed = std::chrono::duration<double>(now - batch_start).count();
    const double eta = (todo.size() - done) * (finished_seconds / done) / FLAGS_jobs;
    std::printf("ipvf_batch: [%zu/%zu] %s: %s in %.1fs, %.0f MB  (elapsed %s, ETA %s)\n", done,
                todo.size(), it->mesh.name.c_str(), s.status.c_str(), s.seconds, s.peak_memory_mb,
                Hms(elapsed).c_str(), Hms(eta).c_str());
    std::fflush(stdout);
    running.erase(it);
  }
}

// --flagfile belongs to the ipvf runs: taken out of argv before gflags sees it.
std::string TakeFlagFile(int* argc, char** argv) {
  std::string flagfile;
  int kept = 0;
  for (int i = 0; i < *argc; ++i) {
    if (std::strncmp(argv[i], "--flagfile=", 11) == 0) {
      flagfile = argv[i] + 11;
    } else {
      argv[kept++] = argv[i];
    }
  }
  *argc = kept;
  return flagfile;
}

// What a batch run needs, checked from the flags; false with one line naming the flag.
struct BatchPlan {
  std::string flagfile, binary;
  std::vector<ipvf::BatchMesh> meshes;  // of this shard
};
bool PlanFromFlags(std::string flagfile, BatchPlan* plan, std::string* error) {
  auto fail = [&](const std::string& message) {
    *error = message;
    return false;
  };
  if (FLAGS_input_dir.empty()) return fail("--input_dir is required");
  if (!fs::is_directory(FLAGS_input_dir)) return fail(FLAGS_input_dir + ": no such folder");
  if (FLAGS_jobs < 1) return fail("--jobs must be >= 1 (got " + std::to_string(FLAGS_jobs) + ")");
  ipvf::RenderOptions render;
  if (!ipvf::MakeRenderOptions(FLAGS_render_size, "", &render, error)) return false;
  if (FLAGS_per_mesh_timeout_s < 0 || !std::isfinite(FLAGS_per_mesh_timeout_s))
    return fail("--per_mesh_timeout_s must be >= 0");
  if (!flagfile.empty() && !fs::is_regular_file(flagfile))
    return fail(flagfile + ": no such flag file");
  if (!flagfile.empty()) flagfile = fs::absolute(flagfile).string();
  plan->flagfile = flagfile;
  int shard_k = 0, shard_n = 1;
  if (!FLAGS_shard.empty()) {
    char slash = 0;
    if (std::sscanf(FLAGS_shard.c_str(), "%d%c%d", &shard_k, &slash, &shard_n) != 3 ||
        slash != '/' || shard_n < 1 || shard_k < 0 || shard_k >= shard_n)
      return fail("--shard must be K/N with 0 <= K < N (got '" + FLAGS_shard + "')");
  }
  plan->binary = FLAGS_ipvf;
  if (plan->binary.empty())
    plan->binary = (fs::canonical("/proc/self/exe").parent_path() / "ipvf").string();
  if (access(plan->binary.c_str(), X_OK) != 0)
    return fail(plan->binary + ": ipvf binary not found (--ipvf)");
  const std::vector<ipvf::BatchMesh> all = FindMeshes(FLAGS_input_dir);
  for (size_t i = 0; i < all.size(); ++i)
    if (static_cast<int>(i % shard_n) == shard_k) plan->meshes.push_back(all[i]);
  if (plan->meshes.empty())
    return fail(FLAGS_input_dir + ": no meshes (.obj, .off, .ply, .stl) in this shard");
  std::error_code ec;
  fs::create_directories(FLAGS_output_dir, ec);
  if (ec) return fail(FLAGS_output_dir + ": cannot create (" + ec.message() + ")");
  return true;
}

// The meshes to run: all, or with --resume those without a batch_status.json yet.
std::vector<ipvf::BatchMesh> ToDo(const std::vector<ipvf::BatchMesh>& meshes) {
  std::vector<ipvf::BatchMesh> todo;
  int skipped = 0;
  for (const auto& m : meshes) {
    if (FLAGS_resume && fs::exists(fs::path(FLAGS_output_dir) / m.name / "batch_status.json")) {
      ++skipped;
      continue;
    }
    todo.push_back(m);
  }
  std::printf("ipvf_batch: %zu meshes (%d already finished), %d job(s)\n", todo.size(), skipped,
              FLAGS_jobs);
  std::fflush(stdout);
  return todo;
}

// summary.md and summary.csv over every finished mesh, and the closing line.
int Summarize(const std::vector<ipvf::BatchMesh>& meshes) {
  std::vector<ipvf::BatchRow> rows;
  for (const auto& m : meshes)
    if (fs::exists(fs::path(FLAGS_output_dir) / m.name / "batch_status.json"))
      rows.push_back(ipvf::ReadBatchRow((fs::path(FLAGS_output_dir) / m.name).string()));
  std::string error;
  if (!ipvf::WriteBatchSummary(FLAGS_output_dir, rows, &error)) return Fail(error);
  int ok = 0;
  std::vector<std::string> statuses;
  for (const auto& r : rows) {
    ok += ipvf::MetStoppingTest(r.status);
    statuses.push_back(r.status);
  }
  std::printf("ipvf_batch: %d of %zu meshes met the stopping test (%s); summary in %s\n", ok,
              rows.size(), ipvf::StatusCounts(statuses).c_str(),
              (fs::absolute(FLAGS_output_dir) / "summary.md").lexically_normal().c_str());
  return 0;
}

const char kUsage[] =
    "ipvf_batch: ipvf over a folder of meshes\n"
    "  ipvf_batch --input_dir=DIR --output_dir=OUT [--flagfile=F] [--jobs=N] [--resume]\n"
    "             [--per_mesh_timeout_s=S] [--shard=K/N]\n"
    "  ipvf_batch --merge=OUT1,OUT2,... --output_dir=OUT";

}  // namespace

int main(int argc, char** argv) {
  const std::string flagfile = TakeFlagFile(&argc, argv);
  gflags::SetUsageMessage(kUsage);
  if (ipvf::ParseFlagsWithHelp(&argc, &argv, "tools/ipvf_batch.cc", kUsage,
                               {{"Batch",
                                 {"input_dir", "output_dir", "jobs", "resume", "per_mesh_timeout_s",
                                  "shard", "merge", "ipvf"}},
                                {"Pictures", {"render", "render_size"}}}))
    return 0;
  if (argc > 1) return Fail(std::string("unexpected argument '") + argv[1] + "'");
  if (FLAGS_output_dir.empty()) return Fail("--output_dir is required");
  if (!FLAGS_merge.empty()) return Merge();
  BatchPlan plan;
  std::string error;
  if (!PlanFromFlags(flagfile, &plan, &error)) return Fail(error);
  RunJobs(ToDo(plan.meshes), plan.binary, plan.flagfile);
  return Summarize(plan.meshes);
}
