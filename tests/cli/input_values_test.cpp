// input_values_test.cpp: values given on the command line are checked before anything runs or is
// written — empty values, periods below the physics step, long file names — and a replay that does
// not reproduce its batch's row, and a report over a link (docs/hardening.md, "Input values").
#include <catch2/catch.hpp>

#include <string>

#include "tests/cli/cli_util.h"

using namespace hoptest;

namespace {

/// A finished one-run batch, made once per test process.
struct OneRun {
  TempDir d;
  std::string dir;
  OneRun() {
    dir = d.file("b");
    REQUIRE(hopbench_in(d.path, "run --terrains 1 --feet A --duration 3 --threads 1 --out " + dir) == 0);
  }
};

/// The number of entries in a folder (hidden ones too).
int files_in(const std::string& dir) {
  std::string out;
  run_command("ls -A '" + dir + "' | wc -l", &out);
  return std::stoi(out);
}

OneRun& one_run() {
  static OneRun r;
  return r;
}

}  // namespace

TEST_CASE("cli: case 12, an empty value is exit 2 in compare and replay, never a default", "[cli][input]") {
  const std::string b = one_run().dir;
  const std::string replay = "replay " + b + " --terrain 0 --foot A ";
  for (const std::string& args :
       {"compare " + b + " " + b + " --out ''", "compare " + b + " " + b + " --out-boundaries ''",
        "compare " + b + " " + b + " --margin ''", "compare " + b + " " + b + " --margin-d ''",
        "compare " + b + " " + b + " --alpha ''", "replay " + b + " --terrain '' --foot A", replay + "--trace ''",
        replay + "--svg ''", replay + "--trace-ms ''", replay + "--strobe-ms ''", std::string("verify ''")}) {
    std::string out;
    INFO(args);
    CHECK(hopbench_in(one_run().d.path, args, &out) == 2);
    CHECK_THAT(out, Catch::Contains("empty value"));
  }
}

TEST_CASE("cli: case 13, a replay period of 0 or below the physics step is exit 2 before the run", "[cli][input]") {
  const std::string replay = "replay " + one_run().dir + " --terrain 0 --foot A ";
  TempDir d;
  // (options, what the message says); none may write its file
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--trace-ms 0 --trace t.csv", "--trace-ms must be positive"},
      {"--trace-ms 1e-4 --trace t.csv", "--trace-ms 0.0001: below the physics step sim.dt"},
      {"--strobe-ms 1e-4 --svg s.svg", "--strobe-ms 0.0001: below the physics step"}};
  for (const auto& [options, message] : bad) {
    std::string out;
    INFO(options);
    CHECK(hopbench_in(d.path, replay + options, &out) == 2);
    CHECK_THAT(out, Catch::Contains(message));
  }
  CHECK(files_in(d.path) == 0);
}

TEST_CASE("cli: case 14, a replay that differs from its batch's row exits 1", "[cli][input][replay]") {
  TempDir d;
  const std::string b = d.file("b");
  REQUIRE(run_command("cp -a '" + one_run().dir + "' '" + b + "'") == 0);
  std::string out;
  REQUIRE(hopbench_in(d.path, "replay " + b + " --terrain 0 --foot A", &out) == 0);
  CHECK_THAT(out, Catch::Contains("the same as its row"));
  // the config edited after the batch ran: the replay no longer gives the row
  std::string c = read_text(b + "/config.toml");
  const std::size_t p = c.find("duration_s = ");
  REQUIRE(p != std::string::npos);
  c.replace(p, 13, "duration_s = 2.0 #");
  write_text(b + "/config.toml", c);
  CHECK(hopbench_in(d.path, "replay " + b + " --terrain 0 --foot A", &out) == 1);
  CHECK_THAT(out, Catch::Contains("differs from its row"));
}

TEST_CASE("cli: case 15, a --trace name at the file system's limit is written, a longer one refused first",
          "[cli][input][replay]") {
  TempDir d;
  const std::string replay = "replay " + one_run().dir + " --terrain 0 --foot A --trace ";
  const std::string name250 = std::string(246, 't') + ".csv", name300 = std::string(296, 't') + ".csv";
  std::string out;
  CHECK(hopbench_in(d.path, replay + name250, &out) == 0);
  CHECK_FALSE(path_kind_missing(d.file(name250)));
  CHECK(files_in(d.path) == 1);  // no temporary file left beside it
  CHECK(hopbench_in(d.path, replay + name300, &out) == 2);
  CHECK_THAT(out, Catch::Contains("a file name of 300 characters"));
  CHECK_THAT(out, !Catch::Contains("runs.csv"));  // refused before the run
}

TEST_CASE("cli: case 16, report over a summary.csv or report.html that is a link is exit 2, nothing written",
          "[cli][input][report]") {
  for (const char* name : {"summary.csv", "report.html"}) {
    TempDir d;
    const std::string b = d.file("b");
    REQUIRE(run_command("cp -a '" + one_run().dir + "' '" + b + "'") == 0);
    write_text(d.file("victim.txt"), "a user's file\n");
    REQUIRE(run_command("rm '" + b + "/" + name + "' && ln -s '" + d.file("victim.txt") + "' '" + b + "/" + name + "'") == 0);
    const std::string runs = read_text(b + "/runs.csv"), manifest = read_text(b + "/manifest.json");
    std::string out;
    INFO(name);
    CHECK(hopbench_in(d.path, "report " + b + " --strobes 0", &out) == 2);
    CHECK_THAT(out, Catch::Contains(name) && Catch::Contains("symbolic link"));
    CHECK(read_text(b + "/runs.csv") == runs);
    CHECK(read_text(b + "/manifest.json") == manifest);
    CHECK(read_text(d.file("victim.txt")) == "a user's file\n");
  }
}
