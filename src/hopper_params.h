// hopper_params.h: [hopper], [controller], [feet.A|B|C] and the physics step.
#pragma once

namespace hop {

/// The hopper's mechanics ([hopper]). The simulator owner extends this.
struct HopperParams {
  double body_mass = 10.0;      ///< kg, balance arm (body)
  double body_inertia = 10.0;   ///< kg·m²
  double leg_mass = 1.0;        ///< kg
  double leg_inertia = 1.0;     ///< kg·m²
  double leg_rest_length = 1.0; ///< m
  double leg_spring = 1000.0;   ///< N/m
  double hip_offset = 0.4;      ///< m, hip below the body's centre of mass
};

/// The locomotion controller and the anti-slip layer ([controller]).
struct ControllerParams {
  double control_period_s = 0.05;  ///< s
  bool anti_slip = true;
  bool friction_adaptive = false;  ///< friction_estimate = "adaptive"
  double friction_estimate = 0.9;  ///< K when fixed
  double desired_speed = 1.0;      ///< m/s
};

/// Feet A, B, C ([feet.A], [feet.B], [feet.C]). The simulator owner fills these in.
struct FootParams {};
struct FeetParams {
  FootParams A, B, C;
};

/// Physics stepping.
struct SimParams {
  double dt = 0.001;  ///< s, physics step
};

}  // namespace hop
