#include "report/batch_summary.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "util/atomic_file.h"

namespace ipvf {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

bool ReadJsonFile(const fs::path& path, json* j) {
  std::ifstream in(path);
  if (!in) return false;
  *j = json::parse(in, nullptr, /*allow_exceptions=*/false);
  return !j->is_discarded();
}

std::string Csv(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string Number(double v, const char* format) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, v);
  return buffer;
}

}  // namespace

bool WriteBatchStatus(const std::string& mesh_dir, const BatchMesh& mesh, const BatchStatus& status,
                      std::string* error) {
  const json j = {{"mesh", mesh.path},         {"input", mesh.sidecar},
                  {"status", status.status},   {"exit_code", status.exit_code},
                  {"seconds", status.seconds}, {"peak_memory_mb", status.peak_memory_mb}};
  return WriteFileAtomically((fs::path(mesh_dir) / "batch_status.json").string(), j.dump(2) + "\n",
                             error);
}

BatchRow ReadBatchRow(const std::string& mesh_dir) {
  BatchRow row;
  row.name = fs::path(mesh_dir).filename().string();
  json status, report;
  if (ReadJsonFile(fs::path(mesh_dir) / "batch_status.json", &status)) {
    row.status = status.value("status", "");
    row.seconds = status.value("seconds", 0.0);
    row.peak_memory_mb = status.value("peak_memory_mb", 0.0);
    row.input = fs::path(status.value("input", "")).filename().string();
  }
  if (fs::is_regular_file(fs::path(mesh_dir) / "thumbnail.png"))
    row.thumbnail = (fs::path(mesh_dir) / "thumbnail.png").string();
  if (ReadJsonFile(fs::path(mesh_dir) / "report.json", &report) && report.contains("integration")) {
    row.has_report = true;
    row.faces = report["mesh"].value("faces", 0L);
    row.iterations = report["result"].value("iterations", 0);
    const json& i = report["integration"];
    row.flips = i.value("flipped_faces", -1);
    row.singularities = i.value("singularities", -1);
    row.poisson_mean = i.value("poisson_mean", -1.0);
    row.poisson_max = i.value("poisson_max", -1.0);
  }
  return row;
}

bool WriteBatchSummary(const std::string& out_dir, std::vector<BatchRow> rows, std::string* error) {
  std::sort(rows.begin(), rows.end(),
            [](const BatchRow& a, const BatchRow& b) { return a.name < b.name; });
  std::string csv =
      "mesh,faces,input,status,iterations,seconds,peak_memory_mb,flips,poisson_mean,poisson_max,"
      "singularities\n";
  const bool pictures =
      std::any_of(rows.begin(), rows.end(), [](const BatchRow& r) { return !r.thumbnail.empty(); });
  std::string md =
      "| mesh | faces | input | status | iterations | seconds | peak MB | flips | Poisson mean | "
      "Poisson max | singularities |" +
      std::string(pictures ? " picture |" : "") +
      "\n|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|" + (pictures ? "---|" : "") + "\n";
  std::vector<double> times;
  int ok = 0;
  std::vector<std::string> statuses;
  for (const BatchRow& r : rows) {
    const std::string faces = r.has_report ? std::to_string(r.faces) : "";
    const std::string it = r.has_report ? std::to_string(r.iterations) : "";
    const std::string flips = r.has_report ? std::to_string(r.flips) : "";
    const std::string pm = r.has_report ? Number(r.poisson_mean, "%.3e") : "";
    const std::string px = r.has_report ? Number(r.poisson_max, "%.3e") : "";
    const std::string sg = r.has_report ? std::to_string(r.singularities) : "";
    csv += Csv(r.name) + "," + faces + "," + Csv(r.input) + "," + Csv(r.status) + "," + it + "," +
           Number(r.seconds, "%.2f") + "," + Number(r.peak_memory_mb, "%.1f") + "," + flips + "," +
           pm + "," + px + "," + sg + "\n";
    md += "| " + r.name + " | " + faces + " | " + (r.input.empty() ? "none" : r.input) + " | " +
          r.status + " | " + it + " | " + Number(r.seconds, "%.1f") + " | " +
          Number(r.peak_memory_mb, "%.0f") + " | " + flips + " | " + pm + " | " + px + " | " + sg +
          " |";
    if (pictures) {
      std::error_code ec;
      const fs::path relative = fs::relative(r.thumbnail, out_dir, ec);
      if (!r.thumbnail.empty())
        md += " <img src=\"" + (ec ? fs::path(r.thumbnail) : relative).generic_string() +
              "\" width=\"128\"> |";
      else
        md += "  |";
    }
    md += "\n";
    times.push_back(r.seconds);
    ok += MetStoppingTest(r.status);
    statuses.push_back(r.status);
  }
  std::sort(times.begin(), times.end());
  double mean = 0.0;
  for (double t : times) mean += t;
  const size_t n = times.size();
  if (n > 0) mean /= n;
  const double median = n == 0  ? 0.0
                        : n % 2 ? times[n / 2]
                                : 0.5 * (times[n / 2 - 1] + times[n / 2]);
  const long under4 = std::count_if(times.begin(), times.end(), [](double t) { return t < 240.0; });
  md +=
      "\n| meshes | met the stopping test | mean s | median s | max s | under 4 minutes |\n"
      "|---:|---:|---:|---:|---:|---:|\n| " +
      std::to_string(n) + " | " + std::to_string(ok) + " | " + Number(mean, "%.1f") + " | " +
      Number(median, "%.1f") + " | " + Number(n ? times.back() : 0.0, "%.1f") + " | " +
      (n ? Number(100.0 * under4 / n, "%.0f") : std::string("0")) +
      "% |\n\nBy status: " + StatusCounts(statuses) + ".\n";
  return WriteFileAtomically((fs::path(out_dir) / "summary.csv").string(), csv, error) &&
         WriteFileAtomically((fs::path(out_dir) / "summary.md").string(), md, error);
}

bool MetStoppingTest(const std::string& status) {
  return status == "ok" || status == "time limit" || status == "quad defects";
}

std::string StatusCounts(const std::vector<std::string>& statuses) {
  std::vector<std::pair<std::string, int>> counts;
  for (const std::string& s : statuses) {
    auto it =
        std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == s; });
    if (it == counts.end()) {
      counts.push_back({s, 1});
    } else {
      ++it->second;
    }
  }
  std::string text;
  for (const auto& [status, count] : counts)
    text += (text.empty() ? "" : ", ") + status + " " + std::to_string(count);
  return text.empty() ? "none" : text;
}

}  // namespace ipvf
