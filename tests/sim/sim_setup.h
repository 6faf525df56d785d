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

/// The first terrain of data/scenarios/wet-ice.toml (seed 2026): flat patches of static friction
/// 0.2-0.3, sliding friction half of it, as terrains/T0000.csv lists them (end x, mu_s).
inline Terrain wet_ice() {
  const std::vector<std::pair<double, double>> patches = {
      {8.000000, 0.290605},  {14.889532, 0.251140}, {17.732159, 0.202155}, {26.643169, 0.260717},
      {30.838531, 0.286011}, {39.200617, 0.274476}, {43.489542, 0.228558}, {46.077636, 0.259612},
      {52.380894, 0.282321}, {61.080588, 0.248228}, {63.720671, 0.230676}, {66.502718, 0.244473},
      {68.854230, 0.268370}, {72.119555, 0.220559}, {77.998161, 0.215015}, {83.822450, 0.278651},
      {87.335257, 0.266435}, {96.459751, 0.267215}, {98.630406, 0.236601}, {100.000000, 0.289605}};
  Terrain t;
  t.terrain_class = "slippery";
  double x0 = 0;
  for (const auto& [x1, mu_s] : patches) {
    Segment s;
    s.x0 = x0;
    s.x1 = x1;
    s.material.mu_s = mu_s;
    s.material.mu_k = 0.5 * mu_s;
    s.material.restitution = 0.065231;
    s.material.stiffness = 227755.8;
    s.material.damping = 2000.0;
    t.segments.push_back(s);
    x0 = x1;
  }
  t.start_x = 3;
  return t;
}

}  // namespace hop
