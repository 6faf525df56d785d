// controller.cpp: stance/flight PD laws chosen from the sensors, no phase state.
#include "control/controller.h"

#include <algorithm>
#include <cmath>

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

double stance_energy(const MachineModel& m, const SensorReadings& s) {
  double c = std::cos(s.leg_angle), sn = std::sin(s.leg_angle);
  double y = s.leg_length * c;
  double vy = s.leg_length_rate * c - s.leg_length * s.leg_angle_rate * sn;
  double dl = std::max(m.leg_rest_length - s.leg_length, 0.0);
  return 0.5 * m.mass * vy * vy + m.mass * m.gravity * y + 0.5 * m.leg_spring * dl * dl;
}

double apex_energy(const ControllerParams& p, const MachineModel& m) {
  return m.mass * m.gravity * (m.leg_rest_length + p.hop_height_m);
}

double hop_thrust(const ControllerParams& p, const MachineModel& m, const SensorReadings& s) {
  // only while the compressed leg extends: in the last 2 cm before full extension (touchdown,
  // liftoff) the leg-kinematic energy misses the body's own motion and the quotient runs away
  const double rest = m.leg_rest_length - s.leg_length;
  if (s.leg_length_rate <= 0 || rest < kThrustMinCompression) return 0.0;
  double f = (apex_energy(p, m) - stance_energy(m, s)) / rest;
  double floor = -0.5 * m.leg_spring * rest;
  return std::clamp(f, std::max(-m.max_thrust, floor), m.max_thrust);
}

Commands control_step(const ControllerParams& p, const MachineModel& h, const SensorReadings& s) {
  Commands c;
  c.law = choose_law(p, s);
  if (c.law == ControlLaw::stance) {
    // level the balance arm: the body gets -Tb
    c.tb = p.stance_kp * s.body_pitch + p.stance_kd * s.body_pitch_rate;
  } else {
    // place the leg for landing
    double target = flight_leg_angle(p, s);
    c.tb = -p.flight_kp * (s.leg_angle - target) - p.flight_kd * s.leg_angle_rate;
  }
  c.tb = std::clamp(c.tb, -h.max_hip_torque, h.max_hip_torque);
  return c;
}

}  // namespace hop
