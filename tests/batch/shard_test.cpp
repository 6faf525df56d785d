// shard_test.cpp: --shard auto (K/N from a Slurm array task's variables) and the lines a shard leaves
// in a log file: the plain progress line at --progress-interval and the summary that ends the log.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <vector>
#include <regex>
#include <sstream>
#include <string>

#include "batch/batch.h"
#include "tests/test_util.h"
#include "util/errors.h"

using namespace hoptest;

namespace {

using Env = std::map<std::string, std::string>;

hop::Shard shard_of(const Env& env) {
  return hop::slurm_array_shard([&env](const char* name) -> const char* {
    auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  });
}

// the UsageError's message for this environment ("" when it makes a shard)
std::string error_of(const Env& env) {
  try {
    shard_of(env);
  } catch (const hop::UsageError& e) {
    return e.what();
  }
  return "";
}

const Env kTask2of3 = {{"SLURM_ARRAY_TASK_ID", "2"},
                       {"SLURM_ARRAY_TASK_MIN", "1"},
                       {"SLURM_ARRAY_TASK_MAX", "3"},
                       {"SLURM_ARRAY_TASK_COUNT", "3"}};

Env with(Env env, const std::string& name, const std::string& value) {
  env[name] = value;
  return env;
}

Env without(Env env, const std::string& name) {
  env.erase(name);
  return env;
}

}  // namespace

TEST_CASE("shard: shards are disjoint, cover every run and each holds every foot in equal shares", "[shard]") {
  // the default batch's layout: 120 terrains, each a block of (foot, variant) runs. With run mod N,
  // three feet in three shards put one foot in each shard.
  for (int feet : {1, 2, 3})
    for (int variants : {1, 2, 3, 4}) {
      hop::BatchPlan plan;
      plan.feet.assign(static_cast<std::size_t>(feet), "A");
      plan.variant_configs.resize(static_cast<std::size_t>(variants));
      plan.terrain_count = 120;
      const int block = feet * variants;
      for (int n = 1; n <= 16; ++n) {
        std::vector<std::vector<int>> of_place(static_cast<std::size_t>(n), std::vector<int>(block, 0));
        std::size_t covered = 0;
        for (int k = 1; k <= n; ++k) {
          const std::vector<std::int64_t> runs = plan.shard_runs(hop::Shard{k, n});
          covered += runs.size();
          for (std::int64_t r : runs) {
            REQUIRE(plan.shard_of(r, n) == k - 1);
            ++of_place[static_cast<std::size_t>(k - 1)][static_cast<std::size_t>(r % block)];
          }
        }
        REQUIRE(covered == static_cast<std::size_t>(plan.run_count()));  // disjoint (shard_of is one value)
        // each place of the block (a foot, a variant) within one run of its even share, terrains / n
        for (int k = 0; k < n; ++k)
          for (int j = 0; j < block; ++j) {
            INFO(feet << " feet, " << variants << " variants, shard " << k + 1 << "/" << n << ", place " << j);
            CHECK(std::abs(of_place[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] * n - 120) <= n);
          }
      }
    }
}

TEST_CASE("shard: --shard auto is K = ID - MIN + 1 of N = COUNT", "[shard]") {
  hop::Shard s = shard_of(kTask2of3);
  CHECK(s.index == 2);
  CHECK(s.count == 3);
  // an array numbered from 0, or from 5: the same shards
  s = shard_of({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_MAX", "3"},
                {"SLURM_ARRAY_TASK_COUNT", "4"}});
  CHECK(s.str() == "1/4");
  s = shard_of({{"SLURM_ARRAY_TASK_ID", "8"}, {"SLURM_ARRAY_TASK_MIN", "5"}, {"SLURM_ARRAY_TASK_MAX", "8"},
                {"SLURM_ARRAY_TASK_COUNT", "4"}});
  CHECK(s.str() == "4/4");
  // MAX is only a check: without it ID, MIN and COUNT decide
  CHECK(shard_of(without(kTask2of3, "SLURM_ARRAY_TASK_MAX")).str() == "2/3");
}

TEST_CASE("shard: --shard auto outside an array job names the missing variable", "[shard]") {
  for (const char* name : {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_COUNT"}) {
    INFO(name);
    std::string e = error_of(without(kTask2of3, name));
    CHECK_THAT(e, Catch::Contains(std::string(name) + " is not set") && Catch::Contains("Slurm array job"));
  }
  CHECK_THAT(error_of({}), Catch::Contains("SLURM_ARRAY_TASK_ID is not set"));
}

TEST_CASE("shard: --shard auto refuses values that are not a shard", "[shard]") {
  CHECK_THAT(error_of(with(kTask2of3, "SLURM_ARRAY_TASK_ID", "two")),
             Catch::Contains("SLURM_ARRAY_TASK_ID='two' is not a non-negative integer"));
  CHECK_THAT(error_of(with(kTask2of3, "SLURM_ARRAY_TASK_ID", "")), Catch::Contains("SLURM_ARRAY_TASK_ID=''"));
  CHECK_THAT(error_of(with(kTask2of3, "SLURM_ARRAY_TASK_ID", "2 ")), Catch::Contains("not a non-negative integer"));
  CHECK_THAT(error_of(with(kTask2of3, "SLURM_ARRAY_TASK_MIN", "-1")), Catch::Contains("SLURM_ARRAY_TASK_MIN='-1'"));
  CHECK_THAT(error_of(with(kTask2of3, "SLURM_ARRAY_TASK_COUNT", "99999999999999999999")),
             Catch::Contains("SLURM_ARRAY_TASK_COUNT='99999999999999999999' is not a non-negative integer"));
  CHECK_THAT(error_of(with(kTask2of3, "SLURM_ARRAY_TASK_COUNT", "0")), Catch::Contains("out of range"));
  CHECK_THAT(error_of(with(kTask2of3, "SLURM_ARRAY_TASK_COUNT", "3000000000")), Catch::Contains("out of range"));
  // a task outside MIN..MIN+COUNT-1
  CHECK_THAT(error_of(with(with(kTask2of3, "SLURM_ARRAY_TASK_ID", "4"), "SLURM_ARRAY_TASK_MAX", "")),
             Catch::Contains("SLURM_ARRAY_TASK_MAX=''"));
  Env outside = without(with(kTask2of3, "SLURM_ARRAY_TASK_ID", "4"), "SLURM_ARRAY_TASK_MAX");
  CHECK_THAT(error_of(outside), Catch::Contains("is not a shard"));
  CHECK_THAT(error_of(without(with(kTask2of3, "SLURM_ARRAY_TASK_ID", "0"), "SLURM_ARRAY_TASK_MAX")),
             Catch::Contains("is not a shard"));
  // --array=1-5:2 (tasks 1, 3, 5: COUNT 3, MAX 5) and --array=1,2,7 do not number their tasks 1..N
  CHECK_THAT(error_of(with(kTask2of3, "SLURM_ARRAY_TASK_MAX", "5")),
             Catch::Contains("not 1..3") && Catch::Contains("--array=1-3"));
}

TEST_CASE("cli: --shard auto in and outside a Slurm array task", "[cli][shard]") {
  TempDir d;
  std::string out;
  const std::string run = hopbench_exe() + " run --terrains 3 --feet A --duration 2 --threads 1 --progress never";
  const std::string unset = "env -u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_MIN -u SLURM_ARRAY_TASK_MAX "
                            "-u SLURM_ARRAY_TASK_COUNT ";
  CHECK(run_command(unset + run + " --shard auto --out " + d.file("none"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("SLURM_ARRAY_TASK_ID is not set"));
  CHECK(run_command(unset + "SLURM_ARRAY_TASK_ID=x SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3 " + run +
                        " --shard auto --out " + d.file("none"),
                    &out) == 2);
  CHECK_THAT(out, Catch::Contains("SLURM_ARRAY_TASK_ID='x'"));
  CHECK(access(d.file("none").c_str(), F_OK) != 0);  // nothing written

  // task 3 of an array 1-3 runs the same runs as --shard 3/3
  REQUIRE(run_command(unset + "SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=3 "
                              "SLURM_ARRAY_TASK_COUNT=3 " + run + " --shard auto --out " + d.file("auto"),
                      &out) == 0);
  REQUIRE(run_command(run + " --shard 3/3 --out " + d.file("k"), &out) == 0);
  CHECK(read_text(d.file("auto") + "/runs.csv") == read_text(d.file("k") + "/runs.csv"));
  CHECK_THAT(read_text(d.file("auto") + "/manifest.json"), Catch::Contains("\"shard\": \"3/3\""));
}

TEST_CASE("cli: --progress plain prints a line every --progress-interval, the summary ends the log",
          "[cli][progress]") {
  TempDir d;
  std::string out;
  // 4 runs of about 0.2 s each: lines at 0.1 s, none at the default 10 s
  const std::string run = hopbench_exe() + " run --terrains 4 --feet A,C --duration 20 --threads 1 --shard 2/2";
  REQUIRE(run_command(run + " --progress plain --progress-interval 0.1 --out " + d.file("o"), &out) == 0);
  std::istringstream lines(out);
  std::string line, last;
  int progress_lines = 0;
  const std::regex progress(
      R"(hopbench: \d+:\d\d elapsed, [1-4]/4 runs \(\d+%\), [0-9.]+ runs/s, [0-4] falls, ETA .*)");
  while (std::getline(lines, line)) {
    INFO(line);
    if (line.find(" elapsed, ") != std::string::npos) {
      CHECK(std::regex_match(line, progress));
      ++progress_lines;
    }
    if (!line.empty()) last = line;
  }
  CHECK(progress_lines >= 1);
  // runs 1, 2, 5, 6 (run mod 2 + terrain is odd): feet C, A, C, A
  CHECK(std::regex_match(last, std::regex(R"(hopbench: shard 2/2 done, 4 runs \(4 run now, 0 kept from before; )"
                                          R"(0 sim_error\), falls by foot: A \d/2 C \d/2, [0-9.]+ s wall -> .*/o )"
                                          R"(\(open .*/o/report.html\))")));

  // the default interval (10 s) prints no line in a batch this short: only what compare can see
  // between such batches, and the summary
  REQUIRE(run_command(run + " --progress plain --out " + d.file("p"), &out) == 0);
  CHECK(out.find(" elapsed, ") == std::string::npos);
  CHECK_THAT(out, Catch::StartsWith("hopbench: warning: with 4 terrains per foot and variant no change") &&
                      Catch::Contains("\nhopbench: shard 2/2 done, 4 runs"));
  CHECK(std::count(out.begin(), out.end(), '\n') == 2);

  CHECK(run_command(run + " --progress plain --progress-interval 0 --out " + d.file("q"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("--progress-interval"));
  CHECK(run_command(run + " --progress sometimes --out " + d.file("q"), &out) == 2);
}
