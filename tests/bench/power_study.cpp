// power_study.cpp: hopbench_power DIR [TRIALS] [FIT] — what a nightly batch can detect.
//
// From a finished batch (DIR/runs.csv) it builds a model of each run's fall probability: the
// logistic fit of its (foot, variant, class) against difficulty where the fit exists, else the fall
// share of its (foot, variant, class, difficulty) cell. It then draws seeded Monte Carlo pairs of
// batches on the same terrains — a baseline from the model and a candidate from the model changed —
// and applies `hopbench compare`'s own rules (eval/regression.h, eval/boundary.h):
//   - null: the same model (the false-alarm rate; each run redrawn independently, which is more
//     discordance than a jittered re-run shows, so the rate is an upper estimate);
//   - odds: every run's fall odds multiplied by OR (a uniformly worse controller);
//   - shift: every fitted curve moved to easier terrain by Δ (the boundary d50 drops by Δ).
// For each it prints the mean fall-rate change and the share of trials flagged by the fall-rate
// rule, by the d50 rule, and by either (the exit status of compare). FIT is the d50 rule's reading,
// as batch.boundary_fit: logistic (default: the paired bootstrap of the logistic fits) or posterior
// (the two posteriors, eval/regression_adaptive.h). docs/evaluation.md quotes it.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "eval/boundary.h"
#include "eval/csv.h"
#include "eval/regression.h"
#include "eval/regression_adaptive.h"
#include "eval/summary.h"
#include "util/rng.h"

namespace {

using hop::RunRow;

using Rng = hop::SplitMix64;

double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

/// The per-run model: logit of the fall probability as a function of difficulty.
struct RunModel {
  bool fitted = false;
  double b0 = 0, b1 = 0;  // fitted: logit p = b0 + b1 d
  double p = 0;           // not fitted: the cell's fall share
};

std::vector<RunModel> build_model(const std::vector<RunRow>& runs) {
  using Key = std::tuple<std::string, std::string, std::string>;
  std::map<Key, std::vector<hop::Trial>> groups;
  std::map<std::tuple<std::string, std::string, std::string, double>, std::pair<int, int>> cells;
  for (const RunRow& r : runs) {
    if (hop::is_sim_error(r)) continue;
    groups[{r.foot, r.variant, r.terrain_class}].push_back({r.difficulty, hop::is_fall(r)});
    auto& c = cells[{r.foot, r.variant, r.terrain_class, std::isfinite(r.difficulty) ? r.difficulty : -1.0}];
    c.first += hop::is_fall(r), c.second += 1;
  }
  std::map<Key, hop::LogisticFit> fits;
  for (const auto& [k, trials] : groups) fits[k] = hop::fit_logistic(hop::aggregate_levels(trials));
  std::vector<RunModel> m;
  for (const RunRow& r : runs) {
    RunModel x;
    const hop::LogisticFit& f = fits[{r.foot, r.variant, r.terrain_class}];
    if (std::isfinite(r.difficulty) && std::isfinite(f.b0) && std::isfinite(f.b1) && f.b1 > 0) {
      x.fitted = true, x.b0 = f.b0, x.b1 = f.b1;
    } else {
      auto c = cells[{r.foot, r.variant, r.terrain_class, std::isfinite(r.difficulty) ? r.difficulty : -1.0}];
      x.p = c.second ? static_cast<double>(c.first) / c.second : 0.0;
    }
    m.push_back(x);
  }
  return m;
}

/// One drawn batch: the rows of `runs` with outcomes drawn from the model (odds ratio, d shift).
std::vector<RunRow> draw(const std::vector<RunRow>& runs, const std::vector<RunModel>& m, double odds, double shift,
                         Rng& rng) {
  std::vector<RunRow> out = runs;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (hop::is_sim_error(runs[i])) continue;
    double p = m[i].fitted ? logistic(m[i].b0 + m[i].b1 * (runs[i].difficulty + shift)) : m[i].p;
    if (odds != 1.0 && p > 0 && p < 1) p = logistic(std::log(p / (1 - p)) + std::log(odds));
    bool fall = rng.uniform() < p;
    out[i].outcome = fall ? hop::Outcome::fell : hop::Outcome::completed;
    out[i].fall_cause = fall ? hop::FallCause::tilt : hop::FallCause::none;
  }
  return out;
}

double fall_rate(const std::vector<RunRow>& runs) {
  int n = 0, k = 0;
  for (const RunRow& r : runs)
    if (!hop::is_sim_error(r)) ++n, k += hop::is_fall(r);
  return n ? static_cast<double>(k) / n : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: hopbench_power DIR [TRIALS] [logistic|posterior]\n");
    return 2;
  }
  const std::string dir = argv[1];
  const int trials = argc > 2 ? std::atoi(argv[2]) : 200;
  const std::string fit = argc > 3 ? argv[3] : "logistic";
  if (dir.empty() || trials < 1 || (fit != "logistic" && fit != "posterior")) {
    const char* what = dir.empty()   ? "DIR is empty"
                       : trials < 1  ? "TRIALS must be at least 1"
                                     : "FIT must be logistic or posterior";
    std::fprintf(stderr, "hopbench_power: %s\n", what);
    return 2;
  }
  std::vector<RunRow> runs;
  try {
    runs = hop::read_runs_csv(dir + "/runs.csv");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hopbench_power: %s\n", e.what());
    return 2;
  }
  const std::vector<RunModel> model = build_model(runs);
  hop::BoundaryParams bp;
  bp.replicates = 400;  // enough for the verdicts here; compare itself uses 1000
  struct Change {
    const char* what;
    double odds, shift;
  };
  const std::vector<Change> changes = {{"null", 1, 0},      {"odds x1.5", 1.5, 0}, {"odds x2", 2, 0},
                                       {"odds x3", 3, 0},   {"d50 -0.05", 1, 0.05}, {"d50 -0.10", 1, 0.10},
                                       {"d50 -0.15", 1, 0.15}, {"d50 -0.20", 1, 0.20}};
  std::printf("%zu runs, %d trials per change, d50 by the %s fit; compare's defaults: alpha 0.05, margin 0.02, "
              "margin-d 0.05\n", runs.size(), trials, fit.c_str());
  std::printf("%-12s %12s %12s %12s %12s\n", "change", "rate change", "fall rule", "d50 rule", "either");
  for (const Change& c : changes) {
    Rng rng{0x5EED0000ull + static_cast<std::uint64_t>(c.odds * 1000 + c.shift * 1e6)};
    int by_rate = 0, by_d50 = 0, either = 0;
    double delta = 0;
    for (int t = 0; t < trials; ++t) {
      std::vector<RunRow> base = draw(runs, model, 1, 0, rng), cand = draw(runs, model, c.odds, c.shift, rng);
      bp.seed = 20260101 + static_cast<std::uint64_t>(t);
      // compare's two rules in each reading (eval/regression_adaptive.h, compare_runs)
      const hop::BatchComparison cmp = hop::compare_runs(
          base, cand, fit == "posterior" ? hop::CompareReading::posterior : hop::CompareReading::logistic, 0.05, 0.02,
          0.05, bp);
      const bool a = cmp.rates.regression, b = cmp.d50.regression;
      by_rate += a, by_d50 += b, either += a || b;
      delta += fall_rate(cand) - fall_rate(base);
    }
    std::printf("%-12s %12.3f %12.3f %12.3f %12.3f\n", c.what, delta / trials, static_cast<double>(by_rate) / trials,
                static_cast<double>(by_d50) / trials, static_cast<double>(either) / trials);
  }
  return 0;
}
