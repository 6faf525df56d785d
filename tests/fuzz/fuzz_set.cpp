// fuzz_set.cpp: libFuzzer target for the --set parser (apply_setting), one KEY=VALUE per line.
#include <cstddef>
#include <cstdint>

#include "fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hopfuzz::fuzz_set_one(data, size);
  return 0;
}
