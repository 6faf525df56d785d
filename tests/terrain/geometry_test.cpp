// geometry_test.cpp: GroundGeometry, exact validation and simplification on hand-built terrains.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

#include "terrain/geometry.h"

using namespace hop;

namespace {

Terrain polyline(std::initializer_list<std::pair<double, double>> pts) {
  Terrain t;
  const std::pair<double, double>* prev = nullptr;
  for (const auto& p : pts) {
    if (prev) {
      Segment s;
      s.x0 = prev->first, s.y0 = prev->second, s.x1 = p.first, s.y1 = p.second;
      t.segments.push_back(s);
    }
    prev = &p;
  }
  return t;
}

}  // namespace

TEST_CASE("terrain: GroundGeometry on a ramp with an obstacle", "[terrain]") {
  // flat to 2, ramp up to (4, 1), flat to 6; a 0.4 m x 0.1 m box centred at 5
  Terrain t = polyline({{0, 0}, {2, 0}, {4, 1}, {6, 1}});
  Obstacle o;
  o.x = 5;
  o.width = 0.4;
  o.height = 0.1;
  t.obstacles.push_back(o);
  GroundGeometry g(t);

  CHECK(g.height_at(1) == 0.0);
  CHECK(g.slope_at(1) == 0.0);
  CHECK(g.segment_at(1) == 0);
  CHECK(g.height_at(3) == Approx(0.5));
  CHECK(g.slope_at(3) == Approx(std::atan(0.5)));
  CHECK(g.segment_at(3) == 1);
  CHECK(g.obstacle_at(3) == -1);
  // on the box top
  CHECK(g.height_at(5) == Approx(1.1));
  CHECK(g.slope_at(5) == 0.0);
  CHECK(g.segment_at(5) == -1);
  CHECK(g.obstacle_at(5) == 0);
  CHECK(g.height_at(4.8) == Approx(1.1));  // the side: the higher side
  // past it, back on the ground
  CHECK(g.height_at(5.3) == Approx(1.0));
  CHECK(g.segment_at(5.3) == 2);
  CHECK(g.height_at(4.5) == Approx(1.0));
  // pieces: contiguous and sorted
  const auto& pc = g.pieces();
  REQUIRE(pc.size() == 5);
  for (std::size_t i = 1; i < pc.size(); ++i) CHECK(pc[i].x0 == pc[i - 1].x1);
}

TEST_CASE("terrain: an obstacle on a slope rests on its highest ground", "[terrain]") {
  Terrain t = polyline({{0, 0}, {10, 1}});
  Obstacle o;
  o.x = 5;
  o.width = 1.0;
  o.height = 0.2;
  t.obstacles.push_back(o);
  ObstaclePose pose = obstacle_pose_at(t, o, 0);
  CHECK(pose.y_bottom == Approx(0.55));
  GroundGeometry g(t);
  CHECK(g.height_at(5) == Approx(0.75));
  CHECK(g.height_at(4.6) == Approx(0.75));
  // a moving box, later in time, is elsewhere
  t.obstacles[0].vx = 0.5;
  t.obstacles[0].travel = 1.0;
  GroundGeometry later(t, 2.0);  // 2 s at 0.5 m/s: x = 6
  CHECK(later.obstacle_at(6) == 0);
  CHECK(later.obstacle_at(4.8) == -1);
  CHECK(later.height_at(6) == Approx(0.65 + 0.2));
}

TEST_CASE("terrain: exact validation rejects broken profiles", "[terrain]") {
  CHECK_NOTHROW(validate_profile_exact(polyline({{0, 0}, {1, 0}, {2, 1}})));
  CHECK_THROWS_AS(validate_profile_exact(Terrain{}), std::invalid_argument);
  CHECK_THROWS_WITH(validate_profile_exact(polyline({{0, 0}, {1, 0}, {1, 1}})), Catch::Contains("x does not increase"));
  Terrain gap = polyline({{0, 0}, {1, 0}, {2, 1}});
  gap.segments[1].y0 = 1e-12;
  CHECK_THROWS_WITH(validate_profile_exact(gap), Catch::Contains("gap"));
  Terrain nan = polyline({{0, 0}, {1, 0}});
  nan.segments[0].y1 = std::nan("");
  CHECK_THROWS_WITH(validate_profile_exact(nan), Catch::Contains("non-finite"));
  Terrain ob = polyline({{0, 0}, {10, 0}});
  Obstacle a, b;
  a.x = 5, b.x = 5.2;
  ob.obstacles = {a, b};
  CHECK_THROWS_WITH(validate_profile_exact(ob), Catch::Contains("overlaps"));
  ob.obstacles = {a};
  ob.obstacles[0].x = 9.9;
  CHECK_THROWS_WITH(validate_profile_exact(ob), Catch::Contains("outside the profile"));
}

TEST_CASE("terrain: simplification bounds the vertical error, not the perpendicular one", "[terrain]") {
  // a steep ramp with a 5 mm vertical bump: its perpendicular distance is only ~0.5 mm
  Terrain steep = polyline({{0, 0}, {0.1, 1.005}, {0.2, 2.0}});
  CHECK(simplify_profile(steep, 0.001).size() == 2);  // vertical 5 mm > 1 mm: kept
  CHECK(simplify_profile(steep, 0.01).size() == 1);   // within 10 mm: removed
  // many collinear points become one segment; a material boundary stays
  Terrain line = polyline({{0, 0}, {1, 0.1}, {2, 0.2}, {3, 0.3}, {4, 0.4}, {5, 0.5}});
  CHECK(simplify_profile(line, 1e-6).size() == 1);
  line.segments[3].material.mu_s = 0.2;
  line.segments[4].material.mu_s = 0.2;
  std::vector<Segment> s = simplify_profile(line, 1e-6);
  REQUIRE(s.size() == 2);
  CHECK(s[0].x1 == 3.0);
  CHECK(s[1].material.mu_s == 0.2);
  // tolerance 0: unchanged
  CHECK(simplify_profile(line, 0).size() == 5);
}

TEST_CASE("terrain: simplification keeps the ground under obstacles and never cuts them", "[terrain]") {
  // small zigzag roughness everywhere; a box over x in [4.875, 5.125]
  Terrain t;
  for (int i = 0; i < 80; ++i) {
    Segment s;
    s.x0 = 0.125 * i, s.x1 = 0.125 * (i + 1);
    s.y0 = (i % 2) * 0.0005, s.y1 = ((i + 1) % 2) * 0.0005;
    t.segments.push_back(s);
  }
  Obstacle o;
  o.x = 5.0, o.width = 0.25, o.height = 0.05;
  t.obstacles.push_back(o);
  std::vector<Segment> s = simplify_profile(t, 0.001);
  CHECK(s.size() < 20);
  // the segments overlapping [4.875, 5.125] are all still there, exactly
  int under = 0;
  for (const Segment& g : s)
    if (g.x1 > 4.875 && g.x0 < 5.125) {
      ++under;
      CHECK(g.x1 - g.x0 == 0.125);
    }
  CHECK(under == 2);
  // and a kept x stays a vertex
  std::vector<Segment> k = simplify_profile(t, 0.001, {2.0});
  CHECK(std::any_of(k.begin(), k.end(), [](const Segment& g) { return g.x0 == 2.0; }));
  CHECK(std::none_of(s.begin(), s.end(), [](const Segment& g) { return g.x0 == 2.0; }));
  Terrain st = t;
  st.segments = s;
  CHECK(obstacle_pose_at(st, o, 0).y_bottom == obstacle_pose_at(t, o, 0).y_bottom);
  CHECK_NOTHROW(validate_profile_exact(st));
}

TEST_CASE("terrain: GroundGeometry is built and queried the same in 2 threads", "[terrain]") {
  Terrain t = polyline({{0, 0}, {2, 0}, {4, 1}, {6, 1}, {9, 0.2}});
  Obstacle o;
  o.x = 7.5, o.width = 0.3, o.height = 0.1, o.vx = 0.1, o.travel = 0.5;
  t.obstacles.push_back(o);
  auto sample = [&t](double time) {
    GroundGeometry g(t, time);
    std::vector<double> y;
    for (int i = 0; i <= 900; ++i) y.push_back(g.height_at(0.01 * i) + 10.0 * g.segment_at(0.01 * i));
    return y;
  };
  std::vector<double> a0 = sample(1.0), b0 = sample(2.0), a, b;
  std::thread ta([&] { for (int k = 0; k < 20; ++k) a = sample(1.0); });
  std::thread tb([&] { for (int k = 0; k < 20; ++k) b = sample(2.0); });
  ta.join();
  tb.join();
  CHECK(a == a0);
  CHECK(b == b0);
  CHECK(a0 != b0);  // the box moved
}
