// controller_laws_test.cpp: the stateless controller as a pure function of (parameters, sensors).
#include <catch2/catch.hpp>

#include <cmath>

#include "control/anti_slip.h"
#include "control/controller.h"

using namespace hop;

namespace {

SensorReadings flight_sensors(double vx) {
  SensorReadings s;
  s.leg_length = 1.0;
  s.body_vx = vx;
  s.foot_axial = 0;
  return s;
}

}  // namespace

TEST_CASE("controller: stance or flight from the foot load", "[controller]") {
  ControllerParams p;
  p.touchdown_load = 20;
  SensorReadings s;
  s.foot_axial = 19.9;
  CHECK(choose_law(p, s) == ControlLaw::flight);
  s.foot_axial = 20.1;
  CHECK(choose_law(p, s) == ControlLaw::stance);
  // the same readings always give the same law: no hidden phase state
  CHECK(choose_law(p, s) == ControlLaw::stance);
  s.foot_axial = 0;
  CHECK(choose_law(p, s) == ControlLaw::flight);
}

TEST_CASE("controller: foot placement sign and speed correction", "[controller]") {
  ControllerParams p;
  p.desired_speed = 1.0;
  p.stance_time = 0.3;
  p.speed_gain = 0.1;
  p.max_leg_angle = 0.6;
  // at the desired speed: the neutral point v·Ts/2 ahead of the hip
  double a = flight_leg_angle(p, flight_sensors(1.0));
  CHECK(a == Approx(std::asin(0.15)).epsilon(1e-12));
  CHECK(a > 0);  // foot ahead of the hip when moving forward
  // too fast: the foot goes further ahead (to brake); too slow: less far
  CHECK(flight_leg_angle(p, flight_sensors(1.5)) == Approx(std::asin(0.225 + 0.05)));
  CHECK(flight_leg_angle(p, flight_sensors(0.5)) == Approx(std::asin(0.075 - 0.05)));
  // moving backwards: foot behind
  CHECK(flight_leg_angle(p, flight_sensors(-1.0)) < 0);
  // clamped
  CHECK(flight_leg_angle(p, flight_sensors(20.0)) == Approx(0.6));
}

TEST_CASE("controller: stance law levels the arm and thrusts while the leg extends", "[controller]") {
  ControllerParams p;
  MachineModel h;
  p.stance_kp = 300;
  p.stance_kd = 100;
  SensorReadings s;
  s.leg_length = 0.85;
  s.foot_axial = 200;
  s.body_pitch = 0.1;  // nose up: the body needs a negative torque, so Tb on the leg is positive
  s.body_pitch_rate = -0.2;
  s.leg_length_rate = -0.5;  // compressing: no thrust
  Commands c = control_step(p, h, s);
  CHECK(c.law == ControlLaw::stance);
  CHECK(c.tb == Approx(300 * 0.1 + 100 * -0.2));
  CHECK(hop_thrust(p, h, s) == 0);  // compressing: the leg servo does not thrust
  s.leg_length_rate = 0.5;  // extending below the apex energy: the hop-height law thrusts
  CHECK(hop_thrust(p, h, s) > 0);
}

TEST_CASE("controller: flight law drives the leg to the placement angle within limits", "[controller]") {
  ControllerParams p;
  MachineModel h;
  h.max_hip_torque = 50;
  p.flight_kp = 100;
  p.flight_kd = 10;
  SensorReadings s = flight_sensors(p.desired_speed);
  double target = flight_leg_angle(p, s);
  s.leg_angle = target - 0.1;
  s.leg_angle_rate = 0.5;
  Commands c = control_step(p, h, s);
  CHECK(c.law == ControlLaw::flight);
  CHECK(c.tb == Approx(100 * 0.1 - 10 * 0.5));
  s.leg_angle = target - 2.0;  // far off: saturates at the actuator limit
  CHECK(control_step(p, h, s).tb == Approx(50));
}

TEST_CASE("controller: the hop-height law puts back what the hop lacks over the rest of the extension", "[controller]") {
  ControllerParams p;
  p.hop_height_m = 0.2;
  MachineModel m;
  m.mass = 10;
  m.leg_spring = 2000;
  m.leg_rest_length = 1.0;
  m.gravity = 10;
  m.max_thrust = 1000;
  SensorReadings s;
  s.leg_angle = 0;
  s.leg_length = 0.9;
  s.leg_length_rate = 1.0;
  // E = ½·10·1² + 10·10·0.9 + ½·2000·0.1² = 5 + 90 + 10 = 105 J; E* = 10·10·1.2 = 120 J
  CHECK(stance_energy(m, s) == Approx(105));
  CHECK(apex_energy(p, m, s) == Approx(120));
  CHECK(hop_thrust(p, m, s) == Approx(15 / 0.1));
  // a hop with too much energy brakes, but never below half the spring force
  s.leg_length_rate = 3.0;  // E = 45 + 90 + 10 = 145 J: 25 J too much
  CHECK(hop_thrust(p, m, s) == Approx(-100));  // -250 N asked, floor -½·2000·0.1
  // compressing: no thrust; the limit holds
  s.leg_length_rate = -1.0;
  CHECK(hop_thrust(p, m, s) == 0);
  s.leg_length_rate = 0.1;
  s.leg_length = 0.95;  // E = 0.05 + 95 + 2.5 J: 22 J short over 5 cm asks for 449 N
  m.max_thrust = 50;
  CHECK(hop_thrust(p, m, s) == Approx(50));
  // the vertical rate comes from leg kinematics: a tilted leg sweeping forward rises too
  s.leg_length = 1.0;
  s.leg_length_rate = 0;
  s.leg_angle = 0.2;
  s.leg_angle_rate = -1.0;  // the hip moves over the foot
  double vy = -1.0 * -1.0 * std::sin(0.2);
  CHECK(stance_energy(m, s) == Approx(0.5 * 10 * vy * vy + 10 * 10 * std::cos(0.2)));
}

TEST_CASE("controller: on a slope the lift-off speed lands at the flat hop's speed", "[controller]") {
  ControllerParams p;
  p.hop_height_m = 0.3;
  p.stance_time = 0.23;
  MachineModel m;
  m.gravity = 9.81;
  const double flat = std::sqrt(2 * 9.81 * 0.3);
  SensorReadings s;
  s.body_vx = 0.8;
  s.ground_angle = 0;
  CHECK(liftoff_speed(p, m, s) == Approx(flat));
  // the flight of a lift-off at vy that lands at the flat speed lasts t = (vy + flat)/g; by then the
  // hip has met the ground under the next foothold, risen by vx·tan θ·(t + Ts)
  for (double deg : {-25.0, -20.0, -10.0, 2.0, 5.0}) {  // inside the clamps
    INFO(deg << " deg");
    s.ground_angle = deg * M_PI / 180;
    const double vy = liftoff_speed(p, m, s), t = (vy + flat) / m.gravity;
    const double rise = s.body_vx * std::tan(s.ground_angle);
    CHECK(vy * t - 0.5 * m.gravity * t * t == Approx(rise * (t + p.stance_time)).margin(1e-9));
    CHECK((deg < 0 ? vy < flat : vy > flat));
  }
  // hopping backwards up a slope is a descent
  s.ground_angle = 10 * M_PI / 180;
  s.body_vx = -0.8;
  CHECK(liftoff_speed(p, m, s) < flat);
  // the clamps: a steep descent at speed still hops, a steep ascent is not a leap
  s.body_vx = 2.0;
  s.ground_angle = -40 * M_PI / 180;
  CHECK(liftoff_speed(p, m, s) == Approx(kMinLiftoffShare * flat));
  s.ground_angle = 40 * M_PI / 180;
  CHECK(liftoff_speed(p, m, s) == Approx(kMaxLiftoffShare * flat));
  // gain 0: the flat hop on every slope; the energy aimed for is m·g·L0 + ½·m·vy²
  p.hop_slope_gain = 0;
  CHECK(liftoff_speed(p, m, s) == Approx(flat));
  CHECK(apex_energy(p, m, s) == Approx(m.mass * m.gravity * (m.leg_rest_length + 0.3)));
}

TEST_CASE("controller: the hop energy counts the sprung mass, the liftoff jerk and the foot's springs", "[controller]") {
  ControllerParams p;
  p.hop_height_m = 0.2;
  MachineModel m;
  m.mass = 10;
  m.unsprung_mass = 0.5;
  m.leg_spring = 2000;
  m.leg_rest_length = 1.0;
  m.gravity = 10;
  SensorReadings s;
  s.leg_length = 0.9;
  s.leg_length_rate = 1.0;
  // the lower leg and foot stand still: only the sprung 9.5 kg move and rise; the foot's springs hold
  // what their encoders say
  s.foot_spring_energy = 2.0;
  CHECK(stance_energy(m, s) == Approx(0.5 * 9.5 * 1 + 9.5 * 10 * 0.9 + 0.5 * 2000 * 0.01 + 2.0));
  // at full extension the 9.5 kg share their momentum with the 0.5 kg: to fly at v = √(2·g·h) the
  // sprung mass must leave at v·10/9.5
  const double v = std::sqrt(2 * 10 * 0.2) * 10 / 9.5;
  CHECK(apex_energy(p, m, s) == Approx(9.5 * 10 * 1.0 + 0.5 * 9.5 * v * v));
  // without unsprung mass it is the whole machine's apex energy
  m.unsprung_mass = 0;
  CHECK(apex_energy(p, m, s) == Approx(10 * 10 * 1.2));
}

TEST_CASE("controller: the time to touchdown from the body's fall toward the flat hop's landing speed",
          "[controller]") {
  ControllerParams p;
  p.hop_height_m = 0.3;
  MachineModel m;
  SensorReadings s = flight_sensors(0.8);
  const double land = std::sqrt(2 * m.gravity * 0.3);
  s.body_vy = 0;  // apex: half the flight to go
  CHECK(time_to_touchdown(p, m, s) == Approx(std::sqrt(2 * 0.3 / m.gravity)));
  s.body_vy = -land;  // at the landing speed: now
  CHECK(time_to_touchdown(p, m, s) == Approx(0).margin(1e-12));
  s.body_vy = -land - 0.981;  // faster: 0.1 s late
  CHECK(time_to_touchdown(p, m, s) == Approx(-0.1));
}

TEST_CASE("controller: ground-speed matching swings the leg back so that the foot lands at the ground's speed",
          "[controller]") {
  ControllerParams p;  // defaults: hop 0.3 m, control period 50 ms
  MachineModel m;
  SensorReadings s = flight_sensors(0.8);
  const double place = flight_leg_angle(p, s);
  const double land = std::sqrt(2 * m.gravity * p.hop_height_m);
  // off (the default): the placement angle, held still
  REQUIRE_FALSE(p.ground_speed_matching);
  s.body_vy = -0.5 * land;
  CHECK(flight_leg_target(p, m, s).angle == Approx(place));
  CHECK(flight_leg_target(p, m, s).rate == 0);

  p.ground_speed_matching = true;
  p.retraction_gain = 1.0;
  p.retraction_time_s = 0.1;
  const double omega = 0.8 / std::cos(place);  // rad/s: L·cos ψ·ψ̇ cancels the hip's 0.8 m/s
  // the command is held for a control period: the target is the one at its middle, 25 ms on
  auto at = [&](double tau) {
    s.body_vy = m.gravity * (tau + 0.5 * p.control_period_s) - land;
    return flight_leg_target(p, m, s);
  };
  // early in the fall: the leg waits ahead of the placement angle by the swing to come, still
  CHECK(at(0.3).angle == Approx(place + omega * 0.1));
  CHECK(at(0.3).rate == 0);
  // within the window: swinging back at ω, through the placement angle at the expected touchdown
  CHECK(at(0.05).angle == Approx(place + omega * 0.05));
  CHECK(at(0.05).rate == Approx(-omega));
  CHECK(at(0).angle == Approx(place).margin(1e-12));
  // the foot's speed over the ground at touchdown: hip speed + L·cos ψ·ψ̇ = 0
  CHECK(0.8 + s.leg_length * std::cos(place) * at(0).rate == Approx(0).margin(1e-12));
  // a late touchdown (lower ground): the swing goes on for at most another window, then holds
  CHECK(at(-0.05).angle == Approx(place - omega * 0.05));
  CHECK(at(-0.05).rate == Approx(-omega));
  CHECK(at(-0.3).angle == Approx(place - omega * 0.1));
  CHECK(at(-0.3).rate == 0);
  // half the gain: half the swing
  p.retraction_gain = 0.5;
  CHECK(at(0.05).rate == Approx(-0.5 * omega));
  // within the leg's angle limit
  p.retraction_gain = 2;
  p.max_leg_angle = place + 0.01;
  CHECK(at(0.3).angle == Approx(place + 0.01));
  // the flight law tracks the target's rate too: at the target angle and rate, no torque
  p.retraction_gain = 1;
  p.max_leg_angle = 0.5;
  const LegTarget mid = at(0.05);
  s.leg_angle = mid.angle;
  s.leg_angle_rate = mid.rate;
  CHECK(control_step(p, m, s).tb == Approx(0).margin(1e-9));
}

TEST_CASE("controller: with ground-speed matching the foot is placed where the stance sweeps inside the cone",
          "[controller]") {
  ControllerParams p;  // stance 0.23 s, desired speed 0.8 m/s, speed gain 0.2
  MachineModel m;
  p.ground_speed_matching = true;
  // B's landing on wet ice (docs/controller.md): 0.45 m/s, well below the desired speed, so the
  // speed correction places the foot behind the hip (-0.019 rad)
  SensorReadings s = flight_sensors(0.449);
  const double place = flight_leg_angle(p, s);
  REQUIRE(place < 0);
  const double sweep = 0.449 * p.stance_time;  // rad the hip passes over the foot
  const double k = std::tan(std::atan(0.10) - 0.01);  // the layer's cone at K 0.10 with its margin
  const double a = std::atan(k);
  s.cone_k = k;
  // the placement that keeps the tilt within +-a from touchdown (tilt psi) to liftoff (psi - sweep)
  CHECK(cone_placement(p, s, place) == Approx(sweep - a));
  // one already inside stays, one too far ahead comes back to the cone's edge
  CHECK(cone_placement(p, s, 0.05) == Approx(0.05));
  CHECK(cone_placement(p, s, 0.2) == Approx(a));
  // moving backwards, the sweep runs the other way
  s.body_vx = -0.449;
  CHECK(cone_placement(p, s, 0.05) == Approx(a - sweep));
  // a sweep wider than the cone: no placement holds it, the angle is left as it is
  s.body_vx = 1.2;
  CHECK(cone_placement(p, s, 0.1) == Approx(0.1));
  // the target: without the layer's cone (cone_k 0, the layer off) the placement of before; with it,
  // the placed angle, where the swing ends at the expected touchdown
  s = flight_sensors(0.449);
  const double land = std::sqrt(2 * m.gravity * p.hop_height_m);
  s.body_vy = m.gravity * 0.5 * p.control_period_s - land;  // touchdown at the middle of the period
  CHECK(flight_leg_target(p, m, s).angle == Approx(place).margin(1e-12));
  s.cone_k = k;
  CHECK(flight_leg_target(p, m, s).angle == Approx(sweep - a).margin(1e-12));
  // without matching the cone changes nothing, unless cone_placement asks for the placement alone
  p.ground_speed_matching = false;
  CHECK(flight_leg_target(p, m, s).angle == Approx(place));
  p.cone_placement = true;
  CHECK(flight_leg_target(p, m, s).angle == Approx(sweep - a));
  CHECK(flight_leg_target(p, m, s).rate == 0);
  s.cone_k = 0;  // the layer off: no cone to place in
  CHECK(flight_leg_target(p, m, s).angle == Approx(place));
}

TEST_CASE("controller: retraction_k_max keeps the swing to grounds whose K in use is at most it", "[controller]") {
  ControllerParams p;
  MachineModel m;
  p.ground_speed_matching = true;
  SensorReadings s = flight_sensors(0.8);
  const double land = std::sqrt(2 * m.gravity * p.hop_height_m);
  s.body_vy = m.gravity * (0.05 + 0.5 * p.control_period_s) - land;  // 50 ms before the expected touchdown
  auto cone = [&](double k) { return anti_slip_cone_k(k, p.anti_slip_margin); };
  // the swing's target at K 0.9 (the default's): the rate −ω, as at any K while the key is 0
  s.cone_k = cone(0.9);
  const LegTarget swing = flight_leg_target(p, m, s);
  REQUIRE(swing.rate < 0);
  REQUIRE(retraction_allowed(p, s));
  // with the key at 0.5: no swing at K 0.9, the placed angle at rest (placed as with matching)
  p.retraction_k_max = 0.5;
  CHECK_FALSE(retraction_allowed(p, s));
  const LegTarget held = flight_leg_target(p, m, s);
  CHECK(held.rate == 0);
  CHECK(held.angle == Approx(cone_placement(p, s, flight_leg_angle(p, s))));
  // at K 0.5 and below, the swing as before (the same K, the same margin: at the bound it swings)
  s.cone_k = cone(0.5);
  CHECK(retraction_allowed(p, s));
  s.cone_k = cone(0.1);
  p.retraction_k_max = 0;
  const LegTarget any = flight_leg_target(p, m, s);
  p.retraction_k_max = 0.5;
  CHECK(flight_leg_target(p, m, s).angle == Approx(any.angle));
  CHECK(flight_leg_target(p, m, s).rate == Approx(any.rate));
  CHECK(any.rate < 0);
  // the layer off: no K is known, the key cannot tell, the leg swings
  s.cone_k = 0;
  CHECK(retraction_allowed(p, s));
}

TEST_CASE("controller: the leg servo in flight holds the shortening while rising and lets it out past the apex",
          "[controller]") {
  ControllerParams p;
  MachineModel m;
  m.leg_spring = 2000;
  m.leg_damping = 2;
  m.unsprung_mass = 0.2;
  m.gravity = 10;
  SensorReadings s = flight_sensors(1.0);
  s.body_vy = 1.0;
  CHECK(flight_shortening_thrust(p, m, s) == 0);  // off by default
  p.flight_shortening_m = 0.05;
  p.flight_extend_time_s = 0.1;
  // rising: the whole shortening, the spring's push at 5 cm cancelled
  CHECK(flight_shortening_thrust(p, m, s) == Approx(-100));
  s.body_vy = -0.5;  // 0.05 s past the apex: half way out
  CHECK(flight_shortening_thrust(p, m, s) == Approx(-50));
  s.body_vy = -1.5;  // 0.15 s past it: the leg is free
  CHECK(flight_shortening_thrust(p, m, s) == 0);
  // the unsprung mass critically damped on the spring: 2·√(2000·0.2) = 40 N·s/m, less the slider's 2
  s.body_vy = 1.0;
  s.leg_length_rate = 0.5;
  CHECK(flight_shortening_thrust(p, m, s) == Approx(-100 - 38 * 0.5));
  m.max_thrust = 50;  // the actuator's limit holds
  CHECK(flight_shortening_thrust(p, m, s) == Approx(-50));
}
