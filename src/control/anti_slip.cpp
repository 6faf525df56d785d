// anti_slip.cpp: torque bounds from the friction cone, and the adaptive K of an anti-skid brake.
#include "control/anti_slip.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "util/units.h"

namespace hop {

TorqueBounds anti_slip_bounds(double leg_length, double leg_force, double tilt, double k) {
  TorqueBounds b;
  if (leg_force <= 0 || leg_length <= 0) return b;
  const double inf = std::numeric_limits<double>::infinity();
  double alpha = std::atan(std::max(k, 0.0));
  double lf = leg_length * leg_force;
  // each side is finite only while its angle stays below 90 degrees
  double a_hi = alpha - tilt, a_lo = alpha + tilt;
  b.hi = a_hi >= kHalfPi ? inf : a_hi <= -kHalfPi ? -inf : lf * std::tan(a_hi);
  b.lo = a_lo >= kHalfPi ? -inf : a_lo <= -kHalfPi ? inf : -lf * std::tan(a_lo);
  if (b.lo > b.hi) {
    // the cone does not contain the leg axis at all: no torque helps, apply the least harmful
    double mid = 0.5 * (b.lo + b.hi);
    b.lo = b.hi = std::isfinite(mid) ? mid : 0.0;
  }
  return b;
}

double anti_slip_clip(double tb, const TorqueBounds& b, bool* clipped) {
  double out = std::min(std::max(tb, b.lo), b.hi);
  if (clipped) *clipped = out != tb;
  return out;
}

bool cone_infeasible(double leg_length, double axial, double tilt, double k, double max_torque) {
  if (!(axial > 0) || !(leg_length > 0)) return true;
  const double lean = std::fabs(tilt) - std::atan(std::max(k, 0.0));
  if (lean <= 0) return false;
  return lean >= kHalfPi || leg_length * axial * std::tan(lean) > max_torque;
}

AdaptiveK adaptive_start(const ControllerParams& p) {
  AdaptiveK a;
  a.k = std::clamp(p.adaptive_initial, p.adaptive_floor, p.adaptive_ceiling);
  return a;
}

void adaptive_update(const ControllerParams& p, AdaptiveK& a, bool stance, double slip_speed, double dt) {
  a.loaded_s = stance ? a.loaded_s + dt : 0.0;
  bool settled = stance && a.loaded_s > p.adaptive_settle_s;
  // the sensed slip, debounced: fast for a while starts an episode, calm for a while ends it
  double v = std::fabs(slip_speed);
  a.fast_s = settled && v > p.adaptive_slip_speed ? a.fast_s + dt : 0.0;
  a.calm_s = !settled || v < 0.5 * p.adaptive_slip_speed ? a.calm_s + dt : 0.0;
  if (!a.slipping && a.fast_s >= p.adaptive_slip_min_s) {
    a.slipping = true;
    a.k *= p.adaptive_backoff;  // back off once per slip episode
  } else if (a.slipping && a.calm_s >= p.adaptive_slip_min_s) {
    a.slipping = false;
  }
  if (settled && !a.slipping && a.fast_s == 0.0) a.k += p.adaptive_rate * dt;
  a.k = std::clamp(a.k, p.adaptive_floor, p.adaptive_ceiling);
}

double anti_slip_k(const ControllerParams& p, const AdaptiveK& a) {
  return (p.friction_adaptive ? a.k : p.friction_estimate) * p.friction_share;
}

}  // namespace hop
