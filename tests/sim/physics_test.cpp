// physics_test.cpp: the polyline collider and contact materials against mechanics — a block
// sticks/slides on a slope (also 0.5° either side of atan μs), sliding decelerates at
// g(μk cos θ − sin θ), a ball bounces to e² of its height, a body sinks mg/kp, free flight.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/world.h"
#include "sim/simulation.h"
#include "test_bodies.h"
#include "model/terrain_collider.h"

using namespace hop;
using hoptest::TestBody;
using hoptest::add_test_box;
using hoptest::add_test_sphere;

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

TEST_CASE("sim: a block sticks on a slope below atan mu_s", "[sim][physics]") {
  Material m = mat(0.6, 0.4, 0, 1e7, 1e4);
  double theta = std::atan(0.8 * 0.6);
  double s0, v0;
  SlideResult r = slide(theta, m, 0.1, 2.0, &s0, &v0);
  CHECK(std::fabs(r.s - s0) < 1e-3);
  CHECK(std::fabs(r.v) < 1e-3);
  CHECK(r.segment == 1);
}

TEST_CASE("sim: a block slides above atan mu_s with g(sin - mu_k cos) per segment material", "[sim][physics]") {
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

TEST_CASE("sim: a ball dropped on a hard segment returns to e^2 of its height", "[sim][physics]") {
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

TEST_CASE("sim: a resting body sinks mg/kp into a soft segment on the right segment", "[sim][physics]") {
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

TEST_CASE("sim: free flight is a parabola", "[sim][physics]") {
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

TEST_CASE("sim: sphere and box colliders against a crest", "[sim][physics]") {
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

TEST_CASE("sim: a sphere beside a step's top edge and above its tread does not touch", "[sim][physics]") {
  // flat to x = 0, a riser of 0.2 m over 1 mm, a tread to x = 1
  Terrain t;
  Segment a, riser, tread;
  a.x0 = -1; a.x1 = 0;
  riser.x0 = 0; riser.y0 = 0; riser.x1 = 0.001; riser.y1 = 0.2;
  tread.x0 = 0.001; tread.y0 = 0.2; tread.x1 = 1; tread.y1 = 0.2;
  t.segments = {a, riser, tread};
  dContactGeom c[8];
  // 5 cm ball, its centre 1 cm past the edge and 10 cm above the tread: 5 cm clear of everything.
  // (The riser's own line passes above the centre; the collider once took that for a centre
  // inside the ground and made a contact 15 cm deep.)
  CHECK(collide_sphere_polyline(t, 0.01, 0.3, 0.05, 8, c, sizeof(dContactGeom)) == 0);
  // resting 1 cm into the tread: one contact, normal up
  int n = collide_sphere_polyline(t, 0.5, 0.24, 0.05, 8, c, sizeof(dContactGeom));
  REQUIRE(n == 1);
  CHECK(c[0].depth == Approx(0.01));
  CHECK(c[0].normal[1] == Approx(1.0));
  // the centre 1 cm inside the step: a deep contact, r + 1 cm
  n = collide_sphere_polyline(t, 0.5, 0.19, 0.05, 8, c, sizeof(dContactGeom));
  REQUIRE(n >= 1);
  CHECK(c[0].depth == Approx(0.06));
  // just in front of the riser, touching it: a contact with the riser's normal (pointing back, -x)
  n = collide_sphere_polyline(t, -0.045, 0.1, 0.05, 8, c, sizeof(dContactGeom));
  REQUIRE(n == 1);
  CHECK(c[0].normal[0] < -0.99);
}

TEST_CASE("sim: a long box resting across a step edge is not pushed by its far corner", "[sim][physics]") {
  // flat top to x = 0, then a 34 degree drop: a foot-A block lying on the top, its front end over
  // the edge, 0.2 mm into the ground
  Terrain t;
  Segment top, drop;
  top.x0 = -2; top.y0 = 0; top.x1 = 0; top.y1 = 0;
  drop.x0 = 0; drop.y0 = 0; drop.x1 = 0.2; drop.y1 = -0.2 * std::tan(0.6);
  t.segments = {top, drop};
  dContactGeom c[8];
  int n = collide_box_polyline(t, -0.05, 0.02 - 0.0002, 0.0, 0.1, 0.02, 8, c, sizeof(dContactGeom));
  REQUIRE(n >= 1);
  for (int i = 0; i < n; ++i) {
    INFO("contact " << i << " at x " << c[i].pos[0]);
    // every contact as deep as the block really is in the ground (the far-corner support along the
    // edge's mean normal gave 44 mm)
    CHECK(c[i].depth == Approx(0.0002).margin(1e-9));
    CHECK(c[i].normal[1] == Approx(1.0));
  }
}

// ---------------------------------------------------------------------------------------------
// Friction near the threshold: a box resting flat on one inclined segment (model/contact.h has the
// stick/slide rule). The box starts at rest at its static sink (m·g·cos θ shared by its two corner
// contacts), so the run begins in equilibrium: a box released at zero depth lands, its normal force
// dips below the weight for ~20 ms and its friction saturates; between atan μk and atan μs that
// slip, Coulomb-correctly, goes on at μk (docs/controller.md, "Contact friction").

namespace {

struct Pair {
  double mu_s, mu_k, kp, kd;
};
// hard contacts (overdamped for the box's 0.5 kg per corner: no bounce), and three pairs
const Pair kPairs[] = {{0.6, 0.4, 1e7, 1e4}, {0.3, 0.2, 1e7, 1e4}, {1.0, 0.8, 1e6, 3e3}};

// a polyline of one segment of slope theta through the origin
Terrain incline(double theta, const Material& m) {
  Terrain t;
  Segment s;
  s.x0 = -20;
  s.x1 = 20;
  s.y0 = s.x0 * std::tan(theta);
  s.y1 = s.x1 * std::tan(theta);
  s.material = m;
  t.segments.push_back(s);
  return t;
}

// one step of a box run: time, position and velocity along the slope (+ uphill), friction state
struct BlockSample {
  double t, s, v;
  bool sliding;
};

// a 1 kg, 0.2 × 0.1 m box flat on the incline, started with speed v0 along it (+ uphill), dt 1 ms
std::vector<BlockSample> block_run(const Pair& p, double theta, double v0, double seconds) {
  ode_init_process();
  ode_init_thread();
  Terrain t = incline(theta, mat(p.mu_s, p.mu_k, 0, p.kp, p.kd));
  SimParams sp;
  sp.dt = 0.001;
  SimWorld w(t, sp, SolverParams{});
  double mass = 1.0, lx = 0.2, ly = 0.1;
  double sink = mass * g * std::cos(theta) / (2 * p.kp);
  double nx = -std::sin(theta), ny = std::cos(theta), tx = std::cos(theta), ty = std::sin(theta);
  double h = 0.5 * ly - sink;  // centre above the ground
  TestBody b = add_test_box(w, mass, lx, ly, nx * h, ny * h, theta);
  dBodySetLinearVel(b.body, v0 * tx, v0 * ty, 0);
  const dReal* pos = dBodyGetPosition(b.body);
  const dReal* vel = dBodyGetLinearVel(b.body);
  std::vector<BlockSample> out;
  out.push_back({0.0, 0.0, v0, false});
  while (w.t < seconds - 1e-9) {
    w.physics_step();
    out.push_back({w.t, pos[0] * tx + pos[1] * ty, vel[0] * tx + vel[1] * ty, w.friction[0].sliding});
  }
  return out;
}

const BlockSample& at(const std::vector<BlockSample>& r, double t) {
  return r[static_cast<std::size_t>(std::lround(t / 0.001))];
}

double deg(double d) { return d * M_PI / 180.0; }

}  // namespace

TEST_CASE("physics: a block sticks at atan(mu_s) - 0.5 deg", "[sim][physics]") {
  for (const Pair& p : kPairs) {
    double theta = std::atan(p.mu_s) - deg(0.5);
    std::vector<BlockSample> r = block_run(p, theta, 0.0, 2.2);
    // after 0.2 s of settling, 2 s at rest
    double ds = at(r, 2.2).s - at(r, 0.2).s, vmax = 0;
    bool slid = false;
    for (const BlockSample& x : r) {
      slid = slid || x.sliding;
      if (x.t >= 0.2) vmax = std::max(vmax, std::fabs(x.v));
    }
    INFO("mu_s " << p.mu_s << " mu_k " << p.mu_k << " theta " << theta * 180 / M_PI << " deg: moved " << ds
                 << " m in 2 s, max speed " << vmax << " m/s");
    CHECK(std::fabs(ds) < 1e-6);
    CHECK(vmax < 1e-5);
    CHECK_FALSE(slid);
  }
}

TEST_CASE("physics: a block slides at atan(mu_s) + 0.5 deg from the first steps, at mu_k", "[sim][physics]") {
  for (const Pair& p : kPairs) {
    double theta = std::atan(p.mu_s) + deg(0.5);
    std::vector<BlockSample> r = block_run(p, theta, 0.0, 2.0);
    double a_k = g * (std::sin(theta) - p.mu_k * std::cos(theta));  // downhill
    // onset: the first step in the mu_k state, and the time to 1 cm/s downhill (at mu_k 6–9 ms
    // here; held at the mu_s limit it would take 0.1–0.5 s)
    double onset = -1, to_1cm = -1;
    int switches = 0;
    for (std::size_t i = 1; i < r.size(); ++i) {
      if (r[i].sliding != r[i - 1].sliding) ++switches;
      if (onset < 0 && r[i].sliding) onset = r[i].t;
      if (to_1cm < 0 && r[i].v < -0.01) to_1cm = r[i].t;
    }
    // it keeps going: speeding up every step after the onset, and at the mu_k rate
    bool monotone = true;
    for (std::size_t i = 1; i < r.size(); ++i)
      if (r[i].t > onset && r[i].v >= r[i - 1].v) monotone = false;
    double a = -(at(r, 2.0).v - at(r, 0.5).v) / 1.5;
    INFO("mu_s " << p.mu_s << " mu_k " << p.mu_k << " theta " << theta * 180 / M_PI << " deg: mu_k from " << onset
                 << " s, 1 cm/s at " << to_1cm << " s, acceleration " << a << " m/s^2, expected " << a_k
                 << " (error " << 100 * (a / a_k - 1) << " %)");
    CHECK(onset > 0);
    CHECK(onset <= 0.005);
    CHECK(to_1cm > 0);
    CHECK(to_1cm <= 0.015);
    CHECK(switches == 1);
    CHECK(monotone);
    CHECK(a == Approx(a_k).epsilon(0.02));
    // the distance over 2 s is the mu_k one, from the start
    CHECK(-at(r, 2.0).s == Approx(0.5 * a_k * 2.0 * 2.0).epsilon(0.02));
  }
}

TEST_CASE("physics: sliding deceleration and acceleration are g(mu_k cos - sin) within 2 %", "[sim][physics]") {
  for (const Pair& p : kPairs) {
    double tk = std::atan(p.mu_k), ts = std::atan(p.mu_s);
    struct Case {
      double theta, v0;  // v0 along the slope, + uphill
      const char* what;
    };
    const Case cases[] = {
        {0.0, -2.0, "flat, pushed"},
        {tk - deg(5), -2.0, "below atan mu_k, pushed downhill: decelerates"},
        {0.5 * (tk + ts), -0.5, "between atan mu_k and atan mu_s, pushed downhill: accelerates"},
        {ts + deg(5), 0.0, "above atan mu_s, released: accelerates"},
    };
    for (const Case& c : cases) {
      // downhill motion: acceleration along the motion = g(sin - mu_k cos), i.e. a deceleration
      // of g(mu_k cos - sin)
      double decel = g * (p.mu_k * std::cos(c.theta) - std::sin(c.theta));
      double seconds = decel > 0 ? -c.v0 / decel : 1.5;  // to the stop, or 1.5 s
      std::vector<BlockSample> r = block_run(p, c.theta, c.v0, seconds + 0.3);
      // a window once the slide is established, ending 50 ms before the stop
      const BlockSample &a0 = at(r, 0.05), &a1 = at(r, seconds - 0.05);
      double t0 = a0.t, t1 = a1.t;
      double measured = (a1.v - a0.v) / (t1 - t0);  // + uphill = decelerating a downhill slide
      INFO("mu_s " << p.mu_s << " mu_k " << p.mu_k << " theta " << c.theta * 180 / M_PI << " deg, " << c.what
                   << ": deceleration " << measured << " m/s^2 over [" << t0 << ", " << t1 << "] s, expected " << decel
                   << " (error " << 100 * (measured / decel - 1) << " %)");
      CHECK(measured == Approx(decel).epsilon(0.02));
      if (decel > 0) {
        // it comes to rest and stays (mu_s holds it)
        CHECK(std::fabs(r.back().v) < 1e-4);
        CHECK_FALSE(r.back().sliding);
        // where kinematics says
        CHECK(-r.back().s == Approx(c.v0 * c.v0 / (2 * decel)).epsilon(0.02));
      }
    }
  }
}

TEST_CASE("physics: a block pushed uphill between atan mu_k and atan mu_s stops and stays", "[sim][physics]") {
  // At the turning point static friction applies: it holds the block (tan θ < μs), although μk
  // alone could not (tan θ > μk). Ten start speeds a tenth of a step's speed change apart: in
  // some the step that reaches rest ends at zero under μk, in others the speed reverses within
  // the step (the rule's `reversed` case).
  for (const Pair& p : kPairs) {
    double theta = 0.5 * (std::atan(p.mu_k) + std::atan(p.mu_s));
    double decel = g * (std::sin(theta) + p.mu_k * std::cos(theta));
    for (int k = 0; k < 10; ++k) {
      double v0 = 1.0 + 0.1 * k * decel * 0.001;
      double t_stop = v0 / decel;
      std::vector<BlockSample> r = block_run(p, theta, v0, t_stop + 1.0);
      const BlockSample &a0 = at(r, 0.02), &a1 = at(r, t_stop - 0.02);
      double measured = -(a1.v - a0.v) / (a1.t - a0.t);
      double s_stop = at(r, t_stop + 0.05).s, ds = r.back().s - s_stop;
      INFO("mu_s " << p.mu_s << " mu_k " << p.mu_k << " theta " << theta * 180 / M_PI << " deg, v0 " << v0
                   << " m/s: deceleration " << measured << " m/s^2, expected " << decel << " (error "
                   << 100 * (measured / decel - 1) << " %); moved " << ds << " m in the 0.95 s after the stop");
      CHECK(measured == Approx(decel).epsilon(0.02));
      CHECK(s_stop == Approx(v0 * v0 / (2 * decel)).epsilon(0.02));
      CHECK(std::fabs(ds) < 1e-6);
      CHECK_FALSE(r.back().sliding);
    }
  }
}
