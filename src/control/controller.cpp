// controller.cpp: stance/flight PD laws chosen from the sensors, no phase state.
#include "control/controller.h"

#include <algorithm>
#include <cmath>

#include "control/anti_slip.h"

namespace hop {

ControlLaw choose_law(const ControllerParams& p, const SensorReadings& s) {
  return s.foot_axial > p.touchdown_load ? ControlLaw::stance : ControlLaw::flight;
}

double flight_leg_angle(const ControllerParams& p, const SensorReadings& s) {
  // neutral point v·Ts/2 plus a correction toward the desired speed
  double xf = s.body_vx * p.stance_time * 0.5 + p.speed_gain * (s.body_vx - p.desired_speed);
  double r = std::clamp(xf / std::max(s.leg_length, 1e-3), -1.0, 1.0);
  return std::clamp(std::asin(r), -p.max_leg_angle, p.max_leg_angle);
}

double time_to_touchdown(const ControllerParams& p, const MachineModel& m, const SensorReadings& s) {
  return (std::sqrt(2 * m.gravity * p.hop_height_m) + s.body_vy) / m.gravity;
}

double cone_placement(const ControllerParams& p, const SensorReadings& s, double angle) {
  const double a = std::atan(s.cone_k);
  const double sweep = s.body_vx * p.stance_time / std::max(s.leg_length, 1e-3);
  if (std::fabs(sweep) > 2 * a) return angle;  // no placement keeps the whole sweep inside
  return std::clamp(angle, std::max(-a, sweep - a), std::min(a, sweep + a));
}

bool retraction_allowed(const ControllerParams& p, const SensorReadings& s) {
  // the layer reports its narrowed cone, tan(atan K − margin): compare the bound's cone the same way
  if (p.retraction_k_max <= 0 || s.cone_k <= 0) return true;
  return s.cone_k <= anti_slip_cone_k(p.retraction_k_max, p.anti_slip_margin) + 1e-12;
}

LegTarget flight_leg_target(const ControllerParams& p, const MachineModel& m, const SensorReadings& s) {
  LegTarget t;
  t.angle = flight_leg_angle(p, s);
  const bool matching = p.ground_speed_matching && p.retraction_time_s > 0;
  if (s.cone_k > 0 && (matching || p.cone_placement))
    t.angle = std::clamp(cone_placement(p, s, t.angle), -p.max_leg_angle, p.max_leg_angle);
  if (!matching || !retraction_allowed(p, s)) return t;
  // the swing rate that stops the foot: foot vx = hip vx + L·cos ψ·ψ̇ (the flight leg at full length)
  const double omega = p.retraction_gain * s.body_vx / (std::max(s.leg_length, 1e-3) * std::cos(t.angle));
  const double T = p.retraction_time_s;
  const double tau = time_to_touchdown(p, m, s) - 0.5 * p.control_period_s;
  t.angle = std::clamp(t.angle + omega * std::clamp(tau, -T, T), -p.max_leg_angle, p.max_leg_angle);
  if (std::fabs(tau) < T) t.rate = -omega;
  return t;
}

double stance_energy(const MachineModel& m, const SensorReadings& s) {
  double c = std::cos(s.leg_angle), sn = std::sin(s.leg_angle);
  double y = s.leg_length * c;
  double vy = s.leg_length_rate * c - s.leg_length * s.leg_angle_rate * sn;
  double dl = std::max(m.leg_rest_length - s.leg_length, 0.0);
  const double ms = m.mass - m.unsprung_mass;
  return 0.5 * ms * vy * vy + ms * m.gravity * y + 0.5 * m.leg_spring * dl * dl + s.foot_spring_energy;
}

double liftoff_speed(const ControllerParams& p, const MachineModel& m, const SensorReadings& s) {
  // on flat ground: the take-off speed of a ballistic hop of hop_height_m
  const double flat = std::sqrt(2 * m.gravity * p.hop_height_m);
  // On a slope the ground under the next foothold has risen by rise·(t + Ts) after a flight of t s:
  // rise = vx·tan θ m per s, and the foot lands vx·Ts/2 ahead of the hip and left vx·Ts/2 behind it
  // (the neutral point). The hip meets that height at the flat hop's landing speed `flat` when
  //   vy·t − g·t²/2 = rise·(t + Ts)  with  t = (vy + flat)/g,
  // that is vy² − 2·rise·vy − (flat² + 2·rise·flat + 2·g·rise·Ts) = 0.
  const double rise = p.hop_slope_gain * s.body_vx * std::tan(s.ground_angle);
  const double disc = (rise + flat) * (rise + flat) + 2 * m.gravity * rise * p.stance_time;
  // no real root: a descent so steep at that speed that even no hop lands faster than the flat one
  const double vy = disc > 0 ? rise + std::sqrt(disc) : 0.0;
  // a steep descent would ask for (almost) no hop, a steep ascent for a very high one
  return std::clamp(vy, kMinLiftoffShare * flat, kMaxLiftoffShare * flat);
}

double apex_energy(const ControllerParams& p, const MachineModel& m, const SensorReadings& s) {
  const double ms = m.mass - m.unsprung_mass;
  const double vy = liftoff_speed(p, m, s) * m.mass / ms;
  return ms * m.gravity * m.leg_rest_length + 0.5 * ms * vy * vy;
}

double hop_thrust(const ControllerParams& p, const MachineModel& m, const SensorReadings& s) {
  // only while the compressed leg extends: in the last 2 cm before full extension (touchdown,
  // liftoff) the leg-kinematic energy misses the body's own motion and the quotient runs away
  const double rest = m.leg_rest_length - s.leg_length;
  if (s.leg_length_rate <= 0 || rest < kThrustMinCompression) return 0.0;
  double f = (apex_energy(p, m, s) - stance_energy(m, s)) / rest;
  double floor = -0.5 * m.leg_spring * rest;
  return std::clamp(f, std::max(-m.max_thrust, floor), m.max_thrust);
}

double flight_shortening_thrust(const ControllerParams& p, const MachineModel& m, const SensorReadings& s) {
  if (!(p.flight_shortening_m > 0)) return 0.0;
  // time past the apex, −vy/g: the whole shortening while the body rises, let out over the next T
  const double past_apex = -s.body_vy / m.gravity;
  const double share = p.flight_extend_time_s > 0 ? std::clamp(1 - past_apex / p.flight_extend_time_s, 0.0, 1.0)
                                                  : (past_apex < 0 ? 1.0 : 0.0);
  const double damping = std::max(2 * std::sqrt(m.leg_spring * m.unsprung_mass) - m.leg_damping, 0.0);
  const double f = -m.leg_spring * p.flight_shortening_m * share - damping * s.leg_length_rate;
  return std::clamp(f, -m.max_thrust, m.max_thrust);
}

Commands control_step(const ControllerParams& p, const MachineModel& h, const SensorReadings& s) {
  Commands c;
  c.law = choose_law(p, s);
  if (c.law == ControlLaw::stance) {
    // level the balance arm: the body gets -Tb
    c.tb = p.stance_kp * s.body_pitch + p.stance_kd * s.body_pitch_rate;
  } else {
    // place the leg for landing (swinging it back before touchdown with ground-speed matching)
    const LegTarget target = flight_leg_target(p, h, s);
    c.tb = -p.flight_kp * (s.leg_angle - target.angle) - p.flight_kd * (s.leg_angle_rate - target.rate);
  }
  c.tb = std::clamp(c.tb, -h.max_hip_torque, h.max_hip_torque);
  return c;
}

}  // namespace hop
