// controller_anti_slip_test.cpp: anti-slip torque bounds against hand-computed values, and the
// adaptive friction estimate.
#include <catch2/catch.hpp>

#include <cmath>

#include "control/anti_slip.h"

using namespace hop;

TEST_CASE("controller: anti-slip bounds match hand-computed values", "[controller]") {
  // L = 1 m, Fh = 200 N, K = 0.9: atan 0.9 = 0.7328151 rad
  TorqueBounds b = anti_slip_bounds(1.0, 200.0, 0.0, 0.9);
  CHECK(b.lo == Approx(-180.0));
  CHECK(b.hi == Approx(180.0));
  b = anti_slip_bounds(1.0, 200.0, 0.1, 0.9);  // foot ahead of the hip
  CHECK(b.lo == Approx(-219.926568541));
  CHECK(b.hi == Approx(146.687048375));
  b = anti_slip_bounds(1.0, 200.0, -0.2, 0.9);
  CHECK(b.lo == Approx(-117.940958586));
  CHECK(b.hi == Approx(269.756037436));
  // the 3D penalty: K 0.9 × 0.707, L 0.85, Fh 250, θ 0.15
  b = anti_slip_bounds(0.85, 250.0, 0.15, 0.9 * 0.707);
  CHECK(b.hi == Approx(94.052716653));
  CHECK(b.lo == Approx(-185.133809724));
  // unloaded leg: no torque at all
  b = anti_slip_bounds(1.0, 0.0, 0.1, 0.9);
  CHECK(b.lo == 0);
  CHECK(b.hi == 0);
}

TEST_CASE("controller: at the bound the ground force is exactly on the friction cone", "[controller]") {
  // F = Fh·u + (Tb/L)·p with u the leg axis, p = z × u; n the ground normal (flat ground here)
  const double L = 0.9, Fh = 300, K = 0.6;
  for (double theta : {-0.3, -0.1, 0.0, 0.2, 0.4}) {
    TorqueBounds b = anti_slip_bounds(L, Fh, theta, K);
    for (double tb : {b.lo, b.hi}) {
      double ux = -std::sin(theta), uy = std::cos(theta);
      double px = -uy, py = ux;
      double fx = Fh * ux + tb / L * px, fy = Fh * uy + tb / L * py;
      CHECK(std::fabs(fx) == Approx(K * fy).epsilon(1e-9));
    }
    // inside the bounds the force is inside the cone
    double mid = 0.5 * (b.lo + b.hi);
    double ux = -std::sin(theta), uy = std::cos(theta);
    double fx = Fh * ux - mid / L * uy, fy = Fh * uy + mid / L * ux;
    CHECK(std::fabs(fx) < K * fy);
  }
}

TEST_CASE("controller: clipping reports whether Tb changed", "[controller]") {
  TorqueBounds b{-10, 20};
  bool clipped = true;
  CHECK(anti_slip_clip(5, b, &clipped) == 5);
  CHECK_FALSE(clipped);
  CHECK(anti_slip_clip(25, b, &clipped) == 20);
  CHECK(clipped);
  CHECK(anti_slip_clip(-30, b, &clipped) == -10);
  CHECK(clipped);
}

TEST_CASE("controller: adaptive K ignores a sensed slip speed that flickers around the threshold", "[controller]") {
  // a foot rocking on its contact: the sensed speed crosses the threshold every millisecond
  ControllerParams p;
  p.friction_adaptive = true;
  p.adaptive_initial = 0.8;
  p.adaptive_settle_s = 0.0;
  AdaptiveK a = adaptive_start(p);
  for (int i = 0; i < 300; ++i) adaptive_update(p, a, true, i % 2 ? 0.08 : 0.02, 0.001);
  CHECK_FALSE(a.slipping);
  CHECK(a.k >= 0.8);
  // a sustained slip of the same speed is one episode and one back-off
  for (int i = 0; i < 300; ++i) adaptive_update(p, a, true, 0.08, 0.001);
  CHECK(a.slipping);
  CHECK(a.k == Approx(0.8 * p.adaptive_backoff).margin(0.01));
}

TEST_CASE("controller: adaptive K rises slowly and backs off on slip", "[controller]") {
  ControllerParams p;
  p.friction_adaptive = true;
  p.adaptive_initial = 0.3;
  p.adaptive_rate = 0.1;
  p.adaptive_backoff = 0.6;  // larger back-off than mu_k/mu_s = 0.78 for clay
  p.adaptive_floor = 0.05;
  p.adaptive_ceiling = 1.0;
  p.adaptive_slip_speed = 0.05;
  p.adaptive_settle_s = 0.0;
  p.friction_share = 1.0;
  AdaptiveK a = adaptive_start(p);
  CHECK(a.k == Approx(0.3));
  // one second of stance without slip: + rate × 1 s
  for (int i = 0; i < 1000; ++i) adaptive_update(p, a, true, 0.0, 0.001);
  CHECK(a.k == Approx(0.4).epsilon(1e-9));
  // flight: unchanged
  for (int i = 0; i < 1000; ++i) adaptive_update(p, a, false, 1.0, 0.001);
  CHECK(a.k == Approx(0.4).epsilon(1e-9));
  // a slip episode of 20 steps backs off once
  for (int i = 0; i < 20; ++i) adaptive_update(p, a, true, 0.2, 0.001);
  CHECK(a.k == Approx(0.24).epsilon(1e-9));
  CHECK(a.slipping);
  // with a settling time, a skid right after touchdown is not a slip
  p.adaptive_settle_s = 0.05;
  for (int i = 0; i < 10; ++i) adaptive_update(p, a, false, 0.0, 0.001);
  double before = a.k;
  for (int i = 0; i < 40; ++i) adaptive_update(p, a, true, 0.5, 0.001);
  CHECK(a.k == before);
  for (int i = 0; i < 25; ++i) adaptive_update(p, a, true, 0.5, 0.001);
  CHECK(a.k == Approx(before * 0.6));
  p.adaptive_settle_s = 0.0;
  // the ceiling and the floor hold
  for (int i = 0; i < 100000; ++i) adaptive_update(p, a, true, 0.0, 0.001);
  CHECK(a.k == Approx(1.0));
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 20; ++j) adaptive_update(p, a, true, 0.5, 0.001);  // an episode
    for (int j = 0; j < 20; ++j) adaptive_update(p, a, true, 0.0, 0.001);  // calm: it ends
  }
  CHECK(a.k == Approx(0.05).margin(0.002));
  // the K used includes the 3D penalty
  p.friction_share = 0.707;
  CHECK(anti_slip_k(p, a) == Approx(a.k * 0.707));
  p.friction_adaptive = false;
  p.friction_estimate = 0.9;
  CHECK(anti_slip_k(p, a) == Approx(0.9 * 0.707));
}

TEST_CASE("anti-slip: the cone is out of reach when the leg leans outside it beyond the torque", "[controller]") {
  // L 1 m, 100 N along the leg, K 0.1 (atan 0.0996687): at 0.5 rad the torque needed is
  // 100·tan(0.5 − 0.0996687) = 42.28 N·m
  CHECK(cone_infeasible(1.0, 100.0, 0.5, 0.1, 40.0));
  CHECK(cone_infeasible(1.0, 100.0, -0.5, 0.1, 40.0));
  CHECK_FALSE(cone_infeasible(1.0, 100.0, 0.5, 0.1, 45.0));
  CHECK_FALSE(cone_infeasible(1.0, 100.0, 0.09, 0.1, 0.0));  // the leg inside the cone needs no torque
  CHECK(cone_infeasible(1.0, 100.0, 0.11, 0.1, 0.0));
  CHECK(cone_infeasible(1.0, 0.0, 0.0, 0.9, 200.0));         // nothing pushes along the leg
  CHECK(cone_infeasible(1.0, 100.0, 1.8, 0.1, 1e9));         // beyond 90° no torque turns it back
}
