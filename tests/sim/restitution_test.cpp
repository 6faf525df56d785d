// restitution_test.cpp: the ground's restitution — the soft contact's rebound as a function of its
// damping, the damping that gives a restitution, and a part dropped on a segment rebounding at it.
#include <catch2/catch.hpp>

#include <cmath>

#include "model/contact.h"
#include "sim/simulation.h"
#include "sim/world.h"
#include "test_bodies.h"

using namespace hop;

namespace {

// one flat segment of restitution e on 1e5 N/m (its damping column 2000 N·s/m, which e replaces)
Terrain flat(double e) {
  Terrain t;
  Segment s;
  s.x0 = -5;
  s.x1 = 5;
  s.material.restitution = e;
  s.material.stiffness = 1e5;
  s.material.damping = 2e3;
  t.segments.push_back(s);
  return t;
}

// a 1 kg ball (radius 5 cm) dropped from `height` at steps of dt: its vertical speed just after it
// leaves the ground over the one just before it touches
double rebound_ratio(double e, double height, double dt) {
  ode_init_process();
  ode_init_thread();
  Terrain t = flat(e);
  SimParams sp;
  sp.dt = dt;
  SimWorld w(t, sp, SolverParams{});
  const double r = 0.05;
  hoptest::TestBody b = hoptest::add_test_sphere(w, 1.0, r, 0.0, r + height);
  double v_in = 0, v_out = 0;
  bool touched = false;
  while (w.t < 3.0) {
    const double vy = dBodyGetLinearVel(b.body)[1];
    w.physics_step();
    if (w.n_contacts > 0 && !touched) {
      touched = true;
      v_in = -vy;
    }
    if (touched && w.n_contacts == 0) {
      v_out = dBodyGetLinearVel(b.body)[1];
      break;
    }
  }
  REQUIRE(touched);
  return v_out / v_in;
}

}  // namespace

TEST_CASE("contact: the soft contact's rebound falls with damping, and damping_for_restitution inverts it",
          "[sim][contact]") {
  const double kp = 2e5, m = 0.25;
  double last = 2;
  for (double kd : {0.0, 50.0, 200.0, 800.0, 3200.0}) {
    const double e = soft_contact_restitution(kp, kd, m, 0.0005);
    CHECK(e < last);
    CHECK(e >= 0);
    last = e;
  }
  // the step's own loss: a light part on a stiff ground cannot rebound at 0.6 with 1 ms steps
  const double most = soft_contact_restitution(kp, 0.0, m, 0.001);
  CHECK(most == Approx(0.39).margin(0.01));
  CHECK(damping_for_restitution(kp, m, 0.001, 0.6) < 0);
  for (double e : {0.05, 0.2, 0.35}) {
    const double kd = damping_for_restitution(kp, m, 0.001, e);
    REQUIRE(kd >= 0);
    CHECK(soft_contact_restitution(kp, kd, m, 0.001) == Approx(e).margin(1e-3));
  }
  // the ground's damping column applies at restitution 0, a soft part keeps its own
  Material g;
  g.restitution = 0;
  g.damping = 2e3;
  CHECK(contact_damping(g, PartMaterial{}, m, 0.001).kd == 2e3);
  g.restitution = 0.2;
  CHECK(contact_damping(g, PartMaterial{}, m, 0.001).kd < 2e3);
  PartMaterial rubber;
  rubber.stiffness = 1e4;
  rubber.damping = 50;
  CHECK(contact_damping(g, rubber, m, 0.001).kd == Approx(series(2e3, 50.0)));
  // beyond what the step allows: the damping column and ODE's bounce velocity
  g.restitution = 0.6;
  const ContactDamping beyond = contact_damping(g, PartMaterial{}, m, 0.001);
  CHECK(beyond.bounce);
  CHECK(beyond.kd == 2e3);
}

TEST_CASE("sim: a ball dropped on a soft segment rebounds at the segment's restitution", "[sim][physics]") {
  // 1 kg on 1e5 N/m: the contact lasts about 10 ms, 20 steps of 0.5 ms. The damping is chosen for
  // a ball that meets the ground half a step deep, without gravity; meeting it anywhere within the
  // step moves the rebound by up to ±0.022 (the same model from 0 to 1 step deep), and gravity takes
  // g·10 ms ≈ 0.1 m/s of the 4.4 m/s impact (≤ 0.02) over the contact: within 0.04
  for (double e : {0.2, 0.6}) {
    const double ratio = rebound_ratio(e, 1.0, 0.0005);
    CHECK(ratio == Approx(e).margin(0.04));
  }
  // before the damping came from the restitution the column's 2000 N·s/m (damping ratio 3.2)
  // overdamped both: the key made no difference
  CHECK(rebound_ratio(0.6, 1.0, 0.0005) - rebound_ratio(0.2, 1.0, 0.0005) > 0.3);
}
