// libFuzzer target: the face cluster hierarchy decoded from arbitrary arrays
// (Testing/Fuzz/HierarchyFuzzInput.h gives the byte layout).
#include "HierarchyFuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  fcr::fuzz::DecodeAndUse(data, size);
  return 0;
}
