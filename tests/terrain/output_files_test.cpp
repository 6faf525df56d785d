// output_files_test.cpp: what terrains.csv and the terrain pictures tell a reader:
// the source file of a --terrain-file terrain, the terrain-set hash without it, the vertical
// exaggeration factor, and the legend of the obstacle symbols.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include "terrain/svg.h"
#include "terrain/terrain_io.h"

using namespace hop;

namespace {

const std::string kData = std::string(HOPBENCH_SOURCE_DIR) + "/tests/data/terrain/";

// a flat profile from 0 to `length` with one box at x = 5 (moving when vx != 0)
Terrain boxed(double length, double vx) {
  Terrain t;
  t.terrain_class = "obstacles";
  Segment s;
  s.x0 = 0, s.y0 = 0, s.x1 = length, s.y1 = 0.5;
  t.segments.push_back(s);
  Obstacle o;
  o.x = 5, o.vx = vx, o.travel = vx != 0 ? 0.5 : 0;
  t.obstacles.push_back(o);
  return t;
}

// the numbers of every <text ...>N</text> whose attributes contain `anchor`, with its `attr` coordinate
std::vector<std::pair<double, double>> ticks(const std::string& svg, const std::string& anchor, const char* attr) {
  std::vector<std::pair<double, double>> out;
  const std::regex re("<text x=\"([-0-9.]+)\" y=\"([-0-9.]+)\" text-anchor=\"" + anchor + "\">(-?[0-9.]+)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it) {
    const double pos = std::atof((*it)[std::string(attr) == "x" ? 1 : 2].str().c_str());
    out.emplace_back(std::atof((*it)[3].str().c_str()), pos);
  }
  return out;
}

}  // namespace

TEST_CASE("terrain output: terrains.csv keeps a file terrain's source, the hash bytes do not", "[terrain]") {
  Terrain t = read_terrain_file(kData + "good.csv", 3);
  const std::string row = terrains_csv_row(t, kData + "good.csv");
  CHECK(row.substr(row.size() - (kData.size() + 10)) == "," + kData + "good.csv\n");  // the path as given
  CHECK(terrains_csv_row(t).back() == '\n');
  CHECK(terrains_csv_row(t).substr(terrains_csv_row(t).size() - 2) == ",\n");  // generated: empty source
  // the hashed bytes are the row without its source: the same for another path and for no source
  CHECK(terrains_csv_without_source(row) == terrains_csv_without_source(terrains_csv_row(t, "/else/where/x.csv")));
  CHECK(terrains_csv_without_source(row) == terrains_csv_without_source(terrains_csv_row(t)));
  // ... and they are the schema-2 layout: every column up to difficulty
  CHECK(terrains_csv_without_source(terrains_csv_header()) ==
        "terrain,terrain_class,seed,length_m,mean_slope_deg,max_slope_deg,roughness_m,mu_s_min,mu_s_max,"
        "restitution_max,obstacles,difficulty\n");
  // a name that would break the CSV is made safe, never written raw
  CHECK(terrain_source_cell("dir/my,\"odd\"\tname.csv") == "dir/my;'odd' name.csv");
  CHECK(terrain_source_cell("plain.csv") == "plain.csv");
  const std::string odd = terrains_csv_row(t, "a/b,c.csv");
  CHECK(std::count(odd.begin(), odd.end(), ',') == std::count(row.begin(), row.end(), ','));
}

TEST_CASE("terrain output: the picture states its vertical exaggeration, and the ticks agree", "[terrain]") {
  for (double rise : {0.5, 5.0, 60.0}) {
    Terrain t;
    t.terrain_class = "hills";
    Segment s;
    s.x0 = 0, s.y0 = 0, s.x1 = 100, s.y1 = rise;
    t.segments.push_back(s);
    const std::string svg = terrain_svg(t);
    // the factor of the title
    std::smatch m;
    REQUIRE(std::regex_search(svg, m, std::regex("(exaggerated|compressed) ([0-9.]+)\xC3\x97|true scale")));
    // px per metre of the drawn ticks, across and up
    auto xs = ticks(svg, "middle", "x"), ys = ticks(svg, "end", "y");
    REQUIRE(xs.size() >= 2);
    REQUIRE(ys.size() >= 2);
    const double across = (xs.back().second - xs.front().second) / (xs.back().first - xs.front().first);
    const double up = -(ys.back().second - ys.front().second) / (ys.back().first - ys.front().first);
    const double measured = up / across;
    INFO("rise " << rise << ": " << m.str(0) << ", measured " << measured);
    if (m[2].matched) {
      const double stated = std::atof(m[2].str().c_str());
      CHECK(stated == Approx(measured).epsilon(0.06));  // 2 significant digits
      CHECK((m[1] == "exaggerated") == (measured > 1));
    } else {
      CHECK(measured == Approx(1).epsilon(0.05));
    }
    CHECK(vertical_exaggeration(terrain_view(t)) == Approx(measured).epsilon(1e-3));
  }
}

TEST_CASE("terrain output: obstacle symbols are explained, the moving one only when there is one", "[terrain]") {
  Terrain none = read_terrain_file(kData + "good.csv", 0);
  none.obstacles.clear();
  CHECK(terrain_svg(none).find("obstacle-legend") == std::string::npos);
  const std::string still = terrain_svg(boxed(20, 0));
  CHECK(still.find("class=\"obstacle-legend\"") != std::string::npos);
  CHECK(still.find(">obstacle</text>") != std::string::npos);
  CHECK(still.find("moving obstacle") == std::string::npos);
  const std::string moving = terrain_svg(boxed(20, 0.2));
  CHECK(moving.find("moving obstacle, drawn where it is at t = 0 s; the bar above it spans its range of motion") !=
        std::string::npos);
  // the legend's symbol is drawn as the obstacle itself is: dashed, translucent
  const std::size_t legend = moving.find("class=\"obstacle-legend\"");
  CHECK(moving.find("stroke-dasharray=\"3,2\" fill-opacity=\"0.6\"", legend) != std::string::npos);
}
