// file_input_test.cpp: what the terrain reader refuses beyond malformed CSV (docs/hardening.md, bad input) —
// physically meaningless materials, files that are not regular files or are too large — and that a
// written terrain always reads back, also one with sub-micrometre segments.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "terrain/params.h"
#include "terrain/terrain_io.h"
#include "tests/test_util.h"

using namespace hop;

namespace {

using Dir = hoptest::TempDir;

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

const char* kHeader = "x0,y0,x1,y1,mu_s,mu_k,restitution,stiffness,damping\n";

std::string read_error(const std::string& path) {
  try {
    read_terrain_file(path, 0);
  } catch (const TerrainFileError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("terrain input: materials out of the [terrain] key bounds are refused", "[terrain][input]") {
  Dir d;
  struct Case {
    std::string material, column, what;
  };
  const Case cases[] = {
      {"0.9,0.7,0,1e-323,0", "stiffness", "out of range [1000, 1e+09]"},  // aborted in ODE before
      {"0.9,0.7,0,999,2000", "stiffness", "999 is out of range [1000, 1e+09]"},
      {"0.9,0.7,0,2e9,2000", "stiffness", "out of range [1000, 1e+09]"},
      {"0.9,0.7,0,200000,-1", "damping", "-1 is out of range [0, 1e+07]"},
      {"0.9,0.7,0,200000,2e7", "damping", "out of range [0, 1e+07]"},
      {"6,0.7,0,200000,2000", "mu_s", "6 is out of range [0, 5]"},
      {"0.9,-0.1,0,200000,2000", "mu_k", "-0.1 is out of range [0, 5]"},
      {"0.9,0.7,-0.5,200000,2000", "restitution", "-0.5 is out of range [0, 1]"},
  };
  for (const Case& c : cases) {
    const std::string path = d.file("m.csv");
    write_text(path, std::string(kHeader) + "0,0,30,0," + c.material + "\n");
    const std::string msg = read_error(path);
    INFO(c.material << " -> " << msg);
    CHECK(msg.find("m.csv:2: column '" + c.column + "': ") != std::string::npos);
    CHECK(msg.find(c.what) != std::string::npos);
  }
  // the bounds themselves are good ground (undamped stiff ground too), and an obstacle has the same
  write_text(d.file("ok.csv"), std::string(kHeader) + "0,0,30,0,5,5,1,1000,0\n30,0,40,0,0,0,0,1e9,1e7\n");
  CHECK(read_error(d.file("ok.csv")) == "(no error)");
  write_text(d.file("ok.obstacles.csv"), "x,width,height,vx,travel,mu_s,mu_k,restitution,stiffness,damping\n"
                                         "20,0.3,0.1,0,0,0.9,0.7,0,10,2000\n");
  CHECK(read_error(d.file("ok.csv")).find("ok.obstacles.csv:2: column 'stiffness': 10 is out of range") !=
        std::string::npos);
  // one source of the bounds
  CHECK(kMaterialStiffnessMin == 1e3);
  CHECK(kMaterialStiffnessMax == 1e9);
  CHECK(kMaterialDampingMax == 1e7);
}

TEST_CASE("terrain input: a directory, a device, a fifo or a huge file is not read", "[terrain][input]") {
  Dir d;
  REQUIRE(mkdir(d.file("dir.csv").c_str(), 0755) == 0);
  CHECK(read_error(d.file("dir.csv")) == d.file("dir.csv") + ": not a regular file (a directory): a terrain file must be a CSV file");
  // /dev/zero grew memory without bound
  CHECK(read_error("/dev/zero").find("/dev/zero: not a regular file (a device, fifo or socket)") != std::string::npos);
  // a fifo with no writer: refused at once, not waited on
  REQUIRE(mkfifo(d.file("fifo.csv").c_str(), 0644) == 0);
  CHECK(read_error(d.file("fifo.csv")).find("fifo.csv: not a regular file") != std::string::npos);
  // a companion obstacle "file" that is a directory is named, not overlooked
  write_text(d.file("good.csv"), std::string(kHeader) + "0,0,30,0,0.9,0.7,0,200000,2000\n");
  CHECK(read_error(d.file("good.csv")) == "(no error)");
  REQUIRE(mkdir(d.file("good.obstacles.csv").c_str(), 0755) == 0);
  CHECK(read_error(d.file("good.csv")).find("good.obstacles.csv: not a regular file (a directory)") != std::string::npos);
  // larger than the limit (a sparse file: no disk used)
  const std::string big = d.file("big.csv");
  int fd = open(big.c_str(), O_CREAT | O_WRONLY, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(ftruncate(fd, static_cast<off_t>(kMaxTerrainFileBytes) + 1) == 0);
  close(fd);
  CHECK(read_error(big) == big + ": file of 67108865 bytes: a terrain file may have at most 67108864 bytes (64 MiB)");
  CHECK(read_error(d.file("missing.csv")).find("missing.csv: cannot open file (No such file or directory)") !=
        std::string::npos);
}

TEST_CASE("terrain input: a terrain written reads back exactly, sub-micrometre segments too", "[terrain][input]") {
  Dir d;
  // 6 decimals would round the 0.1 um segment to nothing (the copy in terrains/ did not read back)
  write_text(d.file("fine.csv"), std::string(kHeader) +
                                     "0,0,10,0,0.9,0.7,0,200000,2000\n"
                                     "10,0,10.0000001,0.00000002,0.9,0.7,0,200000.04,2000\n"
                                     "10.0000001,0.00000002,30,0.00000002,0.9,0.7,0,200000,2000.25\n");
  Terrain t = read_terrain_file(d.file("fine.csv"), 0);
  std::ostringstream seg;
  write_segments_csv(t, seg);
  // the values 6 decimals hold are written as before; the others in their shortest exact form
  CHECK(seg.str() == std::string(kHeader) +
                         "0.000000,0.000000,10.000000,0.000000,0.900000,0.700000,0.000000,200000.0,2000.0\n"
                         "10.000000,0.000000,10.0000001,2e-08,0.900000,0.700000,0.000000,200000.04,2000.0\n"
                         "10.0000001,2e-08,30.000000,2e-08,0.900000,0.700000,0.000000,200000.0,2000.25\n");
  write_text(d.file("copy.csv"), seg.str());
  Terrain back = read_terrain_file(d.file("copy.csv"), 0);
  REQUIRE(back.segments.size() == t.segments.size());
  for (std::size_t i = 0; i < t.segments.size(); ++i) {
    const Segment &a = t.segments[i], &b = back.segments[i];
    CHECK(a.x0 == b.x0);
    CHECK(a.y0 == b.y0);
    CHECK(a.x1 == b.x1);
    CHECK(a.y1 == b.y1);
    CHECK(a.material.stiffness == b.material.stiffness);
    CHECK(a.material.damping == b.material.damping);
  }
}

TEST_CASE("terrain input: a file a batch wrote keeps its class and difficulty from the batch's terrains.csv",
          "[terrain][input]") {
  Dir d;
  const std::string profile = std::string(kHeader) + "0,0,30,0,0.9,0.7,0.05,100000,2000\n";
  mkdir(d.file("batch").c_str(), 0755);
  mkdir(d.file("batch/terrains").c_str(), 0755);
  write_text(d.file("batch/terrains/T0003.csv"), profile);
  write_text(d.file("batch/terrains.csv"), terrains_csv_header() +
                                               "2,flat,1,30,0,0,0,0.9,0.9,0.05,0,0.1000,\n"
                                               "3,hills,7,30,0,0,0,0.9,0.9,0.05,0,0.4000,\n");
  Terrain t = read_terrain_file(d.file("batch/terrains/T0003.csv"), 0);
  CHECK(t.terrain_class == "hills");
  CHECK(t.difficulty == Approx(0.4));
  // the same profile anywhere else is a plain file terrain
  write_text(d.file("T0003.csv"), profile);
  t = read_terrain_file(d.file("T0003.csv"), 0);
  CHECK(t.terrain_class == "file");
  CHECK(std::isnan(t.difficulty));
  // a terrain the table does not list stays a file terrain; an unlevelled one keeps its class only
  write_text(d.file("batch/terrains/T0009.csv"), profile);
  CHECK(read_terrain_file(d.file("batch/terrains/T0009.csv"), 0).terrain_class == "file");
  write_text(d.file("batch/terrains.csv"), terrains_csv_header() + "3,rough,7,30,0,0,0,0.9,0.9,0.05,0,,\n");
  t = read_terrain_file(d.file("batch/terrains/T0003.csv"), 0);
  CHECK(t.terrain_class == "rough");
  CHECK(std::isnan(t.difficulty));
  // a table that says nonsense about the terrain is refused with its line
  write_text(d.file("batch/terrains.csv"), terrains_csv_header() + "3,hills,7,30,0,0,0,0.9,0.9,0.05,0,1.5,\n");
  CHECK_THAT(read_error(d.file("batch/terrains/T0003.csv")),
             Catch::Contains("terrains.csv:2: terrain 3: difficulty '1.5' is not a number in [0, 1]"));
}
