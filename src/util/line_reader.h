// Line-by-line reading of ipvf's text formats, with line numbers in messages: LineReader for
// the files ipvf writes (param.obj, .sings, seams.txt), TokenLineReader for the ones users
// write (constraints, strokes).
#ifndef IPVF_UTIL_LINE_READER_H_
#define IPVF_UTIL_LINE_READER_H_

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

// "path:line", the prefix of a message about that line.
inline std::string FileLine(const std::string& path, int line) {
  return path + ":" + std::to_string(line);
}

// Lines as whitespace-separated tokens: `#` starts a comment to the end of the line, and lines
// with no token are skipped. line() is the number of the line last read (1-based; at the end,
// the number of lines in the file).
class TokenLineReader {
 public:
  explicit TokenLineReader(const std::string& path) : in_(path) {}
  bool ok() const { return static_cast<bool>(in_); }
  bool Next(std::vector<std::string>* tokens) {
    std::string text;
    while (std::getline(in_, text)) {
      ++line_;
      const size_t hash = text.find('#');
      if (hash != std::string::npos) text.resize(hash);
      std::istringstream ls(text);
      tokens->clear();
      for (std::string t; ls >> t;) tokens->push_back(t);
      if (!tokens->empty()) return true;
    }
    return false;
  }
  int line() const { return line_; }

 private:
  std::ifstream in_;
  int line_ = 0;
};

}  // namespace ipvf

#endif  // IPVF_UTIL_LINE_READER_H_
