// chaos_null.cpp: hopbench_chaos_null [M] [--strides N,N,...] [DIR VARIANT] — the chaos test
// (eval/chaos.h) on series whose answer is known, as CSV on stdout:
//   check,series,strides,count,flagged,rate
// check `self`: surrogates of the Gaussian-copula null fitted to a series, tested again (a generator
// must not reject its own output more than alpha); `null`: the linear nulls of
// tests/eval/chaos_series.h (false alarms); `power`: logistic r = 4, Henon and the noisy stride-like
// map (detections). M series of each (default 100) at each length (default 100,130,400,800).
// With DIR VARIANT it also tests the stride series of that batch's runs (at least eval.lyapunov_min_n
// strides; check `batch`) and 4 copula surrogates of each (check `batch_self`).
// docs/evaluation.md ("The chaos test") quotes it:
//   build/tests/bench/hopbench_chaos_null 200
//   build/tests/bench/hopbench_chaos_null 0 OUT/slippery k008
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "eval/chaos.h"
#include "eval/csv.h"
#include "eval/evaluate.h"
#include "eval/params.h"
#include "tests/eval/chaos_series.h"

namespace {

using namespace hop;

void row(const char* check, const std::string& series, std::size_t n, int count, int flagged) {
  std::printf("%s,%s,%zu,%d,%d,%.4f\n", check, series.c_str(), n, count, flagged,
              count > 0 ? static_cast<double>(flagged) / count : 0.0);
  std::fflush(stdout);
}

void synthetic(int m, const std::vector<std::size_t>& lengths, const EvalParams& p) {
  using namespace chaos_series;
  const std::vector<Generator> bases = {linear_nulls()[0], linear_nulls()[2], chaotic_maps()[0], chaotic_maps()[2]};
  for (std::size_t n : lengths)
    for (const Generator& g : bases) row("self", g.name, n, m, self_flagged(g.make(n, 7), m, p));
  for (std::size_t n : lengths)
    for (const Generator& g : linear_nulls()) row("null", g.name, n, m, flagged(g, n, m, p));
  for (std::size_t n : lengths)
    for (const Generator& g : chaotic_maps()) row("power", g.name, n, m, flagged(g, n, m, p));
}

int batch(const std::string& dir, const std::string& variant, const EvalParams& p) {
  std::map<std::pair<int, std::string>, std::vector<double>> series;  // (terrain, foot) -> lengths
  try {
    for (const StrideRow& s : read_strides_csv(dir + "/strides.csv"))
      if (s.variant == variant) series[{s.terrain, s.foot}].push_back(s.length_m);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hopbench_chaos_null: %s\n", e.what());
    return 2;
  }
  int runs = 0, flagged = 0, self = 0;
  std::size_t n_sum = 0;
  for (const auto& [key, x] : series) {
    if (static_cast<int>(x.size()) < p.lyapunov_min_n) continue;
    ++runs;
    n_sum += x.size();
    flagged += stride_chaos(x, p, chaos_seed(key.first, key.second, variant)).chaotic == 1;
    self += chaos_series::self_flagged(x, 4, p);
  }
  if (runs == 0) {
    std::fprintf(stderr, "hopbench_chaos_null: no run of variant %s in %s/strides.csv has %d strides\n",
                 variant.c_str(), dir.c_str(), p.lyapunov_min_n);
    return 2;
  }
  row("batch", variant, n_sum / static_cast<std::size_t>(runs), runs, flagged);
  row("batch_self", variant, n_sum / static_cast<std::size_t>(runs), 4 * runs, self);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int m = 100;
  std::vector<std::size_t> lengths = {100, 130, 400, 800};
  std::vector<std::string> rest;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--strides" && i + 1 < argc) {
      lengths.clear();
      std::stringstream ss(argv[++i]);
      for (std::string t; std::getline(ss, t, ',');) lengths.push_back(static_cast<std::size_t>(std::atol(t.c_str())));
    } else {
      rest.push_back(a);
    }
  }
  if (!rest.empty()) m = std::atoi(rest[0].c_str());
  if (m < 0 || rest.size() == 2 || rest.size() > 3 || (rest.size() == 3 && rest[1].empty())) {
    std::fprintf(stderr, "usage: hopbench_chaos_null [M] [--strides N,N,...] [DIR VARIANT]\n");
    return 2;
  }
  for (std::size_t n : lengths)
    if (n < 20) {
      std::fprintf(stderr, "hopbench_chaos_null: --strides: every length must be at least 20\n");
      return 2;
    }
  const EvalParams p;
  std::printf("check,series,strides,count,flagged,rate\n");
  if (m > 0) synthetic(m, lengths, p);
  return rest.size() == 3 ? batch(rest[1], rest[2], p) : 0;
}
