// slip_speed_test.cpp: the slip speed the evaluation reads (ground_slip_speed) on hand-built foot
// parts resting on the ground: the speed where friction acts, not a part's rolling or a light
// part's drag.
#include <catch2/catch.hpp>

#include <ode/ode.h>

#include <cmath>

#include "sim/run.h"
#include "sim/simulation.h"
#include "test_bodies.h"

using namespace hop;
using hoptest::TestBody;
using hoptest::add_test_sphere;

namespace {

Terrain clay_flat() {
  Terrain t;
  Segment s;
  s.x0 = -5;
  s.x1 = 5;
  s.material.mu_s = 0.9;
  s.material.mu_k = 0.7;
  s.material.stiffness = 1e7;
  s.material.damping = 1e4;
  t.segments.push_back(s);
  return t;
}

// the contact of the last step made by `b`'s geom, -1 when none
int contact_of(const SimWorld& w, const TestBody& b) {
  for (int i = 0; i < w.n_contacts; ++i)
    if (w.model.geoms[w.recs[i].geom].geom == b.geom) return i;
  return -1;
}

// a foot of two parts settled for 0.5 s on the ground: a 5 kg heel (radius 5 cm) at x 0 and a
// part of `mass` kg and radius r 0.3 m ahead of it; both touch the ground
struct TwoParts {
  TestBody heel, part;
};
TwoParts settled_parts(SimWorld& w, double mass, double r) {
  TwoParts f{add_test_sphere(w, 5.0, 0.05, 0, 0.05), add_test_sphere(w, mass, r, 0.3, r)};
  while (w.t < 0.5) w.physics_step();
  return f;
}

void set_motion(const TestBody& b, double vx, double wz) {
  dBodySetLinearVel(b.body, vx, 0, 0);
  dBodySetAngularVel(b.body, 0, 0, wz);
}

}  // namespace

TEST_CASE("sim: the slip speed is the foot's where no loaded part of it holds", "[sim][slip]") {
  ode_init_process();
  ode_init_thread();
  const Terrain t = clay_flat();
  // two parts of one foot at rest on the ground: a 5 kg heel and a 1 kg probe (17 % of the load)
  SimWorld w(t, SimParams{}, SolverParams{});
  const TwoParts f = settled_parts(w, 1.0, 0.02);
  const TestBody &heel = f.heel, &probe = f.part;
  const int hc = contact_of(w, heel), pc = contact_of(w, probe);
  REQUIRE(hc >= 0);
  REQUIRE(pc >= 0);
  REQUIRE(w.normal_force(pc) > 0.1 * (w.normal_force(hc) + w.normal_force(pc)));

  // both slide forward: the foot slides, at the slower one's speed
  set_motion(heel, 0.2, 0);
  set_motion(probe, 0.2, 0);
  CHECK(ground_slip_speed(w) == Approx(0.2).margin(1e-9));
  set_motion(probe, 0.1, 0);
  CHECK(ground_slip_speed(w) == Approx(0.1).margin(1e-9));
  // the heel (the most loaded contact) creeps while the probe holds: no slip, though the heel's
  // own contact point moves (what the main contact alone would read)
  set_motion(probe, 0, 0);
  CHECK(contact_tangential_speed(w, hc) == Approx(0.2).margin(1e-9));
  CHECK(ground_slip_speed(w) == 0);
  // the parts move apart: the foot turns about a point between them
  set_motion(probe, -0.1, 0);
  CHECK(ground_slip_speed(w) == 0);
  // the heel rolls (centre at ω·r, contact point still) while the probe holds: no slip
  set_motion(heel, 0.2, -0.2 / 0.05);
  set_motion(probe, 0, 0);
  CHECK(std::fabs(contact_tangential_speed(w, hc)) < 1e-3);
  CHECK(std::fabs(ground_slip_speed(w)) < 1e-3);
  // backwards: signed
  set_motion(heel, -0.3, 0);
  set_motion(probe, -0.3, 0);
  CHECK(ground_slip_speed(w) == Approx(-0.3).margin(1e-9));
}

TEST_CASE("sim: a part carrying under a tenth of the foot's load does not hold it", "[sim][slip]") {
  ode_init_process();
  ode_init_thread();
  const Terrain t = clay_flat();
  SimWorld w(t, SimParams{}, SolverParams{});
  const TwoParts f = settled_parts(w, 0.2, 0.01);  // the tip: 4 % of the load
  const TestBody &heel = f.heel, &tip = f.part;
  REQUIRE(contact_of(w, tip) >= 0);
  set_motion(heel, 0.2, 0);
  set_motion(tip, 0, 0);
  CHECK(ground_slip_speed(w) == Approx(0.2).margin(1e-9));
  // without contacts: 0
  set_motion(heel, 0, 0);
  w.n_contacts = 0;
  CHECK(ground_slip_speed(w) == 0);
}
