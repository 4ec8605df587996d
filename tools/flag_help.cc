#include "tools/flag_help.h"

#include <gflags/gflags.h>

#include <cstdio>
#include <map>
#include <set>
#include <sstream>

DECLARE_bool(help);

namespace ipvf {
namespace {

// `text` wrapped at `width` columns, every line after the first indented by `indent`.
std::string Wrap(const std::string& text, size_t indent, size_t width) {
  std::istringstream words(text);
  std::string out, line, word;
  while (words >> word) {
    if (!line.empty() && indent + line.size() + 1 + word.size() > width) {
      out += line + "\n" + std::string(indent, ' ');
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return out + line;
}

void PrintFlag(const gflags::CommandLineFlagInfo& f) {
  std::string head = "  --" + f.name;
  if (f.type == "string") {
    head += "=\"" + f.default_value + "\"";
  } else {
    head += "=" + f.default_value;
  }
  constexpr size_t kColumn = 34, kWidth = 100;
  if (head.size() + 2 > kColumn) {
    std::printf("%s\n%s%s\n", head.c_str(), std::string(kColumn, ' ').c_str(),
                Wrap(f.description, kColumn, kWidth).c_str());
  } else {
    std::printf("%-*s%s\n", static_cast<int>(kColumn), head.c_str(),
                Wrap(f.description, kColumn, kWidth).c_str());
  }
}

}  // namespace

bool ParseFlagsWithHelp(int* argc, char*** argv, const char* file, const std::string& usage,
                        const std::vector<FlagGroup>& groups) {
  gflags::ParseCommandLineNonHelpFlags(argc, argv, true);
  if (!FLAGS_help) {
    gflags::HandleCommandLineHelpFlags();  // --helpfull, --helpshort, --version, ...
    return false;
  }
  std::vector<gflags::CommandLineFlagInfo> all;
  gflags::GetAllFlags(&all);
  std::map<std::string, gflags::CommandLineFlagInfo> own;
  const std::string ending(file);
  for (const auto& f : all)
    if (f.filename.size() >= ending.size() &&
        f.filename.compare(f.filename.size() - ending.size(), ending.size(), ending) == 0)
      own[f.name] = f;
  std::printf("%s\n", usage.c_str());
  std::set<std::string> listed;
  for (const FlagGroup& group : groups) {
    std::printf("\n%s:\n", group.title);
    for (const char* name : group.flags) {
      const auto it = own.find(name);
      if (it == own.end()) continue;
      PrintFlag(it->second);
      listed.insert(name);
    }
  }
  bool other = false;
  for (const auto& [name, f] : own) {
    if (listed.count(name)) continue;
    if (!other) std::printf("\nOther:\n");
    other = true;
    PrintFlag(f);
  }
  std::printf(
      "\n--flagfile=F reads flags from a file (one --name=value per line); --helpfull lists "
      "every flag, glog's included.\n");
  return true;
}

}  // namespace ipvf
