// hopper_params.h: [hopper], [controller], [feet.A|B|C] and [sim] — the model, never run state.
//
// Axes: x forward, y up, z out of the plane; angles counter-clockwise positive about +z.
// Every field is a config key (src/config_keys_hopper.cpp) with the same unit and range.
#pragma once

namespace hop {

/// The hopper's mechanics ([hopper]).
struct HopperParams {
  double body_mass = 10.0;       ///< kg, balance arm (body, the reaction mass), [0.1, 1000]
  double body_inertia = 10.0;    ///< kg·m², body about z, [0.01, 1000]
  double arm_length = 1.6;       ///< m, collision length of the balance arm (thin box), [0.1, 10]
  double arm_thickness = 0.06;   ///< m, collision thickness of the arm, [0.005, 1]
  double leg_mass = 1.0;         ///< kg, whole leg (upper + lower), [0.01, 100]
  double leg_inertia = 1.0;      ///< kg·m², whole leg about its centre, [0.001, 100]
  double lower_leg_fraction = 0.3;  ///< 1, share of leg mass and inertia in the sliding lower leg, [0.05, 0.95]
  double leg_rest_length = 1.0;  ///< m, hip to ankle at full extension (hard stop), [0.2, 5]
  double leg_travel = 0.3;       ///< m, spring travel from full extension to the lower hard stop, [0.01, 2]
  double leg_spring = 1000.0;    ///< N/m, leg spring, [1, 1e6]
  double leg_damping = 2.0;      ///< N·s/m, viscous damping of the leg slider, [0, 1e4]
  double leg_bumper_travel = 0.0;     ///< m, last part of the travel where a rubber bumper engages (0 = none), [0, 2]
  double leg_bumper_stiffness = 1e4;  ///< N/m, bumper stiffness, [0, 1e7]
  double leg_bumper_damping = 100.0;  ///< N·s/m, bumper damping (only while compressing it), [0, 1e5]
  double hip_offset = 0.4;       ///< m, hip below the body's centre of mass, [0, 5]
  double max_hip_torque = 200.0; ///< N·m, balance actuator limit |Tb|, [0, 1e5]
  double max_thrust = 800.0;     ///< N, hop actuator limit |Fh| beyond the spring, [0, 1e6]
  double start_height = 0.05;    ///< m, foot clearance above the ground at the start, [0, 5]
};

/// The stateless locomotion controller and the anti-slip layer below it ([controller]).
struct ControllerParams {
  double control_period_s = 0.05;  ///< s, locomotion controller period; commands held between ticks, [0.001, 1]
  // the ten tuning parameters
  double desired_speed = 1.0;      ///< m/s, desired forward speed, [-5, 5]
  double hop_thrust = 180.0;       ///< N, hop actuator force while the stance leg extends, [0, 1e5]
  double stance_kp = 300.0;        ///< N·m/rad, stance law: body-pitch stiffness, [0, 1e5]
  double stance_kd = 150.0;        ///< N·m·s/rad, stance law: body-pitch damping, [0, 1e5]
  double flight_kp = 150.0;        ///< N·m/rad, flight law: leg-angle stiffness, [0, 1e5]
  double flight_kd = 15.0;         ///< N·m·s/rad, flight law: leg-angle damping, [0, 1e5]
  double stance_time = 0.26;       ///< s, expected stance duration Ts for the neutral point v·Ts/2, [0.01, 5]
  double speed_gain = 0.12;        ///< m per m/s, foot placement correction per speed error, [0, 5]
  double touchdown_load = 20.0;    ///< N, foot axial load above which the stance law is chosen, [0, 1e4]
  double max_leg_angle = 0.5;      ///< rad, largest commanded leg angle from vertical in flight, [0, 1.5]
  // anti-slip
  bool anti_slip = true;           ///< the anti-slip torque constraint on or off
  bool friction_adaptive = false;  ///< friction_estimate = "adaptive"
  double friction_estimate = 0.9;  ///< 1, anti-slip K when fixed, [0, 5]
  double friction_share = 1.0;     ///< 1, the paper's "3D penalty": K used = K × share, [0, 1]
  double anti_slip_period_s = 0.0; ///< s, anti-slip update period, 0 = every physics step, [0, 1]
  double adaptive_initial = 0.6;   ///< 1, adaptive K at the start of a run, [0, 5]
  double adaptive_rate = 0.05;     ///< 1/s, rise of adaptive K per second of stance without slip, [0, 100]
  double adaptive_backoff = 0.6;   ///< 1, factor applied to K on a sensed slip (< mu_k/mu_s), [0.01, 1]
  double adaptive_floor = 0.05;    ///< 1, lowest adaptive K, [0, 5]
  double adaptive_ceiling = 1.5;   ///< 1, highest adaptive K, [0, 5]
  double adaptive_slip_speed = 0.05;  ///< m/s, sensed foot slip speed that triggers a back-off, [0.001, 10]
  double adaptive_settle_s = 0.08;    ///< s, landing skid: slips this soon after touchdown do not count, [0, 1]
};

/// Foot A: a block on an ankle hinge with a rotational spring; ground angle from the ankle deflection.
struct FootAParams {
  double length = 0.20;        ///< m, block length along the sole, [0.02, 1]
  double height = 0.04;        ///< m, block height, [0.005, 0.5]
  double mass = 0.1;           ///< kg, [0.001, 10]
  double ankle_spring = 8.0;   ///< N·m/rad, rotational spring at the ankle, [0, 1e4]
  double ankle_damping = 0.05; ///< N·m·s/rad, [0, 1e3]
  double ankle_limit = 0.6;    ///< rad, ankle hinge stops at ± this, [0.01, 1.5]
  double toe_ahead = 0.04;     ///< m, ankle ahead of the block centre (negative = behind), [-0.5, 0.5]
};

/// Foot B: a round load-bearing heel and a passive sprung ground-angle probe ahead of it.
struct FootBParams {
  double heel_radius = 0.05;   ///< m, heel sphere radius (fixed to the lower leg), [0.005, 0.5]
  double probe_length = 0.25;  ///< m, heel centre to probe tip, [0.02, 2]
  double probe_radius = 0.01;  ///< m, probe tip radius, [0.001, 0.2]
  double probe_mass = 0.02;    ///< kg, [0.001, 10]
  double probe_spring = 0.6;   ///< N·m/rad, spring pushing the probe down, [0, 1e3]
  double probe_damping = 0.005;  ///< N·m·s/rad, [0, 100]
  double probe_rest = -0.4;    ///< rad, probe rest angle below the sole line (negative = tip down), [-1.5, 0]
  // 0.8: the probe's up-stop (rest + 0.8 = 0.4 rad above the leg normal) must clear the slopes the
  // probe meets. With 0.6 the probe hit its stop on grades above ~15 deg plus the leg tilt, became a
  // rigid strut 25 cm ahead of the heel and threw the hopper back down every ascent of the feet
  // scenario (B 10 m against A 31 m in 30 s); with 0.8 it climbs them (28.5 m, seed 7, 200 terrains).
  // 1.0 (0.6 rad above the leg normal): on the 20-28 deg hills of feet-bumper the 0.8 stop was reached
  // again at the foot of 28 deg ramps and B bounced back down (terrain 94, seed 7: 5.9 m in 30 s);
  // with 1.0 B's mean speed there is 0.907 m/s against 0.754 (seed 7, 100 terrains), and on the feet
  // scenario's 14-23 deg hills nothing changes (0.952 m/s either way).
  double probe_limit = 1.0;    ///< rad, probe hinge stops at rest ± this, [0.01, 1.5]
};

/// Foot C: sprung toe, rubbery heel, slippery toe, crest-sensing sole and an anti-extension rope.
struct FootCParams {
  double length = 0.22;          ///< m, heel centre to toe centre, [0.02, 1]
  double heel_radius = 0.04;     ///< m, [0.005, 0.5]
  double toe_radius = 0.015;     ///< m, [0.002, 0.2]
  double mass = 0.1;             ///< kg, [0.001, 10]
  double heel_ahead = 0.0;       ///< m, heel centre (the foot hinge) ahead of the leg axis (negative = behind), [-0.5, 0.5]
  double heel_stiffness = 4.0e4; ///< N/m, rubbery heel (in series with the ground), [1, 1e9]
  double heel_damping = 600.0;   ///< N·s/m, heel damping (in series with the ground), [0, 1e7]
  double toe_mu = 0.2;           ///< 1, toe friction K (min with the ground's mu), [0, 5]
  double toe_spring = 6.0;       ///< N·m/rad, ankle spring pushing the toe down, [0, 1e4]
  double toe_damping = 0.05;     ///< N·m·s/rad, [0, 1e3]
  double toe_preload = 0.3;      ///< rad, spring rest angle, toe down from the leg normal, [0, 1.5]
  double rope_limit = 0.45;      ///< rad, the rope stops the toe going further down than this, [0.01, 1.5]
  // toe-up stop 0.8 rad (was 0.6): late in an ascent stance the hip passes over the flat foot and the
  // hinge opens toe-up; on 20-28 deg grades it reached 0.6, the heel levered up onto the slippery toe
  // and the hopper pitched back (replay of feet-bumper terrain 4, seed 7). Falls of C, seed 7, 200
  // terrains: feet scenario 9 (0.6) / 4 (0.8) / 4 (1.0); feet-bumper 103 / 45 / 44.
  double heel_limit = 0.8;       ///< rad, toe-up hard stop, [0.01, 1.5]
  double sole_thickness = 0.01;  ///< m, crest-sensing sole box between heel and toe, [0.001, 0.1]
};

/// The three feet ([feet.A], [feet.B], [feet.C]).
struct FeetParams {
  FootAParams A;
  FootBParams B;
  FootCParams C;
};

/// Physics stepping and the fall rule for arm touches ([sim]).
struct SimParams {
  double dt = 0.001;               ///< s, physics step (dWorldStep), [1e-5, 0.01]
  double stick_speed = 0.01;       ///< m/s, contact tangential speed below which mu_s is used, [0, 10]
  double slide_speed = 0.02;       ///< m/s, above which mu_k is used (hysteresis between), [0, 10]
  double arm_touch_force = 300.0;  ///< N, an arm touch above this normal force is a body-contact fall, [0, 1e6]
  double arm_touch_s = 0.3;        ///< s, an arm touch longer than this is a body-contact fall, [0, 60]
  double max_energy = 1.0e5;       ///< J, mechanical energy above which the run is a sim_error, [1, 1e12]
};

}  // namespace hop
