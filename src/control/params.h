// control/params.h: [controller] — the stateless locomotion controller and the anti-slip layer.
//
// Axes: x forward, y up, z out of the plane; angles counter-clockwise positive about +z.
// Every field is a config key; its range and doc are in the key table (src/config/keys_hopper.cpp).
#pragma once

namespace hop {

/// The stateless locomotion controller and the anti-slip layer below it ([controller]).
struct ControllerParams {
  double control_period_s = 0.05;  ///< s, locomotion controller period; commands held between ticks
  // the ten tuning parameters
  double desired_speed = 1.0;      ///< m/s, desired forward speed
  double hop_thrust = 180.0;       ///< N, hop actuator force while the stance leg extends
  double stance_kp = 300.0;        ///< N·m/rad, stance law: body-pitch stiffness
  double stance_kd = 150.0;        ///< N·m·s/rad, stance law: body-pitch damping
  double flight_kp = 150.0;        ///< N·m/rad, flight law: leg-angle stiffness
  double flight_kd = 15.0;         ///< N·m·s/rad, flight law: leg-angle damping
  double stance_time = 0.26;       ///< s, expected stance duration Ts for the neutral point v·Ts/2
  double speed_gain = 0.12;        ///< m per m/s, foot placement correction per speed error
  double touchdown_load = 20.0;    ///< N, foot axial load above which the stance law is chosen
  double max_leg_angle = 0.5;      ///< rad, largest commanded leg angle from vertical in flight
  // anti-slip
  bool anti_slip = true;           ///< the anti-slip torque constraint on or off
  bool friction_adaptive = false;  ///< friction_estimate = "adaptive"
  double friction_estimate = 0.9;  ///< 1, anti-slip K when fixed
  double friction_share = 1.0;     ///< 1, the paper's "3D penalty": K used = K × share
  double anti_slip_period_s = 0.0; ///< s, anti-slip update period, 0 = every physics step
  double adaptive_initial = 0.6;   ///< 1, adaptive K at the start of a run
  double adaptive_rate = 0.05;     ///< 1/s, rise of adaptive K per second of stance without slip
  double adaptive_backoff = 0.6;   ///< 1, factor applied to K on a sensed slip (< mu_k/mu_s)
  double adaptive_floor = 0.05;    ///< 1, lowest adaptive K
  double adaptive_ceiling = 1.5;   ///< 1, highest adaptive K
  double adaptive_slip_speed = 0.05;  ///< m/s, sensed foot slip speed that triggers a back-off
  double adaptive_settle_s = 0.08;    ///< s, landing skid: slips this soon after touchdown do not count
};

}  // namespace hop
