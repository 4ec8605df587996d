// libFuzzer entry point; IPVF_FUZZ_TARGET (a compile definition) names the target.
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const ipvf::fuzz::Target target = ipvf::fuzz::TargetByName(IPVF_FUZZ_TARGET);
  return target(data, size);
}
