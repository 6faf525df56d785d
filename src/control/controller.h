// controller.h: the stateless locomotion controller — a pure function of (parameters, sensors).
//
// Sign conventions (x forward, y up, z out of the plane, counter-clockwise positive):
//   body_pitch  balance-arm angle from level;
//   leg_angle   angle of the leg axis (ankle -> hip) from the vertical; the foot is ahead of the
//               hip when leg_angle > 0;
//   Tb          torque of the balance actuator on the leg (the body gets -Tb).
// No ODE types here: the controller can be tested without a physics engine.
#pragma once

#include "control/params.h"

namespace hop {

/// What the hopper's own sensors report at one instant.
struct SensorReadings {
  double leg_length = 1.0;       ///< m, hip to ankle
  double leg_length_rate = 0;    ///< m/s, > 0 while the leg extends
  double leg_angle = 0;          ///< rad, from vertical (see header)
  double leg_angle_rate = 0;     ///< rad/s
  double body_pitch = 0;         ///< rad
  double body_pitch_rate = 0;    ///< rad/s
  double body_vx = 0;            ///< m/s, body velocity
  double body_vy = 0;            ///< m/s
  double foot_axial = 0;         ///< N, "ankle" sensor: load along the leg (compression positive)
  double foot_lateral = 0;       ///< N, "ankle" sensor: load across the leg (along +leg normal)
  double leg_force = 0;          ///< N, sensed leg axial force Fh (spring + hop actuator)
  double ground_angle = 0;       ///< rad, the foot's own ground-slope estimate (uphill towards +x > 0)
  double foot_slip_speed = 0;    ///< m/s, sensed tangential speed of the loaded foot part at its contact
};

/// The actuators' limits ([hopper] max_hip_torque, max_thrust).
struct ActuatorLimits {
  double max_hip_torque = 200.0;  ///< N·m, |Tb|
  double max_thrust = 800.0;      ///< N, |Fh| of the hop actuator beyond the spring
};

/// Which PD law the controller chose.
enum class ControlLaw : unsigned char { flight, stance };

/// Actuator commands (held between control ticks).
struct Commands {
  ControlLaw law = ControlLaw::flight;
  double tb = 0;      ///< N·m, balance torque on the leg
  double thrust = 0;  ///< N, hop actuator force along the leg (added to the spring)
};

/// Stance or flight: the stance law when the foot carries more than touchdown_load.
ControlLaw choose_law(const ControllerParams& p, const SensorReadings& s);
/// Raibert foot placement: leg angle from vertical to aim for in flight, clamped to max_leg_angle.
double flight_leg_angle(const ControllerParams& p, const SensorReadings& s);
/// One locomotion-controller tick: the law and its commands, clamped to the actuator limits.
Commands control_step(const ControllerParams& p, const ActuatorLimits& lim, const SensorReadings& s);

}  // namespace hop
