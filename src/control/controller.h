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
  double foot_spring_energy = 0; ///< J, held in the foot's springs (joint encoders × known springs)
  /// N·m, the foot joint's spring and damper torque on the leg (joint encoder × known spring and
  /// damper; the sign of Tb): it turns the ground force at the foot as Tb does (anti_slip.h)
  double foot_moment = 0;
  /// 1, |Ft|/Fn of the ground force on the foot (the ankle's 2-axis force sensor) in the frame of the
  /// foot's ground-angle estimate; 0 while Fn <= 0
  double ankle_force_ratio = 0;
  /// m/s, the ankle's speed along the estimated ground from leg kinematics: the hip's velocity (the
  /// body's velocity and pitch rate) with the leg's length rate and angle rate (+ towards +x)
  double foot_speed = 0;
  /// 1, tan of the half-angle of the friction cone the anti-slip layer holds (anti_slip_cone_k of
  /// its K in use); 0 with the layer off. Reported up by the layer, read by ground-speed matching.
  double cone_k = 0;
};

/// The foot's contact as the anti-slip layer knows it (model/feet.cpp, foot_levers): how far ahead of
/// (front) and behind (back) the foot joint, along the ground with the foot flat, its ground contact
/// can lie (A: the block's ends; B: the probe's tip and the heel; C: the toe and the heel) — a foot
/// loaded with F passes at most F times these to the ground as its joint's moment, beyond that it
/// tips — and the front part's own friction where it has one (C's slippery toe, B's probe tip)
struct FootLevers {
  double front = 0;       ///< m
  double back = 0;        ///< m
  double front_mu = 1e9;  ///< 1; 1e9: the ground's (A's block is one part)
};

/// What the controller knows of the machine it drives: its actuator limits and, for the hop-height
/// law, its mass, leg spring and leg length, and for the leg servo in flight the slider's damping
/// (from [hopper]).
struct MachineModel {
  double max_hip_torque = 200.0;  ///< N·m, |Tb|
  double max_thrust = 400.0;      ///< N, |Fh| of the hop actuator beyond the spring
  double mass = 11.1;             ///< kg, the whole hopper
  /// kg, the parts below the leg spring (lower leg and foot): at rest on the ground in stance, and
  /// jerked to the body's speed when the leg reaches full extension at liftoff
  double unsprung_mass = 0;
  double leg_spring = 2200.0;     ///< N/m
  double leg_damping = 2.0;       ///< N·s/m, the leg slider's viscous damping
  double leg_rest_length = 1.0;   ///< m
  double gravity = 9.81;          ///< m/s²
  FootLevers foot;                ///< the foot's contact (anti_slip.h)
};

/// Which PD law the controller chose.
enum class ControlLaw : unsigned char { flight, stance };

/// The locomotion controller's commands (held between control ticks): the law in force and the
/// balance torque. The hop actuator's thrust is the leg servo's (hop_thrust, every servo step
/// while the stance law is in force).
struct Commands {
  ControlLaw law = ControlLaw::flight;
  double tb = 0;      ///< N·m, balance torque on the leg
};

/// Stance or flight: the stance law when the foot carries more than touchdown_load.
ControlLaw choose_law(const ControllerParams& p, const SensorReadings& s);
/// Raibert foot placement: leg angle from vertical to aim for in flight, clamped to max_leg_angle.
double flight_leg_angle(const ControllerParams& p, const SensorReadings& s);
/// s, the time to touchdown expected in flight: the hop lands at the flat hop's vertical speed
/// √(2·g·hop_height_m) (liftoff_speed aims for it on any slope), so from the body's vertical speed
/// vy the ground comes in (√(2·g·hop_height_m) + vy)/g. Negative once that speed is passed.
double time_to_touchdown(const ControllerParams& p, const MachineModel& m, const SensorReadings& s);
/// The placement angle ψ (from vertical) moved, if need be, to where the whole stance keeps the
/// leg's tilt inside the cone of half-angle a = atan(s.cone_k): the hip passes over the foot by
/// sweep = vx·stance_time/L rad, so ψ at touchdown must satisfy |ψ| <= a and |ψ − sweep| <= a. The
/// cone is taken about the vertical (exact on level ground): in flight the foot has no reading of
/// the ground to come. When no ψ fits (|sweep| > 2a) ψ is left as it is: centring such a stance on
/// the neutral point instead drops the speed correction, and on the wet-ice scenario every foot
/// then falls. Outside the cone the layer must turn the balance torque against the balance law for
/// the rest of the stance (docs/controller.md, "Ground-speed matching").
double cone_placement(const ControllerParams& p, const SensorReadings& s, double angle);
/// Whether ground-speed matching may swing the leg: always with controller.retraction_k_max 0 or the
/// layer off (s.cone_k 0, no K known); else only while the layer's K in use is at most
/// retraction_k_max (its cone s.cone_k within that K's cone narrowed by the same margin).
bool retraction_allowed(const ControllerParams& p, const SensorReadings& s);
/// The leg angle (rad) and angular rate (rad/s) the flight law tracks.
struct LegTarget {
  double angle = 0;
  double rate = 0;
};
/// The flight law's target. Without ground-speed matching: the placement angle ψ* of
/// flight_leg_angle, at rest. With it (controller.ground_speed_matching): the leg swings back at
/// ω = retraction_gain·vx/(L·cos ψ*), the rate at which the foot's forward speed relative to the hip
/// cancels the body's, over the last retraction_time_s before the expected touchdown τ, and arrives
/// at ψ* then: angle ψ* + ω·clamp(τc, −T, T), rate −ω while |τc| < T, with τc the time to touchdown
/// at the middle of the control period the command is held for (T = retraction_time_s). Clamped to
/// ±max_leg_angle. A foot that lands at the ground's speed holds from touchdown, so with the layer on
/// (s.cone_k > 0) ψ* is first placed where the stance's sweep stays inside the layer's cone
/// (cone_placement); without matching, so is ψ* with controller.cone_placement. The swing is left
/// out (ψ* at rest, placed as with matching) where retraction_allowed is false.
LegTarget flight_leg_target(const ControllerParams& p, const MachineModel& m, const SensorReadings& s);
/// Vertical energy of the hop as the sensors see it in stance, J: ½·ms·vy² + ms·g·y + ½·k·(L0 − L)²,
/// with y = L·cos(leg angle) the hip above the foot, vy its rate (leg kinematics only) and ms the
/// sprung mass (mass − unsprung_mass: the foot and lower leg stand still in stance); plus the
/// energy held in the foot's springs (foot_spring_energy), which they give back at liftoff.
double stance_energy(const MachineModel& m, const SensorReadings& s);
/// Bounds of the slope-compensated lift-off speed, as shares of the flat hop's √(2·g·hop_height_m).
/// The upper one limits the hop that the last ascent stance before a crest asks for, which lands on
/// the far side (1.0 / 1.1 / 1.2 on 100 terrains of 20-28 deg hills, falls A/B/C: 62/43/95,
/// 15/24/87, 36/20/92; docs/controller.md, "Hop height on slopes").
constexpr double kMinLiftoffShare = 0.5, kMaxLiftoffShare = 1.1;
/// m/s, the vertical lift-off speed the leg servo aims for: √(2·g·hop_height_m) on flat ground.
/// On a slope (the foot's ground-angle estimate θ, the body's speed vx) the speed at which the hip
/// meets the next foothold's ground, risen by gain·vx·tan θ·(flight time + stance_time), at the
/// flat hop's vertical speed: lower hops down a slope, higher ones up it (docs/controller.md, "Hop
/// height on slopes"). Clamped to [kMinLiftoffShare, kMaxLiftoffShare] × the flat speed.
double liftoff_speed(const ControllerParams& p, const MachineModel& m, const SensorReadings& s);
/// The hop energy to aim for, J: ms·g·L0 + ½·ms·(vy·m/ms)² with vy = liftoff_speed: at full
/// extension the sprung mass ms shares its momentum with the unsprung parts, so it must leave at
/// m/ms times the speed the whole hopper is to fly at (without unsprung mass, on flat ground:
/// m·g·(L0 + hop_height_m)).
double apex_energy(const ControllerParams& p, const MachineModel& m, const SensorReadings& s);
/// m, the hop-height law acts only while the leg is compressed more than this.
constexpr double kThrustMinCompression = 0.02;
/// The hop-height law: while the stance leg extends, the thrust that puts back over the remaining
/// extension (L0 − L) the energy the hop lacks, (E* − E)/(L0 − L); no thrust while it compresses
/// or within kThrustMinCompression of full extension. Clamped to ±max_thrust, and never below half
/// the spring force (the leg keeps pushing).
double hop_thrust(const ControllerParams& p, const MachineModel& m, const SensorReadings& s);
/// The leg servo in flight (controller.flight_shortening_m > 0; else 0): the thrust that holds the
/// leg shortened by r·share, share = clamp(1 − t / flight_extend_time_s, 0, 1) with t = −vy/g the
/// time past the apex: the whole shortening while the body rises, let out linearly over the next
/// flight_extend_time_s. (Not on the expected touchdown: in flight the controller has no slope, and
/// on an ascent the flat hop's touchdown time is late, so the leg would land short.) It cancels the
/// spring's push at that shortening, −k·r·share, and damps the unsprung mass m_u on it critically,
/// −(2·√(k·m_u) − c)·L̇ with c the slider's own damping. Clamped to ±max_thrust.
double flight_shortening_thrust(const ControllerParams& p, const MachineModel& m, const SensorReadings& s);
/// One locomotion-controller tick: the law and its balance torque, clamped to the actuator limit.
Commands control_step(const ControllerParams& p, const MachineModel& m, const SensorReadings& s);

}  // namespace hop
