// terrain_files_test.cpp: the one terrain-set writer (batch/batch_files.h), used by run and terrain.
#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>

#include "batch/batch_files.h"
#include "terrain/generator.h"
#include "terrain/terrain_io.h"
#include "tests/test_util.h"

using namespace hop;

TEST_CASE("batch: write_terrains writes every terrain file, stable bytes", "[batch]") {
  TerrainParams p;
  p.classes = {1, 1, 1, 1, 1, 2};
  hoptest::TempDir ta, tb;
  const std::string a = ta.path, b = tb.path;
  using hoptest::read_text;
  auto gen = [&p](int i) { return generate_terrain(p, 11, i); };
  std::string ha = write_terrains(gen, 12, a, true, true);
  std::string hb = write_terrains(gen, 12, b, true, false);
  CHECK(ha == hb);  // the pictures are not part of the terrain-set hash
  CHECK(write_terrains(gen, 12, b, false) == ha);  // nor is writing
  std::string index = read_text(a + "/terrains.csv");
  CHECK(index == read_text(b + "/terrains.csv"));
  CHECK(std::count(index.begin(), index.end(), '\n') == 13);
  int with_obstacles = 0;
  for (int i = 0; i < 12; ++i) {
    std::string base = "/terrains/" + terrain_file_name(i);
    std::string seg = read_text(a + base);
    CHECK(seg.rfind("x0,y0,x1,y1,mu_s,mu_k,restitution,stiffness,damping\n", 0) == 0);
    CHECK(seg == read_text(b + base));
    Terrain t = generate_terrain(p, 11, i);
    std::ostringstream s;
    write_segments_csv(t, s);
    CHECK(seg == s.str());
    std::string ob = read_text(a + base.substr(0, base.size() - 4) + ".obstacles.csv");
    CHECK(ob.empty() == t.obstacles.empty());
    with_obstacles += !ob.empty();
    std::string svg = read_text(a + "/terrains/T" + terrain_file_name(i).substr(1, 4) + ".svg");
    CHECK(svg.rfind("<svg", 0) == 0);
    CHECK(svg.find("</svg>") != std::string::npos);
    CHECK(read_text(a + base + ".tmp").empty());  // no temporary left behind
  }
  CHECK(with_obstacles > 0);
}

