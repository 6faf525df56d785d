// anti_slip.cpp: torque bounds from the friction cone, and the adaptive K of an anti-skid brake.
#include "control/anti_slip.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "util/units.h"

namespace hop {

namespace {

// f(k) of the last k this thread asked for at this call site (Site), remembered bit for bit: the
// cone's angles are taken every physics step, and a run's K changes only with the adaptive estimate
template <double (*F)(double), int Site>
double remembered(double k) {
  thread_local std::uint64_t last_bits = ~std::uint64_t{0};  // a NaN's pattern no k has here
  thread_local double last = 0;
  std::uint64_t bits;
  std::memcpy(&bits, &k, sizeof bits);
  if (bits != last_bits) {
    last = F(k);
    last_bits = bits;
  }
  return last;
}

double cone_half_angle(double k) { return std::atan(std::max(k, 0.0)); }
double tan_of(double a) { return std::tan(a); }

}  // namespace

TorqueBounds anti_slip_bounds(double leg_length, double leg_force, double tilt, double k, const FootLoad& foot,
                              double moment_margin) {
  TorqueBounds b;
  if (leg_force <= 0 || leg_length <= 0) return b;
  const double inf = std::numeric_limits<double>::infinity();
  double alpha = remembered<cone_half_angle, 0>(k);
  double lf = leg_length * leg_force;
  // the friction the foot's slippery part cannot give, as a torque on each side: L·D·cos α / cos(a)
  const double ld = foot.friction_deficit > 0 ? leg_length * foot.friction_deficit * std::cos(alpha) : 0.0;
  auto side = [&](double a) { return lf * std::tan(a) - (ld > 0 ? ld / std::cos(a) : 0.0); };
  // each side is finite only while its angle stays below 90 degrees
  double a_hi = alpha - tilt, a_lo = alpha + tilt;
  b.hi = a_hi >= kHalfPi ? inf : a_hi <= -kHalfPi ? -inf : side(a_hi);
  b.lo = a_lo >= kHalfPi ? -inf : a_lo <= -kHalfPi ? inf : -side(a_lo);
  if (b.lo > b.hi) {
    // the cone does not contain the leg axis at all: no torque helps, apply the least harmful
    double mid = 0.5 * (b.lo + b.hi);
    b.lo = b.hi = std::isfinite(mid) ? mid : 0.0;
  }
  // the bounds hold Tb + M: the hip gives what the foot's joint does not
  b.lo -= foot.moment;
  b.hi -= foot.moment;
  // the margin for the moments the model leaves out; a range narrower than twice it keeps its middle
  if (b.hi - b.lo <= 2 * moment_margin) {
    b.lo = b.hi = 0.5 * (b.lo + b.hi);
  } else {
    b.lo += moment_margin;
    b.hi -= moment_margin;
  }
  return b;
}

double foot_moment_held(double foot_moment, double load, double front, double back) {
  const double f = std::max(load, 0.0);
  return std::clamp(foot_moment, -f * back, f * front);
}

double foot_friction_deficit(double held_moment, double k, double front, double front_mu) {
  if (!(held_moment > 0) || !(front > 0) || !(k > front_mu)) return 0.0;
  return (k - front_mu) * held_moment / front;
}

double anti_slip_cone_k(double k, double margin) {
  if (margin <= 0) return k;
  return remembered<tan_of, 3>(std::max(0.0, remembered<cone_half_angle, 2>(k) - margin));
}

double anti_slip_clip(double tb, const TorqueBounds& b, bool* clipped) {
  double out = std::min(std::max(tb, b.lo), b.hi);
  if (clipped) *clipped = out != tb;
  return out;
}

bool cone_infeasible(double leg_length, double axial, double tilt, double k, double max_torque,
                     double foot_moment) {
  if (!(axial > 0) || !(leg_length > 0)) return true;
  const double lean = std::fabs(tilt) - remembered<cone_half_angle, 1>(k);
  if (lean <= 0) return false;
  const double reach = max_torque - (tilt > 0 ? foot_moment : -foot_moment);
  return lean >= kHalfPi || leg_length * axial * std::tan(lean) > reach;
}

AdaptiveK adaptive_start(const ControllerParams& p) {
  AdaptiveK a;
  a.k = std::clamp(p.adaptive_initial, p.adaptive_floor, p.adaptive_ceiling);
  return a;
}

void adaptive_update(const ControllerParams& p, AdaptiveK& a, const AdaptiveInput& in, double dt) {
  a.loaded_s = in.loaded ? a.loaded_s + dt : 0.0;
  const bool settled = in.loaded && a.loaded_s > p.adaptive_settle_s;
  // the sensed speed, debounced: fast for a while starts a slide, calm for a while ends it; the
  // force ratio is averaged over the fast time
  const bool fast = settled && std::fabs(in.foot_speed) > p.adaptive_slip_speed;
  const double r = in.force_ratio;
  a.ratio_lo = !fast ? 0.0 : a.fast_s > 0 ? std::min(a.ratio_lo, r) : r;
  a.ratio_hi = !fast ? 0.0 : a.fast_s > 0 ? std::max(a.ratio_hi, r) : r;
  a.fast_s = fast ? a.fast_s + dt : 0.0;
  a.ratio_s = fast ? a.ratio_s + r * dt : 0.0;
  a.calm_s = !settled || std::fabs(in.foot_speed) < 0.5 * p.adaptive_slip_speed ? a.calm_s + dt : 0.0;
  // a sliding foot's friction is steady at its bound; a foot that rocks or rolls moves under a
  // wandering (or small) force ratio and does not slide
  const double mean = a.fast_s > 0 ? a.ratio_s / a.fast_s : 0.0;
  const bool heard = a.fast_s > 0 && a.fast_s >= p.adaptive_slip_min_s && mean >= p.adaptive_hear_ratio &&
                     a.ratio_hi - a.ratio_lo <= p.adaptive_hear_spread * mean;
  if (!a.slipping && heard) a.slipping = true;
  else if (a.slipping && a.calm_s >= p.adaptive_slip_min_s) a.slipping = false;
  // while it slides the ankle hears the sliding friction: K goes below it
  if (a.slipping && heard) a.k = std::min(a.k, p.adaptive_backoff * mean);
  if (settled && !a.slipping && !fast) a.k += p.adaptive_rate * dt;
  a.k = std::clamp(a.k, p.adaptive_floor, p.adaptive_ceiling);
}

double anti_slip_k(const ControllerParams& p, const AdaptiveK& a) {
  return (p.friction_adaptive ? a.k : p.friction_estimate) * p.friction_share;
}

}  // namespace hop
