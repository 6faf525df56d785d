// input_test.cpp: the batch side of bad input (docs/hardening.md) on inputs that are good — a terrain path
// with a comma, config.toml run from another folder, a terrain file of sub-micrometre segments
// whose copy in terrains/ reads back, and manifest.json written after report.html.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "terrain/terrain_io.h"
#include "tests/test_util.h"

using namespace hoptest;

namespace {

const char* kHeader = "x0,y0,x1,y1,mu_s,mu_k,restitution,stiffness,damping\n";

// hopbench ARGS run in folder `cwd` (a batch without the progress line)
int hopbench_in(const std::string& cwd, const std::string& args, std::string* out = nullptr) {
  const bool run = args.rfind("run ", 0) == 0;
  return run_command("cd '" + cwd + "' && '" + hopbench_exe() + "' " + args + (run ? " --progress never" : ""), out);
}

std::string canonical(const std::string& p) {
  char buf[4096];
  return realpath(p.c_str(), buf) ? std::string(buf) : p;
}

}  // namespace

TEST_CASE("input: terrain paths are taken whole and stored absolute; config.toml runs from anywhere", "[cli][input]") {
  TempDir d;
  const std::string root = canonical(d.path);
  REQUIRE(std::system(("mkdir -p '" + root + "/here' '" + root + "/elsewhere'").c_str()) == 0);
  write_text(root + "/here/hill,wet.csv", std::string(kHeader) + "0,0,12,0,0.9,0.7,0,200000,2000\n");
  std::string out;
  // a relative path with a comma, from the folder `here`
  REQUIRE(hopbench_in(root + "/here", "run --terrain-file hill,wet.csv --feet A --duration 2 --out ../b1", &out) == 0);
  const std::string cfg = read_text(root + "/b1/config.toml");
  CHECK(cfg.find("terrain_files = [\"" + root + "/here/hill,wet.csv\"]") != std::string::npos);
  // the resolved config reproduces the batch from another working directory
  REQUIRE(hopbench_in(root + "/elsewhere", "run ../b1/config.toml --out ../b2", &out) == 0);
  CHECK(read_text(root + "/b2/runs.csv") == read_text(root + "/b1/runs.csv"));
  CHECK(read_text(root + "/b2/config.toml") == cfg);
  // a config file's relative path is relative to its folder
  write_text(root + "/here/c.toml", "[batch]\nterrain_files = [\"hill,wet.csv\"]\nfeet = [\"A\"]\nduration_s = 2.0\n");
  REQUIRE(hopbench_in(root + "/elsewhere", "run ../here/c.toml --out ../b3", &out) == 0);
  CHECK(read_text(root + "/b3/runs.csv") == read_text(root + "/b1/runs.csv"));
}

TEST_CASE("input: the copy of a terrain file in terrains/ reads back, sub-micrometre segments too", "[cli][input]") {
  TempDir d;
  write_text(d.file("fine.csv"), std::string(kHeader) + "0,0,10,0,0.9,0.7,0,200000,2000\n"
                                                        "10,0,10.0000001,0.00000002,0.9,0.7,0,200000,2000\n"
                                                        "10.0000001,0.00000002,30,0.00000002,0.9,0.7,0,200000,2000\n");
  std::string out;
  REQUIRE(hopbench_in(d.path, "run --terrain-file fine.csv --feet A --duration 2 --out b", &out) == 0);
  hop::Terrain orig = hop::read_terrain_file(d.file("fine.csv"), 0);
  hop::Terrain copy = hop::read_terrain_file(d.file("b/terrains/T0000.csv"), 0);
  REQUIRE(copy.segments.size() == orig.segments.size());
  for (std::size_t i = 0; i < orig.segments.size(); ++i) {
    CHECK(copy.segments[i].x0 == orig.segments[i].x0);
    CHECK(copy.segments[i].x1 == orig.segments[i].x1);
    CHECK(copy.segments[i].y1 == orig.segments[i].y1);
  }
  // and a replay of the copy is the batch's run
  REQUIRE(hopbench_in(d.path, "replay --terrain-file b/terrains/T0000.csv --foot A --set batch.duration_s=2", &out) == 0);
  const std::string runs = read_text(d.file("b/runs.csv"));
  const std::string row = runs.substr(runs.find('\n') + 1);
  CHECK(out.find(row) != std::string::npos);
}

TEST_CASE("input: manifest.json is written after report.html and times it", "[cli][input]") {
  TempDir d;
  std::string out;
  REQUIRE(hopbench_in(d.path, "run --terrains 1 --feet A --duration 1 --out b", &out) == 0);
  struct stat m {}, r {};
  REQUIRE(stat(d.file("b/manifest.json").c_str(), &m) == 0);
  REQUIRE(stat(d.file("b/report.html").c_str(), &r) == 0);
  CHECK((m.st_mtim.tv_sec > r.st_mtim.tv_sec ||
         (m.st_mtim.tv_sec == r.st_mtim.tv_sec && m.st_mtim.tv_nsec >= r.st_mtim.tv_nsec)));
  const std::string manifest = read_text(d.file("b/manifest.json"));
  CHECK(manifest.find("\"report_seconds\"") != std::string::npos);
  CHECK(manifest.find("\"complete\": true") != std::string::npos);
  // terrain --count is batch.terrains: 2 terrains
  REQUIRE(hopbench_in(d.path, "terrain --count 2 --out t", &out) == 0);
  struct stat t1 {}, t2 {};
  CHECK(stat(d.file("t/terrains/T0001.csv").c_str(), &t1) == 0);
  CHECK(stat(d.file("t/terrains/T0002.csv").c_str(), &t2) != 0);
}

TEST_CASE("input: --resume of a complete batch changes no result, and writes report.html if it is missing", "[cli][input]") {
  TempDir d;
  std::string out;
  REQUIRE(hopbench_in(d.path, "run --terrains 1 --feet A --duration 1 --out b", &out) == 0);
  const std::string runs = read_text(d.file("b/runs.csv")), manifest = read_text(d.file("b/manifest.json"));
  REQUIRE(hopbench_in(d.path, "run b/config.toml --out b --resume", &out) == 0);
  CHECK(out.find("is complete; nothing to resume") != std::string::npos);
  CHECK(read_text(d.file("b/runs.csv")) == runs);
  CHECK(read_text(d.file("b/manifest.json")) == manifest);  // nothing re-run, nothing re-timed
  REQUIRE(std::remove(d.file("b/report.html").c_str()) == 0);
  REQUIRE(hopbench_in(d.path, "run b/config.toml --out b --resume", &out) == 0);
  struct stat r {};
  CHECK(stat(d.file("b/report.html").c_str(), &r) == 0);
  CHECK(read_text(d.file("b/runs.csv")) == runs);
}
