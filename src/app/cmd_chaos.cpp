// cmd_chaos.cpp: `hopbench chaos` — the stride-chaos metrics and the chaos test of the batch on any
// series (a treadmill's, a robot's): one value per line, or a named column of a CSV file.
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "eval/chaos.h"
#include "eval/evaluate.h"
#include "util/errors.h"

namespace hop {

namespace {

// s without surrounding blanks (spaces, tabs, a CR of a CRLF file)
std::string trimmed(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// the cells of a CSV line (no quoting: numbers and plain names)
std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(trimmed(c));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// a finite number, or a UsageError naming the file, line and cell
double number_at(const std::string& cell, const std::string& where) {
  char* end = nullptr;
  const double v = cell.empty() ? NAN : std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end != '\0' || !std::isfinite(v))
    throw UsageError(where + ": '" + cell + "' is not a finite number");
  return v;
}

/// The series in `path`: every non-empty line a value, or with `column` the cells of that column of a
/// CSV file whose first line names the columns.
std::vector<double> read_series(const std::string& path, const std::string& column) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw UsageError(path + ": no such file");
  if (!S_ISREG(st.st_mode)) throw UsageError(path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError(path + ": cannot open");
  std::vector<double> x;
  std::string line;
  int n = 0;
  long col = -1;
  if (!column.empty()) {
    if (!std::getline(in, line)) throw UsageError(path + ":1: empty file (expected a header naming the columns)");
    ++n;
    const std::vector<std::string> names = cells_of(line);
    std::string all;
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k] == column) col = static_cast<long>(k);
      all += (k ? ", " : "") + names[k];
    }
    if (col < 0) throw UsageError(path + ":1: no column '" + column + "' (the columns are: " + all + ")");
  }
  while (std::getline(in, line)) {
    const std::string where = path + ":" + std::to_string(++n);
    if (trimmed(line).empty()) continue;
    if (col < 0) {
      x.push_back(number_at(trimmed(line), where));
      continue;
    }
    const std::vector<std::string> cells = cells_of(line);
    if (static_cast<long>(cells.size()) <= col)
      throw UsageError(where + ": " + std::to_string(cells.size()) + " cells, no column '" + column + "'");
    x.push_back(number_at(cells[static_cast<std::size_t>(col)], where + ": column " + column));
  }
  return x;
}

// a real cell at fixed precision, empty when undefined
std::string real(double v, int precision) {
  if (!std::isfinite(v)) return "";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", precision, v);
  return b;
}

std::string integer(int v) { return v < 0 ? "" : std::to_string(v); }

// the metrics as (name, cell) pairs, in the order of the table and of the CSV columns
std::vector<std::pair<std::string, std::string>> metric_cells(const ChaosMetrics& c, std::size_t n) {
  return {{"strides", std::to_string(n)},
          {"mean", real(c.mean, 4)},
          {"cv", real(c.cv, 5)},
          {"return_slope", real(c.return_slope, 4)},
          {"period", integer(c.period)},
          {"sampen", real(c.sampen, 4)},
          {"lyapunov", real(c.lyapunov, 4)},
          {"prediction_error", real(c.prediction_error, 4)},
          {"surrogates", std::to_string(c.surrogates)},
          {"lyapunov_rank", integer(c.lyapunov_rank)},
          {"prediction_rank", integer(c.prediction_rank)},
          {"chaos_p", real(c.p_value, 4)},
          {"chaotic", integer(c.chaotic)}};
}

// the surrogates' seed: a batch's run's ("TERRAIN/FOOT/VARIANT", as the batch seeds that run's
// chaos test), else from batch.seed
std::uint64_t surrogate_seed(const std::string& run, const Config& cfg) {
  if (run.empty()) return mix64(cfg.batch.seed);
  const std::size_t a = run.find('/'), b = a == std::string::npos ? a : run.find('/', a + 1);
  const std::string terrain = run.substr(0, a);
  const bool index = !terrain.empty() && terrain.size() < 10 &&
                     terrain.find_first_not_of("0123456789") == std::string::npos;
  if (!index || b == std::string::npos || b == a + 1 || b + 1 == run.size() ||
      run.find('/', b + 1) != std::string::npos)
    throw UsageError("--run '" + run + "': expected TERRAIN/FOOT/VARIANT, a run of a batch (e.g. 3/B/base)");
  return chaos_seed(std::stoi(terrain), run.substr(a + 1, b - a - 1), run.substr(b + 1));
}

int run_chaos(const std::string& file, const std::string& column, bool csv, const std::string& run,
              const ConfigArgs& args) {
  if (!run.empty() && !args.seed.empty())
    throw UsageError("--run and --seed: give one (--run draws the surrogates as the batch did for its run)");
  const Config cfg = build_config("", args);
  const std::uint64_t seed = surrogate_seed(run, cfg);
  const std::vector<double> x = read_series(file, column);
  const EvalParams& p = cfg.eval;
  if (static_cast<int>(x.size()) < p.lyapunov_min_n)
    throw UsageError(file + ": " + std::to_string(x.size()) + " values; the chaos test needs at least " +
                     std::to_string(p.lyapunov_min_n) + " (eval.lyapunov_min_n)");
  const ChaosMetrics c = stride_chaos(x, p, seed);
  const auto cells = metric_cells(c, x.size());
  std::string out;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (csv) {
      out += (k ? "," : "") + cells[k].first;
    } else {
      char b[128];
      std::snprintf(b, sizeof b, "%-17s %s\n", cells[k].first.c_str(), cells[k].second.empty() ? "-" : cells[k].second.c_str());
      out += b;
    }
  }
  if (csv) {
    out += '\n';
    for (std::size_t k = 0; k < cells.size(); ++k) out += (k ? "," : "") + cells[k].second;
    out += '\n';
  }
  std::fputs(out.c_str(), stdout);
  return 0;
}

}  // namespace

Subcommand add_chaos_command(CLI::App& app) {
  struct Args {
    std::string file, column, run;
    bool csv = false;
    ConfigArgs config;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "chaos", "the stride-chaos metrics and the chaos test of the batch on any series (docs/evaluation.md)");
  cmd->add_option("FILE", a->file, "the series: one value per line, or a CSV file with --column")
      ->type_name("FILE")
      ->required();
  cmd->add_option("--column", a->column, "read this column of a CSV file whose first line names the columns")
      ->type_name("NAME")
      ->check(non_empty());
  cmd->add_flag("--csv", a->csv, "print a CSV header and one row instead of the table");
  add_seed_option(*cmd, a->config);
  cmd->add_option("--run", a->run,
                  "draw the surrogates as a batch does for its run TERRAIN/FOOT/VARIANT (e.g. 3/B/base): on that "
                  "run's strides.csv length_m the table is the run's runs.csv row, chaos_p included")
      ->type_name("T/F/V")
      ->check(non_empty());
  add_set_option(*cmd, a->config);
  cmd->footer("The surrogates are drawn from batch.seed (--seed), or as for a batch's run (--run); the eval.* keys "
              "set the test (--set).");
  return {cmd, [a] { return run_chaos(a->file, a->column, a->csv, a->run, a->config); }};
}

}  // namespace hop
