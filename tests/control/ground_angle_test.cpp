// ground_angle_test.cpp: the feet's ground-slope estimates as geometry, without ODE.
#include <catch2/catch.hpp>

#include <cmath>

#include "control/ground_angle.h"

using namespace hop;

TEST_CASE("ground angle: a sole flat on the ground reads leg angle plus ankle deflection", "[control]") {
  // the leg tilted 0.1 rad forward and the ankle turned back 0.3 rad: the sole lies at -0.2 rad
  CHECK(sole_ground_angle(0.1, -0.3) == Approx(-0.2));
  CHECK(sole_ground_angle(0.0, 0.0) == 0.0);
}

TEST_CASE("ground angle: foot B's tangent under heel and probe tip", "[control]") {
  // equal radii: the tangent is parallel to the heel-to-tip line
  CHECK(probe_ground_angle(0.1, 0.2, 0.01, 0.01, 0.25) == Approx(0.3));
  // heel 5 cm, tip 1 cm, 25 cm apart: on level ground the heel-to-tip line points down by
  // asin(0.04 / 0.25) and the estimate corrects for it
  double tilt = std::asin(0.04 / 0.25);
  CHECK(probe_ground_angle(0.0, -tilt, 0.05, 0.01, 0.25) == Approx(0.0).margin(1e-12));
  // a probe shorter than the radius difference is clamped, not NaN
  CHECK(std::isfinite(probe_ground_angle(0.0, 0.0, 0.5, 0.01, 0.1)));
}
