// controller_anti_slip_test.cpp: anti-slip torque bounds against hand-computed values, and the
// adaptive friction estimate.
#include <catch2/catch.hpp>

#include <cmath>

#include "control/anti_slip.h"

using namespace hop;

TEST_CASE("controller: anti-slip bounds match hand-computed values", "[controller]") {
  // L = 1 m, Fh = 200 N, K = 0.9: atan 0.9 = 0.7328151 rad
  TorqueBounds b = anti_slip_bounds(1.0, 200.0, 0.0, 0.9, FootLoad{}, 0.0);
  CHECK(b.lo == Approx(-180.0));
  CHECK(b.hi == Approx(180.0));
  b = anti_slip_bounds(1.0, 200.0, 0.1, 0.9, FootLoad{}, 0.0);  // foot ahead of the hip
  CHECK(b.lo == Approx(-219.926568541));
  CHECK(b.hi == Approx(146.687048375));
  b = anti_slip_bounds(1.0, 200.0, -0.2, 0.9, FootLoad{}, 0.0);
  CHECK(b.lo == Approx(-117.940958586));
  CHECK(b.hi == Approx(269.756037436));
  // the 3D penalty: K 0.9 × 0.707, L 0.85, Fh 250, θ 0.15
  b = anti_slip_bounds(0.85, 250.0, 0.15, 0.9 * 0.707, FootLoad{}, 0.0);
  CHECK(b.hi == Approx(94.052716653));
  CHECK(b.lo == Approx(-185.133809724));
  // unloaded leg: no torque at all
  b = anti_slip_bounds(1.0, 0.0, 0.1, 0.9, FootLoad{}, 0.0);
  CHECK(b.lo == 0);
  CHECK(b.hi == 0);
}

TEST_CASE("controller: at the bound the ground force is exactly on the friction cone", "[controller]") {
  // F = Fh·u + (Tb/L)·p with u the leg axis, p = z × u; n the ground normal (flat ground here)
  const double L = 0.9, Fh = 300, K = 0.6;
  for (double theta : {-0.3, -0.1, 0.0, 0.2, 0.4}) {
    TorqueBounds b = anti_slip_bounds(L, Fh, theta, K, FootLoad{}, 0.0);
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

TEST_CASE("controller: with the foot joint's torque M the bounds hold Tb + M on the friction cone", "[controller]") {
  // the ground forces under a hinged foot part have the joint spring's moment M about the hinge:
  // at the ankle the force crosses the leg with (Tb + M) / L (anti_slip.h)
  const double L = 0.9, Fh = 200, K = 0.1;
  for (double m : {-0.8, 0.0, 2.7}) {
    for (double theta : {-0.08, 0.0, 0.09, 0.15}) {
      const TorqueBounds b = anti_slip_bounds(L, Fh, theta, K, FootLoad{m, 0.0}, 0.0);
      const TorqueBounds none = anti_slip_bounds(L, Fh, theta, K, FootLoad{}, 0.0);
      CHECK(b.lo == Approx(none.lo - m));
      CHECK(b.hi == Approx(none.hi - m));
      for (double tb : {b.lo, b.hi}) {
        const double perp = (tb + m) / L;
        const double fn = Fh * std::cos(theta) - perp * std::sin(theta);
        const double ft = -Fh * std::sin(theta) - perp * std::cos(theta);
        CHECK(std::fabs(ft) == Approx(K * fn).epsilon(1e-9));
      }
    }
  }
  // a leg leaning 0.4 rad forward outside the cone of 0.1 needs L·Fh·tan(0.4003) = 42.3 N·m back; a
  // foot torque of +3 N·m (the toe pushed down) asks 3 more of the hip, -3 N·m 3 less
  CHECK_FALSE(cone_infeasible(1.0, 100.0, 0.5, 0.1, 44.0, 0.0));
  CHECK(cone_infeasible(1.0, 100.0, 0.5, 0.1, 44.0, 3.0));
  CHECK_FALSE(cone_infeasible(1.0, 100.0, 0.5, 0.1, 40.0, -3.0));
  // leaning back, the same torque helps
  CHECK_FALSE(cone_infeasible(1.0, 100.0, -0.5, 0.1, 40.0, 3.0));
  CHECK(cone_infeasible(1.0, 100.0, -0.5, 0.1, 44.0, -3.0));
}

TEST_CASE("controller: with a slippery front part the bounds hold |Ft| = K·Fn − D", "[controller]") {
  // foot C's toe: 2.7 N·m over 0.235 m presses it with 11.5 N at mu 0.2; at K 0.9 the foot as a whole
  // carries (0.9 - 0.2)·11.5 = 8.0 N less than K·Fn
  const double d = foot_friction_deficit(2.7, 0.9, 0.235, 0.2);
  CHECK(d == Approx(0.7 * 2.7 / 0.235));
  CHECK(foot_friction_deficit(2.7, 0.1, 0.235, 0.2) == 0.0);  // K below the toe's own friction
  CHECK(foot_friction_deficit(-1.0, 0.9, 0.235, 0.2) == 0.0); // the toe lifted: nothing on it
  CHECK(foot_friction_deficit(2.7, 0.9, 0.06, 1e9) == 0.0);   // A's block: one part, the ground's friction
  const double L = 0.9, Fh = 300, K = 0.9;
  for (double theta : {-0.3, 0.0, 0.2}) {
    const TorqueBounds b = anti_slip_bounds(L, Fh, theta, K, FootLoad{2.7, d}, 0.0);
    for (double tb : {b.lo, b.hi}) {
      const double perp = (tb + 2.7) / L;
      const double fn = Fh * std::cos(theta) - perp * std::sin(theta);
      const double ft = -Fh * std::sin(theta) - perp * std::cos(theta);
      CHECK(std::fabs(ft) == Approx(K * fn - d).epsilon(1e-9));
    }
    // narrower than without the deficit, on both sides
    const TorqueBounds wide = anti_slip_bounds(L, Fh, theta, K, FootLoad{2.7, 0.0}, 0.0);
    CHECK(b.lo > wide.lo);
    CHECK(b.hi < wide.hi);
  }
}

TEST_CASE("controller: the moment margin narrows the torque range on each side, down to its middle", "[controller]") {
  // L·Fh·tan(α ∓ θ) at K 0.1, L 0.9, Fh 200, θ 0.05: a range of 36.1 N·m, M = 2.7 shifts it
  const TorqueBounds wide = anti_slip_bounds(0.9, 200.0, 0.05, 0.1, FootLoad{2.7, 0.0}, 0.0);
  const TorqueBounds b = anti_slip_bounds(0.9, 200.0, 0.05, 0.1, FootLoad{2.7, 0.0}, 0.6);
  CHECK(b.lo == Approx(wide.lo + 0.6));
  CHECK(b.hi == Approx(wide.hi - 0.6));
  // at 5 N the range (0.90 N·m) is narrower than twice the margin: its middle
  const TorqueBounds light = anti_slip_bounds(0.9, 5.0, 0.05, 0.1, FootLoad{2.7, 0.0}, 0.0);
  const TorqueBounds held = anti_slip_bounds(0.9, 5.0, 0.05, 0.1, FootLoad{2.7, 0.0}, 0.6);
  CHECK(light.hi - light.lo < 1.2);
  CHECK(held.lo == held.hi);
  CHECK(held.lo == Approx(0.5 * (light.lo + light.hi)));
  // an unloaded leg gets no torque whatever the margin
  const TorqueBounds none = anti_slip_bounds(0.9, 0.0, 0.05, 0.1, FootLoad{2.7, 0.0}, 0.6);
  CHECK(none.lo == 0);
  CHECK(none.hi == 0);
}

TEST_CASE("controller: with a margin the bound keeps the force in K's cone for a tilt error up to the margin",
          "[controller]") {
  CHECK(anti_slip_cone_k(0.1, 0.0) == 0.1);
  CHECK(anti_slip_cone_k(0.1, 0.01) == Approx(0.0899097539));  // tan(atan 0.1 - 0.01)
  CHECK(anti_slip_cone_k(0.005, 0.01) == 0.0);                  // a margin wider than the cone: no friction
  const double L = 0.9, Fh = 300, K = 0.1, margin = 0.01;
  for (double error : {-0.01, -0.005, 0.0, 0.005, 0.01, 0.012}) {
    // the estimate's tilt is 0.1; the true tilt from the ground normal is 0.1 + error
    const TorqueBounds b = anti_slip_bounds(L, Fh, 0.1, anti_slip_cone_k(K, margin), FootLoad{}, 0.0);
    const double theta = 0.1 + error;
    int outside = 0;
    for (double tb : {b.lo, b.hi}) {
      const double fn = Fh * std::cos(theta) - tb / L * std::sin(theta);
      const double ft = -Fh * std::sin(theta) - tb / L * std::cos(theta);
      if (std::fabs(ft) > K * fn * (1 + 1e-9)) ++outside;
    }
    INFO("error " << error);
    CHECK(outside == (std::fabs(error) <= margin ? 0 : 1));  // beyond the margin one side leaves the cone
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

namespace {

// the adaptive estimate's defaults with a plain K (no 3D penalty)
ControllerParams adaptive_params() {
  ControllerParams p;
  p.friction_adaptive = true;
  p.friction_share = 1.0;
  return p;
}

// n servo steps of 1 ms with the same sensed input
void hear(const ControllerParams& p, AdaptiveK& a, const AdaptiveInput& in, int n) {
  for (int i = 0; i < n; ++i) adaptive_update(p, a, in, 0.001);
}

}  // namespace

TEST_CASE("controller: adaptive K falls below the sliding friction within 11 ms of a loaded slide", "[controller]") {
  // wet ice: mu_k 0.12; the foot slides at 0.3 m/s and the ankle senses the sliding friction
  ControllerParams p = adaptive_params();
  AdaptiveK a = adaptive_start(p);
  REQUIRE(a.k == Approx(0.6));
  const AdaptiveInput slide{true, 0.3, 0.12};
  hear(p, a, slide, 9);  // shorter than adaptive_slip_min_s: not yet a slide
  CHECK(a.k == Approx(0.6));
  CHECK_FALSE(a.slipping);
  hear(p, a, slide, 2);
  CHECK(a.slipping);
  CHECK(a.k < 0.12);
  CHECK(a.k == Approx(p.adaptive_backoff * 0.12));
  // a landing skid is heard from the first milliseconds of the load (no settling time by default)
  AdaptiveK b = adaptive_start(p);
  hear(p, b, {false, 0.0, 0.0}, 50);
  hear(p, b, slide, 11);
  CHECK(b.k < 0.12);
  // a slide in flight (unloaded) is not heard
  AdaptiveK c = adaptive_start(p);
  hear(p, c, {false, 0.8, 0.12}, 100);
  CHECK(c.k == Approx(0.6));
}

TEST_CASE("controller: adaptive K hears a slide only while the force ratio is steady", "[controller]") {
  // clay, mu_k 0.7: a slide at a steady ratio is heard, at its mean (within the spread)
  ControllerParams p = adaptive_params();
  p.adaptive_initial = 1.0;
  AdaptiveK a = adaptive_start(p);
  for (int i = 0; i < 20; ++i) adaptive_update(p, a, {true, 0.4, i % 2 ? 0.72 : 0.68}, 0.001);
  CHECK(a.slipping);
  CHECK(a.k == Approx(p.adaptive_backoff * 0.7).epsilon(0.01));
  // a block turning on its edge on rough ground: the ankle moves fast, the ratio wanders from 0.0
  // to 0.12 around a mean of 0.06 (a 1 ms trace of foot A on the default batch, terrain 2)
  AdaptiveK b = adaptive_start(p);
  for (int i = 0; i < 40; ++i) adaptive_update(p, b, {true, 0.3, 0.12 * (i % 5) / 4.0}, 0.001);
  CHECK_FALSE(b.slipping);
  CHECK(b.k >= 1.0);
}

TEST_CASE("controller: adaptive K rises slowly while the foot sticks, not in flight", "[controller]") {
  ControllerParams p = adaptive_params();
  p.adaptive_initial = 0.3;
  AdaptiveK a = adaptive_start(p);
  // one second of loaded stance without a slide: + rate × 1 s
  hear(p, a, {true, 0.01, 0.2}, 1000);
  CHECK(a.k == Approx(0.3 + p.adaptive_rate).epsilon(1e-9));
  // flight: unchanged
  hear(p, a, {false, 1.0, 0.0}, 1000);
  CHECK(a.k == Approx(0.3 + p.adaptive_rate).epsilon(1e-9));
  // after a slide the estimate stays below the heard friction until the foot has stuck a while
  hear(p, a, {true, 0.3, 0.15}, 20);
  const double after = a.k;
  CHECK(after == Approx(p.adaptive_backoff * 0.15));
  hear(p, a, {true, 0.0, 0.1}, 9);  // calm, but not yet for adaptive_slip_min_s: the slide goes on
  CHECK(a.k == after);
  hear(p, a, {true, 0.0, 0.1}, 200);
  CHECK(a.k > after);
  CHECK(a.k < after + 0.2 * p.adaptive_rate + 1e-12);
}

TEST_CASE("controller: adaptive K does not back off for a rocking foot", "[controller]") {
  const ControllerParams p = adaptive_params();
  struct Case {
    const char* what;
    AdaptiveInput (*input)(int);  // the sensed input at servo step i of a loaded foot
  };
  const Case cases[] = {
      // a block rocking on its edge: the ankle moves fast for 30 ms each way under a small ratio
      {"rocking", [](int i) { return AdaptiveInput{true, (i / 30) % 2 ? -0.2 : 0.2, 0.03}; }},
      // the sensed speed flickers around the threshold under a large ratio
      {"flicker", [](int i) { return AdaptiveInput{true, i % 2 ? 0.2 : 0.05, 0.4}; }},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    AdaptiveK a = adaptive_start(p);
    for (int i = 0; i < 600; ++i) adaptive_update(p, a, c.input(i), 0.001);
    CHECK_FALSE(a.slipping);
    CHECK(a.k >= 0.6);
  }
}

TEST_CASE("controller: adaptive K keeps its floor and ceiling, and the K used has the 3D penalty", "[controller]") {
  ControllerParams p = adaptive_params();
  p.adaptive_ceiling = 1.0;
  AdaptiveK a = adaptive_start(p);
  hear(p, a, {true, 0.0, 0.5}, 100000);
  CHECK(a.k == Approx(1.0));
  hear(p, a, {true, 0.5, 0.06}, 20);  // a slide on the slipperiest ground: 0.8 × 0.06 < floor
  CHECK(a.k == Approx(p.adaptive_floor));
  p.friction_share = 0.707;
  CHECK(anti_slip_k(p, a) == Approx(a.k * 0.707));
  p.friction_adaptive = false;
  p.friction_estimate = 0.9;
  CHECK(anti_slip_k(p, a) == Approx(0.9 * 0.707));
}

TEST_CASE("anti-slip: the cone is out of reach when the leg leans outside it beyond the torque", "[controller]") {
  // L 1 m, 100 N along the leg, K 0.1 (atan 0.0996687): at 0.5 rad the torque needed is
  // 100·tan(0.5 − 0.0996687) = 42.28 N·m
  CHECK(cone_infeasible(1.0, 100.0, 0.5, 0.1, 40.0, 0.0));
  CHECK(cone_infeasible(1.0, 100.0, -0.5, 0.1, 40.0, 0.0));
  CHECK_FALSE(cone_infeasible(1.0, 100.0, 0.5, 0.1, 45.0, 0.0));
  CHECK_FALSE(cone_infeasible(1.0, 100.0, 0.09, 0.1, 0.0, 0.0));  // the leg inside the cone needs no torque
  CHECK(cone_infeasible(1.0, 100.0, 0.11, 0.1, 0.0, 0.0));
  CHECK(cone_infeasible(1.0, 0.0, 0.0, 0.9, 200.0, 0.0));         // nothing pushes along the leg
  CHECK(cone_infeasible(1.0, 100.0, 1.8, 0.1, 1e9, 0.0));         // beyond 90° no torque turns it back
}
