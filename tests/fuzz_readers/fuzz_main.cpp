// libFuzzer's entry point for one harness, chosen at compile time
// (DELPSC_HARNESS_FN, a function of harnesses.h).
#include "harnesses.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  delpsc::fuzz_readers::DELPSC_HARNESS_FN(data, size);
  return 0;
}
