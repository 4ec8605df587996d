// One reader for every text format ipvf reads: meshes (OBJ, OFF, the PLY header), constraints
// (text and DMAT), strokes, fields (.rawfield, .ffield), and its own outputs read back
// (param.obj, .sings, seams.txt). Every message about a place in a file has one form,
// "path:line: what" (as compilers write it), and about the file as a whole "path: what".
#ifndef IPVF_UTIL_TEXT_READER_H_
#define IPVF_UTIL_TEXT_READER_H_

#include <fstream>
#include <string>
#include <vector>

namespace ipvf {

// A whole token as a number: strtod/strtol must take every character (so "0.6x" and "" are
// not numbers); ParseInteger also fails on overflow. Neither checks finiteness.
bool ParseNumber(const std::string& token, double* value);
bool ParseInteger(const std::string& token, long* value);
// The whitespace-separated tokens of a line (no comment handling).
std::vector<std::string> SplitTokens(const std::string& text);
// tokens[first], ..., tokens[first + n - 1] as n numbers into out; false when there are fewer
// tokens or one is not a number (finite: also when one is NaN or Inf). More tokens may follow.
bool ParseNumbers(const std::vector<std::string>& tokens, size_t first, int n, double* out,
                  bool finite = false);

// "path:line", the prefix of a message about a line found after reading (a constraint checked
// against the mesh, a stroke point that misses it); TextReader::Error writes the same form.
inline std::string FileLine(const std::string& path, int line) {
  return path + ":" + std::to_string(line);
}

class TextReader {
 public:
  struct Options {
    bool hash_comments = true;  // '#' starts a comment to the end of the line
    bool binary = false;        // opened in binary mode (a binary body follows a text header)
  };
  explicit TextReader(const std::string& path) : TextReader(path, Options()) {}
  TextReader(const std::string& path, const Options& options);

  bool ok() const { return static_cast<bool>(in_); }
  const std::string& path() const { return path_; }
  // The number of the line last read (1-based; 0 before the first).
  int line() const { return line_; }
  // "path:line: what", about the line last read or about `line`.
  std::string Error(const std::string& what) const { return Error(line_, what); }
  std::string Error(int line, const std::string& what) const;
  // "path: what", about the file as a whole; "path: cannot open file".
  std::string FileError(const std::string& what) const { return path_ + ": " + what; }
  std::string OpenError() const { return FileError("cannot open file"); }

  // The next line that has a token, split at whitespace (comments removed).
  bool NextLine(std::vector<std::string>* tokens);
  // The next line as it is (a trailing '\r' removed), blank and comment lines included.
  bool NextRawLine(std::string* text);
  // Tokens across lines, for formats that are a stream of numbers (.rawfield, DMAT): the rest
  // of the line last read first, then the next lines'.
  bool NextToken(std::string* token);
  // The next token as a finite number (an integer for NextInteger); false with an Error()
  // naming `what` when the file ends, the token is not a number, or it is NaN or Inf.
  bool NextNumber(double* value, const char* what, std::string* error);
  bool NextInteger(long* value, const char* what, std::string* error);
  // True when nothing but whitespace (and comments) is left.
  bool AtEnd();

  // The underlying stream, for a binary body after a text header (PLY, binary DMAT).
  std::istream& stream() { return in_; }

 private:
  std::string path_;
  Options options_;
  std::ifstream in_;
  int line_ = 0;
  std::vector<std::string> pending_;  // NextToken: the rest of the current line
  size_t next_ = 0;
};

}  // namespace ipvf

#endif  // IPVF_UTIL_TEXT_READER_H_
