// `--help` for the ipvf tools: the tool's own flags first, in groups, each with its default;
// the flags of glog and gflags only under --helpfull (gflags' own listing of everything).
#ifndef IPVF_TOOLS_FLAG_HELP_H_
#define IPVF_TOOLS_FLAG_HELP_H_

#include <string>
#include <vector>

namespace ipvf {

struct FlagGroup {
  const char* title;
  std::vector<const char*> flags;
};

// Parses the command line (gflags::ParseCommandLineNonHelpFlags, removing the flags from argv).
// With --help (or -h, --h), prints `usage`, then every group's flags and then the flags defined
// in `file` (a path ending, e.g. "tools/ipvf.cc") that no group lists, and returns true: the
// caller exits with 0. Otherwise hands the other help flags (--helpfull, --helpshort, --version,
// ...) to gflags, which print and exit, and returns false.
bool ParseFlagsWithHelp(int* argc, char*** argv, const char* file, const std::string& usage,
                        const std::vector<FlagGroup>& groups);

}  // namespace ipvf

#endif  // IPVF_TOOLS_FLAG_HELP_H_
