// sim_physics_test.cpp: the polyline collider and contact materials against mechanics — a block
// sticks/slides on a slope, a ball bounces to e² of its height, a body sinks mg/kp, free flight.
#include <catch2/catch.hpp>

#include <cmath>

#include "sim/sim_world.h"
#include "sim/simulation.h"
#include "model/terrain_collider.h"

using namespace hop;

namespace {

constexpr double g = 9.81;

Material mat(double mu_s, double mu_k, double e, double kp, double kd) {
  Material m;
  m.mu_s = mu_s;
  m.mu_k = mu_k;
  m.restitution = e;
  m.stiffness = kp;
  m.damping = kd;
  return m;
}

// three collinear segments of slope theta through the origin; the middle one has material `mid`
Terrain slope_terrain(double theta, const Material& mid, const Material& outer) {
  Terrain t;
  double xs[4] = {-20, -2, 2, 20};
  for (int i = 0; i < 3; ++i) {
    Segment s;
    s.x0 = xs[i];
    s.x1 = xs[i + 1];
    s.y0 = s.x0 * std::tan(theta);
    s.y1 = s.x1 * std::tan(theta);
    s.material = i == 1 ? mid : outer;
    t.segments.push_back(s);
  }
  return t;
}

// distance travelled along the slope by a block resting on it, and its speed, after `seconds`
struct SlideResult {
  double s = 0, v = 0;
  int segment = -1;
};

SlideResult slide(double theta, const Material& m, double t0, double t1, double* s0, double* v0) {
  ode_init_process();
  ode_init_thread();
  Terrain t = slope_terrain(theta, m, mat(5, 5, 0, 1e7, 1e4));
  SimParams sp;
  SimWorld w(t, sp, SolverParams{});
  double lx = 0.2, ly = 0.1;
  // bottom face on the ground, centred on the middle segment
  TestBody b = add_test_box(w, 1.0, lx, ly, -std::sin(theta) * ly / 2, std::cos(theta) * ly / 2, theta);
  double tx = std::cos(theta), ty = std::sin(theta);
  while (w.t < t0 - 1e-9) w.physics_step();
  const dReal* p = dBodyGetPosition(b.body);
  const dReal* v = dBodyGetLinearVel(b.body);
  *s0 = p[0] * tx + p[1] * ty;
  *v0 = v[0] * tx + v[1] * ty;
  while (w.t < t1 - 1e-9) w.physics_step();
  SlideResult r;
  r.s = p[0] * tx + p[1] * ty;
  r.v = v[0] * tx + v[1] * ty;
  r.segment = w.n_contacts > 0 ? w.recs[0].segment : -1;
  return r;
}

}  // namespace

TEST_CASE("sim: a block sticks on a slope below atan mu_s", "[sim]") {
  Material m = mat(0.6, 0.4, 0, 1e7, 1e4);
  double theta = std::atan(0.8 * 0.6);
  double s0, v0;
  SlideResult r = slide(theta, m, 0.1, 2.0, &s0, &v0);
  CHECK(std::fabs(r.s - s0) < 1e-3);
  CHECK(std::fabs(r.v) < 1e-3);
  CHECK(r.segment == 1);
}

TEST_CASE("sim: a block slides above atan mu_s with g(sin - mu_k cos) per segment material", "[sim]") {
  for (auto mk : {std::pair<double, double>{0.5, 0.3}, std::pair<double, double>{0.3, 0.15}}) {
    Material m = mat(mk.first, mk.second, 0, 1e7, 1e4);
    double theta = 35.0 * M_PI / 180.0;  // tan 35° = 0.70 > mu_s
    double s0, v0;
    double t0 = 0.2, t1 = 0.8;
    SlideResult r = slide(theta, m, t0, t1, &s0, &v0);
    double dt = t1 - t0;
    double a_measured = -(r.v - v0) / dt;  // downhill is -x along the tangent
    double a_expected = g * (std::sin(theta) - mk.second * std::cos(theta));
    CHECK(a_measured == Approx(a_expected).epsilon(0.02));
    // position agrees with constant acceleration too
    double ds = -(r.s - s0);
    CHECK(ds == Approx(-v0 * dt + 0.5 * a_expected * dt * dt).epsilon(0.02));
    CHECK(r.segment == 1);
  }
}

TEST_CASE("sim: a ball dropped on a hard segment returns to e^2 of its height", "[sim]") {
  ode_init_process();
  ode_init_thread();
  for (double e : {0.5, 0.8}) {
    Terrain t = slope_terrain(0.0, mat(0.9, 0.7, e, 1e8, 1e6), mat(0.9, 0.7, e, 1e8, 1e6));
    SimParams sp;
    SimWorld w(t, sp, SolverParams{});
    double r = 0.05, h = 1.0;
    TestBody b = add_test_sphere(w, 1.0, r, 0.0, r + h);
    bool touched = false;
    double apex = 0;
    while (w.t < 2.0) {
      w.physics_step();
      double y = dBodyGetPosition(b.body)[1] - r;
      if (w.n_contacts > 0) touched = true;
      if (touched && w.n_contacts == 0) apex = std::max(apex, y);
      if (touched && apex > 0 && dBodyGetLinearVel(b.body)[1] < 0) break;  // first apex after the bounce
    }
    CHECK(touched);
    CHECK(apex == Approx(e * e * h).epsilon(0.05));
  }
}

TEST_CASE("sim: a resting body sinks mg/kp into a soft segment on the right segment", "[sim]") {
  ode_init_process();
  ode_init_thread();
  Terrain t = slope_terrain(0.0, mat(0.9, 0.7, 0, 2e4, 2e3), mat(0.9, 0.7, 0, 1e8, 1e4));
  SimParams sp;
  SimWorld w(t, sp, SolverParams{});
  double r = 0.1, m = 10;
  TestBody b = add_test_sphere(w, m, r, 0.3, r);
  while (w.t < 3.0) w.physics_step();
  double sink = r - dBodyGetPosition(b.body)[1];
  CHECK(sink == Approx(m * g / 2e4).epsilon(0.02));
  REQUIRE(w.n_contacts == 1);
  CHECK(w.recs[0].segment == 1);
  // the contact force read back balances the weight
  CHECK(w.feedback[0].f1[1] == Approx(m * g).epsilon(0.01));
}

TEST_CASE("sim: free flight is a parabola", "[sim]") {
  ode_init_process();
  ode_init_thread();
  Terrain t = slope_terrain(0.0, Material{}, Material{});
  SimParams sp;
  SimWorld w(t, sp, SolverParams{});
  double x0 = -3, y0 = 5, vx = 2, vy = 4;
  TestBody b = add_test_sphere(w, 2.0, 0.1, x0, y0);
  dBodySetLinearVel(b.body, vx, vy, 0);
  while (w.t < 1.0 - 1e-9) w.physics_step();
  const dReal* p = dBodyGetPosition(b.body);
  double tt = w.t;
  CHECK(w.n_contacts == 0);
  CHECK(p[0] == Approx(x0 + vx * tt).epsilon(1e-9));
  // semi-implicit Euler: within g·h·t of the exact parabola
  CHECK(std::fabs(p[1] - (y0 + vy * tt - 0.5 * g * tt * tt)) < g * sp.dt * tt);
  CHECK(p[2] == 0);
}

TEST_CASE("sim: sphere and box colliders against a crest", "[sim]") {
  // a crest at x = 0: up at 20 degrees, then down at 20 degrees
  Terrain t;
  Segment a, b;
  a.x0 = -2; a.y0 = -2 * std::tan(0.35); a.x1 = 0; a.y1 = 0;
  b.x0 = 0; b.y0 = 0; b.x1 = 2; b.y1 = -2 * std::tan(0.35);
  t.segments = {a, b};
  dContactGeom c[8];
  // a sphere right above the crest touches the vertex once, normal straight up
  int n = collide_sphere_polyline(t, 0.0, 0.09, 0.1, 8, c, sizeof(dContactGeom));
  REQUIRE(n == 1);
  CHECK(c[0].depth == Approx(0.01));
  CHECK(c[0].normal[1] == Approx(1.0));
  // a sphere on the uphill face: one contact on segment 0 with the face normal
  n = collide_sphere_polyline(t, -1.0 - 0.099 * std::sin(0.35), -std::tan(0.35) + 0.099 * std::cos(0.35), 0.1, 8, c,
                              sizeof(dContactGeom));
  REQUIRE(n == 1);
  CHECK(c[0].side1 == 0);
  CHECK(c[0].depth == Approx(0.001).margin(1e-9));
  CHECK(c[0].normal[0] == Approx(-std::sin(0.35)).margin(1e-3));
  // a flat box across the crest is poked by the vertex
  n = collide_box_polyline(t, 0.0, 0.04, 0.0, 0.2, 0.05, 8, c, sizeof(dContactGeom));
  REQUIRE(n == 1);
  CHECK(c[0].pos[0] == 0.0);
  CHECK(c[0].depth == Approx(0.01));
  CHECK(c[0].side1 == 1);
}
