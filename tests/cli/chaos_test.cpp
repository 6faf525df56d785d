// chaos_test.cpp: `hopbench chaos FILE` — the batch's chaos test on a user's series: a value per line or
// a named CSV column, a table or CSV, and exit 2 with a message naming what and where on bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include "tests/cli/cli_util.h"

using namespace hoptest;

namespace {

// n values of the logistic map r = 4, one a line
std::string logistic_lines(int n) {
  std::string s;
  double x = 0.3;
  char b[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(b, sizeof b, "%.6f\n", x = 4 * x * (1 - x));
    s += b;
  }
  return s;
}

// the cell of `name` in the CSV output (header line, then one row)
std::string csv_cell(const std::string& out, const std::string& name) {
  const std::size_t nl = out.find('\n');
  const std::string head = out.substr(0, nl), row = out.substr(nl + 1);
  std::size_t col = 0, at = 0;
  for (std::size_t p = 0; p < head.size() && head.compare(p, name.size(), name) != 0; ++p) col += head[p] == ',';
  for (std::size_t k = 0; k < col; ++k) at = row.find(',', at) + 1;
  return row.substr(at, row.find_first_of(",\n", at) - at);
}

}  // namespace

TEST_CASE("cli chaos: a value per line or a named column gives the same table, chaotic for the logistic map",
          "[cli][chaos]") {
  TempDir d;
  const std::string lines = logistic_lines(200);
  write_text(d.file("x.txt"), lines);
  std::string csv = "t,length_m\n";
  int i = 0;
  for (std::size_t a = 0, b; (b = lines.find('\n', a)) != std::string::npos; a = b + 1)
    csv += std::to_string(i++) + "," + lines.substr(a, b - a) + "\n";
  write_text(d.file("x.csv"), csv);
  std::string table, table2, out;
  REQUIRE(hopbench_split(d.path, "chaos x.txt", &table, nullptr) == 0);
  REQUIRE(hopbench_split(d.path, "chaos x.csv --column length_m", &table2, nullptr) == 0);
  CHECK(table == table2);
  CHECK_THAT(table, Catch::Contains("strides           200") && Catch::Contains("chaotic           1") &&
                        Catch::Contains("chaos_p           0.0250"));
  REQUIRE(hopbench_split(d.path, "chaos x.txt --csv", &out, nullptr) == 0);
  CHECK(out.rfind("strides,mean,cv,return_slope,period,sampen,lyapunov,prediction_error,surrogates,"
                  "lyapunov_rank,prediction_rank,chaos_p,chaotic\n200,", 0) == 0);
  CHECK(csv_cell(out, "chaotic") == "1");
  CHECK(csv_cell(out, "period") == "0");
  CHECK(std::stod(csv_cell(out, "lyapunov")) == Approx(std::log(2.0)).epsilon(0.1));
  // the eval keys set the test: with 9 surrogates no p-value reaches 0.05
  REQUIRE(hopbench_split(d.path, "chaos x.txt --csv --set eval.surrogates=9", &out, nullptr) == 0);
  CHECK(csv_cell(out, "chaos_p") == "0.1000");
  CHECK(csv_cell(out, "chaotic") == "0");
}

TEST_CASE("cli chaos: a periodic series has its period and no test", "[cli][chaos]") {
  TempDir d;
  std::string s;
  for (int i = 0; i < 120; ++i) s += i % 14 == 0 ? "0.61\n" : (i % 14) % 2 ? "0.5\n" : "0.55\n";
  write_text(d.file("p.txt"), s);
  std::string out;
  REQUIRE(hopbench_split(d.path, "chaos p.txt --csv", &out, nullptr) == 0);
  CHECK(csv_cell(out, "period") == "14");
  CHECK(csv_cell(out, "chaos_p").empty());
  CHECK(csv_cell(out, "chaotic") == "0");
}

TEST_CASE("cli chaos: bad input is exit 2 naming what and where, nothing on stdout", "[cli][chaos]") {
  TempDir d;
  write_text(d.file("bad.txt"), logistic_lines(60) + "0.5x\n");
  write_text(d.file("short.txt"), logistic_lines(20));
  write_text(d.file("a.csv"), "t,length_m\n0,0.5\n");
  write_text(d.file("cell.csv"), "t,length_m\n0,0.5\n1,\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"chaos nosuch.txt", "nosuch.txt: no such file"},
      {"chaos .", ".: not a regular file"},
      {"chaos bad.txt", "bad.txt:61: '0.5x' is not a finite number"},
      {"chaos short.txt", "short.txt: 20 values; the chaos test needs at least 50 (eval.lyapunov_min_n)"},
      {"chaos a.csv --column stride", "a.csv:1: no column 'stride' (the columns are: t, length_m)"},
      {"chaos cell.csv --column length_m", "cell.csv:3: column length_m: '' is not a finite number"},
      {"chaos short.txt --set eval.surrogates=lots", "--set eval.surrogates=lots"},
  };
  for (const auto& [args, message] : cases) {
    INFO(args);
    std::string out, err;
    CHECK(hopbench_split(d.path, args, &out, &err) == 2);
    CHECK_THAT(err, Catch::Contains(message));
    CHECK(out.empty());
  }
}

TEST_CASE("cli chaos: --run T/F/V draws the surrogates as the batch did: a run's strides give its runs.csv row",
          "[cli][chaos]") {
  TempDir d;
  std::string out, err;
  REQUIRE(hopbench_in(d.path, "run --terrains 3 --feet A,B --duration 60 --out b", &out) == 0);
  // terrain, foot, variant, chaos_p, chaotic, stride_cv of every run whose chaos test ran
  REQUIRE(run_command("cd '" + d.path + "' && awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next } "
                      "$c[\"chaos_p\"] != \"\" { print $1, $3, $4, $c[\"chaos_p\"], $c[\"chaotic\"], "
                      "$c[\"stride_cv\"] }' b/runs.csv",
                      &out) == 0);
  std::istringstream rows(out);
  int checked = 0;
  for (std::string t, f, v, p, chaotic, cv; rows >> t >> f >> v >> p >> chaotic >> cv;) {
    INFO(t << "/" << f << "/" << v);
    REQUIRE(run_command("cd '" + d.path + "' && awk -F, '$1 == \"" + t + "\" && $2 == \"" + f + "\" && $3 == \"" +
                            v + "\" { print $9 }' b/strides.csv > s.txt",
                        nullptr) == 0);
    REQUIRE(hopbench_in(d.path, "chaos s.txt --csv --run " + t + "/" + f + "/" + v, &out) == 0);
    CHECK(csv_cell(out, "chaos_p") == p);
    CHECK(csv_cell(out, "chaotic") == chaotic);
    CHECK(csv_cell(out, "cv") == cv);
    ++checked;
  }
  CHECK(checked >= 3);
  for (const char* bad : {"3/B", "x/B/base", "3//base", "3/B/", "1/A/base/x"}) {
    INFO(bad);
    CHECK(hopbench_split(d.path, std::string("chaos s.txt --run ") + bad, &out, &err) == 2);
    CHECK_THAT(err, Catch::Contains("expected TERRAIN/FOOT/VARIANT"));
  }
  CHECK(hopbench_split(d.path, "chaos s.txt --run 1/A/base --seed 3", &out, &err) == 2);
  CHECK_THAT(err, Catch::Contains("--run and --seed: give one"));
}
