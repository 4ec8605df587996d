// printf-style formatting into a std::string, for the one-line messages and summaries the tools
// print (lines longer than 1023 characters are cut).
#ifndef IPVF_UTIL_STRING_FORMAT_H_
#define IPVF_UTIL_STRING_FORMAT_H_

#include <string>

namespace ipvf {

std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace ipvf

#endif  // IPVF_UTIL_STRING_FORMAT_H_
