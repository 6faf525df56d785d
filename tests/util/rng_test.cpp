// Tests of src/util/rng.h: the one generator gives the published SplitMix64 sequence and the
// conversions stay in their ranges.
#include <catch2/catch.hpp>

#include <cstdint>

#include "util/rng.h"

using hop::SplitMix64;

TEST_CASE("rng: SplitMix64 gives the reference sequence of its authors' code", "[util]") {
  // splitmix64.c (Vigna), seed 1234567
  SplitMix64 g(1234567);
  CHECK(g.next() == 6457827717110365317ull);
  CHECK(g.next() == 3203168211198807973ull);
  CHECK(g.next() == 9817491932198370423ull);
  CHECK(g.next() == 4593380528125082431ull);
  CHECK(g.next() == 16408922859458223821ull);
}

TEST_CASE("rng: the same seed gives the same draws, another seed others", "[util]") {
  SplitMix64 a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.next();
    CHECK(x == b.next());
    CHECK(x != c.next());
  }
}

TEST_CASE("rng: uniform, uniform_int and normal stay in their ranges", "[util]") {
  SplitMix64 g(7);
  double sum = 0;
  for (int i = 0; i < 10000; ++i) {
    const double u = g.uniform();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    const double v = g.uniform(-2.0, 3.0);
    REQUIRE(v >= -2.0);
    REQUIRE(v <= 3.0);
    const int k = g.uniform_int(-1, 1);
    REQUIRE(k >= -1);
    REQUIRE(k <= 1);
    const double n = g.normal();
    REQUIRE(n >= -6.0);
    REQUIRE(n <= 6.0);
    sum += n;
  }
  CHECK(sum / 10000 == Approx(0.0).margin(0.05));
}
