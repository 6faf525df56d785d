// determinism_test.cpp: terrain i depends only on (seed, i, params).
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "terrain/generator.h"
#include "tests/terrain/test_util.h"

using namespace hop;
using hop::test::terrain_bytes;

TEST_CASE("terrain: terrain i is the same alone, in a batch, in any order and in 2 threads", "[terrain]") {
  TerrainParams p;
  const std::uint64_t seed = 2026;
  const int n = 60;

  // in order, as a batch
  std::vector<std::string> batch(n);
  for (int i = 0; i < n; ++i) batch[static_cast<std::size_t>(i)] = terrain_bytes(generate_terrain(p, seed, i));

  // alone
  CHECK(terrain_bytes(generate_terrain(p, seed, 37)) == batch[37]);
  CHECK(terrain_bytes(generate_terrain(p, seed, 0)) == batch[0]);

  // reverse order
  for (int i = n - 1; i >= 0; --i) CHECK(terrain_bytes(generate_terrain(p, seed, i)) == batch[static_cast<std::size_t>(i)]);

  // two threads, interleaved indices
  std::vector<std::string> threaded(n);
  auto work = [&](int first) {
    for (int i = first; i < n; i += 2) threaded[static_cast<std::size_t>(i)] = terrain_bytes(generate_terrain(p, seed, i));
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  CHECK(threaded == batch);

  // and the seed matters
  CHECK(terrain_bytes(generate_terrain(p, seed + 1, 5)) != batch[5]);
  CHECK(batch[5] != batch[6]);
}

TEST_CASE("terrain: per-terrain seeds are stable values", "[terrain]") {
  // pinned so that a change of the derivation (which changes every terrain) is noticed
  CHECK(terrain_seed(1, 0) == 14445349681843478652ull);
  CHECK(terrain_seed(1, 11) == 9188912140061370220ull);
  CHECK(terrain_seed(1, 0) != terrain_seed(1, 1));
  CHECK(terrain_seed(1, 0) != terrain_seed(2, 0));
}

TEST_CASE("terrain: the reference set data/terrains/default-seed1 regenerates byte for byte", "[terrain]") {
  const std::string ref = std::string(HOPBENCH_SOURCE_DIR) + "/data/terrains/default-seed1";
  auto read_text = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  TerrainParams p;  // the built-in defaults
  std::string index = terrains_csv_header();
  for (int i = 0; i < 12; ++i) {
    Terrain t = generate_terrain(p, 1, i);
    std::ostringstream seg, ob;
    write_segments_csv(t, seg);
    std::string path = ref + "/terrains/" + terrain_file_name(i);
    INFO(path);
    CHECK(seg.str() == read_text(path));
    if (!t.obstacles.empty()) {
      write_obstacles_csv(t, ob);
      CHECK(ob.str() == read_text(obstacles_path_for(path)));
    }
    // and the file reads back to the same geometry
    Terrain r = read_terrain_file(path, i);
    CHECK(hop::test::terrain_bytes(r) == hop::test::terrain_bytes(t));
    index += terrains_csv_row(t);
  }
  CHECK(index == read_text(ref + "/terrains.csv"));
}

TEST_CASE("terrain: the hand-made reference terrains are valid", "[terrain]") {
  const std::string ref = std::string(HOPBENCH_SOURCE_DIR) + "/data/terrains/";
  Terrain crest = read_terrain_file(ref + "crest-10deg.csv", 0);
  CHECK(terrain_stats(crest).max_slope_deg == Approx(10.0).margin(1e-4));
  Terrain slip = read_terrain_file(ref + "slippery-flat.csv", 1);
  CHECK(slip.segments[0].material.mu_s == 0.2);
  CHECK(slip.segments[0].material.mu_k == 0.1);
  Terrain box = read_terrain_file(ref + "box-flat.csv", 2);
  CHECK(box.obstacles.size() == 2);
  CHECK(box.obstacles[1].vx == 0.2);
}
