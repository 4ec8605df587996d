// Line-by-line reading of the small text formats ipvf writes (param.obj, .sings, seams.txt),
// with line numbers in messages.
#ifndef IPVF_UTIL_LINE_READER_H_
#define IPVF_UTIL_LINE_READER_H_

#include <fstream>
#include <sstream>
#include <string>

namespace ipvf {

class LineReader {
 public:
  explicit LineReader(const std::string& path) : path_(path), in_(path) {}
  bool ok() const { return static_cast<bool>(in_); }
  // The next line that is neither empty nor a comment.
  bool Next(std::istringstream* fields) {
    std::string line;
    while (std::getline(in_, line)) {
      ++number_;
      const size_t start = line.find_first_not_of(" \t\r");
      if (start == std::string::npos || line[start] == '#') continue;
      fields->clear();
      fields->str(line);
      return true;
    }
    return false;
  }
  std::string Where() const { return path_ + ":" + std::to_string(number_) + ": "; }

 private:
  std::string path_;
  std::ifstream in_;
  int number_ = 0;
};

}  // namespace ipvf

#endif  // IPVF_UTIL_LINE_READER_H_
