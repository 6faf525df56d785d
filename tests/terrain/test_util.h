// test_util.h: helpers shared by the terrain tests.
#pragma once

#include <sstream>
#include <string>

#include "terrain/terrain.h"
#include "terrain/terrain_io.h"

namespace hop::test {

/// The bytes of a terrain's segment and obstacle files.
inline std::string terrain_bytes(const Terrain& t) {
  std::ostringstream s;
  write_segments_csv(t, s);
  write_obstacles_csv(t, s);
  return s.str();
}

/// Vertical distance from (x, y) to the bare profile.
inline double vertical_gap(const Terrain& t, double x, double y) { return y - ground_height_at(t, x); }

}  // namespace hop::test
