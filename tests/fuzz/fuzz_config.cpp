// fuzz_config.cpp: libFuzzer target for the TOML config reader (load_config).
#include <cstddef>
#include <cstdint>

#include "fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hopfuzz::fuzz_config_one(data, size);
  return 0;
}
