// subsets_test.cpp: `hopbench subsets DIR` on a small batch — the table it writes, the same bytes at
// any thread count, --out, report rewriting it, and bad input (exit 2, named, nothing written).
#include <catch2/catch.hpp>

#include <cstdio>
#include <string>

#include "tests/cli/cli_util.h"

using namespace hoptest;

TEST_CASE("cli subsets: a finished batch gets subsets.csv, the same at any thread count", "[cli][subsets]") {
  TempDir d;
  std::string out;
  REQUIRE(hopbench_in(d.path, "run --terrains 3 --feet A,C --duration 3 --threads 1 --out b1", &out) == 0);
  REQUIRE(hopbench_in(d.path, "run --terrains 3 --feet A,C --duration 3 --threads 2 --out b2", &out) == 0);
  REQUIRE(hopbench_in(d.path, "subsets b1", &out) == 0);
  CHECK(out.find("b1/subsets.csv") != std::string::npos);
  REQUIRE(hopbench_in(d.path, "subsets b2 --out s2.csv", &out) == 0);
  const std::string table = read_text(d.file("b1/subsets.csv"));
  CHECK(table == read_text(d.file("s2.csv")));
  CHECK(table.rfind("foot,variant,b_foot,b_variant,measure,subset,statistic,", 0) == 0);
  CHECK(table.find("\n*,*,,,slope_deg,rules,rule,0,,,8.000000,") != std::string::npos);
  CHECK(table.find("\nA,base,,,fall,climb,share,3,") != std::string::npos);
  CHECK(table.find("\nA,base,C,base,fall,climb,mcnemar,3,") != std::string::npos);
  // report re-evaluates the runs and rewrites a subsets.csv that is there, not one that is not
  REQUIRE(hopbench_in(d.path, "report b1", &out) == 0);
  CHECK(out.find("subsets.csv") != std::string::npos);
  CHECK(read_text(d.file("b1/subsets.csv")) == table);
  REQUIRE(hopbench_in(d.path, "report b2", &out) == 0);
  CHECK(out.find("subsets.csv") == std::string::npos);
  CHECK(path_kind_missing(d.file("b2/subsets.csv")));
}

TEST_CASE("cli subsets: bad input is exit 2 naming what, nothing written", "[cli][subsets]") {
  TempDir d;
  std::string out;
  CHECK(hopbench_in(d.path, "subsets nowhere", &out) == 2);
  CHECK(out.find("nowhere: not a batch directory") != std::string::npos);
  REQUIRE(hopbench_in(d.path, "run --terrains 2 --feet A --duration 2 --out b", &out) == 0);
  REQUIRE(std::remove(d.file("b/terrains/T0001.csv").c_str()) == 0);
  CHECK(hopbench_in(d.path, "subsets b", &out) == 2);
  CHECK(out.find("T0001.csv: missing") != std::string::npos);
  CHECK(path_kind_missing(d.file("b/subsets.csv")));
  // the batch's own files are not an --out
  CHECK(hopbench_in(d.path, "subsets b --out b/runs.csv", &out) == 2);
}
