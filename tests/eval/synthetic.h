// synthetic.h: synthetic run records and run rows for the evaluator tests and benchmarks.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "eval/record.h"
#include "eval/rows.h"
#include "terrain/terrain.h"

namespace hop::synth {

/// AR(1) noise around 1 m, x[n+1] - 1 = phi (x[n] - 1) + e with e ~ N(0, 0.05), after a burn-in of
/// 100: the kind of stride series a hopper on rough ground gives (correlated, not chaotic).
inline std::vector<double> ar1(double phi, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> d(0, 0.05);
  std::vector<double> x;
  double v = 0;
  for (std::size_t i = 0; i < n + 100; ++i) {
    v = phi * v + d(g);
    if (i >= 100) x.push_back(1 + v);
  }
  return x;
}

/// A flat terrain from -10 m to `length` m (one segment), or with a slope of `slope_rad` over
/// [0, length] after a flat part on [-10, 0].
inline Terrain flat_terrain(double length = 200.0) {
  Terrain t;
  t.terrain_class = "flat";
  Segment s;
  s.x0 = -10, s.y0 = 0, s.x1 = length, s.y1 = 0;
  t.segments.push_back(s);
  return t;
}

inline Terrain sloped_terrain(double slope_rad, double length = 200.0) {
  Terrain t;
  t.terrain_class = "hills";
  Segment a;
  a.x0 = -10, a.y0 = 0, a.x1 = 0, a.y1 = 0;
  Segment b;
  b.x0 = 0, b.y0 = 0, b.x1 = length, b.y1 = length * std::tan(slope_rad);
  t.segments = {a, b};
  return t;
}

/// Shape of a synthetic hopping gait.
struct Gait {
  double dt = 0.001;        ///< s
  double stance_s = 0.2;    ///< s
  double flight_s = 0.6;    ///< s (an even number of steps, so the apex is a sample)
  double leg = 0.9;         ///< hip height above the ground in stance, m
  double hop = 0.3;         ///< extra hip height at the flight apex, m
  double x0 = 1.0;          ///< first touchdown x, m
  double weight_n = 0;      ///< N, RunRecord::weight_n (0: an old record without it)
  double load_s = 0.03;     ///< s, with a weight: the leg force Fh ramps from 0 to 2 weights over this after touchdown
};

/// A run that starts in flight, touches down at x0 and then at x0 + cumulative `lengths`, and ends
/// in the stance after the last touchdown. Foot force 200 N normal, 0 tangential in stance; with
/// `g.weight_n` the leg force Fh ramps up after each touchdown (else it stays 0).
inline RunRecord hopping_run(const std::vector<double>& lengths, const Terrain& terrain, const Gait& g = {}) {
  RunRecord r;
  r.terrain = 3;
  r.terrain_class = terrain.terrain_class;
  r.foot = Foot::B;
  r.variant = "base";
  r.dt = g.dt;
  r.weight_n = g.weight_n;
  const long stance_n = std::lround(g.stance_s / g.dt), flight_n = std::lround(g.flight_s / g.dt);
  std::vector<double> xs = {g.x0};
  for (double l : lengths) xs.push_back(xs.back() + l);
  r.start_x = g.x0 - lengths.front();
  long step = 0;
  auto push = [&](double hip_x, double hip_y, double foot_x, double foot_y, bool contact, double fh = 0) {
    ServoSample s;
    s.t = static_cast<double>(step++) * g.dt;
    s.hip_x = static_cast<float>(hip_x);
    s.hip_y = static_cast<float>(hip_y);
    s.foot_x = static_cast<float>(foot_x);
    s.foot_y = static_cast<float>(foot_y);
    if (contact) {
      s.flags = kFootContact | kStanceLaw;
      s.fn = 200;
      s.fh = static_cast<float>(fh);
      s.segment = segment_index_at(terrain, foot_x);
    }
    r.samples.push_back(s);
  };
  // flight from a to b (hip parabola over the ground)
  auto flight = [&](double a, double b) {
    for (long j = 0; j < flight_n; ++j) {
      double u = static_cast<double>(j) / static_cast<double>(flight_n);
      double x = a + u * (b - a);
      double ground = ground_height_at(terrain, x);
      push(x, ground + g.leg + 4 * g.hop * u * (1 - u), x, ground + g.leg + 4 * g.hop * u * (1 - u) - g.leg, false);
    }
  };
  flight(r.start_x, xs[0]);
  for (std::size_t k = 0; k < xs.size(); ++k) {
    double ground = ground_height_at(terrain, xs[k]);
    for (long j = 0; j < stance_n; ++j) {
      double u = g.load_s > 0 ? std::min(1.0, static_cast<double>(j) * g.dt / g.load_s) : 1.0;
      push(xs[k], ground + g.leg, xs[k], ground, true, 2 * g.weight_n * u);
    }
    if (k + 1 < xs.size()) flight(xs[k], xs[k + 1]);
  }
  r.end.outcome = Outcome::completed;
  r.end.sim_time_s = static_cast<double>(step) * g.dt;
  return r;
}

/// Index of the sample at time t.
inline std::size_t at(const RunRecord& r, double t) { return static_cast<std::size_t>(std::lround(t / r.dt)); }

/// A run row with the given outcome and a few plausible numbers.
inline RunRow run_row(int terrain, const std::string& cls, const std::string& foot, const std::string& variant,
                      const std::string& outcome) {
  RunRow r;
  r.terrain = terrain;
  r.terrain_class = cls;
  r.foot = foot;
  r.variant = variant;
  if (!parse_outcome(outcome, &r.outcome)) throw std::invalid_argument("run_row: unknown outcome " + outcome);
  r.fall_cause = r.outcome == Outcome::fell      ? FallCause::tilt
                 : r.outcome == Outcome::stalled ? FallCause::stall
                 : r.outcome == Outcome::sim_error ? FallCause::sim_error
                                                   : FallCause::none;
  bool ended = r.outcome != Outcome::completed;
  r.fall_time_s = ended ? 12.5 : NAN;
  r.fall_x_m = ended ? 7.25 : NAN;
  r.sim_time_s = ended ? 12.5 : 40.0;
  r.distance_m = 20.0 + terrain;
  r.hops = 40;
  r.slip_events = 2;
  r.slip_distance_m = 0.0125;
  r.torque_limited_stances = 4;
  r.arm_touches = 1;
  r.max_friction_use = 0.61;
  r.stride_mean_m = 0.5;
  r.stride_cv = 0.01 * (1 + terrain % 5);
  r.stride_return_slope = -0.2;
  r.stride_period = 0;
  r.stride_lyapunov = NAN;
  r.stride_sampen = NAN;
  r.chaotic = -1;
  r.skid_events = 30;
  r.stop_stances = 1;
  r.peak_force_bw = 3.25 + 0.125 * (terrain % 4);
  r.difficulty = 0.5;
  return r;
}

}  // namespace hop::synth
