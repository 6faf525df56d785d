// adaptive_config.h: the small adaptive batch the batch tests share — 9 terrains in rounds of 3, two
// feet, short runs.
#pragma once

#include <string>

#include "tests/test_util.h"

namespace hoptest {

/// Writes the adaptive batch's config into `d` (a.toml) and returns its path.
inline std::string adaptive_config(const TempDir& d) {
  const std::string path = d.file("a.toml");
  write_text(path, "[batch]\nseed = 3\nterrains = 9\nduration_s = 5.0\nfeet = [\"A\", \"C\"]\n"
                   "sampler = \"adaptive\"\nround_size = 3\n");
  return path;
}

}  // namespace hoptest
