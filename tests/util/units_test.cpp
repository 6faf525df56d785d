// Tests of src/util/units.h: the one pair of angle conversions.
#include <catch2/catch.hpp>

#include <cmath>

#include "util/units.h"

using hop::deg_from_rad;
using hop::kPi;
using hop::rad_from_deg;

TEST_CASE("units: degrees and radians convert both ways", "[util]") {
  CHECK(rad_from_deg(180.0) == kPi);
  CHECK(deg_from_rad(kPi) == 180.0);
  CHECK(rad_from_deg(90.0) == hop::kHalfPi);
  CHECK(deg_from_rad(1.0) == Approx(57.29577951308232).epsilon(1e-15));
  CHECK(rad_from_deg(-30.0) == Approx(-kPi / 6).epsilon(1e-15));
  for (double d : {-720.0, -45.0, 0.0, 0.3, 35.0, 89.9})
    CHECK(deg_from_rad(rad_from_deg(d)) == Approx(d).epsilon(1e-14).margin(1e-14));
}

TEST_CASE("units: the conversions round as deg * pi / 180 and rad * 180 / pi", "[util]") {
  // the order of the operations is part of the rule: results stay the same to the last bit
  for (double d : {0.1, 1.0, 7.5, 33.3, 61.0})
    CHECK(rad_from_deg(d) == d * kPi / 180.0);
  for (double r : {0.001, 0.1, 0.7, 1.3})
    CHECK(deg_from_rad(r) == r * 180.0 / kPi);
  static_assert(rad_from_deg(180.0) == kPi, "usable in constant expressions");
}
