// fuzz_terrain.cpp: libFuzzer target for the terrain CSV reader (read_terrain_file); a NUL byte starts the obstacle file.
#include <cstddef>
#include <cstdint>

#include "fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hopfuzz::fuzz_terrain_one(data, size);
  return 0;
}
