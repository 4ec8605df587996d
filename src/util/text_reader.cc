#include "util/text_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace ipvf {

bool ParseNumber(const std::string& token, double* value) {
  if (token.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

bool ParseInteger(const std::string& token, long* value) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *value = std::strtol(token.c_str(), &end, 10);
  return end == token.c_str() + token.size() && errno == 0;
}

std::vector<std::string> SplitTokens(const std::string& text) {
  std::istringstream fields(text);
  std::vector<std::string> tokens;
  for (std::string t; fields >> t;) tokens.push_back(t);
  return tokens;
}

bool ParseNumbers(const std::vector<std::string>& tokens, size_t first, int n, double* out,
                  bool finite) {
  if (tokens.size() < first + n) return false;
  for (int k = 0; k < n; ++k)
    if (!ParseNumber(tokens[first + k], &out[k]) || (finite && !std::isfinite(out[k])))
      return false;
  return true;
}

TextReader::TextReader(const std::string& path, const Options& options)
    : path_(path),
      options_(options),
      in_(path, options.binary ? std::ios::in | std::ios::binary : std::ios::in) {}

std::string TextReader::Error(int line, const std::string& what) const {
  return FileLine(path_, line) + ": " + what;
}

bool TextReader::NextRawLine(std::string* text) {
  pending_.clear();
  next_ = 0;
  if (!std::getline(in_, *text)) return false;
  ++line_;
  if (!text->empty() && text->back() == '\r') text->pop_back();
  return true;
}

bool TextReader::NextLine(std::vector<std::string>* tokens) {
  std::string text;
  while (NextRawLine(&text)) {
    if (options_.hash_comments) {
      const size_t hash = text.find('#');
      if (hash != std::string::npos) text.resize(hash);
    }
    *tokens = SplitTokens(text);
    if (!tokens->empty()) return true;
  }
  return false;
}

bool TextReader::NextToken(std::string* token) {
  if (next_ >= pending_.size()) {
    std::vector<std::string> tokens;
    if (!NextLine(&tokens)) return false;
    pending_ = std::move(tokens);
    next_ = 0;
  }
  *token = pending_[next_++];
  return true;
}

bool TextReader::NextNumber(double* value, const char* what, std::string* error) {
  std::string token;
  if (!NextToken(&token)) {
    *error = Error(std::string("file ends early (expected ") + what + ")");
    return false;
  }
  if (!ParseNumber(token, value)) {
    *error = Error("'" + token + "' is not a number");
    return false;
  }
  if (!std::isfinite(*value)) {
    *error = Error(std::string(what) + " is NaN or Inf");
    return false;
  }
  return true;
}

bool TextReader::NextInteger(long* value, const char* what, std::string* error) {
  double d;
  if (!NextNumber(&d, what, error)) return false;
  if (d != std::floor(d) || std::fabs(d) > 2e9) {
    *error = Error(std::string(what) + " must be an integer");
    return false;
  }
  *value = static_cast<long>(d);
  return true;
}

bool TextReader::AtEnd() {
  std::string token;
  if (!NextToken(&token)) return true;
  --next_;  // put it back
  return false;
}

}  // namespace ipvf
