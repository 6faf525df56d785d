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
  // 0.8 m/s: on the feet scenario's 14-23 deg hills (40 terrains) falls A/B/C 0/5/9 against 14/15/30
  // at 1.0, and the median run's peak ground force 5.9-6.0 body weights against 6.6-8.7 (at 1.0 the
  // hopper speeds up on descents and brakes onto the bumper)
  double desired_speed = 0.8;      ///< m/s, desired forward speed
  // 0.3 m: on the feet scenario's 14-23 deg hills a lower hop stubs the foot on the rising slope
  // (30 terrains, falls A/B/C: 0.2 m 23/20/26, 0.3 m 9/6/17, 0.35 m 10/17/23)
  double hop_height_m = 0.3;       ///< m, commanded hop height: foot clearance at the apex under a vertical leg
  // 1: the hop lands at the flat hop's vertical speed on any slope the foot senses (0 = the same
  // lift-off speed on every slope; see liftoff_speed and docs/controller.md, "Hop height")
  double hop_slope_gain = 1.0;     ///< 1, slope compensation of the hop height
  double stance_kp = 150.0;       ///< N·m/rad, stance law: body-pitch stiffness
  double stance_kd = 75.0;        ///< N·m·s/rad, stance law: body-pitch damping
  double flight_kp = 40.0;        ///< N·m/rad, flight law: leg-angle stiffness
  double flight_kd = 4.0;         ///< N·m·s/rad, flight law: leg-angle damping
  double stance_time = 0.23;       ///< s, expected stance duration Ts for the neutral point v·Ts/2
  double speed_gain = 0.20;        ///< m/(m/s), foot placement correction per speed error
  double touchdown_load = 20.0;    ///< N, foot axial load above which the stance law is chosen
  double max_leg_angle = 0.5;      ///< rad, largest commanded leg angle from vertical in flight
  // a diagnostic, not a machine: the controller reads the terrain's true slope under the foot in
  // place of the foot's estimate, so that an ablation can tell a foot's sensing from its mechanics
  bool ground_angle_oracle = false; ///< ideal ground-angle sensor (the terrain's slope under the foot)
  // ground-speed matching: in late flight the leg swings back so that the foot meets the ground
  // at about the ground's speed rather than the body's (docs/controller.md, "Ground-speed matching")
  // off: on the default batch (60 s) it raises falls A/B/C from 1/3/3 to 5/7/7 on 24 terrains and
  // from 8/12/12 to 18/19/20 on 48
  bool ground_speed_matching = false; ///< retract the leg before the expected touchdown
  bool cone_placement = false;        ///< place the foot inside the layer's cone without matching too (with it, always)
  // 0.7 and 0.2 s: wet-ice skids per 100 hops A/B/C at K 0.10 98/83/98 -> 1.2/2.4/4.9 (gain 0.5:
  // 2.3/12/6.1; 1.0 swings the foot backwards, -0.1 to -0.3 m/s at touchdown, and the speed alternates)
  double retraction_gain = 0.7;       ///< 1, share of the hip's forward speed the swing cancels at the foot
  double retraction_time_s = 0.2;     ///< s, the swing starts this long before the expected touchdown
  // on a slope the swing diverges (a stride's error moves its touchdown time, the swing turns the time
  // into a leg angle: docs/controller.md, "On hills it diverges"); skids need it only on low friction,
  // so the swing can be kept to grounds the anti-slip layer's K in use calls slippery
  double retraction_k_max = 0.0;      ///< 1, the leg swings only while the layer's K is at most this (0: any K)
  // leg shortening in flight, an experiment beyond the paper (off): the hop actuator holds the leg
  // this much shorter than full length while the body rises, for clearance over a rising ground, and
  // lets it out again over flight_extend_time_s past the apex (docs/controller.md, "Leg shortening in
  // flight"). The paper describes no shortening.
  double flight_shortening_m = 0.0;   ///< m, the leg's shortening held in flight (0: none)
  double flight_extend_time_s = 0.1;  ///< s, the leg is let out over this long past the apex
  // anti-slip
  bool anti_slip = true;           ///< the anti-slip torque constraint on or off
  bool friction_adaptive = false;  ///< friction_estimate = "adaptive"
  double friction_estimate = 0.9;  ///< 1, anti-slip K when fixed
  double friction_share = 1.0;     ///< 1, the paper's "3D penalty": K used = K × share
  double anti_slip_period_s = 0.0; ///< s, anti-slip update period, 0 = every physics step
  double adaptive_initial = 0.6;   ///< 1, adaptive K at the start of a run
  double adaptive_rate = 0.05;     ///< 1/s, rise of adaptive K per second of loaded stance without slide
  double adaptive_backoff = 0.8;   ///< 1, K after a sensed slide: at most this × the sensed force ratio (μk)
  double adaptive_floor = 0.05;    ///< 1, lowest adaptive K
  double adaptive_ceiling = 1.5;   ///< 1, highest adaptive K
  // a slide must last adaptive_slip_min_s above adaptive_slip_speed and ends after as long below
  // half of it: a foot rocking on its contact, whose sensed speed flickers around the threshold, is
  // one slide or none
  double adaptive_slip_min_s = 0.01;  ///< s
  // 0.15 m/s: the ankle of a rolling heel (B, C) moves at 0.06-0.08 m/s along the ground while
  // its contact holds (1 ms traces on flat clay); wet-ice touchdown skids run at 0.3-0.6 m/s
  double adaptive_slip_speed = 0.15;  ///< m/s, sensed foot speed (leg kinematics) of a slide
  double adaptive_settle_s = 0.0;     ///< s, a slide this soon after the load comes on is not heard
  double adaptive_hear_ratio = 0.05;  ///< 1, least mean sensed force ratio of a slide (below: rocking)
  // 0.25: in 1 ms traces the ratio's range over the first 10 ms of a wet-ice skid is 0-2 % of its
  // mean, over a block's rock or a heel's roll on rough clay 78-235 %
  double adaptive_hear_spread = 0.25; ///< 1, largest range of the sensed force ratio in a slide, × its mean
  // the cone the layer holds is narrower than K's by this half-angle, the error of the feet's
  // ground-angle estimate under load: the loaded heel (B, C) or the block's loaded end (A) sinks into
  // the ground and the light probe or toe does not, depth / lever = Fn / (k·l): 550 N (5 body
  // weights) on 2.2e5 N/m over B's 0.25 m is 0.010 rad; measured on wet ice, 95th percentile of
  // |error| over the loaded time A 0.0044, B 0.0088, C 0.0094 (docs/controller.md, "The friction
  // cone at the ground")
  double anti_slip_margin = 0.01;      ///< rad, margin in the cone's half-angle: the bound holds tan(atan K − margin)
  // the layer counts the foot joint's torque on the leg (SensorReadings::foot_moment): foot C's toe
  // spring alone turns the ground force by 0.015 at 200 N (docs/controller.md, "The foot joint's moment")
  bool anti_slip_foot_moment = true;   ///< the bound holds Tb + M, M the foot joint's torque on the leg
  // what the massless leg leaves out, as a torque: the leg's own weight about the hip (g·Σ m·l =
  // 4.7 N·m per radian of tilt, 0.47 N·m at 0.1 rad) and its swing; in 1 ms traces the moment at the
  // ground beyond Tb + M is within ±0.3-0.6 N·m of it (wet ice, feet A and C). It matters where the
  // leg force is small: at 25 N, 0.6 N·m turns the force by 0.024 (touchdown, liftoff)
  double anti_slip_moment_margin = 0.6;  ///< N·m, the bound's torque range narrowed by this on each side
};

}  // namespace hop
