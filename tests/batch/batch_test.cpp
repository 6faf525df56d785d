// batch_test.cpp: the hopbench executable end to end — determinism across threads, shards + merge,
// kill and resume, refusal of a non-empty --out, compare, replay, bad input.
#include <catch2/catch.hpp>

#include <csignal>
#include <string>
#include <thread>
#include <vector>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "tests/test_util.h"
#include "util/hash.h"

using namespace hoptest;

namespace {

// a small batch: a few terrains of every class, two feet, two variants, short runs
const char* kSmallConfig = R"([batch]
seed = 11
terrains = 3
duration_s = 6.0
feet = ["A", "C"]

[[variants]]
name = "base"

[[variants]]
name = "k05"
controller.friction_estimate = 0.5
)";

const std::vector<std::string> kResultFiles = {"boundaries.csv", "boundary_comparisons.csv", "runs.csv", "strides.csv", "events.csv",
                                               "summary.csv", "comparisons.csv", "terrains.csv",
                                               "config.toml", "terrains/T0000.csv"};

std::string hb() { return hopbench_exe(); }

int hopbench(const std::string& args, std::string* out = nullptr) { return run_hopbench(args, out); }

void require_same_files(const std::string& a, const std::string& b) {
  REQUIRE(first_differing_file(a, b, kResultFiles) == "");
}

std::string small_config(const TempDir& d) {
  std::string p = d.file("small.toml");
  write_text(p, kSmallConfig);
  return p;
}

}  // namespace

TEST_CASE("cli: version, help, and bad usage", "[cli]") {
  std::string out;
  CHECK(hopbench("--version", &out) == 0);
  CHECK_THAT(out, Catch::Contains("hopbench"));
  CHECK(hopbench("--help", &out) == 0);
  for (const char* sub : {"run", "terrain", "replay", "report", "compare", "merge", "config"}) {
    INFO(sub);
    CHECK(hopbench(std::string(sub) + " --help") == 0);
  }
  CHECK(hopbench("fly", &out) == 2);
  CHECK_THAT(out, Catch::Contains("usage") && Catch::Contains("unknown subcommand 'fly'"));
  CHECK(hopbench("terrain --count 0 --out /tmp/never-written-hopbench", &out) == 2);
  CHECK_THAT(out, Catch::Contains("--count"));
  CHECK(hopbench("run --no-such-flag", &out) == 2);
  CHECK_THAT(out, Catch::Contains("usage"));
  CHECK(hopbench("", &out) == 2);
}

TEST_CASE("cli: bad input is exit 2 with a message, and nothing is written", "[cli]") {
  TempDir d;
  std::string out;
  std::string dir = d.file("o");
  CHECK(hopbench("run --shard 0/2 --out " + dir, &out) == 2);
  CHECK_THAT(out, Catch::Contains("--shard"));
  CHECK(hopbench("run --shard 3/2 --out " + dir, &out) == 2);
  CHECK(hopbench("run --set controller.nope=1 --out " + dir, &out) == 2);
  CHECK_THAT(out, Catch::Contains("controller.nope"));
  write_text(d.file("bad.toml"), "[batch]\nterrains = \"many\"\n");
  CHECK(hopbench("run " + d.file("bad.toml") + " --out " + dir, &out) == 2);
  CHECK_THAT(out, Catch::Contains("bad.toml:2") && Catch::Contains("batch.terrains"));
  write_text(d.file("bad.csv"), "x0,y0,x1,y1,mu_s,mu_k,restitution,stiffness,damping\n0,0,1,0,0.5,0.9,0,100000,1000\n");
  CHECK(hopbench("run --terrain-file " + d.file("bad.csv") + " --out " + dir, &out) == 2);
  CHECK_THAT(out, Catch::Contains("bad.csv:2"));
  struct stat st;
  CHECK(stat(dir.c_str(), &st) != 0);  // never created
}

TEST_CASE("cli: the same batch gives the same bytes at 1 and 2 threads", "[cli][determinism]") {
  TempDir d;
  std::string cfg = small_config(d);
  REQUIRE(hopbench("run " + cfg + " --threads 1 --progress never --out " + d.file("t1")) == 0);
  REQUIRE(hopbench("run " + cfg + " --threads 2 --progress never --out " + d.file("t2")) == 0);
  require_same_files(d.file("t1"), d.file("t2"));

  SECTION("config.toml reproduces the batch") {
    REQUIRE(hopbench("run " + d.file("t1") + "/config.toml --progress never --out " + d.file("again")) == 0);
    require_same_files(d.file("t1"), d.file("again"));
  }
  SECTION("a non-empty --out is refused, and left as it was") {
    std::string before = read_text(d.file("t1") + "/runs.csv"), out;
    CHECK(hopbench("run " + cfg + " --out " + d.file("t1"), &out) == 2);
    CHECK_THAT(out, Catch::Contains("not empty"));
    CHECK(read_text(d.file("t1") + "/runs.csv") == before);
    CHECK(hopbench("run " + cfg + " --progress never --force --out " + d.file("t1")) == 0);
    CHECK(read_text(d.file("t1") + "/runs.csv") == before);
  }
  SECTION("replay reproduces a run of the batch") {
    std::string out;
    REQUIRE(hopbench("replay " + d.file("t1") + " --terrain 1 --foot C --variant k05 --svg " +
                         d.file("r.svg") + " --trace " + d.file("r.csv"),
                     &out) == 0);
    std::string runs = read_text(d.file("t1") + "/runs.csv");
    // stdout: the header, then the row; stderr (after it here) says it is the batch's run
    const std::size_t from = out.find('\n') + 1;
    std::string line = out.substr(from, out.find('\n', from) + 1 - from);
    CHECK(line.size() > 10);
    CHECK_THAT(runs, Catch::Contains(line));
    CHECK_THAT(out, Catch::Contains("the batch's run, the same as its row of"));
    CHECK_THAT(read_text(d.file("r.svg")), Catch::Contains("<svg"));
    CHECK_FALSE(read_text(d.file("r.csv")).empty());
  }
  SECTION("report rewrites the summaries to the same bytes") {
    std::string s = read_text(d.file("t1") + "/summary.csv");
    REQUIRE(hopbench("report " + d.file("t1")) == 0);
    CHECK(read_text(d.file("t1") + "/summary.csv") == s);
  }
}

TEST_CASE("cli: shards merge into the bytes of the unsharded batch", "[cli][shard]") {
  TempDir d;
  std::string cfg = small_config(d);
  REQUIRE(hopbench("run " + cfg + " --progress never --out " + d.file("all")) == 0);
  for (int k = 1; k <= 3; ++k)
    REQUIRE(hopbench("run " + cfg + " --progress never --shard " + std::to_string(k) + "/3 --out " +
                     d.file("s" + std::to_string(k))) == 0);
  std::string out;
  REQUIRE(hopbench("merge " + d.file("s1") + " " + d.file("s2") + " " + d.file("s3") + " --out " + d.file("m"),
                   &out) == 0);
  require_same_files(d.file("all"), d.file("m"));

  CHECK(hopbench("merge " + d.file("s1") + " " + d.file("s2") + " --out " + d.file("m2"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("missing") && Catch::Contains("3/3"));
  CHECK(hopbench("merge " + d.file("s1") + " " + d.file("s1") + " " + d.file("s2") + " --out " + d.file("m3"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("twice"));
  REQUIRE(hopbench("run " + cfg + " --seed 12 --progress never --shard 3/3 --out " + d.file("other")) == 0);
  CHECK(hopbench("merge " + d.file("s1") + " " + d.file("s2") + " " + d.file("other") + " --out " + d.file("m4"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("different"));
}

TEST_CASE("cli: a batch killed with SIGKILL and resumed equals an uninterrupted one", "[cli][resume]") {
  TempDir d;
  std::string cfg = d.file("kill.toml");
  write_text(cfg, "[batch]\nseed = 5\nterrains = 6\nduration_s = 8.0\nfeet = [\"A\", \"B\", \"C\"]\n");
  REQUIRE(hopbench("run " + cfg + " --progress never --out " + d.file("ref")) == 0);
  std::string dir = d.file("killed");
  int kills = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    std::vector<std::string> args = {hb(), "run", cfg, "--progress", "never", "--threads", "2", "--out", dir};
    if (attempt > 0) args.push_back("--resume");
    const pid_t pid = spawn_quiet(args);
    REQUIRE(pid >= 0);
    // let it journal a run or more, then kill it without warning
    int status = 0;
    for (int i = 0; i < 4000; ++i) {
      struct stat js;
      if (stat((dir + "/journal.log").c_str(), &js) == 0 &&
          read_text(dir + "/journal.log").find("\n@run ") != std::string::npos)
        break;  // a run's record (the journal's head is there from the start)
      if (waitpid(pid, &status, WNOHANG) != 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50 * attempt));
    if (waitpid(pid, &status, WNOHANG) == 0) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      ++kills;
    }
  }
  CHECK(kills >= 1);
  REQUIRE(hopbench("run " + cfg + " --progress never --resume --out " + dir) == 0);
  require_same_files(d.file("ref"), dir);
  struct stat st;
  CHECK(stat((dir + "/journal.log").c_str(), &st) != 0);  // removed once complete
}

TEST_CASE("cli: compare finds a constructed regression and refuses other terrain sets", "[cli][compare]") {
  TempDir d;
  // many short runs, so that a real difference is significant
  std::string cfg = d.file("cmp.toml");
  write_text(cfg, "[batch]\nseed = 3\nterrains = 24\nduration_s = 2.0\nfeet = [\"C\"]\n");
  REQUIRE(hopbench("run " + cfg + " --progress never --out " + d.file("base")) == 0);
  std::string out;
  CHECK(hopbench("compare " + d.file("base") + " " + d.file("base") + " --out " + d.file("v.csv"), &out) == 0);
  CHECK_FALSE(read_text(d.file("v.csv")).empty());

  // the candidate: the same batch, but every run of foot C fell
  REQUIRE(run_command("cp -r " + d.file("base") + " " + d.file("cand")) == 0);
  std::string runs = read_text(d.file("cand") + "/runs.csv"), edited;
  std::size_t pos = 0;
  bool header = true;
  while (pos < runs.size()) {
    std::size_t nl = runs.find('\n', pos);
    std::string line = runs.substr(pos, nl - pos);
    pos = nl + 1;
    if (!header && line.find(",C,") != std::string::npos) {
      // outcome is the 5th column
      std::vector<std::string> f;
      std::size_t p = 0, c;
      while ((c = line.find(',', p)) != std::string::npos) f.push_back(line.substr(p, c - p)), p = c + 1;
      f.push_back(line.substr(p));
      f[4] = "fell";
      f[5] = "tilt";
      f[6] = f[8];  // a fall has its time (at the end of the run) and place
      f[7] = "0.0000";
      line.clear();
      for (std::size_t i = 0; i < f.size(); ++i) line += (i ? "," : "") + f[i];
    }
    header = false;
    edited += line + "\n";
  }
  write_text(d.file("cand") + "/runs.csv", edited);
  // an edited runs.csv is not what its manifest claims: refused, never compared
  CHECK(hopbench("compare " + d.file("base") + " " + d.file("cand"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("cand/runs.csv has changed since the batch finished"));
  // a batch that really made those falls records their bytes in its manifest
  const std::string mpath = d.file("cand") + "/manifest.json";
  nlohmann::ordered_json m = nlohmann::ordered_json::parse(read_text(mpath));
  m["files"]["runs.csv"] = hop::fnv1a_hex(edited);
  write_text(mpath, m.dump(2) + "\n");
  int rc = hopbench("compare " + d.file("base") + " " + d.file("cand"), &out);
  CHECK(rc == 1);
  CHECK_THAT(out, Catch::Contains("regression"));

  REQUIRE(hopbench("run " + cfg + " --seed 99 --progress never --out " + d.file("other")) == 0);
  CHECK(hopbench("compare " + d.file("base") + " " + d.file("other"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("not comparable"));
  // the same terrains with another foot: the run sets differ, and the refusal says "not comparable" once
  write_text(d.file("cmp-a.toml"), "[batch]\nseed = 3\nterrains = 24\nduration_s = 2.0\nfeet = [\"A\"]\n");
  REQUIRE(hopbench("run " + d.file("cmp-a.toml") + " --progress never --out " + d.file("foot-a")) == 0);
  CHECK(hopbench("compare " + d.file("base") + " " + d.file("foot-a"), &out) == 2);
  CHECK_THAT(out, Catch::Contains("compare: not comparable: ") && !Catch::Contains("not comparable: not comparable"));
  CHECK(hopbench("compare " + d.file("base") + " " + d.file("nowhere"), &out) == 2);
  // --out: the verdict file is written and the command says where
  CHECK(hopbench("compare " + d.file("base") + " " + d.file("base") + " --out " + d.file("verdict.csv"), &out) == 0);
  CHECK_THAT(out, Catch::Contains("hopbench: compare: wrote " + d.file("verdict.csv")));
  CHECK_THAT(out, Catch::Contains("can flag a fall-rate rise of") || Catch::Contains("no change of the fall rate can be flagged"));
  CHECK(access(d.file("verdict.csv").c_str(), F_OK) == 0);
}

TEST_CASE("cli: docs/config.md is the key table's own reference", "[cli][docs]") {
  std::string out;
  REQUIRE(run_command(hb() + " config --markdown 2>/dev/null", &out) == 0);
  // regenerate with scripts/gen-docs after changing a key or a default
  CHECK(out == read_text(std::string(HOPBENCH_SOURCE_DIR) + "/docs/config.md"));
}
