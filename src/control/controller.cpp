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

Commands control_step(const ControllerParams& p, const ActuatorLimits& h, const SensorReadings& s) {
  Commands c;
  c.law = choose_law(p, s);
  if (c.law == ControlLaw::stance) {
    // level the balance arm: the body gets -Tb
    c.tb = p.stance_kp * s.body_pitch + p.stance_kd * s.body_pitch_rate;
    // thrust while the leg extends
    c.thrust = s.leg_length_rate > 0 ? p.hop_thrust : 0.0;
  } else {
    // place the leg for landing
    double target = flight_leg_angle(p, s);
    c.tb = -p.flight_kp * (s.leg_angle - target) - p.flight_kd * s.leg_angle_rate;
    c.thrust = 0;
  }
  c.tb = std::clamp(c.tb, -h.max_hip_torque, h.max_hip_torque);
  c.thrust = std::clamp(c.thrust, -h.max_thrust, h.max_thrust);
  return c;
}

}  // namespace hop
