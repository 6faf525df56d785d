// difficulty_test.cpp: terrain levels — the knobs follow the difficulty, levels spread evenly over
// each class, and a shorter batch is a prefix of a longer one.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "terrain/difficulty.h"
#include "terrain/generator.h"
#include "terrain/terrain_io.h"

using namespace hop;

namespace {

TerrainParams only(const char* cls) {
  TerrainParams p;
  p.classes = {0, 0, 0, 0, 0, 0};
  std::string c = cls;
  if (c == "hills") p.classes.hills = 1;
  if (c == "rough") p.classes.rough = 1;
  if (c == "steps") p.classes.steps = 1;
  if (c == "slippery") p.classes.slippery = 1;
  if (c == "obstacles") p.classes.obstacles = 1;
  if (c == "flat") p.classes.flat = 1;
  return p;
}

double max_abs_slope_deg(const Terrain& t) {
  double m = 0;
  for (const Segment& s : t.segments) m = std::max(m, std::fabs(std::atan2(s.y1 - s.y0, s.x1 - s.x0)) * 180 / M_PI);
  return m;
}

double min_mu_s(const Terrain& t) {
  double m = 10;
  for (const Segment& s : t.segments) m = std::min(m, s.material.mu_s);
  return m;
}

}  // namespace

TEST_CASE("difficulty: each class's knob follows d", "[terrain][difficulty]") {
  // hills: the steepest ramp grows with d and stays within 8 + 24 d degrees
  double last = -1;
  for (double d : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    double steepest = 0;
    for (int i = 0; i < 6; ++i) steepest = std::max(steepest, max_abs_slope_deg(generate_terrain(only("hills"), 3, i, d)));
    CHECK(steepest <= 8 + 24 * d + 1e-3);
    CHECK(steepest >= 0.6 * (8 + 24 * d) - 1e-3);
    CHECK(steepest > last);
    last = steepest;
  }
  // slippery: clay at 0, ice at 1, 0.9 - 0.85 sqrt(d) between
  CHECK(min_mu_s(generate_terrain(only("slippery"), 3, 0, 0.0)) == Approx(0.9));
  CHECK(min_mu_s(generate_terrain(only("slippery"), 3, 0, 0.25)) == Approx(0.475));
  CHECK(min_mu_s(generate_terrain(only("slippery"), 3, 0, 1.0)) == Approx(0.05));
  // obstacles: count 1 + round(6 d), heights within [0.7 h, h]
  for (double d : {0.0, 0.5, 1.0}) {
    Terrain t = generate_terrain(only("obstacles"), 5, 1, d);
    CHECK(static_cast<int>(t.obstacles.size()) == 1 + static_cast<int>(std::lround(6 * d)));
    for (const Obstacle& o : t.obstacles) {
      CHECK(o.height <= 0.02 + 0.20 * d + 1e-6);
      CHECK(o.height >= 0.7 * (0.02 + 0.20 * d) - 1e-6);
    }
  }
  // rough: more amplitude, more roughness
  CHECK(terrain_stats(generate_terrain(only("rough"), 3, 2, 1.0)).roughness_m >
        3 * terrain_stats(generate_terrain(only("rough"), 3, 2, 0.0)).roughness_m);
  // steps: the largest rise
  auto biggest_step = [](const Terrain& t) {
    double m = 0;
    for (const Segment& s : t.segments) m = std::max(m, std::fabs(s.y1 - s.y0));
    return m;
  };
  CHECK(biggest_step(generate_terrain(only("steps"), 3, 0, 1.0)) <= 0.25 + 1e-6);
  CHECK(biggest_step(generate_terrain(only("steps"), 3, 0, 1.0)) >= 0.125 - 1e-6);
  CHECK(biggest_step(generate_terrain(only("steps"), 3, 0, 0.0)) <= 0.02 + 1e-6);
  // rough: the slope limit grows too (at d = 1 beyond the 20 degrees of max_grade_deg)
  CHECK(max_abs_slope_deg(generate_terrain(only("rough"), 3, 2, 1.0)) > 20.0);
  CHECK(max_abs_slope_deg(generate_terrain(only("rough"), 3, 2, 0.0)) <= 10.0 + 1e-3);
  // the level is recorded; without levels it is NaN
  CHECK(generate_terrain(only("hills"), 3, 0, 0.25).difficulty == 0.25);
  CHECK(std::isnan(generate_terrain(only("hills"), 3, 0).difficulty));
  CHECK_THROWS(params_at_difficulty(TerrainParams{}, "hills", 1.5));
}

TEST_CASE("difficulty: levels spread each class evenly, in a prefix-stable order", "[terrain][difficulty]") {
  TerrainParams p;  // the default class mix
  const int n = 600, levels = 5;
  std::vector<double> d = batch_difficulties(p, 42, n, levels);
  REQUIRE(d.size() == static_cast<std::size_t>(n));
  std::map<std::string, std::map<double, int>> per_class;
  for (int i = 0; i < n; ++i) {
    std::string cls = terrain_class_of(p, 42, i);
    CHECK(cls == generate_terrain(p, 42, i).terrain_class);
    per_class[cls][d[static_cast<std::size_t>(i)]]++;
  }
  for (const auto& [cls, counts] : per_class) {
    if (cls == "flat") {
      CHECK(counts.size() == 1);
      CHECK(counts.begin()->first == 0.0);
      continue;
    }
    REQUIRE(counts.size() == static_cast<std::size_t>(levels));
    int lo = n, hi = 0;
    for (const auto& [level, c] : counts) lo = std::min(lo, c), hi = std::max(hi, c);
    CHECK(hi - lo <= 1);  // as even as the class's count allows
    CHECK(counts.begin()->first == 0.0);
    CHECK(counts.rbegin()->first == 1.0);
  }
  // a prefix
  std::vector<double> shorter = batch_difficulties(p, 42, 50, levels);
  CHECK(std::equal(shorter.begin(), shorter.end(), d.begin()));
  CHECK(batch_difficulties(p, 42, 50, 0).empty());
  // the order of levels within a class
  std::vector<int> order;
  for (int k = 0; k < 5; ++k) order.push_back(class_level(k, 5));
  CHECK(order == std::vector<int>{0, 2, 1, 3, 4});
  CHECK(class_level(7, 5) == 1);
  CHECK(level_difficulty("hills", 2, 5) == 0.5);
  CHECK(level_difficulty("hills", 0, 1) == 0.5);
  CHECK(level_difficulty("flat", 4, 5) == 0.0);
}

TEST_CASE("difficulty: the ramps are the terrain.difficulty parameters, not constants", "[terrain][difficulty]") {
  TerrainParams p = only("hills");
  p.difficulty.hills_grade_max_deg = 2.0;
  p.difficulty.hills_grade_max_span_deg = 4.0;
  p.difficulty.hills_grade_min_share = 0.5;
  const TerrainParams q = params_at_difficulty(p, "hills", 0.5);
  CHECK(q.hills.grade_max_deg == 4.0);
  CHECK(q.hills.grade_min_deg == 2.0);
  CHECK(max_abs_slope_deg(generate_terrain(p, 3, 0, 1.0)) <= 6.0 + 1e-3);

  TerrainParams s = only("slippery");
  s.difficulty.slippery_mu_s = 0.6;
  s.difficulty.slippery_mu_s_drop = 0.4;
  CHECK(min_mu_s(generate_terrain(s, 3, 0, 1.0)) == Approx(0.2));

  TerrainParams o = only("obstacles");
  o.difficulty.obstacles_count = 2;
  o.difficulty.obstacles_count_span = 0;
  CHECK(generate_terrain(o, 5, 1, 1.0).obstacles.size() == 2u);

  // a drop larger than the friction at difficulty 0 would leave negative friction: refused
  TerrainParams bad;
  bad.difficulty.slippery_mu_s_drop = 1.0;
  CHECK_THROWS_WITH(validate_terrain_params(bad), Catch::Matchers::Contains("terrain.difficulty.slippery_mu_s_drop"));
}
