// io_test.cpp: terrain CSV files — round trip, byte stability, and every bad input.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "terrain/generator.h"
#include "terrain/svg.h"
#include "terrain/terrain_io.h"
#include "tests/terrain/test_util.h"

using namespace hop;

namespace {

const std::string kData = std::string(HOPBENCH_SOURCE_DIR) + "/tests/data/terrain/";
// the one tree of bad inputs (also the rows of tests/data/bad/cases.tsv)
const std::string kBad = std::string(HOPBENCH_SOURCE_DIR) + "/tests/data/bad/terrain/";

/// A fresh empty directory under the build tree.
std::string temp_dir(const std::string& name) {
  std::string d = std::string(HOPBENCH_BINARY_DIR) + "/terrain_test_" + name + "_" + std::to_string(::getpid());
  ::mkdir(d.c_str(), 0777);
  return d;
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

/// The message of the TerrainFileError thrown when reading kBad + name.
std::string read_error(const std::string& name) {
  try {
    read_terrain_file(kBad + name, 0);
  } catch (const TerrainFileError& e) {
    return e.what();
  }
  return "(no error)";
}

bool same_material(const Material& a, const Material& b) {
  return a.mu_s == b.mu_s && a.mu_k == b.mu_k && a.restitution == b.restitution && a.stiffness == b.stiffness &&
         a.damping == b.damping;
}

}  // namespace

TEST_CASE("terrain: files written read back to the identical terrain", "[terrain]") {
  TerrainParams p;
  p.classes = {1, 1, 1, 1, 1, 3};
  std::string dir = temp_dir("roundtrip");
  for (int i = 0; i < 60; ++i) {
    Terrain t = generate_terrain(p, 5, i);
    std::string path = dir + "/" + terrain_file_name(i);
    std::ostringstream seg, ob;
    write_segments_csv(t, seg);
    write_obstacles_csv(t, ob);
    write_text(path, seg.str());
    std::remove(obstacles_path_for(path).c_str());
    if (!t.obstacles.empty()) write_text(obstacles_path_for(path), ob.str());

    Terrain r = read_terrain_file(path, i);
    INFO("terrain " << i << " " << t.terrain_class);
    CHECK(r.index == i);
    CHECK(r.terrain_class == "file");
    REQUIRE(r.segments.size() == t.segments.size());
    for (std::size_t k = 0; k < t.segments.size(); ++k) {
      const Segment &a = t.segments[k], &b = r.segments[k];
      REQUIRE((a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1));
      REQUIRE(same_material(a.material, b.material));
    }
    REQUIRE(r.obstacles.size() == t.obstacles.size());
    for (std::size_t k = 0; k < t.obstacles.size(); ++k) {
      const Obstacle &a = t.obstacles[k], &b = r.obstacles[k];
      REQUIRE((a.x == b.x && a.width == b.width && a.height == b.height && a.vx == b.vx && a.travel == b.travel));
      REQUIRE(same_material(a.material, b.material));
    }
    CHECK(r.start_x == t.start_x);
    CHECK(hop::test::terrain_bytes(r) == hop::test::terrain_bytes(t));
  }
}

TEST_CASE("terrain: reads a hand-written file with obstacles and CRLF line ends", "[terrain]") {
  Terrain t = read_terrain_file(kData + "good.csv", 3);
  REQUIRE(t.segments.size() == 2);
  CHECK(t.segments[1].y1 == 0.5);
  REQUIRE(t.obstacles.size() == 1);
  CHECK(t.obstacles[0].x == 7.0);
  CHECK(t.obstacles[0].material.stiffness == 1e6);
  CHECK(t.start_x == 2.5);  // half of the 5 m leading flat
  Terrain c = read_terrain_file(kData + "good_crlf.csv", 0);
  CHECK(c.segments.size() == 2);
  CHECK(c.obstacles.empty());
}

TEST_CASE("terrain: each bad input gives one line naming file, line and column", "[terrain]") {
  struct Case {
    const char* file;
    const char* where;  // "FILE:LINE: column 'NAME'"
    const char* what;
  };
  const Case cases[] = {
      {"bad_number.csv", "bad_number.csv:3: column 'y1'", "'abc' is not a number"},
      {"bad_nan.csv", "bad_nan.csv:3: column 'y1'", "not a finite number"},
      {"bad_inf.csv", "bad_inf.csv:3: column 'x1'", "not a finite number"},
      {"bad_x_order.csv", "bad_x_order.csv:3: column 'x1'", "is not greater than x0 5"},
      {"bad_gap_y.csv", "bad_gap_y.csv:3: column 'y0'", "does not continue"},
      {"bad_gap_x.csv", "bad_gap_x.csv:3: column 'x0'", "does not continue"},
      {"bad_mu_k.csv", "bad_mu_k.csv:7: column 'mu_k'", "0.95 is greater than mu_s 0.9"},
      {"bad_stiffness.csv", "bad_stiffness.csv:3: column 'stiffness'", "-5 is out of range [1000, 1e+09]"},
      {"bad_restitution.csv", "bad_restitution.csv:3: column 'restitution'", "out of range"},
      {"bad_missing_column.csv", "bad_missing_column.csv:1: column 'damping'", "missing column"},
      {"bad_extra_column.csv", "bad_extra_column.csv:1: column 'colour'", "unexpected extra column"},
      {"bad_misnamed_column.csv", "bad_misnamed_column.csv:1: column 'mu_k'", "'mu_d'"},
      {"bad_short_row.csv", "bad_short_row.csv:3: column 'damping'", "missing value"},
      {"bad_long_row.csv", "bad_long_row.csv:2: ", "extra value '1.0'"},
      {"empty.csv", "empty.csv:1: ", "empty file"},
      {"header_only.csv", "header_only.csv:2: ", "no segments"},
      {"bad_obstacle.csv", "bad_obstacle.obstacles.csv:3: column 'width'", "-0.2 is out of range"},
      {"bad_obstacle_mu.csv", "bad_obstacle_mu.obstacles.csv:2: column 'mu_k'", "greater than mu_s 0.6"},
      {"bad_obstacle_outside.csv", "bad_obstacle_outside.obstacles.csv:2: column 'x'", "outside the profile"},
  };
  for (const Case& c : cases) {
    std::string msg = read_error(c.file);
    INFO(c.file << " -> " << msg);
    CHECK(msg.find(kBad + c.where) == 0);
    CHECK(msg.find(c.what) != std::string::npos);
    CHECK(msg.find('\n') == std::string::npos);
  }
  CHECK_THROWS_AS(read_terrain_file(kData + "no_such_file.csv", 0), TerrainFileError);
}

TEST_CASE("terrain: terrains.csv header, rows and file names", "[terrain]") {
  CHECK(terrains_csv_header() ==
        "terrain,terrain_class,seed,length_m,mean_slope_deg,max_slope_deg,roughness_m,mu_s_min,mu_s_max,"
        "restitution_max,obstacles,difficulty,source\n");
  CHECK(terrain_file_name(0) == "T0000.csv");
  CHECK(terrain_file_name(42) == "T0042.csv");
  Terrain t = read_terrain_file(kData + "good.csv", 3);
  // 5 m flat and 5 m at atan(0.1) = 5.710593 deg: mean 2.855297
  CHECK(terrains_csv_row(t) == "3,file,0,10.000000,2.855297,5.710593," +
                                   [&] {
                                     char b[32];
                                     std::snprintf(b, sizeof b, "%.6f", terrain_stats(t).roughness_m);
                                     return std::string(b);
                                   }() +
                                   ",0.900000,0.900000,0.000000,1,,\n");
  CHECK(terrain_stats(t).roughness_m > 0);   // the kink at x = 5
  CHECK(terrain_stats(t).roughness_m < 0.02);
  TerrainParams p;
  p.classes = {1, 0, 0, 0, 0, 0};
  CHECK(terrain_stats(generate_terrain(p, 1, 0)).roughness_m == 0.0);
}

TEST_CASE("terrain: svg body draws every segment and obstacle", "[terrain]") {
  Terrain t = read_terrain_file(kData + "good.csv", 0);
  SvgView v = terrain_view(t);
  std::string body = terrain_svg_body(t, v);
  std::size_t lines = 0, rects = 0;
  for (std::size_t k = body.find("<line"); k != std::string::npos; k = body.find("<line", k + 1)) ++lines;
  for (std::size_t k = body.find("<rect"); k != std::string::npos; k = body.find("<rect", k + 1)) ++rects;
  CHECK(lines == 2);
  CHECK(rects == 1);
  CHECK(v.px(v.x_min) == v.left_px);
  CHECK(v.py(v.y_max) == v.top_px);
}
