// config_keys_terrain.cpp: the [terrain] keys (owner: terrain generator).
#include "config.h"

namespace hop {

void add_terrain_keys(std::vector<KeyDef>& k) {
  k.push_back(real_key("terrain.length", "m", 10, 10000, "length of each generated profile",
                       [](Config& c) -> double& { return c.terrain.length; }));
  k.push_back(real_key("terrain.runup", "m", 2, 100, "flat run-up at the start of each profile",
                       [](Config& c) -> double& { return c.terrain.runup; }));
}

}  // namespace hop
