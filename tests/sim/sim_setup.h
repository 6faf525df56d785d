// sim_setup.h: run setups for the sim tests without the config and batch layers. The defaults of a
// batch are the parameter structs' own (Config{} holds HopperParams{}, FeetParams{}, ...), so a
// default SimSetup with a foot and a duration is what the batch's sim_setup(Config, foot) makes of
// the default config.
#pragma once

#include <cmath>
#include <utility>
#include <vector>

#include "sim/simulation.h"
#include "util/units.h"

namespace hop {

/// The default setup of a run that lasts at most `duration_s`.
inline SimSetup default_setup(double duration_s) {
  SimSetup s;
  s.duration_s = duration_s;
  return s;
}

/// `s` for foot `foot`.
inline SimSetup sim_setup(SimSetup s, Foot foot) {
  s.foot = foot;
  return s;
}

/// Clay (mu_s 0.9, mu_k 0.7) through the points (x, y); the run starts at x = 0.
inline Terrain clay(const std::vector<std::pair<double, double>>& pts, const char* cls) {
  Terrain t;
  t.terrain_class = cls;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    Segment s;
    s.x0 = pts[i].first;
    s.y0 = pts[i].second;
    s.x1 = pts[i + 1].first;
    s.y1 = pts[i + 1].second;
    s.material.mu_s = 0.9;
    s.material.mu_k = 0.7;
    t.segments.push_back(s);
  }
  t.start_x = 0;
  return t;
}

/// Clay: flat, then up 20 m at 12 deg, down 20 m, flat (a 60 s run at 0.8 m/s crosses the hill).
inline Terrain hill_12deg() {
  const double rise = 20 * std::tan(rad_from_deg(12.0));
  return clay({{-5, 0}, {4, 0}, {24, rise}, {44, 0}, {80, 0}}, "hills");
}

}  // namespace hop
