// control_loop_test.cpp: the servo step as a pure function — periods, held commands, the anti-slip
// layer's authority and the adaptive estimate, without a physics engine.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "control/control_loop.h"

using namespace hop;

namespace {

SensorReadings stance_sensors() {
  SensorReadings s;
  s.foot_axial = 300;   // loaded
  s.leg_force = 300;
  s.leg_length = 0.9;
  s.body_pitch = 0.2;   // a large levelling torque
  s.leg_angle = 0.1;
  s.ground_angle = 0.0;
  return s;
}

}  // namespace

TEST_CASE("control loop: periods are whole servo steps, at least one", "[control]") {
  ControllerParams c;
  c.control_period_s = 0.05;
  c.anti_slip_period_s = 0.0;
  ControlLoopParams p = make_control_loop(c, {}, 0.001);
  CHECK(p.control_every == 50);
  CHECK(p.bound_every == 1);
  c.control_period_s = 0.0001;
  c.anti_slip_period_s = 0.004;
  p = make_control_loop(c, {}, 0.001);
  CHECK(p.control_every == 1);
  CHECK(p.bound_every == 4);
}

TEST_CASE("control loop: the locomotion controller runs at its period, commands held between", "[control]") {
  ControllerParams c;
  c.anti_slip = false;
  ControlLoopParams p = make_control_loop(c, {}, 0.001);
  ControlState st = control_start(p);
  SensorReadings s = stance_sensors();
  ControlTick t = controller_tick(p, st, s);
  double tb0 = t.out.tb;
  CHECK(tb0 == Approx(c.stance_kp * 0.2));
  // the pitch changes, but the next 49 servo steps hold the tick's command
  s.body_pitch = -0.2;
  for (int i = 1; i < 50; ++i) {
    t = controller_tick(p, t.state, s);
    CHECK(t.out.tb == tb0);
  }
  t = controller_tick(p, t.state, s);  // step 50: a new tick
  CHECK(t.out.tb == Approx(-c.stance_kp * 0.2));
  CHECK(t.state.step == 51);
}

TEST_CASE("control loop: a step of several servo periods counts as that many, up to the next tick", "[control]") {
  ControllerParams c;
  c.anti_slip = false;
  c.friction_adaptive = true;
  ControlLoopParams p = make_control_loop(c, {}, 0.001);
  ControlState st = control_start(p);
  SensorReadings s;  // in flight: unloaded
  CHECK(steps_to_next_tick(p, st) == 50);
  ControlTick t = controller_tick(p, st, s);  // the tick at step 0
  CHECK(steps_to_next_tick(p, t.state) == 49);
  t = controller_tick(p, t.state, s, 4);
  CHECK(t.state.step == 5);
  CHECK(steps_to_next_tick(p, t.state) == 45);
  // the adaptive estimate's clocks advance by the step's whole length
  CHECK(t.state.adaptive.calm_s == Approx(0.005));
  // five steps of 1 and one of 5 leave the same state (in flight, with the same sensors)
  ControlTick a = t, b = t;
  for (int i = 0; i < 5; ++i) a = controller_tick(p, a.state, s);
  b = controller_tick(p, b.state, s, 5);
  CHECK(a.state.step == b.state.step);
  CHECK(a.state.adaptive.k == b.state.adaptive.k);
  CHECK(a.out.tb == b.out.tb);
}

TEST_CASE("control loop: the anti-slip layer clips Tb only while the foot is loaded", "[control]") {
  ControllerParams c;
  c.friction_estimate = 0.1;
  MachineModel m;  // foot C's levers: the toe 0.235 m ahead of its hinge, the heel 0.04 behind
  m.foot = {0.235, 0.04, 0.2};
  ControlLoopParams p = make_control_loop(c, m, 0.001);
  SensorReadings s = stance_sensors();
  s.foot_moment = 2.5;  // a toe spring's preload, as C's
  ControlTick t = controller_tick(p, control_start(p), s);
  // the bounds of the cone narrowed by the margin, less the foot's torque; K in use stays the estimate's
  const double theta = s.leg_angle - s.ground_angle, k = anti_slip_cone_k(0.1, c.anti_slip_margin);
  const FootLoad foot{s.foot_moment, 0.0};  // K 0.10 is below the toe's 0.2: no friction deficit
  TorqueBounds b = anti_slip_bounds(s.leg_length, s.leg_force, theta, k, foot, c.anti_slip_moment_margin);
  CHECK(t.out.clipped);
  CHECK(t.out.tb == Approx(b.hi));
  CHECK(b.hi < anti_slip_bounds(s.leg_length, s.leg_force, theta, 0.1, foot, 0.0).hi);
  CHECK(b.hi == Approx(anti_slip_bounds(s.leg_length, s.leg_force, theta, k, FootLoad{}, 0.0).hi - 2.5 -
                       c.anti_slip_moment_margin));
  // a foot that cannot pass its torque to the ground (its load times its lever) passes what it can
  SensorReadings light = s;
  light.leg_force = light.foot_axial = 25.0;  // above the touchdown load, 25 N × 0.04 m behind
  light.foot_moment = -2.5;
  const TorqueBounds lb =
      anti_slip_bounds(light.leg_length, 25.0, theta, k, FootLoad{-1.0, 0.0}, c.anti_slip_moment_margin);
  CHECK(controller_tick(p, control_start(p), light).out.tb == Approx(std::clamp(t.state.held.tb, lb.lo, lb.hi)));
  // without the foot's torque in the bound, only the margin moves it
  ControlLoopParams q = p;
  q.controller.anti_slip_foot_moment = false;
  CHECK(controller_tick(q, control_start(q), s).out.tb ==
        Approx(anti_slip_bounds(s.leg_length, s.leg_force, theta, k, FootLoad{}, c.anti_slip_moment_margin).hi));
  CHECK(t.out.tb < t.state.held.tb);
  CHECK(t.out.k_used == Approx(0.1));
  // the state is a value: the same input state gives the same output, whatever ran in between
  ControlTick again = controller_tick(p, control_start(p), s);
  CHECK(again.out.tb == t.out.tb);
  // unloaded (flight): no authority
  s.foot_axial = 0;
  ControlTick f = controller_tick(p, control_start(p), s);
  CHECK_FALSE(f.out.clipped);
  CHECK(f.out.tb == f.state.held.tb);
}

TEST_CASE("control loop: the adaptive estimate hears the ankle force ratio and the foot's speed", "[control]") {
  ControllerParams c;
  c.friction_adaptive = true;
  c.adaptive_initial = 0.5;
  c.adaptive_backoff = 0.5;
  ControlLoopParams p = make_control_loop(c, {}, 0.001);
  SensorReadings s = stance_sensors();
  s.foot_speed = 0.3;
  s.ankle_force_ratio = 0.2;
  s.foot_slip_speed = 0.0;  // the engine's contact-point speed is not what the estimate hears
  // the sensed slide must last adaptive_slip_min_s (10 servo steps) to count
  ControlTick t{control_start(p), {}};
  for (int i = 0; i < 9; ++i) t = controller_tick(p, t.state, s);
  CHECK(t.state.adaptive.k == Approx(0.5));
  t = controller_tick(p, t.state, s);
  CHECK(t.state.adaptive.slipping);
  CHECK(t.state.adaptive.k == Approx(0.1));
  CHECK(t.out.k_used == Approx(0.1));
  // the leg does not push: nothing is heard
  s.leg_force = 0;
  ControlTick u{control_start(p), {}};
  for (int i = 0; i < 20; ++i) u = controller_tick(p, u.state, s);
  CHECK(u.state.adaptive.k == Approx(0.5));
}

TEST_CASE("control loop: the hop thrust acts only while the foot carries load, at every servo step", "[control]") {
  ControllerParams c;
  c.anti_slip = false;
  MachineModel m;
  ControlLoopParams p = make_control_loop(c, m, 0.001);
  // stance at the tick: the compressed leg extends below the commanded hop energy
  SensorReadings s = stance_sensors();
  s.leg_length = 0.8;
  s.leg_length_rate = 1.0;
  s.body_pitch = 0;
  ControlTick t = controller_tick(p, control_start(p), s);
  REQUIRE(t.state.held.law == ControlLaw::stance);
  const double thrust = hop_thrust(c, m, s);
  REQUIRE(thrust > 0);
  CHECK(t.out.thrust == thrust);
  // the foot leaves the ground between ticks: the stance law is held, the thrust stops at once,
  // though the load cell, in series with the actuator, still reads its push on the unsprung mass
  s.foot_axial = 0;
  s.leg_force = 450;
  ControlTick air = controller_tick(p, t.state, s);
  CHECK(air.state.held.law == ControlLaw::stance);
  CHECK(air.out.thrust == 0);
  // the ankle loaded but the leg's load cell below the touchdown load: no thrust either
  s.foot_axial = 300;
  s.leg_force = 0.5 * c.touchdown_load;
  CHECK(controller_tick(p, t.state, s).out.thrust == 0);
  // both loaded again before the next tick: the thrust is back
  s.leg_force = 300;
  ControlTick back = controller_tick(p, air.state, s);
  CHECK(back.state.step % p.control_every != 0);
  CHECK(back.out.thrust == thrust);
}

TEST_CASE("control loop: the leg servo in flight acts only while the foot is below the touchdown load", "[control]") {
  ControllerParams c;
  c.anti_slip = false;
  c.flight_shortening_m = 0.05;
  MachineModel m;
  ControlLoopParams p = make_control_loop(c, m, 0.001);
  SensorReadings s = stance_sensors();
  s.body_vy = 2.0;  // rising: the whole shortening
  s.foot_axial = 0;
  s.leg_force = 0;
  ControlTick air = controller_tick(p, control_start(p), s);
  CHECK(air.out.thrust == Approx(-m.leg_spring * 0.05));
  CHECK(air.out.thrust == flight_shortening_thrust(c, m, s));
  // a light touch (a toe on a rising slope) keeps it; a load above the touchdown load ends it
  s.foot_axial = 0.5 * c.touchdown_load;
  CHECK(controller_tick(p, air.state, s).out.thrust == air.out.thrust);
  s.foot_axial = 2 * c.touchdown_load;
  CHECK(controller_tick(p, air.state, s).out.thrust == 0);
}
