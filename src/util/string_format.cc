#include "util/string_format.h"

#include <cstdarg>
#include <cstdio>

namespace ipvf {

std::string Format(const char* format, ...) {
  char line[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(line, sizeof(line), format, args);
  va_end(args);
  return line;
}

}  // namespace ipvf
