// params.h: the [terrain] section — what the generator makes. Units and ranges are documented
// on each field and in the key table (src/config_keys_terrain.cpp), which is the one place the
// parser and docs/config.md come from.
#pragma once

namespace hop {

/// Generator parameters ([terrain] in the config). The terrain-generator owner extends this.
struct TerrainParams {
  double length = 100.0;  ///< profile length, m, [10, 10000]
  double runup = 8.0;     ///< flat run-up at the start, m, [2, 100]
};

}  // namespace hop
