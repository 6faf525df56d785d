// generator_test.cpp: properties of generated terrains over many seeds.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

#include "terrain/generator.h"
#include "terrain/geometry.h"
#include "tests/terrain/test_util.h"
#include "util/units.h"

using namespace hop;

namespace {

double deg(double rad) { return rad * 180.0 / kPi; }

/// A segment's material within the params' ranges (a slippery terrain's: the base's or a slippery one).
void check_material(const TerrainParams& p, const std::string& terrain_class, const Material& m) {
  CHECK(m.mu_k <= m.mu_s);
  CHECK(m.mu_s >= 0);
  CHECK(m.restitution >= p.material.restitution_min - 1e-6);
  CHECK(m.restitution <= p.material.restitution_max + 1e-6);
  CHECK(m.stiffness >= p.material.stiffness_min - 0.05);
  CHECK(m.stiffness <= p.material.stiffness_max + 0.05);
  CHECK(m.damping == Approx(p.material.damping));
  if (terrain_class == "slippery") {
    bool base = m.mu_s == Approx(p.material.mu_s) && m.mu_k == Approx(p.material.mu_k);
    bool slip = m.mu_s >= p.slippery.mu_s_min - 1e-6 && m.mu_s <= p.slippery.mu_s_max + 1e-6 &&
                m.mu_k >= m.mu_s * p.slippery.mu_k_ratio_min - 2e-6 &&
                m.mu_k <= m.mu_s * p.slippery.mu_k_ratio_max + 2e-6;
    CHECK((base || slip));
  } else {
    CHECK(m.mu_s == Approx(p.material.mu_s));
    CHECK(m.mu_k == Approx(p.material.mu_k));
  }
}

/// Obstacles rest on the ground: bottom on the silhouette, not floating, not buried.
void check_obstacles(const TerrainParams& p, const Terrain& t) {
  if (t.obstacles.empty()) return;
  GroundGeometry g(t, 0.0);
  for (std::size_t j = 0; j < t.obstacles.size(); ++j) {
    const Obstacle& o = t.obstacles[j];
    ObstaclePose pose = obstacle_pose_at(t, o, 0.0);
    double lo = pose.x - 0.5 * o.width, hi = pose.x + 0.5 * o.width;
    double ground_max = std::max(ground_height_at(t, lo), ground_height_at(t, hi));
    for (const Segment& s : t.segments)
      if (s.x0 > lo && s.x0 < hi) ground_max = std::max(ground_max, s.y0);
    CHECK(pose.y_bottom == Approx(ground_max).margin(1e-12));  // touches: not floating
    for (int k = 0; k <= 20; ++k) {                             // never above the bottom: not buried
      double x = lo + (hi - lo) * k / 20.0;
      CHECK(ground_height_at(t, x) <= pose.y_bottom + 1e-12);
    }
    CHECK(g.height_at(pose.x) == Approx(pose.y_bottom + o.height).margin(1e-9));
    CHECK(g.obstacle_at(pose.x) == static_cast<int>(j));
    CHECK(o.height >= p.obstacles.height_min_m - 1e-6);
    CHECK(o.height <= p.obstacles.height_max_m + 1e-6);
  }
}

/// Checks one generated terrain against the params it came from.
void check_terrain(const TerrainParams& p, const Terrain& t) {
  INFO("terrain " << t.index << " class " << t.terrain_class);
  REQUIRE(!t.segments.empty());
  CHECK(t.x_min() == 0.0);
  CHECK(t.x_max() == Approx(p.length).margin(1e-9));
  REQUIRE_NOTHROW(validate_profile_exact(t));

  const double riser_deg = deg(std::atan2(p.steps.height_max_m, p.steps.riser_m)) + 1e-3;
  for (std::size_t i = 0; i < t.segments.size(); ++i) {
    const Segment& s = t.segments[i];
    // monotone and continuous
    REQUIRE(s.x1 > s.x0);
    if (i > 0) {
      REQUIRE(s.x0 == t.segments[i - 1].x1);
      REQUIRE(s.y0 == t.segments[i - 1].y1);
    }
    check_material(p, t.terrain_class, s.material);
    // slopes within the configured bound (step risers have their own)
    // (with the slope change that rounding y to 1e-6 m can make)
    double dx = s.x1 - s.x0;
    double a = std::fabs(deg(std::atan2(s.y1 - s.y0, dx)));
    auto bound = [dx](double limit_deg) { return deg(std::atan(std::tan(limit_deg * kPi / 180) + 2.1e-6 / dx)); };
    if (t.terrain_class == "steps") {
      CHECK(a <= riser_deg);
      if (dx > p.steps.riser_m + 1e-6) CHECK(a == 0.0);
    } else if (t.terrain_class == "hills") {
      CHECK(a <= bound(p.hills.grade_max_deg));
    } else {
      CHECK(a <= bound(p.max_grade_deg));
    }
    if (t.terrain_class == "flat" || t.terrain_class == "slippery") CHECK(a == 0.0);
  }

  // flat run-up, start on it
  for (const Segment& s : t.segments) {
    if (s.x0 >= p.runup - 1e-9) break;
    CHECK(s.y0 == 0.0);
    CHECK(s.y1 == 0.0);
  }
  CHECK(t.start_x > 0.0);
  CHECK(t.start_x < p.runup);
  CHECK(ground_height_at(t, t.start_x) == 0.0);

  check_obstacles(p, t);
}

/// Largest vertical distance from the vertices of `raw` to the profile `simple`.
double max_vertical_error(const Terrain& raw, const Terrain& simple) {
  double worst = 0;
  for (const Segment& s : raw.segments)
    worst = std::max({worst, std::fabs(hop::test::vertical_gap(simple, s.x0, s.y0)),
                      std::fabs(hop::test::vertical_gap(simple, s.x1, s.y1))});
  return worst;
}

}  // namespace

TEST_CASE("terrain: properties over 1200 seeds of the default mix", "[terrain]") {
  TerrainParams p;  // defaults
  TerrainParams raw_p = p;
  raw_p.simplify_tolerance_m = 0;
  std::map<std::string, int> classes;
  std::size_t raw_vertices = 0, simple_vertices = 0;
  int crests = 0, hills = 0;
  for (int i = 0; i < 1200; ++i) {
    Terrain t = generate_terrain(p, 12345, i);
    check_terrain(p, t);
    ++classes[t.terrain_class];
    // simplification: vertical error within the tolerance, material of every raw segment kept
    Terrain raw = generate_terrain(raw_p, 12345, i);
    REQUIRE(raw.terrain_class == t.terrain_class);
    CHECK(max_vertical_error(raw, t) <= p.simplify_tolerance_m + 1e-9);
    CHECK(raw.obstacles.size() == t.obstacles.size());
    for (const Segment& s : raw.segments) {
      const Segment& q = t.segments[static_cast<std::size_t>(segment_index_at(t, 0.5 * (s.x0 + s.x1)))];
      CHECK(q.material.mu_s == s.material.mu_s);
    }
    raw_vertices += raw.segments.size();
    simple_vertices += t.segments.size();
    // hills: some crest (up then down)
    if (t.terrain_class == "hills") {
      ++hills;
      for (std::size_t k = 1; k < t.segments.size(); ++k)
        if (t.segments[k - 1].y1 > t.segments[k - 1].y0 && t.segments[k].y1 < t.segments[k].y0) {
          ++crests;
          break;
        }
    }
  }
  for (const char* c : {"flat", "hills", "rough", "steps", "slippery", "obstacles"}) CHECK(classes[c] > 0);
  CHECK(crests == hills);
  CHECK(simple_vertices < raw_vertices);  // simplification does something
}

TEST_CASE("terrain: properties with wider ranges and many obstacles", "[terrain]") {
  TerrainParams p;
  p.classes = {0, 1, 1, 1, 1, 2};
  p.length = 60;
  p.runup = 5;
  p.material.restitution_min = 0.0;
  p.material.restitution_max = 0.8;
  p.material.stiffness_min = 3e4;
  p.material.stiffness_max = 1e8;
  p.rough.amplitude_m = 0.08;
  p.rough.hurst = 0.4;
  p.max_grade_deg = 12;
  p.hills.grade_max_deg = 12;
  p.obstacles.count_max = 12;
  p.obstacles.moving_share = 0.6;
  p.obstacles.ground_roughness_m = 0.03;
  p.simplify_tolerance_m = 0.005;
  REQUIRE_NOTHROW(validate_terrain_params(p));
  TerrainParams raw_p = p;
  raw_p.simplify_tolerance_m = 0;
  int moving = 0;
  for (int i = 0; i < 400; ++i) {
    Terrain t = generate_terrain(p, 99, i);
    check_terrain(p, t);
    CHECK(max_vertical_error(generate_terrain(raw_p, 99, i), t) <= p.simplify_tolerance_m + 1e-9);
    for (const Obstacle& o : t.obstacles) moving += o.vx != 0;
  }
  CHECK(moving > 0);
}

TEST_CASE("terrain: slippery class makes the paper's surface everywhere", "[terrain]") {
  TerrainParams p;
  p.classes = {0, 0, 0, 0, 1, 0};
  p.slippery.coverage = 1;
  p.slippery.mu_s_min = p.slippery.mu_s_max = 0.20;
  p.slippery.mu_k_ratio_min = p.slippery.mu_k_ratio_max = 0.5;
  for (int i = 0; i < 20; ++i) {
    Terrain t = generate_terrain(p, 7, i);
    CHECK(t.terrain_class == "slippery");
    for (const Segment& s : t.segments) {
      CHECK(s.material.mu_s == 0.2);
      CHECK(s.material.mu_k == 0.1);
      CHECK(s.y0 == 0.0);
    }
  }
}

TEST_CASE("terrain: hills with slippery_coverage get friction patches, the hills unchanged", "[terrain]") {
  TerrainParams p;
  p.classes = {0, 1, 0, 0, 0, 0};
  p.slippery.mu_s_min = 0.25;
  p.slippery.mu_s_max = 0.45;
  double wet = 0, dry = 0;
  for (int i = 0; i < 20; ++i) {
    p.hills.slippery_coverage = 0;
    Terrain plain = generate_terrain(p, 7, i);
    for (const Segment& s : plain.segments) CHECK(s.material.mu_s == plain.segments[0].material.mu_s);
    p.hills.slippery_coverage = 0.5;
    Terrain mixed = generate_terrain(p, 7, i);
    CHECK(mixed.terrain_class == "hills");
    // the same ground: every vertex of the mixed profile lies on the plain one (patch ends add
    // vertices only), and the run-up keeps the ground material
    for (const Segment& s : mixed.segments) CHECK(s.y0 == Approx(ground_height_at(plain, s.x0)).margin(1e-5));
    CHECK(mixed.segments[0].material.mu_s == plain.segments[0].material.mu_s);
    for (const Segment& s : mixed.segments) {
      const double len = s.x1 - s.x0;
      if (s.material.mu_s == plain.segments[0].material.mu_s) dry += len;
      else {
        CHECK(s.material.mu_s >= 0.25 - 1e-6);
        CHECK(s.material.mu_s <= 0.45 + 1e-6);
        wet += len;
      }
    }
  }
  // about half of the ground after the run-up is wet
  CHECK(wet / (wet + dry) > 0.3);
  CHECK(wet / (wet + dry) < 0.7);
}

TEST_CASE("terrain: a class weight of 0 disables the class", "[terrain]") {
  TerrainParams p;
  p.classes = {0, 1, 0, 0, 0, 1};
  for (int i = 0; i < 200; ++i) {
    std::string c = generate_terrain(p, 3, i).terrain_class;
    CHECK((c == "hills" || c == "obstacles"));
  }
}

TEST_CASE("terrain: validate_terrain_params rejects bad relations", "[terrain]") {
  TerrainParams p;
  CHECK_NOTHROW(validate_terrain_params(p));
  TerrainParams zero = p;
  zero.classes = {0, 0, 0, 0, 0, 0};
  CHECK_THROWS_WITH(validate_terrain_params(zero), Catch::Contains("all class weights"));
  TerrainParams hill = p;
  hill.hills.grade_min_deg = 10;
  hill.hills.grade_max_deg = 5;
  CHECK_THROWS_WITH(validate_terrain_params(hill), Catch::Contains("terrain.hills.grade_min_deg"));
  TerrainParams steep = p;
  steep.hills.grade_max_deg = 30;
  CHECK_THROWS_WITH(validate_terrain_params(steep), Catch::Contains("max_grade_deg"));
  TerrainParams mu = p;
  mu.material.mu_k = 1.0;
  CHECK_THROWS_AS(validate_terrain_params(mu), std::invalid_argument);
  TerrainParams runup = p;
  runup.length = 10;
  runup.runup = 20;
  CHECK_THROWS_AS(validate_terrain_params(runup), std::invalid_argument);
}

TEST_CASE("terrain: ground_max_height is the highest point of the profile over an interval", "[terrain]") {
  // a roof: up from (0, 0) to (1, 1), down to (3, 0), flat to (5, 0)
  hop::Terrain t;
  const double xs[4] = {0, 1, 3, 5}, ys[4] = {0, 1, 0, 0};
  for (int i = 0; i < 3; ++i) {
    hop::Segment s;
    s.x0 = xs[i];
    s.y0 = ys[i];
    s.x1 = xs[i + 1];
    s.y1 = ys[i + 1];
    t.segments.push_back(s);
  }
  CHECK(hop::ground_max_height(t, 0.0, 0.5) == Approx(0.5));  // rising: the right end
  CHECK(hop::ground_max_height(t, 0.5, 2.0) == Approx(1.0));  // the crest vertex between
  CHECK(hop::ground_max_height(t, 2.0, 2.5) == Approx(0.5));  // falling: the left end
  CHECK(hop::ground_max_height(t, 3.5, 4.0) == Approx(0.0));  // flat
  CHECK(hop::ground_max_height(t, 1.0, 1.0) == Approx(1.0));  // a point
  CHECK(hop::ground_max_height(t, -2.0, 10.0) == Approx(1.0));  // beyond both ends
}

TEST_CASE("terrain: ground_max_height agrees with every vertex inside the interval on generated terrains",
          "[terrain]") {
  // the definition, read directly: the profile's height at both ends, and every segment end strictly
  // between them (a step's vertical segment has both its ends there)
  auto brute = [](const hop::Terrain& t, double xa, double xb) {
    double top = std::max(hop::ground_height_at(t, xa), hop::ground_height_at(t, xb));
    for (const hop::Segment& s : t.segments) {
      if (s.x0 > xa && s.x0 < xb) top = std::max(top, s.y0);
      if (s.x1 > xa && s.x1 < xb) top = std::max(top, s.y1);
    }
    return top;
  };
  TerrainParams p;
  p.length = 30;
  std::mt19937_64 rng(7);
  int checked = 0;
  for (int i = 0; i < 24; ++i) {
    Terrain t = generate_terrain(p, 4242, i);
    std::uniform_real_distribution<double> x(t.x_min() - 1, t.x_max() + 1), w(0, 0.6);
    for (int k = 0; k < 400; ++k) {
      double xa = x(rng), xb = xa + (k % 10 == 0 ? 0.0 : w(rng));
      // on a vertex, at a step's x
      if (k % 7 == 0 && !t.segments.empty()) xa = t.segments[static_cast<std::size_t>(k) % t.segments.size()].x0;
      xb = std::max(xb, xa);
      REQUIRE(hop::ground_max_height(t, xa, xb) == brute(t, xa, xb));
      ++checked;
    }
  }
  CHECK(checked == 24 * 400);
}

TEST_CASE("terrain: a walk from a segment left of x finds the segment the search finds", "[terrain]") {
  // segment_index_after serves the colliders, which search once per part and walk from there
  TerrainParams p;  // defaults
  std::mt19937_64 rng(7);
  int walked = 0;
  for (int i = 0; i < 24; ++i) {
    const Terrain t = generate_terrain(p, 4242, i);
    std::uniform_real_distribution<double> at(t.x_min() - 1.0, t.x_max() + 1.0), ahead(0.0, 0.6);
    for (int k = 0; k < 500; ++k) {
      const double xa = at(rng), xb = xa + ahead(rng);
      const int from = segment_index_at(t, xa);
      INFO("terrain " << i << " xa " << xa << " xb " << xb);
      CHECK(segment_index_after(t, from, xb) == segment_index_at(t, xb));
      CHECK(segment_index_after(t, 0, xb) == segment_index_at(t, xb));
      CHECK(segment_index_after(t, from, xa) == from);
      walked += segment_index_at(t, xb) > from;
    }
    // a vertex itself, and a NaN (the last segment, as the search gives)
    const double v = t.segments[t.segments.size() / 2].x0;
    CHECK(segment_index_after(t, 0, v) == segment_index_at(t, v));
    CHECK(segment_index_after(t, 0, std::nan("")) == segment_index_at(t, std::nan("")));
  }
  CHECK(walked > 500);  // the walks did cross segments
  Terrain empty;
  CHECK(segment_index_after(empty, 0, 1.0) == -1);
}
