// difficulties_from_test.cpp: batch.difficulties_from — a batch at another batch's difficulties (an
// adaptive design replayed): the same terrains, compare pairing every terrain, replay and report from
// the batch's own files, a relative path resolved from the config file, and every refusal.
#include <catch2/catch.hpp>

#include <string>

#include "tests/batch/adaptive_config.h"
#include "tests/test_util.h"

using namespace hoptest;

namespace {

// the adaptive batch of adaptive_config.h run once into d/design: the design
std::string design(const TempDir& d) {
  REQUIRE(run_hopbench("run " + adaptive_config(d) + " --progress never --out " + d.file("design")) == 0);
  return d.file("design");
}

// adaptive_config.h's batch on the grid, its difficulties from `from` (as written in the config file)
std::string replay_config(const TempDir& d, const std::string& from, const std::string& name = "r.toml") {
  const std::string cfg = d.file(name);
  write_text(cfg, "[batch]\nseed = 3\nterrains = 9\nduration_s = 5.0\nfeet = [\"A\", \"C\"]\n"
                  "difficulties_from = \"" + from + "\"\n");
  return cfg;
}

}  // namespace

TEST_CASE("difficulties_from: the design's terrains and runs, compare pairs every terrain, replay and report",
          "[cli][adaptive]") {
  TempDir d;
  const std::string des = design(d);
  // a relative path is the config file's folder's
  const std::string cfg = replay_config(d, "design");
  REQUIRE(run_hopbench("run " + cfg + " --progress never --out " + d.file("night")) == 0);
  const std::string night = d.file("night");
  CHECK_THAT(read_text(night + "/config.toml"), Catch::Contains("difficulties_from = \"" + des + "\""));
  CHECK_THAT(read_text(night + "/config.toml"), Catch::Contains("sampler = \"grid\""));
  // the same terrains at the same difficulties, so the same runs (one controller, deterministic)
  REQUIRE(first_differing_file(des, night, {"terrains.csv", "terrains/T0004.csv", "runs.csv", "strides.csv"}) == "");
  // read by the posterior: the runs sit where the design chose them
  CHECK_THAT(read_text(night + "/boundaries.csv"), Catch::Contains(",psi\n") && !Catch::Contains(",logistic\n"));
  std::string out;
  REQUIRE(run_hopbench("compare " + des + " " + night, &out) == 0);
  CHECK_THAT(out, Catch::Contains("9 terrains ran alike in both batches"));
  // a changed controller on the same design: still every terrain pairs
  REQUIRE(run_hopbench("run " + cfg + " --set controller.friction_estimate=0.5 --progress never --out " +
                       d.file("k05")) == 0);
  run_hopbench("compare " + des + " " + d.file("k05"), &out);
  CHECK_THAT(out, Catch::Contains("9 terrains ran alike in both batches"));
  // replay and the report read the batch's own terrains.csv: the design may be gone
  REQUIRE(run_hopbench("verify " + night) == 0);
  REQUIRE(std::system(("rm -rf '" + des + "'").c_str()) == 0);
  REQUIRE(run_hopbench("replay " + night + " --terrain 7 --foot C", &out) == 0);
  CHECK_THAT(out, Catch::Contains("the batch's run, the same as its row of"));
  REQUIRE(run_hopbench("report " + night) == 0);
}

TEST_CASE("difficulties_from: refused with the adaptive sampler, levels 0, terrain files, no batch, other terrains",
          "[cli][adaptive]") {
  TempDir d;
  const std::string des = design(d);
  const std::string cfg = replay_config(d, des);
  const std::string terrain = std::string(HOPBENCH_SOURCE_DIR) + "/tests/data/terrain/good.csv";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--set batch.sampler=adaptive", "chooses its own"},
      {"--set batch.levels=0", "batch.levels = 0"},
      {"--terrain-file " + terrain, "cannot run on terrain files"},
      {"--set batch.difficulties_from=" + d.file("nosuch"), "nosuch: not a batch folder"},
      {"--set batch.difficulties_from=" + d.path, "terrains.csv: missing"},
      {"--seed 4", "batch.difficulties_from needs the same terrains"},
      {"--terrains 10", "terrain 9 missing"},
      {"--terrains 8", "terrain 8, but this batch has 8"},
  };
  for (const auto& [args, says] : cases) {
    INFO(args);
    std::string out;
    CHECK(run_hopbench("run " + cfg + " " + args + " --progress never --out " + d.file("x"), &out) == 2);
    CHECK_THAT(out, Catch::Contains(says));
    CHECK(read_text(d.file("x") + "/journal.log").empty());
  }
  // a design whose terrains.csv holds an empty line, or is no file at all
  REQUIRE(std::system(("cp -r '" + des + "' '" + d.file("bad") + "' && sed -i '3s/.*//' '" + d.file("bad") +
                       "/terrains.csv' && mkdir '" + d.file("dirs") + "' '" + d.file("dirs") + "/terrains.csv'")
                          .c_str()) == 0);
  for (const auto& [from, says] : std::vector<std::pair<std::string, std::string>>{
           {d.file("bad"), "line 3: not a terrain of this batch"}, {d.file("dirs"), "a directory, not a file"}}) {
    INFO(from);
    std::string out;
    CHECK(run_hopbench("run " + cfg + " --set batch.difficulties_from=" + from + " --progress never --out " +
                       d.file("y"), &out) == 2);
    CHECK_THAT(out, Catch::Contains(says));
    CHECK(read_text(d.file("y") + "/journal.log").empty());
  }
  std::string out;
  CHECK(run_hopbench("terrain " + cfg + " --out " + d.file("t"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("batch.difficulties_from"));
}
