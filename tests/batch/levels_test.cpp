// levels_test.cpp: difficulty levels and start jitter through the whole batch:
// terrains.csv and runs.csv carry the difficulty, a jittered batch is another sample of the same
// terrains, and a replay of a jittered run is the run the batch made.
#include <algorithm>
#include <catch2/catch.hpp>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include <cmath>

#include "eval/boundary.h"
#include "eval/csv.h"
#include "tests/test_util.h"
#include "util/hash.h"

using namespace hoptest;

namespace {

std::string config(const TempDir& d, const std::string& extra) {
  std::string p = d.file("levels.toml");
  write_text(p, "[batch]\nseed = 5\nterrains = 6\nduration_s = 4.0\nfeet = [\"B\"]\nlevels = 3\n" + extra);
  return p;
}

int hopbench(const std::string& args) { return run_command(hopbench_exe() + " " + args + " --progress never"); }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST_CASE("levels: terrains.csv and runs.csv carry each terrain's difficulty", "[cli][levels]") {
  TempDir d;
  REQUIRE(hopbench("run " + config(d, "") + " --out " + d.file("out")) == 0);
  std::map<int, double> level;
  std::vector<std::string> t = lines(read_text(d.file("out/terrains.csv")));
  REQUIRE(t.size() == 7);
  CHECK(t[0].rfind("terrain,terrain_class,", 0) == 0);
  // the difficulty column by name (`source` comes after it since terrains.csv version 3)
  const std::size_t di = static_cast<std::size_t>(std::count(t[0].begin(), t[0].begin() + t[0].find(",difficulty"), ',') + 1);
  for (std::size_t i = 1; i < t.size(); ++i) {
    std::string cell = t[i];
    for (std::size_t k = 0; k < di; ++k) cell = cell.substr(cell.find(',') + 1);
    cell = cell.substr(0, cell.find(','));
    REQUIRE_FALSE(cell.empty());
    level[std::stoi(t[i])] = std::stod(cell);
  }
  for (const hop::RunRow& r : hop::read_runs_csv(d.file("out/runs.csv"))) {
    INFO("terrain " << r.terrain);
    CHECK(r.difficulty == Approx(level.at(r.terrain)));
    CHECK((r.terrain_class == "flat" ? r.difficulty == 0.0 : (r.difficulty >= 0.0 && r.difficulty <= 1.0)));
  }
}

TEST_CASE("levels: batch.jitter makes another sample of the same terrains, reproducibly", "[cli][jitter]") {
  TempDir d;
  REQUIRE(hopbench("run " + config(d, "") + " --out " + d.file("plain")) == 0);
  REQUIRE(hopbench("run " + config(d, "jitter = 0.001\n") + " --out " + d.file("j1")) == 0);
  REQUIRE(hopbench("run " + config(d, "jitter = 0.001\n") + " --out " + d.file("j1again")) == 0);
  REQUIRE(hopbench("run " + config(d, "jitter = 0.001\njitter_seed = 2\n") + " --out " + d.file("j2")) == 0);
  const std::string plain = read_text(d.file("plain/runs.csv")), j1 = read_text(d.file("j1/runs.csv"));
  // the same terrains, other runs
  CHECK(read_text(d.file("plain/terrains.csv")) == read_text(d.file("j1/terrains.csv")));
  CHECK(j1 != plain);
  CHECK(j1 == read_text(d.file("j1again/runs.csv")));
  CHECK(read_text(d.file("j2/runs.csv")) != j1);
  // the replay of a jittered run is that run: the same runs.csv row
  const std::vector<hop::RunRow> rows = hop::read_runs_csv(d.file("j1/runs.csv"));
  for (const hop::RunRow& r : {rows.at(1), rows.at(4)}) {
    std::string out;
    REQUIRE(run_command(hopbench_exe() + " replay " + d.file("j1") + " --terrain " + std::to_string(r.terrain) +
                            " --foot B",
                        &out) == 0);
    CHECK(out.find(hop::format_csv(r)) != std::string::npos);
  }
}

TEST_CASE("levels: compare flags a failure boundary that moved to easier terrain", "[cli][compare][boundary]") {
  // two batches of the same 88 hills terrains (11 levels x 8): the candidate's falls start lower
  auto batch = [](double d50) {
    std::string csv = hop::runs_csv_header();
    for (int level = 0, terrain = 0; level <= 10; ++level)
      for (int i = 0; i < 8; ++i, ++terrain) {
        double d = level / 10.0, p = 1 / (1 + std::exp(-12 * (d - d50)));
        bool fell = i < static_cast<int>(std::lround(8 * p));
        hop::RunRow r;
        r.terrain = terrain, r.terrain_class = "hills", r.foot = "B", r.variant = "base", r.difficulty = d;
        r.outcome = fell ? hop::Outcome::fell : hop::Outcome::completed;
        r.fall_cause = fell ? hop::FallCause::tilt : hop::FallCause::none;
        r.sim_time_s = fell ? 10 : 100;
        r.fall_time_s = fell ? 10 : NAN;
        r.fall_x_m = fell ? 12 : NAN;
        r.distance_m = fell ? 4 : 80;
        r.hops = fell ? 12 : 130;
        r.max_friction_use = r.stride_mean_m = r.stride_cv = r.stride_return_slope = NAN;
        r.stride_lyapunov = r.stride_sampen = r.peak_force_bw = NAN;
        csv += hop::format_csv(r);
      }
    return csv;
  };
  TempDir d;
  // compare reads only batches whose files are what their manifest claims: a real batch of 88
  // terrains (foot B, short runs) whose runs.csv is then replaced, and its manifest's hash of it too
  REQUIRE(hopbench("run --terrains 88 --feet B --duration 0.2 --out " + d.file("real")) == 0);
  auto batch_dir = [&](const std::string& name, const std::string& runs_csv) {
    REQUIRE(run_command("cp -r " + d.file("real") + " " + d.file(name)) == 0);
    write_text(d.file(name) + "/runs.csv", runs_csv);
    const std::string mpath = d.file(name) + "/manifest.json";
    nlohmann::ordered_json m = nlohmann::ordered_json::parse(read_text(mpath));
    m["files"]["runs.csv"] = hop::fnv1a_hex(runs_csv);
    write_text(mpath, m.dump(2) + "\n");
  };
  batch_dir("base", batch(0.6));
  batch_dir("same", batch(0.6));
  batch_dir("easier", batch(0.45));
  std::string out;
  CHECK(run_command(hopbench_exe() + " compare " + d.file("base") + " " + d.file("same"), &out) == 0);
  CHECK(out.find("no d50 regression") != std::string::npos);
  CHECK(run_command(hopbench_exe() + " compare " + d.file("base") + " " + d.file("easier") + " --out-boundaries " +
                        d.file("d50.csv"),
                    &out) == 1);
  INFO(out);
  CHECK(out.find("d50 REGRESSION") != std::string::npos);
  std::vector<hop::BoundaryRegressionRow> rows = hop::read_boundary_regression_csv(d.file("d50.csv"));
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].verdict == "regression");
  CHECK(rows[0].diff == Approx(-0.15).margin(0.05));
  CHECK(rows[0].diff_high < 0);
}
