// config_input_test.cpp: the config side of bad input (docs/hardening.md) — terrain paths that mean the same
// files from any working directory, the material bounds shared with terrain files, and configs of
// many variants read in linear time.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "config/config.h"
#include "tests/test_util.h"

using namespace hop;

namespace {

// a temporary directory under its canonical path, as the reader makes the paths
struct Dir : hoptest::TempDir {
  Dir() {
    char real[4096];
    path = realpath(path.c_str(), real);
  }
};

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

}  // namespace

TEST_CASE("config input: terrain files in a config are relative to its folder, stored absolute", "[config][input]") {
  Dir d;
  REQUIRE(mkdir(d.file("cfg").c_str(), 0755) == 0);
  write_text(d.file("hill.csv"), "x\n");
  write_text(d.file("cfg/b.toml"), "[batch]\nterrain_files = [\"../hill.csv\", \"sub/../ice,2.csv\", \"" +
                                       d.file("abs.csv") + "\"]\n");
  Config c = load_config(d.file("cfg/b.toml"));
  REQUIRE(c.batch.terrain_files.size() == 3);
  CHECK(c.batch.terrain_files[0] == d.file("hill.csv"));
  CHECK(c.batch.terrain_files[1] == d.file("cfg/ice,2.csv"));  // need not exist; "..": lexically
  CHECK(c.batch.terrain_files[2] == d.file("abs.csv"));
  // the resolved config.toml reads back to the same files, wherever it is
  write_text(d.file("resolved.toml"), to_toml(c));
  CHECK(load_config(d.file("resolved.toml")).batch.terrain_files == c.batch.terrain_files);
  CHECK(config_hash(load_config(d.file("resolved.toml"))) == config_hash(c));
  // a symbolic link is resolved (canonical)
  REQUIRE(symlink(d.file("hill.csv").c_str(), d.file("link.csv").c_str()) == 0);
  Config l = default_config();
  l.batch.terrain_files = {d.file("link.csv")};
  resolve_terrain_paths(l, "");
  CHECK(l.batch.terrain_files[0] == d.file("hill.csv"));
  // on the command line ("" = the working directory)
  char cwd[4096];
  REQUIRE(getcwd(cwd, sizeof cwd));
  REQUIRE(chdir(d.path.c_str()) == 0);
  Config w = default_config();
  w.batch.terrain_files = {"hill.csv", "./cfg/../x.csv"};
  resolve_terrain_paths(w, "");
  REQUIRE(chdir(cwd) == 0);
  CHECK(w.batch.terrain_files[0] == d.file("hill.csv"));
  CHECK(w.batch.terrain_files[1] == d.file("x.csv"));
  // an empty path is refused, not taken for the folder
  Config e = default_config();
  e.batch.terrain_files = {""};
  resolve_terrain_paths(e, d.path);
  CHECK(e.batch.terrain_files[0].empty());
  CHECK_THROWS_WITH(validate(e, "x.toml"), Catch::Contains("batch.terrain_files': an empty path"));
  // a path with a NUL byte is refused, not resolved to the file named by its part before the NUL
  // (a fuzz finding: --set batch.terrain_files=b followed by NUL bytes)
  Config z = default_config();
  z.batch.terrain_files = {std::string("hill.csv\0\0", 10)};
  resolve_terrain_paths(z, d.path);
  CHECK(z.batch.terrain_files[0] == std::string("hill.csv\0\0", 10));
  CHECK_THROWS_WITH(validate(z, "x.toml"), Catch::Contains("batch.terrain_files': a path with a NUL byte"));
  Config s = default_config();
  CHECK_THROWS_WITH((apply_setting(s, std::string("batch.terrain_files=b\0\0\0", 24), "--set"), validate(s, "--set")),
                    Catch::Contains("a path with a NUL byte"));
}

TEST_CASE("config input: the [terrain] material keys have the bounds of a terrain file", "[config][input]") {
  auto range = [](const char* key) {
    const KeyDef* k = find_key(key);
    REQUIRE(k);
    return std::make_pair(k->min, k->max);
  };
  CHECK(range("terrain.material.stiffness_min") == std::make_pair(kMaterialStiffnessMin, kMaterialStiffnessMax));
  CHECK(range("terrain.material.stiffness_max") == std::make_pair(kMaterialStiffnessMin, kMaterialStiffnessMax));
  CHECK(range("terrain.material.damping") == std::make_pair(0.0, kMaterialDampingMax));
  CHECK(range("terrain.material.mu_s") == std::make_pair(0.0, kMaterialMuMax));
  CHECK(range("terrain.material.mu_k") == std::make_pair(0.0, kMaterialMuMax));
  CHECK(range("terrain.material.restitution_max") == std::make_pair(0.0, kMaterialRestitutionMax));
}

TEST_CASE("config input: 20 000 variants are read (in linear time), a duplicate named", "[config][input]") {
  Dir d;
  std::string toml = "[batch]\nterrains = 2\n\n";
  for (int i = 0; i < 20000; ++i)
    toml += "[[variants]]\nname = \"v" + std::to_string(i) + "\"\ncontroller.desired_speed = " +
            std::to_string(0.5 + i * 1e-5) + "\n\n";
  write_text(d.file("many.toml"), toml);
  Config c = load_config(d.file("many.toml"));
  REQUIRE(c.variants.size() == 20000);
  // a variant's config holds its own variant only, and the sections
  Config v = resolve_variant(c, c.variants[1234]);
  CHECK(v.variants.size() == 1);
  CHECK(v.variants[0].name == "v1234");
  CHECK(v.batch.terrains == 2);
  CHECK(v.controller.desired_speed == Approx(0.5 + 1234e-5));
  write_text(d.file("dup.toml"), toml + "[[variants]]\nname = \"v17\"\n");
  CHECK_THROWS_WITH(load_config(d.file("dup.toml")), Catch::Contains("variant name 'v17' is used twice"));
}
