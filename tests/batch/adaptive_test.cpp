// adaptive_test.cpp: batch.sampler = "adaptive" end to end — rounds, the same bytes at any thread
// count, replay of a chosen terrain, a killed batch resumed into the same sequence, refusals, and
// shards that run their part of every round (merged: the unsharded bytes).
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "tests/batch/adaptive_config.h"
#include "tests/test_util.h"

using namespace hoptest;

namespace {

const std::vector<std::string> kFiles = {"runs.csv", "strides.csv", "events.csv", "summary.csv", "boundaries.csv",
                                         "terrains.csv", "terrains/T0008.csv"};

void require_same_files(const std::string& a, const std::string& b) {
  REQUIRE(first_differing_file(a, b, kFiles) == "");
}

// the difficulty column of terrains.csv, one per terrain
std::vector<std::string> difficulties(const std::string& dir) {
  std::istringstream in(read_text(dir + "/terrains.csv"));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> d;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    d.push_back(f.at(11));
  }
  return d;
}

// how many run records the journal holds
std::size_t journal_records(const std::string& dir) {
  const std::string j = read_text(dir + "/journal.log");
  std::size_t n = 0;
  for (std::size_t p = j.find("\n@run "); p != std::string::npos; p = j.find("\n@run ", p + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("adaptive: the same bytes at 1 and 2 threads, psi boundaries, replay of a chosen terrain",
          "[cli][adaptive]") {
  TempDir d;
  const std::string cfg = adaptive_config(d);
  REQUIRE(run_hopbench("run " + cfg + " --threads 1 --progress never --out " + d.file("t1")) == 0);
  REQUIRE(run_hopbench("run " + cfg + " --threads 2 --progress never --out " + d.file("t2")) == 0);
  require_same_files(d.file("t1"), d.file("t2"));

  // every non-flat terrain has a chosen difficulty on the candidate grid (multiples of 0.05)
  const std::vector<std::string> dif = difficulties(d.file("t1"));
  REQUIRE(dif.size() == 9);
  for (const std::string& s : dif) {
    INFO(s);
    const double v = std::stod(s);
    CHECK(std::abs(v * 20 - std::round(v * 20)) < 1e-9);
  }
  const std::string b = read_text(d.file("t1") + "/boundaries.csv");
  CHECK_THAT(b, Catch::StartsWith("foot,variant,terrain_class,runs,falls,d50,d50_low,d50_high,slope,note,lapse,method\n"));
  CHECK_THAT(b, Catch::Contains(",psi\n"));
  CHECK_THAT(b, !Catch::Contains(",logistic\n"));
  CHECK_THAT(read_text(d.file("t1") + "/report.html"), Catch::Contains("95 % credible interval"));

  std::string out;
  REQUIRE(run_hopbench("replay " + d.file("t1") + " --terrain 7 --foot C", &out) == 0);
  CHECK_THAT(out, Catch::Contains("the batch's run, the same as its row of"));
  SECTION("report rewrites boundaries.csv to the same bytes") {
    REQUIRE(run_hopbench("report " + d.file("t1")) == 0);
    CHECK(read_text(d.file("t1") + "/boundaries.csv") == b);
  }
}

TEST_CASE("adaptive: a batch killed after its first round resumes into the same sequence", "[cli][adaptive]") {
  TempDir d;
  const std::string cfg = adaptive_config(d);
  REQUIRE(run_hopbench("run " + cfg + " --progress never --out " + d.file("ref")) == 0);
  const std::string dir = d.file("killed");
  const pid_t pid = spawn_quiet({hopbench_exe(), "run", cfg, "--progress", "never", "--threads", "1", "--out", dir});
  REQUIRE(pid >= 0);
  // a round is 3 terrains x 2 feet = 6 runs: kill once the second round has begun
  int status = 0;
  while (journal_records(dir) < 7 && waitpid(pid, &status, WNOHANG) == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const bool killed = waitpid(pid, &status, WNOHANG) == 0;
  if (killed) kill(pid, SIGKILL), waitpid(pid, &status, 0);
  CHECK(killed);
  REQUIRE(run_hopbench("run " + cfg + " --progress never --resume --out " + dir) == 0);
  require_same_files(d.file("ref"), dir);
}

TEST_CASE("adaptive: refused with terrain files, batch.levels = 0, a bad --shard-dirs, and by the terrain command",
          "[cli][adaptive]") {
  TempDir d;
  const std::string cfg = adaptive_config(d);
  std::string out;
  CHECK(run_hopbench("run " + cfg + " --shard 1/2 --progress never --out " + d.file("s"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("--shard 1/2") && Catch::Contains("needs --shard-dirs"));
  CHECK(read_text(d.file("s") + "/journal.log").empty());
  CHECK(run_hopbench("run " + cfg + " --shard 1/2 --shard-dirs " + d.file("s") + " --progress never --out " +
                     d.file("s"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("no %K"));
  CHECK(run_hopbench("run " + cfg + " --shard 2/2 --shard-dirs " + d.file("s-%K") + " --progress never --out " +
                     d.file("s-1"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("shard 2/2's folder would be " + d.file("s-2")) && Catch::Contains("but --out is"));
  CHECK(read_text(d.file("s-1") + "/journal.log").empty());
  CHECK(run_hopbench("run " + cfg + " --set batch.levels=0 --progress never --out " + d.file("l"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("batch.levels = 0"));
  const std::string terrain = std::string(HOPBENCH_SOURCE_DIR) + "/tests/data/terrain/good.csv";
  CHECK(run_hopbench("run " + cfg + " --terrain-file " + terrain + " --progress never --out " + d.file("f"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("--terrain-file"));
  CHECK(read_text(d.file("f") + "/journal.log").empty());
  CHECK(run_hopbench("terrain " + cfg + " --out " + d.file("t"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("chosen by the batch"));
}

namespace {

// shards 1..n of the adaptive batch `cfg` started at once into D/PREFIX-K; `extra` per shard.
// Returns their pids.
std::vector<pid_t> start_shards(const std::string& cfg, const std::string& prefix, int n,
                                const std::vector<std::string>& extra = {}) {
  std::vector<pid_t> pids;
  for (int k = 1; k <= n; ++k) {
    std::vector<std::string> args = {hopbench_exe(), "run", cfg, "--progress", "never", "--threads", "1",
                                     "--shard", std::to_string(k) + "/" + std::to_string(n), "--shard-dirs",
                                     prefix + "-%K", "--out", prefix + "-" + std::to_string(k)};
    args.insert(args.end(), extra.begin(), extra.end());
    pids.push_back(spawn_quiet(args));
    REQUIRE(pids.back() >= 0);
  }
  return pids;
}

int exit_status(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string merge_args(const std::string& prefix, int n) {
  std::string a = "merge";
  for (int k = 1; k <= n; ++k) a += " " + prefix + "-" + std::to_string(k);
  return a + " --out " + prefix + "-merged";
}

}  // namespace

TEST_CASE("adaptive: 2 and 3 shards, each running its part of every round, merge to the unsharded bytes",
          "[cli][adaptive]") {
  TempDir d;
  const std::string cfg = adaptive_config(d);
  REQUIRE(run_hopbench("run " + cfg + " --progress never --out " + d.file("ref")) == 0);
  for (int n : {2, 3}) {
    INFO(n << " shards");
    const std::string prefix = d.file("n" + std::to_string(n));
    for (pid_t pid : start_shards(cfg, prefix, n)) CHECK(exit_status(pid) == 0);
    REQUIRE(run_hopbench(merge_args(prefix, n)) == 0);
    require_same_files(d.file("ref"), prefix + "-merged");
  }
  // a shard run again alone, after the others finished, reads their rounds from their runs.csv
  const std::string prefix = d.file("n2"), again = prefix + "-2";
  const std::string runs = read_text(again + "/runs.csv");
  REQUIRE(run_command("rm -rf " + again) == 0);
  REQUIRE(run_hopbench("run " + cfg + " --progress never --shard 2/2 --shard-dirs " + prefix + "-%K --shard-wait 5 "
                       "--out " + again) == 0);
  CHECK(read_text(again + "/runs.csv") == runs);
}

TEST_CASE("adaptive: a shard killed in a round resumes; the shard waiting for it goes on; the merge is the same",
          "[cli][adaptive]") {
  TempDir d;
  const std::string cfg = adaptive_config(d);
  REQUIRE(run_hopbench("run " + cfg + " --progress never --out " + d.file("ref")) == 0);
  const std::string prefix = d.file("k");
  std::vector<pid_t> pids = start_shards(cfg, prefix, 2, {"--shard-wait", "120"});
  // a round is 6 runs, 3 in each shard: kill shard 2 once its second round has begun
  int status = 0;
  while (journal_records(prefix + "-2") < 4 && waitpid(pids[1], &status, WNOHANG) == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const bool killed = waitpid(pids[1], &status, WNOHANG) == 0;
  if (killed) kill(pids[1], SIGKILL), waitpid(pids[1], &status, 0);
  CHECK(killed);
  REQUIRE(run_hopbench("run " + prefix + "-2/config.toml --progress never --resume --shard 2/2 --shard-dirs " +
                       prefix + "-%K --out " + prefix + "-2") == 0);
  CHECK(exit_status(pids[0]) == 0);
  REQUIRE(run_hopbench(merge_args(prefix, 2)) == 0);
  require_same_files(d.file("ref"), prefix + "-merged");
}

TEST_CASE("adaptive: a shard whose other shards do not come stops after --shard-wait, resumable", "[cli][adaptive]") {
  TempDir d;
  const std::string cfg = adaptive_config(d);
  const std::string prefix = d.file("w");
  std::string out;
  CHECK(run_hopbench("run " + cfg + " --progress never --shard 1/2 --shard-dirs " + prefix + "-%K --shard-wait 0.5 "
                     "--out " + prefix + "-1", &out) == 3);
  CHECK_THAT(out, Catch::Contains("s (--shard-wait) for shard 2/2 (" + prefix + "-2): 3 of its runs of round 1 "
                                  "not there yet; " + prefix + "-2 holds no batch yet"));
  CHECK_THAT(out, Catch::Contains("--resume --shard 1/2 --shard-dirs '" + prefix + "-%K'"));
  CHECK(journal_records(prefix + "-1") == 3);
}

TEST_CASE("adaptive: compare flags friction estimate 0.5 and stance gains -30 %, not a jittered re-run",
          "[cli][adaptive][compare]") {
  // the nightly sensitivity on adaptive batches: the default batch (120 terrains in 10 rounds of 12,
  // 100 s); the candidates choose other difficulties from round 2 on. Smaller batches do not see
  // friction estimate 0.5 with the d50 rows one Holm family (docs/evaluation.md)
  TempDir d;
  const std::string common = " --set batch.sampler=adaptive --progress never --out ";
  REQUIRE(run_hopbench("run" + common + d.file("base")) == 0);
  REQUIRE(run_hopbench("run --set controller.friction_estimate=0.5" + common + d.file("k05")) == 0);
  REQUIRE(run_hopbench("run --set controller.stance_kp=105 --set controller.stance_kd=52.5" + common + d.file("soft")) == 0);
  REQUIRE(run_hopbench("run --set batch.jitter=0.001" + common + d.file("jitter")) == 0);
  std::string out;
  for (const char* flagged : {"k05", "soft"}) {
    INFO(flagged);
    CHECK(run_hopbench("compare " + d.file("base") + " " + d.file(flagged), &out) == 1);
    CHECK_THAT(out, Catch::Contains("terrains ran alike in both batches") && Catch::Contains("unpaired"));
    CHECK_THAT(out, Catch::Contains("\nREGRESSION\n") || Catch::Contains("\nd50 REGRESSION\n"));
  }
  CHECK(run_hopbench("compare " + d.file("base") + " " + d.file("jitter") + " --out-boundaries " + d.file("j.csv"),
                     &out) == 0);
  CHECK_THAT(out, Catch::Contains("no regression") && Catch::Contains("no d50 regression"));
  // the unpaired rows are the d50 rows of every non-flat cell, and they read back
  const std::string j = read_text(d.file("j.csv"));
  CHECK_THAT(j, Catch::Contains("B,base,hills,") && Catch::Contains(",no_difference,unpaired,"));
}

TEST_CASE("adaptive: compare refuses terrains of one difficulty whose profiles differ", "[cli][adaptive][compare]") {
  // other hill lengths: the first round's difficulties agree (chosen before any run), the hills not
  TempDir d;
  const std::string cfg = adaptive_config(d);
  REQUIRE(run_hopbench("run " + cfg + " --progress never --out " + d.file("a")) == 0);
  REQUIRE(run_hopbench("run " + cfg + " --set terrain.hills.length_min_m=5 --progress never --out " + d.file("b")) == 0);
  std::string out;
  CHECK(run_hopbench("compare " + d.file("a") + " " + d.file("b"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("has the same class and difficulty in both batches but another profile") &&
                      Catch::Contains("/terrains/T000"));
  CHECK(run_hopbench("compare " + d.file("a") + " " + d.file("a"), &out) == 0);
  CHECK_THAT(out, Catch::Contains("adaptive: 9 terrains ran alike in both batches"));
}
