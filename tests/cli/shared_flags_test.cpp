// shared_flags_test.cpp: the flags that run, terrain and replay (and config) share are one
// definition each (app/cli_common.cpp): accepted by every command that has them, with the same
// meaning, the same checks and the same help (docs/cli.md).
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "tests/cli/cli_util.h"

using namespace hoptest;

namespace {

const std::string kFlat = std::string(HOPBENCH_SOURCE_DIR) + "/data/terrains/crest-10deg.csv";

}  // namespace

TEST_CASE("cli: a shared flag has the same help in every command that takes it", "[cli][shared]") {
  const std::vector<std::pair<std::string, std::vector<std::string>>> shared = {
      {"--set", {"run", "terrain", "replay", "config", "chaos", "report"}},
      {"--terrains", {"run", "terrain"}},
      {"--seed", {"run", "terrain", "chaos"}},
      {"--out", {"run", "terrain"}},
  };
  for (const auto& [flag, commands] : shared) {
    const std::string first = help_line(commands.front(), flag);
    INFO(flag << " in " << commands.front() << ": " << first);
    REQUIRE_FALSE(first.empty());
    for (const std::string& cmd : commands) {
      INFO(cmd);
      std::string line = help_line(cmd, flag);
      if (flag == "--out") {  // the same words; only the default folder differs
        CHECK_THAT(line, Catch::StartsWith("--out DIR") && Catch::Contains("output directory (default ./"));
        continue;
      }
      CHECK(line == first);
    }
  }
}

TEST_CASE("cli: typed options show their type in --help, and the footer is only in the top help",
          "[cli][shared]") {
  CHECK_THAT(help_line("run", "--terrains"), Catch::StartsWith("--terrains INT "));
  CHECK_THAT(help_line("run", "--seed"), Catch::StartsWith("--seed UINT "));
  CHECK_THAT(help_line("run", "--duration"), Catch::StartsWith("--duration FLOAT "));
  CHECK_THAT(help_line("run", "--feet"), Catch::StartsWith("--feet LIST "));
  CHECK_THAT(help_line("terrain", "--terrains"), Catch::StartsWith("--terrains INT "));
  CHECK_THAT(help_line("report", "--strobes"), Catch::StartsWith("--strobes INT"));
  CHECK_THAT(help_line("replay", "--trace-ms"), Catch::StartsWith("--trace-ms FLOAT "));
  const std::string footer = "for the flags of each subcommand";
  std::string top;
  REQUIRE(run_command(hopbench_exe() + " --help", &top) == 0);
  CHECK_THAT(top, Catch::Contains(footer));
  for (const char* sub : {"run", "terrain", "replay", "report", "compare", "merge", "config", "chaos"}) {
    std::string help;
    REQUIRE(run_command(hopbench_exe() + " " + sub + " --help", &help) == 0);
    INFO(sub);
    CHECK(help.find(footer) == std::string::npos);
    CHECK(help.find("TEXT:FILE") == std::string::npos);
    CHECK(help.find("FILE:FILE") == std::string::npos);
  }
}

TEST_CASE("cli: --set KEY=VALUE is the same as the shorthand, in run and terrain", "[cli][shared]") {
  TempDir d;
  std::string out;
  // run: --seed 7 --terrains 2 --feet a  ==  --set batch.seed=7 --set batch.terrains=2 --set batch.feet=A
  REQUIRE(hopbench_in(d.path, "run --seed 7 --terrains 2 --feet a --duration 1 --out r1", &out) == 0);
  REQUIRE(hopbench_in(d.path,
                      "run --set batch.seed=7 --set batch.terrains=2 --set batch.feet=A --set batch.duration_s=1 "
                      "--out r2",
                      &out) == 0);
  CHECK(read_text(d.file("r1/runs.csv")) == read_text(d.file("r2/runs.csv")));
  CHECK(read_text(d.file("r1/config.toml")) == read_text(d.file("r2/config.toml")));
  CHECK(read_text(d.file("r1/runs.csv")).find("\n0,") != std::string::npos);
  // another seed, other terrains: the flag is not ignored
  REQUIRE(hopbench_in(d.path, "terrain --seed 7 --terrains 2 --out t1", &out) == 0);
  REQUIRE(hopbench_in(d.path, "terrain --set batch.seed=7 --set batch.terrains=2 --out t2", &out) == 0);
  REQUIRE(hopbench_in(d.path, "terrain --seed 8 --terrains 2 --out t3", &out) == 0);
  CHECK(read_text(d.file("t1/terrains.csv")) == read_text(d.file("t2/terrains.csv")));
  CHECK(read_text(d.file("t1/terrains.csv")) != read_text(d.file("t3/terrains.csv")));
  // the batch's terrains are what terrain writes for the same flags
  CHECK(read_text(d.file("r1/terrains.csv")) == read_text(d.file("t1/terrains.csv")));
  // terrain takes --set for any key: a longer terrain
  REQUIRE(hopbench_in(d.path, "terrain --terrains 1 --set terrain.length=30 --out t4", &out) == 0);
  REQUIRE(hopbench_in(d.path, "terrain --terrains 1 --set terrain.length=60 --out t5", &out) == 0);
  CHECK(read_text(d.file("t4/terrains.csv")) != read_text(d.file("t5/terrains.csv")));
  // the old --count is --terrains; both at once is refused
  REQUIRE(hopbench_in(d.path, "terrain --seed 7 --count 2 --out t6", &out) == 0);
  CHECK(read_text(d.file("t6/terrains.csv")) == read_text(d.file("t1/terrains.csv")));
  CHECK(hopbench_in(d.path, "terrain --count 2 --terrains 2 --out t7", &out) == 2);
  CHECK_THAT(out, Catch::Contains("--count") && Catch::Contains("--terrains"));
}

TEST_CASE("cli: --set in replay is the same as the key in a config file", "[cli][shared]") {
  TempDir d;
  write_text(d.file("k.toml"), "[controller]\ndesired_speed = 0.3\n[batch]\nduration_s = 2.0\n");
  std::string a, b, c;
  REQUIRE(hopbench_split(d.path, "replay k.toml --terrain-file " + kFlat + " --foot A", &a, nullptr) == 0);
  REQUIRE(hopbench_split(d.path,
                         "replay --terrain-file " + kFlat +
                             " --foot a --set controller.desired_speed=0.3 --set batch.duration_s=2",
                         &b, nullptr) == 0);
  REQUIRE(hopbench_split(d.path, "replay --terrain-file " + kFlat + " --foot A --set batch.duration_s=2", &c,
                         nullptr) == 0);
  CHECK(a == b);
  CHECK(a != c);  // a slower hopper: the --set is not ignored
}

TEST_CASE("cli: a bad --set is exit 2 naming it, in every command, and every bad one is named", "[cli][shared]") {
  TempDir d;
  for (const std::string& cmd : {std::string("run --out o1"), std::string("terrain --out o2"),
                                 "replay --terrain-file " + kFlat + " --foot A", std::string("config")}) {
    INFO(cmd);
    std::string out;
    CHECK(hopbench_in(d.path, cmd + " --set batch.terrains=lots --set batch.nope=1", &out) == 2);
    CHECK_THAT(out, Catch::Contains("--set batch.terrains=lots: key 'batch.terrains': 'lots' is not an integer"));
    CHECK_THAT(out, Catch::Contains("--set batch.nope=1: unknown key 'batch.nope'"));
    CHECK(hopbench_in(d.path, cmd + " --set controller.anti_slip", &out) == 2);
    CHECK_THAT(out, Catch::Contains("is not KEY=VALUE"));
  }
  CHECK(path_kind_missing(d.file("o1")));
  CHECK(path_kind_missing(d.file("o2")));
  // a config file with errors and a bad --set: each is named, the file's first
  write_text(d.file("bad.toml"), "[batch]\nterrains = \"many\"\n[controller]\nnope = 1\n");
  std::string out;
  CHECK(hopbench_in(d.path, "run bad.toml --set batch.feet=D --out o3", &out) == 2);
  CHECK_THAT(out, Catch::Contains("bad.toml:2") && Catch::Contains("bad.toml:4") &&
                      Catch::Contains("--set batch.feet=D"));
  CHECK(out.find("bad.toml:4") < out.find("--set batch.feet=D"));
  CHECK(path_kind_missing(d.file("o3")));
}

TEST_CASE("cli: --feet in either case, and a bad letter lists A, B, C", "[cli][shared]") {
  TempDir d;
  std::string out;
  CHECK(hopbench_in(d.path, "run --feet a,x --terrains 1 --out o", &out) == 2);
  CHECK_THAT(out, Catch::Contains("--feet 'a,x'") && Catch::Contains("'x' is not allowed (allowed: A, B, C)"));
  REQUIRE(hopbench_in(d.path, "run --feet c,a --terrains 1 --duration 1 --out o", &out) == 0);
  CHECK_THAT(read_text(d.file("o/config.toml")), Catch::Contains("feet = [\"C\", \"A\"]"));
}
