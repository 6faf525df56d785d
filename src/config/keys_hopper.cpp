// keys_hopper.cpp: the [hopper], [controller], [feet.*] and [sim] keys (owner: simulator).
// Units and ranges match the field comments in src/model/params.h, src/control/params.h, src/sim/params.h.
#include "config/config.h"

namespace hop {

// one real key bound to a Config field, allowed in [[variants]]
#define HOP_REAL(name, unit, lo, hi, doc, member) \
  k.push_back(variant_ok(real_key(name, unit, lo, hi, doc, [](Config& c) -> double& { return c.member; })))
#define HOP_INT(name, unit, lo, hi, doc, member) \
  k.push_back(variant_ok(int_key(name, unit, lo, hi, doc, [](Config& c) -> int& { return c.member; })))
#define HOP_BOOL(name, doc, member) \
  k.push_back(variant_ok(bool_key(name, doc, [](Config& c) -> bool& { return c.member; })))

void add_hopper_keys(std::vector<KeyDef>& k) {
  // [hopper]
  HOP_REAL("hopper.body_mass", "kg", 0.1, 1000, "mass of the body (balance arm)", hopper.body_mass);
  HOP_REAL("hopper.body_inertia", "kg*m^2", 0.01, 1000, "body moment of inertia about z", hopper.body_inertia);
  HOP_REAL("hopper.arm_length", "m", 0.1, 10, "collision length of the balance arm", hopper.arm_length);
  HOP_REAL("hopper.arm_thickness", "m", 0.005, 1, "collision thickness of the balance arm", hopper.arm_thickness);
  HOP_REAL("hopper.leg_mass", "kg", 0.01, 100, "mass of the whole leg (upper + lower)", hopper.leg_mass);
  HOP_REAL("hopper.leg_inertia", "kg*m^2", 0.001, 100, "moment of inertia of the whole leg", hopper.leg_inertia);
  HOP_REAL("hopper.lower_leg_fraction", "1", 0.05, 0.95, "share of leg mass and inertia in the sliding lower leg",
           hopper.lower_leg_fraction);
  HOP_REAL("hopper.leg_rest_length", "m", 0.2, 5, "hip to ankle at full extension (hard stop)", hopper.leg_rest_length);
  HOP_REAL("hopper.leg_travel", "m", 0.01, 2, "leg spring travel to the lower hard stop", hopper.leg_travel);
  HOP_REAL("hopper.leg_spring", "N/m", 1, 1e6, "leg spring stiffness", hopper.leg_spring);
  HOP_REAL("hopper.leg_damping", "N*s/m", 0, 1e4, "viscous damping of the leg slider", hopper.leg_damping);
  HOP_REAL("hopper.leg_bumper_travel", "m", 0, 2, "last part of the leg travel where a rubber bumper engages (0 = none)",
           hopper.leg_bumper_travel);
  HOP_REAL("hopper.leg_bumper_stiffness", "N/m", 0, 1e7, "leg bumper stiffness", hopper.leg_bumper_stiffness);
  HOP_REAL("hopper.leg_bumper_damping", "N*s/m", 0, 1e5, "leg bumper damping while it is compressed further",
           hopper.leg_bumper_damping);
  HOP_REAL("hopper.hip_offset", "m", 0, 5, "hip below the body's centre of mass", hopper.hip_offset);
  HOP_REAL("hopper.max_hip_torque", "N*m", 0, 1e5, "balance actuator limit |Tb|", hopper.max_hip_torque);
  HOP_REAL("hopper.max_thrust", "N", 0, 1e6, "hop actuator limit beyond the spring", hopper.max_thrust);
  HOP_REAL("hopper.start_height", "m", 0, 5, "foot clearance above the ground at the start", hopper.start_height);

  // [controller]
  HOP_REAL("controller.control_period_s", "s", 0.001, 1,
           "period of the locomotion controller; commands are held between ticks", controller.control_period_s);
  HOP_REAL("controller.desired_speed", "m/s", -5, 5, "desired forward speed", controller.desired_speed);
  HOP_REAL("controller.hop_height_m", "m", 0.02, 2, "commanded hop height: foot clearance at the apex (vertical leg)",
           controller.hop_height_m);
  HOP_REAL("controller.hop_slope_gain", "1", 0, 2,
           "slope compensation of the hop: 1 = land at the flat hop's vertical speed on the sensed slope, 0 = off",
           controller.hop_slope_gain);
  HOP_REAL("controller.stance_kp", "N*m/rad", 0, 1e5, "stance law: body-pitch stiffness", controller.stance_kp);
  HOP_REAL("controller.stance_kd", "N*m*s/rad", 0, 1e5, "stance law: body-pitch damping", controller.stance_kd);
  HOP_REAL("controller.flight_kp", "N*m/rad", 0, 1e5, "flight law: leg-angle stiffness", controller.flight_kp);
  HOP_REAL("controller.flight_kd", "N*m*s/rad", 0, 1e5, "flight law: leg-angle damping", controller.flight_kd);
  HOP_REAL("controller.stance_time", "s", 0.01, 5, "expected stance duration Ts (neutral point v*Ts/2)",
           controller.stance_time);
  HOP_REAL("controller.speed_gain", "m/(m/s)", 0, 5, "foot placement correction per unit speed error",
           controller.speed_gain);
  HOP_REAL("controller.touchdown_load", "N", 0, 1e4, "foot axial load above which the stance law is chosen",
           controller.touchdown_load);
  HOP_REAL("controller.max_leg_angle", "rad", 0, 1.5, "largest commanded leg angle from vertical in flight",
           controller.max_leg_angle);
  HOP_BOOL("controller.anti_slip", "the anti-slip torque constraint on or off", controller.anti_slip);
  HOP_BOOL("controller.ground_angle_oracle",
           "diagnostic: the controller reads the terrain's true slope under the foot instead of the foot's "
           "ground-angle estimate (an ideal sensor, to tell a foot's sensing error from its mechanics)",
           controller.ground_angle_oracle);
  KeyDef fe = real_key("controller.friction_estimate", "1", 0, 5,
                       "anti-slip friction estimate K, or \"adaptive\" (see controller.adaptive_*)",
                       [](Config& c) -> double& { return c.controller.friction_estimate; });
  fe.type = KeyType::RealOrAdaptive;
  fe.adaptive_flag = [](Config& c) -> bool& { return c.controller.friction_adaptive; };
  k.push_back(variant_ok(fe));
  HOP_REAL("controller.friction_share", "1", 0, 1,
           "3D penalty: the anti-slip K used is friction_estimate x friction_share (0.707 = two axes)",
           controller.friction_share);
  HOP_REAL("controller.anti_slip_period_s", "s", 0, 1, "anti-slip update period, 0 = every physics step",
           controller.anti_slip_period_s);
  HOP_REAL("controller.adaptive_initial", "1", 0, 5, "adaptive K at the start of a run", controller.adaptive_initial);
  HOP_REAL("controller.adaptive_rate", "1/s", 0, 100, "adaptive K rise per second of stance without slip",
           controller.adaptive_rate);
  HOP_REAL("controller.adaptive_backoff", "1", 0.01, 1, "factor applied to adaptive K on a sensed slip",
           controller.adaptive_backoff);
  HOP_REAL("controller.adaptive_floor", "1", 0, 5, "lowest adaptive K", controller.adaptive_floor);
  HOP_REAL("controller.adaptive_ceiling", "1", 0, 5, "highest adaptive K", controller.adaptive_ceiling);
  HOP_REAL("controller.adaptive_slip_speed", "m/s", 0.001, 10, "sensed foot slip speed that triggers a back-off",
           controller.adaptive_slip_speed);
  HOP_REAL("controller.adaptive_slip_min_s", "s", 0, 1,
           "a sensed slip must last this long to start an episode, and calm this long to end it",
           controller.adaptive_slip_min_s);
  HOP_REAL("controller.adaptive_settle_s", "s", 0, 1, "landing skid: slips this soon after touchdown do not count",
           controller.adaptive_settle_s);

  // [feet.A]
  HOP_REAL("feet.A.length", "m", 0.02, 1, "block length along the sole", feet.A.length);
  HOP_REAL("feet.A.height", "m", 0.005, 0.5, "block height", feet.A.height);
  HOP_REAL("feet.A.mass", "kg", 0.001, 10, "block mass", feet.A.mass);
  HOP_REAL("feet.A.ankle_spring", "N*m/rad", 0, 1e4, "rotational spring at the ankle", feet.A.ankle_spring);
  HOP_REAL("feet.A.ankle_damping", "N*m*s/rad", 0, 1e3, "ankle damping", feet.A.ankle_damping);
  HOP_REAL("feet.A.ankle_limit", "rad", 0.01, 1.5, "ankle hinge stops at +- this", feet.A.ankle_limit);
  HOP_REAL("feet.A.toe_ahead", "m", -0.5, 0.5, "ankle ahead of the block centre", feet.A.toe_ahead);
  // [feet.B]
  HOP_REAL("feet.B.heel_radius", "m", 0.005, 0.5, "round heel radius", feet.B.heel_radius);
  HOP_REAL("feet.B.probe_length", "m", 0.02, 2, "heel centre to probe tip", feet.B.probe_length);
  HOP_REAL("feet.B.probe_radius", "m", 0.001, 0.2, "probe tip radius", feet.B.probe_radius);
  HOP_REAL("feet.B.probe_mass", "kg", 0.001, 10, "probe mass", feet.B.probe_mass);
  HOP_REAL("feet.B.probe_spring", "N*m/rad", 0, 1e3, "spring pushing the probe down", feet.B.probe_spring);
  HOP_REAL("feet.B.probe_damping", "N*m*s/rad", 0, 100, "probe damping", feet.B.probe_damping);
  HOP_REAL("feet.B.probe_rest", "rad", -1.5, 0, "probe rest angle below the sole line", feet.B.probe_rest);
  HOP_REAL("feet.B.probe_limit", "rad", 0.01, 1.5, "probe stops at rest +- this", feet.B.probe_limit);
  HOP_REAL("feet.B.probe_mu", "1", 0, 5, "probe tip friction (min with the ground's mu)", feet.B.probe_mu);
  // [feet.C]
  HOP_REAL("feet.C.length", "m", 0.02, 1, "heel centre to toe centre", feet.C.length);
  HOP_REAL("feet.C.heel_radius", "m", 0.005, 0.5, "rubbery heel radius", feet.C.heel_radius);
  HOP_REAL("feet.C.toe_radius", "m", 0.002, 0.2, "slippery toe radius", feet.C.toe_radius);
  HOP_REAL("feet.C.mass", "kg", 0.001, 10, "foot mass", feet.C.mass);
  HOP_REAL("feet.C.heel_ahead", "m", -0.5, 0.5, "heel centre (the foot hinge) ahead of the leg axis", feet.C.heel_ahead);
  HOP_REAL("feet.C.heel_stiffness", "N/m", 1, 1e9, "rubbery heel: spring of the heel slider", feet.C.heel_stiffness);
  HOP_REAL("feet.C.heel_damping", "N*s/m", 0, 1e7, "rubbery heel: damping of the heel slider", feet.C.heel_damping);
  HOP_REAL("feet.C.heel_mass", "kg", 0.001, 10, "rubbery heel: mass of the heel sphere on its slider", feet.C.heel_mass);
  HOP_REAL("feet.C.toe_mu", "1", 0, 5, "slippery toe friction (min with the ground's mu)", feet.C.toe_mu);
  HOP_REAL("feet.C.toe_spring", "N*m/rad", 0, 1e4, "ankle spring pushing the toe down", feet.C.toe_spring);
  HOP_REAL("feet.C.toe_damping", "N*m*s/rad", 0, 1e3, "ankle damping", feet.C.toe_damping);
  HOP_REAL("feet.C.toe_preload", "rad", 0, 1.5, "spring rest angle, toe down", feet.C.toe_preload);
  HOP_REAL("feet.C.rope_limit", "rad", 0.01, 1.5, "rope: furthest toe-down angle", feet.C.rope_limit);
  HOP_REAL("feet.C.heel_limit", "rad", 0.01, 1.5, "toe-up hard stop", feet.C.heel_limit);
  HOP_REAL("feet.C.sole_thickness", "m", 0.001, 0.1, "crest-sensing sole thickness", feet.C.sole_thickness);
  HOP_BOOL("feet.C.sole", "the crest-sensing sole on or off (off: heel and toe only)", feet.C.sole);

  // [sim]
  HOP_REAL("sim.dt", "s", 1e-5, 0.01, "physics step (dWorldStep)", sim.dt);
  // at most 8 ms: the foot springs are explicit, and A's ankle (115 rad/s) swings in flight. The
  // default batch at 10 ms (omega h 1.15) ended 3-6 of 360 runs in sim_error (seeds 1-3), nearly all
  // foot A; at 8 ms (0.92) none of 1 080. 8 ms is the default: with the landing substeps it agrees
  // with the finer reference as 5 ms does (docs/performance.md, "Landing substeps")
  HOP_REAL("sim.flight_dt", "s", 0, 0.008,
           "longer physics step in free flight, taken when no part can reach the ground or an obstacle within it: a whole multiple of sim.dt; a value of sim.dt or less (e.g. 0) turns it off",
           sim.flight_dt);
  HOP_REAL("sim.flight_margin_m", "m", 0, 1, "clearance from the ground every part keeps through a flight step",
           sim.flight_margin_m);
  // 2 by the step study (docs/performance.md, "Landing substeps"): at one step of 1 ms foot A's
  // stride CV was 0.03 lower than at 0.5 ms in each of three seeds; with 2 substeps for the first
  // 10 ms of every contact it agrees with 0.5 ms
  HOP_INT("sim.touchdown_substeps", "1", 1, 16,
          "physics steps per sim.dt while a landing is resolved (the first sim.touchdown_window_s of every contact, and a step in which a part can come to touch); 1: none",
          sim.touchdown_substeps);
  HOP_REAL("sim.touchdown_window_s", "s", 0, 1, "how long after a contact begins its steps are split into sim.touchdown_substeps",
           sim.touchdown_window_s);
  // 8 substeps above 20 N, counting holding parts from 0.75 of their friction bound: the default
  // batch agrees with 8 substeps in all contact in falls and in 35 of 36 paired intervals (sliding
  // parts alone: fewer stance slips of A), and the paper scenarios' falls with 8 or 16 substeps
  // (docs/performance.md, "Substeps where a slip starts or goes on"); a light skid (B's probe tip,
  // C's toe: a few N) is not substepped
  HOP_INT("sim.slide_substeps", "1", 1, 16,
          "physics steps per sim.dt while the parts that slide on the ground (at mu_k), or hold with friction of at least sim.slide_near_limit times its bound, bear more than sim.slide_load; 1: none",
          sim.slide_substeps);
  HOP_REAL("sim.slide_load", "N", 0, 1e6,
           "normal force of the sliding (or nearly sliding) parts above which their steps are split into sim.slide_substeps",
           sim.slide_load);
  HOP_REAL("sim.slide_near_limit", "1", 0, 1,
           "friction over its Coulomb bound (mu_s Fn) from which a holding part counts for sim.slide_substeps, as one about to slip; 1: sliding parts only",
           sim.slide_near_limit);
  HOP_REAL("sim.stick_speed", "m/s", 0, 10,
           "a sliding contact slower than this goes back to static friction once held at mu_k or reversed",
           sim.stick_speed);
  HOP_REAL("sim.slide_speed", "m/s", 0, 10,
           "a static contact faster than this slides (a landing part); it slides anyway once slipping at the mu_s limit",
           sim.slide_speed);
  HOP_REAL("sim.arm_touch_force", "N", 0, 1e6, "arm touch above this normal force is a body-contact fall",
           sim.arm_touch_force);
  HOP_REAL("sim.arm_touch_s", "s", 0, 60, "arm touch longer than this is a body-contact fall", sim.arm_touch_s);
  HOP_REAL("sim.max_energy_ratio", "1", 0.01, 1e6,
           "energy above the ground under the hip, in units of weight x leg rest length, beyond which the run is a sim_error",
           sim.max_energy_ratio);
  // solver constants
  HOP_REAL("sim.gravity", "m/s^2", 0, 100, "gravity, downwards", sim.gravity);
  HOP_REAL("sim.world_erp", "1", 0, 1, "ODE world error reduction per step (joint drift correction)", sim.world_erp);
  HOP_REAL("sim.world_cfm", "1", 0, 1, "ODE world constraint force mixing", sim.world_cfm);
  HOP_REAL("sim.joint_stop_erp", "1", 0, 1, "error reduction of the leg-slider and foot-hinge stops",
           solver.joint_stop_erp);
  HOP_REAL("sim.leg_stop_cfm", "1", 0, 1, "constraint force mixing (softness) of the leg-slider stops",
           solver.leg_stop_cfm);
  HOP_REAL("sim.foot_stop_cfm", "1", 0, 1, "constraint force mixing (softness) of the foot-hinge stops",
           solver.foot_stop_cfm);
  HOP_REAL("sim.bounce_min_speed", "m/s", 0, 10, "contacts slower than this do not bounce", solver.bounce_min_speed);
  HOP_REAL("sim.end_margin_m", "m", 0, 100, "the run completes when the hip is this far from the terrain's end",
           sim.end_margin_m);
  HOP_REAL("sim.start_margin_m", "m", 0, 100, "the run completes when the hip is this far from the terrain's start",
           sim.start_margin_m);
  HOP_REAL("sim.max_turn_per_step", "rad", 0.01, 100, "a body turning more than this per step is a sim_error",
           sim.max_turn_per_step);
}

#undef HOP_REAL
#undef HOP_BOOL

}  // namespace hop
