// Atomic file output: write a temporary file in the same folder, then rename it, so that a
// killed run leaves complete files or none.
#ifndef IPVF_UTIL_ATOMIC_FILE_H_
#define IPVF_UTIL_ATOMIC_FILE_H_

#include <string>

namespace ipvf {

bool WriteFileAtomically(const std::string& path, const std::string& content, std::string* error);

}  // namespace ipvf

#endif  // IPVF_UTIL_ATOMIC_FILE_H_
