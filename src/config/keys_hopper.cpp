// keys_hopper.cpp: the [hopper], [controller], [feet.*], [sim] and [solver] keys (owner: simulator).
// Units and ranges match the field comments in src/model/params.h, src/control/params.h, src/sim/params.h
// (tests/config/unit_comments_test.cpp checks them).
#include "config/key_decl.h"

namespace hop {

namespace {

// every key of these sections but the falls may be varied within a batch ([[variants]])
struct Varied {
  std::vector<KeyDef>& k;
  void operator()(KeyDef d) const { k.push_back(variant_ok(std::move(d))); }
};

// the [hopper] keys: masses, lengths, the leg spring and stops, the actuators' limits
void body_keys(std::vector<KeyDef>& k) {
  const Varied vary{k};
  vary(HOP_REAL_KEY("hopper.body_mass", "kg", 0.1, 1000, "mass of the body (balance arm)", hopper.body_mass));
  vary(
      HOP_REAL_KEY("hopper.body_inertia", "kg*m^2", 0.01, 1000, "body moment of inertia about z", hopper.body_inertia));
  vary(HOP_REAL_KEY("hopper.arm_length", "m", 0.1, 10, "collision length of the balance arm", hopper.arm_length));
  vary(HOP_REAL_KEY("hopper.arm_thickness", "m", 0.005, 1, "collision thickness of the balance arm",
                    hopper.arm_thickness));
  vary(HOP_REAL_KEY("hopper.leg_mass", "kg", 0.01, 100, "mass of the whole leg (upper + lower)", hopper.leg_mass));
  vary(HOP_REAL_KEY("hopper.leg_inertia", "kg*m^2", 0.001, 100, "moment of inertia of the whole leg",
                    hopper.leg_inertia));
  vary(HOP_REAL_KEY("hopper.lower_leg_fraction", "1", 0.05, 0.95,
                    "share of leg mass and inertia in the sliding lower leg", hopper.lower_leg_fraction));
  vary(HOP_REAL_KEY("hopper.leg_rest_length", "m", 0.2, 5, "hip to ankle at full extension (hard stop)",
                    hopper.leg_rest_length));
  vary(HOP_REAL_KEY("hopper.leg_travel", "m", 0.01, 2, "leg spring travel to the lower hard stop", hopper.leg_travel));
  vary(HOP_REAL_KEY("hopper.leg_spring", "N/m", 1, 1e6, "leg spring stiffness", hopper.leg_spring));
  vary(HOP_REAL_KEY("hopper.leg_damping", "N*s/m", 0, 1e4, "viscous damping of the leg slider", hopper.leg_damping));
  vary(HOP_REAL_KEY("hopper.leg_bumper_travel", "m", 0, 2,
                    "last part of the leg travel where a rubber bumper engages (0 = none)", hopper.leg_bumper_travel));
  vary(HOP_REAL_KEY("hopper.leg_bumper_stiffness", "N/m", 0, 1e7, "leg bumper stiffness", hopper.leg_bumper_stiffness));
  vary(HOP_REAL_KEY("hopper.leg_bumper_damping", "N*s/m", 0, 1e5, "leg bumper damping while it is compressed further",
                    hopper.leg_bumper_damping));
  vary(HOP_REAL_KEY("hopper.hip_offset", "m", 0, 5, "hip below the body's centre of mass", hopper.hip_offset));
  vary(HOP_REAL_KEY("hopper.max_hip_torque", "N*m", 0, 1e5, "balance actuator limit |Tb|", hopper.max_hip_torque));
  vary(HOP_REAL_KEY("hopper.max_thrust", "N", 0, 1e6, "hop actuator limit beyond the spring", hopper.max_thrust));
  vary(HOP_REAL_KEY("hopper.start_height", "m", 0, 5, "foot clearance above the ground at the start",
                    hopper.start_height));
}

// the [controller] keys of the PD laws: tick, hop height, gains, speed
void controller_keys(std::vector<KeyDef>& k) {
  const Varied vary{k};
  vary(HOP_REAL_KEY("controller.control_period_s", "s", 0.001, 1,
                    "period of the locomotion controller; commands are held between ticks",
                    controller.control_period_s));
  vary(HOP_REAL_KEY("controller.desired_speed", "m/s", -5, 5, "desired forward speed", controller.desired_speed));
  vary(HOP_REAL_KEY("controller.hop_height_m", "m", 0.02, 2,
                    "commanded hop height: foot clearance at the apex (vertical leg)", controller.hop_height_m));
  vary(HOP_REAL_KEY(
      "controller.hop_slope_gain", "1", 0, 2,
      "slope compensation of the hop: 1 = land at the flat hop's vertical speed on the sensed slope, 0 = off",
      controller.hop_slope_gain));
  vary(HOP_REAL_KEY("controller.stance_kp", "N*m/rad", 0, 1e5, "stance law: body-pitch stiffness",
                    controller.stance_kp));
  vary(HOP_REAL_KEY("controller.stance_kd", "N*m*s/rad", 0, 1e5, "stance law: body-pitch damping",
                    controller.stance_kd));
  vary(
      HOP_REAL_KEY("controller.flight_kp", "N*m/rad", 0, 1e5, "flight law: leg-angle stiffness", controller.flight_kp));
  vary(
      HOP_REAL_KEY("controller.flight_kd", "N*m*s/rad", 0, 1e5, "flight law: leg-angle damping", controller.flight_kd));
  vary(HOP_REAL_KEY("controller.stance_time", "s", 0.01, 5, "expected stance duration Ts (neutral point v*Ts/2)",
                    controller.stance_time));
  vary(HOP_REAL_KEY("controller.speed_gain", "m/(m/s)", 0, 5, "foot placement correction per unit speed error",
                    controller.speed_gain));
  vary(HOP_REAL_KEY("controller.touchdown_load", "N", 0, 1e4, "foot axial load above which the stance law is chosen",
                    controller.touchdown_load));
  vary(HOP_REAL_KEY("controller.max_leg_angle", "rad", 0, 1.5, "largest commanded leg angle from vertical in flight",
                    controller.max_leg_angle));
}

// the [controller] keys of the anti-slip layer beneath the PD laws: on or off, its ground angle, the
// friction estimate, fixed or adaptive
void anti_slip_keys(std::vector<KeyDef>& k) {
  const Varied vary{k};
  vary(HOP_BOOL_KEY("controller.anti_slip", "the anti-slip torque constraint on or off", controller.anti_slip));
  vary(HOP_BOOL_KEY("controller.ground_angle_oracle",
                    "diagnostic: the controller reads the terrain's true slope under the foot instead of the foot's "
                    "ground-angle estimate (an ideal sensor, to tell a foot's sensing error from its mechanics)",
                    controller.ground_angle_oracle));
  vary(HOP_REAL_OR_ADAPTIVE_KEY("controller.friction_estimate", "1", 0, 5,
                                "anti-slip friction estimate K, or \"adaptive\" (see controller.adaptive_*)",
                                controller.friction_estimate, controller.friction_adaptive));
  vary(HOP_REAL_KEY("controller.friction_share", "1", 0, 1,
                    "3D penalty: the anti-slip K used is friction_estimate x friction_share (0.707 = two axes)",
                    controller.friction_share));
  vary(HOP_REAL_KEY("controller.anti_slip_period_s", "s", 0, 1, "anti-slip update period, 0 = every physics step",
                    controller.anti_slip_period_s));
  vary(HOP_REAL_KEY("controller.adaptive_initial", "1", 0, 5, "adaptive K at the start of a run",
                    controller.adaptive_initial));
  vary(HOP_REAL_KEY("controller.adaptive_rate", "1/s", 0, 100, "adaptive K rise per second of loaded stance without a sensed slide",
                    controller.adaptive_rate));
  vary(HOP_REAL_KEY("controller.adaptive_backoff", "1", 0.01, 1,
                    "K after a sensed slide: at most this x the mean force ratio the ankle senses in it (the "
                    "sliding friction)",
                    controller.adaptive_backoff));
  vary(HOP_REAL_KEY("controller.adaptive_floor", "1", 0, 5, "lowest adaptive K", controller.adaptive_floor));
  vary(HOP_REAL_KEY("controller.adaptive_ceiling", "1", 0, 5, "highest adaptive K", controller.adaptive_ceiling));
  vary(HOP_REAL_KEY("controller.adaptive_slip_speed", "m/s", 0.001, 10,
                    "foot speed along the ground (leg kinematics) of a sensed slide", controller.adaptive_slip_speed));
  vary(HOP_REAL_KEY("controller.adaptive_slip_min_s", "s", 0, 1,
                    "a sensed slide must last this long to start, and calm this long to end",
                    controller.adaptive_slip_min_s));
  vary(HOP_REAL_KEY("controller.adaptive_settle_s", "s", 0, 1,
                    "a slide this soon after the foot is loaded is not heard (0: the landing skid is heard)",
                    controller.adaptive_settle_s));
  vary(HOP_REAL_KEY("controller.adaptive_hear_ratio", "1", 0, 5,
                    "least mean ankle force ratio (tangential over normal force) of a sensed slide (a foot "
                    "moving under less rocks or rolls)",
                    controller.adaptive_hear_ratio));
  vary(HOP_REAL_KEY("controller.adaptive_hear_spread", "1", 0, 10,
                    "largest range of the ankle force ratio over a sensed slide, as a share of its mean "
                    "(friction at its sliding bound is steady; a rocking or rolling foot's ratio wanders)",
                    controller.adaptive_hear_spread));
}

// the [controller] keys of the landing: ground-speed matching (the swing, its gain, time and the K it
// is kept to), the placement inside the cone, the leg shortening in flight
void landing_keys(std::vector<KeyDef>& k) {
  const Varied vary{k};
  vary(HOP_BOOL_KEY("controller.ground_speed_matching",
                    "swing the leg back in late flight so that the foot lands at about the ground's speed "
                    "(for flat ground: on hills it costs falls, unless kept to slippery ground by "
                    "controller.retraction_k_max; docs/controller.md)",
                    controller.ground_speed_matching));
  vary(late_key(HOP_BOOL_KEY("controller.cone_placement",
                             "place the foot where the stance's sweep stays inside the anti-slip layer's cone "
                             "also without ground-speed matching (with it, always; docs/controller.md)",
                             controller.cone_placement)));
  vary(HOP_REAL_KEY("controller.retraction_gain", "1", 0, 2,
                    "ground-speed matching: share of the hip's forward speed the leg's swing cancels at the foot",
                    controller.retraction_gain));
  vary(HOP_REAL_KEY("controller.retraction_time_s", "s", 0, 1,
                    "ground-speed matching: the swing starts this long before the expected touchdown",
                    controller.retraction_time_s));
  vary(late_key(HOP_REAL_KEY("controller.retraction_k_max", "1", 0, 10,
                             "ground-speed matching swings the leg only while the anti-slip layer's K in use is at "
                             "most this (0: at any K); with the adaptive estimate it keeps the swing to slippery "
                             "ground (docs/controller.md)",
                             controller.retraction_k_max)));
  vary(late_key(HOP_REAL_KEY("controller.flight_shortening_m", "m", 0, 0.2,
                             "leg shortening in flight, beyond the paper: the hop actuator holds the leg this much "
                             "shorter while the body rises and lets it out past the apex (0: off)",
                             controller.flight_shortening_m)));
  vary(late_key(HOP_REAL_KEY("controller.flight_extend_time_s", "s", 0, 1,
                             "leg shortening in flight: the leg is let out linearly over this long past the apex",
                             controller.flight_extend_time_s)));
}

// the [controller] keys of the anti-slip bound itself: its cone margin, the foot joint's moment
void anti_slip_bound_keys(std::vector<KeyDef>& k) {
  const Varied vary{k};
  vary(HOP_REAL_KEY("controller.anti_slip_margin", "rad", 0, 0.5,
                    "anti-slip: the bound holds the cone narrowed by this half-angle, tan(atan K - margin), for the "
                    "error of the foot's ground-angle estimate under load",
                    controller.anti_slip_margin));
  vary(late_key(HOP_BOOL_KEY("controller.anti_slip_foot_moment",
                             "anti-slip: the bound counts the foot joint's torque on the leg (its spring and damper "
                             "at the joint encoder), which turns the ground force as the hip torque does",
                             controller.anti_slip_foot_moment)));
  vary(late_key(HOP_REAL_KEY("controller.anti_slip_moment_margin", "N*m", 0, 50,
                             "anti-slip: the bound's torque range narrowed by this on each side, for the moments "
                             "the massless leg leaves out (the leg's weight about the hip, its swing)",
                             controller.anti_slip_moment_margin)));
}

// the [feet.A], [feet.B], [feet.C] keys: each foot design's geometry, springs and friction
void feet_keys(std::vector<KeyDef>& k) {
  const Varied vary{k};
  // [feet.A]
  vary(HOP_REAL_KEY("feet.A.length", "m", 0.02, 1, "block length along the sole", feet.A.length));
  vary(HOP_REAL_KEY("feet.A.height", "m", 0.005, 0.5, "block height", feet.A.height));
  vary(HOP_REAL_KEY("feet.A.mass", "kg", 0.001, 10, "block mass", feet.A.mass));
  vary(HOP_REAL_KEY("feet.A.ankle_spring", "N*m/rad", 0, 1e4, "rotational spring at the ankle", feet.A.ankle_spring));
  vary(HOP_REAL_KEY("feet.A.ankle_damping", "N*m*s/rad", 0, 1e3, "ankle damping", feet.A.ankle_damping));
  vary(HOP_REAL_KEY("feet.A.ankle_limit", "rad", 0.01, 1.5, "ankle hinge stops at +- this", feet.A.ankle_limit));
  vary(HOP_REAL_KEY("feet.A.toe_ahead", "m", -0.5, 0.5, "ankle ahead of the block centre", feet.A.toe_ahead));
  // [feet.B]
  vary(HOP_REAL_KEY("feet.B.heel_radius", "m", 0.005, 0.5, "round heel radius", feet.B.heel_radius));
  vary(HOP_REAL_KEY("feet.B.probe_length", "m", 0.02, 2, "heel centre to probe tip", feet.B.probe_length));
  vary(HOP_REAL_KEY("feet.B.probe_radius", "m", 0.001, 0.2, "probe tip radius", feet.B.probe_radius));
  vary(HOP_REAL_KEY("feet.B.probe_mass", "kg", 0.001, 10, "probe mass", feet.B.probe_mass));
  vary(HOP_REAL_KEY("feet.B.probe_spring", "N*m/rad", 0, 1e3, "spring pushing the probe down", feet.B.probe_spring));
  vary(HOP_REAL_KEY("feet.B.probe_damping", "N*m*s/rad", 0, 100, "probe damping", feet.B.probe_damping));
  vary(HOP_REAL_KEY("feet.B.probe_rest", "rad", -1.5, 0, "probe rest angle below the sole line", feet.B.probe_rest));
  vary(HOP_REAL_KEY("feet.B.probe_limit", "rad", 0.01, 1.5, "probe stops at rest +- this", feet.B.probe_limit));
  vary(HOP_REAL_KEY("feet.B.probe_mu", "1", 0, 5, "probe tip friction (min with the ground's mu)", feet.B.probe_mu));
  // [feet.C]
  vary(HOP_REAL_KEY("feet.C.length", "m", 0.02, 1, "heel centre to toe centre", feet.C.length));
  vary(HOP_REAL_KEY("feet.C.heel_radius", "m", 0.005, 0.5, "rubbery heel radius", feet.C.heel_radius));
  vary(HOP_REAL_KEY("feet.C.toe_radius", "m", 0.002, 0.2, "slippery toe radius", feet.C.toe_radius));
  vary(HOP_REAL_KEY("feet.C.mass", "kg", 0.001, 10, "foot mass", feet.C.mass));
  vary(HOP_REAL_KEY("feet.C.heel_ahead", "m", -0.5, 0.5, "heel centre (the foot hinge) ahead of the leg axis",
                    feet.C.heel_ahead));
  vary(HOP_REAL_KEY("feet.C.heel_stiffness", "N/m", 1, 1e9, "rubbery heel: spring of the heel slider",
                    feet.C.heel_stiffness));
  vary(HOP_REAL_KEY("feet.C.heel_damping", "N*s/m", 0, 1e7, "rubbery heel: damping of the heel slider",
                    feet.C.heel_damping));
  vary(HOP_REAL_KEY("feet.C.heel_mass", "kg", 0.001, 10, "rubbery heel: mass of the heel sphere on its slider",
                    feet.C.heel_mass));
  vary(HOP_REAL_KEY("feet.C.toe_mu", "1", 0, 5, "slippery toe friction (min with the ground's mu)", feet.C.toe_mu));
  vary(HOP_REAL_KEY("feet.C.toe_spring", "N*m/rad", 0, 1e4, "ankle spring pushing the toe down", feet.C.toe_spring));
  vary(HOP_REAL_KEY("feet.C.toe_damping", "N*m*s/rad", 0, 1e3, "ankle damping", feet.C.toe_damping));
  vary(HOP_REAL_KEY("feet.C.toe_preload", "rad", 0, 1.5, "spring rest angle, toe down (beyond rope_limit, the spring holds the toe on the taut rope)", feet.C.toe_preload));
  vary(HOP_REAL_KEY("feet.C.rope_limit", "rad", 0.01, 1.5, "rope: furthest toe-down angle", feet.C.rope_limit));
  vary(HOP_REAL_KEY("feet.C.heel_limit", "rad", 0.01, 1.5, "toe-up hard stop", feet.C.heel_limit));
  vary(HOP_REAL_KEY("feet.C.sole_thickness", "m", 0.001, 0.1, "crest-sensing sole thickness", feet.C.sole_thickness));
  vary(HOP_BOOL_KEY("feet.C.sole", "the crest-sensing sole on or off (off: heel and toe only)", feet.C.sole));
}

// the [sim] keys: steps and substeps, sim_error limits, the world, the falls
void sim_keys(std::vector<KeyDef>& k) {
  const Varied vary{k};
  vary(HOP_REAL_KEY("sim.dt", "s", 1e-5, 0.01, "physics step (dWorldStep)", sim.dt));
  // at most 8 ms: the foot springs are explicit, and A's ankle (115 rad/s) swings in flight. The
  // default batch at 10 ms (omega h 1.15) ended 3-6 of 360 runs in sim_error (seeds 1-3), nearly all
  // foot A; at 8 ms (0.92) none of 1 080. 8 ms is the default: with the landing substeps it agrees
  // with the finer reference as 5 ms does (docs/performance.md, "Landing substeps")
  vary(HOP_REAL_KEY("sim.flight_dt", "s", 0, 0.008,
                    "longer physics step in free flight, taken when no part can reach the ground or an obstacle "
                    "within it: a whole multiple of sim.dt; a value of sim.dt or less (e.g. 0) turns it off",
                    sim.flight_dt));
  vary(HOP_REAL_KEY("sim.flight_margin_m", "m", 0, 1,
                    "clearance from the ground every part keeps through a flight step", sim.flight_margin_m));
  // 2 by the step study (docs/performance.md, "Landing substeps"): at one step of 1 ms foot A's
  // stride CV was 0.03 lower than at 0.5 ms in each of three seeds; with 2 substeps for the first
  // 10 ms of every contact it agrees with 0.5 ms
  vary(HOP_INT_KEY("sim.touchdown_substeps", "1", 1, 16,
                   "physics steps per sim.dt while a landing is resolved (the first sim.touchdown_window_s of every "
                   "contact, and a step in which a part can come to touch); 1: none",
                   sim.touchdown_substeps));
  vary(HOP_REAL_KEY("sim.touchdown_window_s", "s", 0, 1,
                    "how long after a contact begins its steps are split into sim.touchdown_substeps",
                    sim.touchdown_window_s));
  // 8 substeps above 20 N, counting holding parts from 0.75 of their friction bound: the default
  // batch agrees with 8 substeps in all contact in falls and in 35 of 36 paired intervals (sliding
  // parts alone: fewer stance slips of A), and the paper scenarios' falls with 8 or 16 substeps
  // (docs/performance.md, "Substeps where a slip starts or goes on"); a light skid (B's probe tip,
  // C's toe: a few N) is not substepped
  vary(HOP_INT_KEY("sim.slide_substeps", "1", 1, 16,
                   "physics steps per sim.dt while the parts that slide on the ground (at mu_k), or hold with friction "
                   "of at least sim.slide_near_limit times its bound, bear more than sim.slide_load; 1: none",
                   sim.slide_substeps));
  vary(HOP_REAL_KEY(
      "sim.slide_load", "N", 0, 1e6,
      "normal force of the sliding (or nearly sliding) parts above which their steps are split into sim.slide_substeps",
      sim.slide_load));
  vary(HOP_REAL_KEY("sim.slide_near_limit", "1", 0, 1,
                    "friction over its Coulomb bound (mu_s Fn) from which a holding part counts for "
                    "sim.slide_substeps, as one about to slip; 1: sliding parts only",
                    sim.slide_near_limit));
  vary(HOP_REAL_KEY("sim.stick_speed", "m/s", 0, 10,
                    "a sliding contact slower than this goes back to static friction once held at mu_k or reversed",
                    sim.stick_speed));
  vary(HOP_REAL_KEY(
      "sim.slide_speed", "m/s", 0, 10,
      "a static contact faster than this slides (a landing part); it slides anyway once slipping at the mu_s limit",
      sim.slide_speed));
  vary(HOP_REAL_KEY("sim.arm_touch_force", "N", 0, 1e6, "arm touch above this normal force is a body-contact fall",
                    sim.arm_touch_force));
  vary(HOP_REAL_KEY("sim.arm_touch_s", "s", 0, 60, "arm touch longer than this is a body-contact fall",
                    sim.arm_touch_s));
  vary(HOP_REAL_KEY("sim.max_energy_ratio", "1", 0.01, 1e6,
                    "energy above the ground under the hip, in units of weight x leg rest length, beyond which the run "
                    "is a sim_error",
                    sim.max_energy_ratio));
  vary(HOP_REAL_KEY("sim.end_margin_m", "m", 0, 100,
                    "the run completes when the hip is this far from the terrain's end", sim.end_margin_m));
  vary(HOP_REAL_KEY("sim.start_margin_m", "m", 0, 100,
                    "the run completes when the hip is this far from the terrain's start", sim.start_margin_m));
  vary(HOP_REAL_KEY("sim.max_turn_per_step", "rad", 0.01, 100, "a body turning more than this per step is a sim_error",
                    sim.max_turn_per_step));
  // the world
  vary(HOP_REAL_KEY("sim.gravity", "m/s^2", 0, 100, "gravity, downwards", sim.gravity));
  vary(HOP_REAL_KEY("sim.world_erp", "1", 0, 1, "ODE world error reduction per step (joint drift correction)",
                    sim.world_erp));
  vary(HOP_REAL_KEY("sim.world_cfm", "1", 0, 1, "ODE world constraint force mixing", sim.world_cfm));
  // falls (the simulator ends a run on them; not varied within a batch)
  k.push_back(HOP_REAL_KEY("sim.max_tilt_deg", "deg", 5, 180, "body tilt beyond which the hopper has fallen",
                           sim.max_tilt_deg));
  k.push_back(HOP_REAL_KEY("sim.collapse_fraction", "1", 0, 1,
                           "leg collapse: hip lower than this fraction of the leg rest length above the ground",
                           sim.collapse_fraction));
  k.push_back(HOP_REAL_KEY("sim.stall_s", "s", 0.1, 600, "stall: no liftoff for this long", sim.stall_s));
}

// the [solver] keys: ODE's joint stops and contacts
void solver_keys(std::vector<KeyDef>& k) {
  const Varied vary{k};
  vary(HOP_REAL_KEY("solver.joint_stop_erp", "1", 0, 1, "error reduction of the leg-slider and foot-hinge stops",
                    solver.joint_stop_erp));
  vary(HOP_REAL_KEY("solver.leg_stop_cfm", "1", 0, 1, "constraint force mixing (softness) of the leg-slider stops",
                    solver.leg_stop_cfm));
  vary(HOP_REAL_KEY("solver.foot_stop_cfm", "1", 0, 1, "constraint force mixing (softness) of the foot-hinge stops",
                    solver.foot_stop_cfm));
  vary(HOP_REAL_KEY("solver.bounce_min_speed", "m/s", 0, 10, "contacts slower than this do not bounce",
                    solver.bounce_min_speed));
}

}  // namespace

void add_hopper_keys(std::vector<KeyDef>& k) {
  body_keys(k);
  controller_keys(k);
  // in this order: config.toml and docs/config.md list the keys as the table holds them
  anti_slip_keys(k);
  landing_keys(k);
  anti_slip_bound_keys(k);
  feet_keys(k);
  sim_keys(k);
  solver_keys(k);
}

}  // namespace hop
