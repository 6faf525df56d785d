// model/params.h: [hopper] and [feet.A|B|C] — the mechanics of the hopper, never run state.
//
// Axes: x forward, y up, z out of the plane; angles counter-clockwise positive about +z.
// Every field is a config key; its range and doc are in the key table (src/config/keys_hopper.cpp).
#pragma once

namespace hop {

/// The hopper's mechanics ([hopper]). docs/controller.md ("Sizing") derives the leg from the
/// regulated hop: a landing from the commanded apex stops well inside the travel, at a few body
/// weights; the bumper at the end of the travel is reached in at most a few per cent of stances.
struct HopperParams {
  double body_mass = 10.0;       ///< kg, balance arm (body, the reaction mass)
  // a 10 kg arm 1.6 m long has 2.13 kg·m² as a uniform bar and at most 6.4 with all its mass at the
  // tips; 5.0 is a balance arm whose end weights carry about three quarters of its mass, a reaction
  // mass (Raibert's simulation used 10, which no 1.6 m arm of 10 kg can have). With 3.0 the slippery
  // scenario's hopper fell within 5 s at K = 0.08 (6 of 6 terrains); with 5.0 none did until the cone
  // margin of Dec 23, after which K = 0.08 stays up only on about Raibert's 10 (a 2.2 m arm) with the
  // stance gains scaled (docs/reproduction-notes.md, "The balance arm"; slippery-heavy-arm.toml).
  double body_inertia = 5.0;     ///< kg·m², body about z (at most body_mass·(arm_length/2)²)
  double arm_length = 1.6;       ///< m, collision length of the balance arm (thin box)
  double arm_thickness = 0.06;   ///< m, collision thickness of the arm
  double leg_mass = 1.0;         ///< kg, whole leg (upper + lower)
  // a 1 kg rod of 1 m has 0.083 kg·m² about its centre (at most 0.25 with all mass at the ends)
  double leg_inertia = 0.08;     ///< kg·m², whole leg about its centre (at most leg_mass·(rest length/2)²)
  // the sliding lower leg is light (0.15 kg): its impact at touchdown is part of the peak ground force
  double lower_leg_fraction = 0.15;  ///< 1, share of leg mass and inertia in the sliding lower leg
  double leg_rest_length = 1.0;  ///< m, hip to ankle at full extension (upper stop)
  double leg_travel = 0.40;      ///< m, spring travel from full extension to the end of travel
  double leg_spring = 2200.0;    ///< N/m, leg spring (sizing: docs/controller.md)
  double leg_damping = 2.0;      ///< N·s/m, viscous damping of the leg slider
  double leg_bumper_travel = 0.05;      ///< m, last part of the travel where a rubber bumper engages (0 = none)
  double leg_bumper_stiffness = 2.0e4;  ///< N/m, bumper stiffness
  double leg_bumper_damping = 300.0;    ///< N·s/m, bumper damping (only while compressing it)
  double hip_offset = 0.4;       ///< m, hip below the body's centre of mass
  double max_hip_torque = 200.0; ///< N·m, balance actuator limit |Tb|
  double max_thrust = 400.0;     ///< N, hop actuator limit |Fh| beyond the spring
  double start_height = 0.05;    ///< m, foot clearance above the ground at the start
};

/// Foot A: a block on an ankle hinge with a rotational spring; ground angle from the ankle deflection.
struct FootAParams {
  double length = 0.20;        ///< m, block length along the sole
  double height = 0.04;        ///< m, block height
  // 0.1 kg: a 20 x 10 cm sole of 4 mm hard rubber (96 g) on a foam core, the block 10 cm deep as
  // its collision box (a solid block of that size would weigh 0.8 kg in rubber, 2.2 kg in aluminium)
  double mass = 0.1;           ///< kg
  double ankle_spring = 8.0;   ///< N·m/rad, rotational spring at the ankle
  double ankle_damping = 0.05; ///< N·m·s/rad
  double ankle_limit = 0.6;    ///< rad, ankle hinge stops at ± this
  double toe_ahead = 0.04;     ///< m, ankle ahead of the block centre (negative = behind)
};

/// Foot B: a round load-bearing heel and a passive sprung ground-angle probe ahead of it.
struct FootBParams {
  double heel_radius = 0.05;   ///< m, heel sphere radius (fixed to the lower leg)
  double probe_length = 0.25;  ///< m, heel centre to probe tip
  double probe_radius = 0.01;  ///< m, probe tip radius
  // 0.02 kg: a 25 cm carbon tube of 8 / 6 mm (9 g), a 2 cm plastic tip ball (6 g) and its hinge
  double probe_mass = 0.02;    ///< kg
  double probe_spring = 0.6;   ///< N·m/rad, spring pushing the probe down
  // 0.03: the critical damping 2·sqrt(k·I) of the probe (k = probe_spring 0.6 N·m/rad, I = m·l²/3 =
  // 4.2e-4 kg·m² about its hinge: 0.032). Until Dec 18 it was 0.005 (damping ratio 0.16, never
  // measured): the probe rang after lift-off and on 20-28 deg ascents sometimes swung to its down-stop,
  // then met the ground before the heel (feet-steep, terrains 0-39, 1 ms traces: 19 such swings in 40
  // runs, and 7 of their 10 falls came 0.14-0.61 s after one; at 0.03 one swing, 3 falls). Falls of
  // 300 on feet-steep by probe_damping: 0.005 67, 0.01 70, 0.02 45, 0.03 24, 0.04 24, 0.055 13,
  // 0.08 13; on feet.toml's 14-23 deg hills none at any. More damping falls less still but lags the
  // ground: B's |ground-angle error| over the first 10 ms of stance on feet.toml is 1.88 deg at 0.005,
  // 2.15 at 0.03, 2.49 at 0.055 (A's 2.35). So the value is the probe's critical damping, from its k
  // and I, not the damping with the fewest falls. These falls are with the tip at the ground's
  // friction, before probe_mu below (docs/controller.md, "The feet on 20-28 deg hills").
  double probe_damping = 0.03;  ///< N·m·s/rad
  double probe_rest = -0.4;    ///< rad, probe rest angle below the sole line (negative = tip down)
  // 0.8: the probe's up-stop (rest + 0.8 = 0.4 rad above the leg normal) must clear the slopes the
  // probe meets. With 0.6 the probe hit its stop on grades above ~15 deg plus the leg tilt, became a
  // rigid strut 25 cm ahead of the heel and threw the hopper back down every ascent of the feet
  // scenario (B 10 m against A 31 m in 30 s); with 0.8 it climbs them (28.5 m, seed 7, 200 terrains).
  // 1.0 (0.6 rad above the leg normal): on the 20-28 deg hills of feet-bumper the 0.8 stop was reached
  // again at the foot of 28 deg ramps and B bounced back down (terrain 94, seed 7: 5.9 m in 30 s);
  // with 1.0 B's mean speed there is 0.907 m/s against 0.754 (seed 7, 100 terrains), and on the feet
  // scenario's 14-23 deg hills nothing changes (0.952 m/s either way).
  double probe_limit = 1.0;    ///< rad, probe hinge stops at rest ± this
  // 0.2, a slippery tip (the paper's K for foot C's slippery toe; a skid or a roller on a real probe).
  // With the ground's friction (clay 0.9) the tip, dragged up an ascent ahead of the heel, wedged in
  // its friction cone and pushed on the leg as a strut 25 cm ahead of the heel, which its 0.6 N·m/rad
  // spring (about 1 N at the tip) cannot do: its ground force exceeded 50 N for 8.5 ms per 30 s run
  // (1.1 ms at 0.2; an experiment build's counters, feet-steep terrains 0-99). That was most of B's
  // falls on 20-28 deg hills, and of their step dependence (docs/performance.md, "The steep hills
  // converge at 8 substeps"). feet-steep, 300 terrains, falls of B at the default step / with all
  // contact in 8 substeps (8 ms flight step): tip mu 0.9 24 / 58; 0.4 6 / 23; 0.2 2 / 9; 0.1 0 / 4;
  // the tip without ground contact (experiment build, ideal sensor) 0 / 2. The tip's friction also
  // drags the probe off the ground's line: B's |ground-angle error| over the first 10 ms of stance on
  // feet.toml is 2.02 deg at 0.2 against 2.15 at 0.9, and its signed error uphill of a crest -13.3
  // against -13.6 (the paper's crest error is kept). feet-crest-wet: B falls on 3 of 300 against 13.
  double probe_mu = 0.2;       ///< 1, probe tip friction K (min with the ground's mu)
};

/// Foot C: sprung toe, rubbery heel, slippery toe, crest-sensing sole and an anti-extension rope.
struct FootCParams {
  double length = 0.22;          ///< m, heel centre to toe centre
  double heel_radius = 0.04;     ///< m
  double toe_radius = 0.015;     ///< m
  // 0.04 kg: a 22 x 3 cm carbon plate of 2 mm (21 g), the 3 cm toe ball of plastic, hollow (10 g),
  // and the hinge fitting (10 g). Until Dec 23 0.1 kg, 5 times B's probe: its swing after liftoff
  // re-compressed the leg (feet.toml, C only, 24 terrains: 2 falls at 0.1 kg, 1 at 0.04)
  double mass = 0.04;            ///< kg
  double heel_ahead = 0.0;       ///< m, heel centre (the foot hinge) ahead of the leg axis (negative = behind)
  // the rubbery heel is a compliant element of its own: the heel sphere rides on a sprung slider
  // along the leg, so that the ground contact stays stiff (millimetres of penetration)
  double heel_stiffness = 1.5e5; ///< N/m, rubbery heel: spring of the heel slider (3 mm at 4 body weights)
  double heel_damping = 300.0;   ///< N·s/m, heel damping (heel slider)
  // 0.05 kg: a hollow rubber ball of 8 cm (a tennis ball, 6.7 cm, weighs 58 g; a solid one 0.3 kg)
  double heel_mass = 0.05;       ///< kg, the heel sphere on its slider
  double toe_mu = 0.2;           ///< 1, toe friction K (min with the ground's mu)
  double toe_spring = 6.0;       ///< N·m/rad, ankle spring pushing the toe down
  double toe_damping = 0.05;     ///< N·m·s/rad
  // The rope is shorter than the spring would go: the spring's rest angle lies 0.05 rad beyond it,
  // so in flight the toe hangs on the taut rope with 0.3 N*m (7 times the foot's own weight torque)
  // and the rope, not the spring, sets where the toe is when the foot meets the ground. Until Dec 23
  // the rest angle (0.3) lay inside the rope (0.45): the rope was slack and the toe swung.
  double toe_preload = 0.45;     ///< rad, spring rest angle, toe down from the leg normal (beyond the rope)
  // 0.40 rad: at the touchdown leg angle of 0.8 m/s (0.09 rad, foot ahead) the toe points 0.31 rad
  // (18 deg) below the horizontal, its bottom 6.6 cm below the heel's: it meets descents of up to
  // 18 deg at first contact and the steeper ones as the leg sweeps forward. A higher toe touches the
  // ascents less but no longer senses the descents (feet.toml, C, 24 terrains, median |ground-angle
  // error| on descents / share of ascent flight with the foot touching on feet-steep's 12 terrains;
  // preload 0.05-0.1 rad beyond the rope): rope 0.05: 22.8 deg / 29 %; 0.15: 18.3 / 38 %; 0.30:
  // 10.2 / 50 %; 0.40: 4.3 / 51 %; the slack rope of before: 5.4 / 45 %. Falls of C on feet.toml's
  // first 72 terrains: 8 before, 8 at 0.40, 3 at 0.30.
  double rope_limit = 0.40;      ///< rad, the rope stops the toe going further down than this
  // toe-up stop 0.8 rad (was 0.6): late in an ascent stance the hip passes over the flat foot and the
  // hinge opens toe-up; on 20-28 deg grades it reached 0.6, the heel levered up onto the slippery toe
  // and the hopper pitched back (replay of feet-bumper terrain 4, seed 7). Falls of C, seed 7, 200
  // terrains: feet scenario 9 (0.6) / 4 (0.8) / 4 (1.0); feet-bumper 103 / 45 / 44.
  // (reached: the foot's turn on feet-steep's 20-28 deg hills goes to 0.800 rad, 12 terrains)
  double heel_limit = 0.8;       ///< rad, toe-up hard stop
  double sole_thickness = 0.01;  ///< m, crest-sensing sole box between heel and toe
  bool sole = true;              ///< the sole on or off (its ablation: c-ablation.toml)
};

/// Solver constants of the hopper's joints and contacts (config keys sim.*).
struct SolverParams {
  double joint_stop_erp = 0.3;     ///< 1, error reduction of the leg-slider and foot-hinge stops
  double leg_stop_cfm = 1e-7;      ///< constraint force mixing of the leg-slider stops (softness)
  double foot_stop_cfm = 1e-6;     ///< constraint force mixing of the foot-hinge stops
  double bounce_min_speed = 0.05;  ///< m/s, contacts slower than this do not bounce (restitution off)
};

/// The three feet ([feet.A], [feet.B], [feet.C]).
struct FeetParams {
  FootAParams A;
  FootBParams B;
  FootCParams C;
};

}  // namespace hop
