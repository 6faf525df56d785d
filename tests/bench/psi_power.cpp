// psi_power.cpp: hopbench_psi_power DIR [SEEDS] [SHIFT] [ROUND] [verdict] — the power per CPU second
// of the two samplers (batch.sampler grid and adaptive) on the model of a finished grid batch.
//
// The model: each (foot, variant, class) cell of DIR/runs.csv outside flat falls as the posterior
// fit of its own runs says (eval/psi.h: d50, slope, lapse), on DIR's terrains (their classes in index
// order); a flat cell falls at its own fall share in DIR. Per seed and sampler it draws three batches
// of DIR's runs: a baseline, a re-run of the same model (null) and a candidate whose every d50 is
// SHIFT lower (default 0.1). The grid sampler runs each terrain at DIR's own difficulty; the adaptive
// one chooses them in rounds of ROUND terrains (default 12) by psi_choose from the draws so far, as an
// adaptive batch does.
//
// Without `verdict`, per cell: a cell's d50 of two batches is "different" when the 95 % credible
// interval of the difference excludes 0 (psi_prob_greater), the same method for both samplers. It
// prints per sampler: power (share of cells x seeds where baseline and candidate differ), false
// alarms (baseline and null differ), the median 95 % interval width of the baselines (open: 1.5) and
// the 10 % and 90 % quantiles of each baseline's own median over its cells, how often the interval
// (an open end unbounded) covers the true d50, the choice's CPU seconds per batch, and power per CPU
// second with DIR's manifest cpu_seconds as the simulation's cost.
//
// With `verdict`, per batch: `hopbench compare`'s own verdict (compare_runs, eval/regression_adaptive.h;
// alpha 0.05, margin 0.02, margin-d 0.05) of baseline against null and against candidate, in each
// reading a sampler's batches get: the grid's logistic fit (the default) and its posterior
// (batch.boundary_fit = "posterior"), adaptive's own (fall rates paired on the terrains run alike, d50
// unpaired); and, as `replayed`, adaptive's baseline against a null and a candidate that run at the
// difficulties the baseline chose (its design replayed, so every terrain pairs; read as compare reads
// an adaptive baseline). It prints per reading the share of seeds flagged by the fall-rate rule, the
// d50 rule and either (compare's exit status 1), under the null and under the shift, the share of
// runs whose outcome differs between baseline and null, the mean count of terrains run alike, and
// the power of the verdict per CPU second. REDRAW (default 1) is the probability that a run of the
// null or the candidate is drawn anew rather than falling as it did in the baseline (1: every run
// on its own; a re-run of the real tool repeats itself exactly, a jittered one changes some
// outcomes). docs/evaluation.md ("Adaptive sampling") quotes both modes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "eval/boundary.h"
#include "eval/csv.h"
#include "eval/psi.h"
#include "eval/regression_adaptive.h"
#include "eval/summary.h"
#include "util/rng.h"

namespace {

using hop::Trial;

struct Curve {
  double d50, slope, lapse;
  double p(double d) const { return 0.5 * lapse + (1 - lapse) / (1 + std::exp(-slope * (d - d50))); }
};

// the model of DIR: its runs (the rows every drawn batch copies), terrain classes and grid
// difficulties in index order, each class's designs, their curves, and the flat cells' fall shares
struct Model {
  std::vector<hop::RunRow> rows;
  std::vector<std::string> cls;
  std::vector<double> grid_d;
  std::map<std::string, std::vector<std::string>> designs;      // class -> labels
  std::map<std::pair<std::string, std::string>, Curve> truth;  // (class, label) -> curve
  std::map<std::pair<std::string, std::string>, double> share;  // (flat, label) -> fall share
};

using Key = std::pair<std::string, std::string>;
using Posteriors = std::map<Key, std::vector<double>>;

Key key_of(const hop::RunRow& r) { return {r.terrain_class, hop::run_label(r.foot, r.variant)}; }

Model load_model(const std::string& dir, const hop::PsiGrid& g) {
  Model m;
  m.rows = hop::read_runs_csv(dir + "/runs.csv");
  std::map<Key, std::vector<Trial>> trials;
  std::map<Key, std::pair<int, int>> flat;  // falls, runs
  for (const hop::RunRow& r : m.rows) {
    if (r.terrain >= static_cast<int>(m.cls.size())) m.cls.resize(r.terrain + 1), m.grid_d.resize(r.terrain + 1);
    m.cls[r.terrain] = r.terrain_class, m.grid_d[r.terrain] = r.difficulty;
    if (hop::is_sim_error(r)) continue;
    if (r.terrain_class == "flat")
      flat[key_of(r)].first += hop::is_fall(r), flat[key_of(r)].second += 1;
    else
      trials[key_of(r)].push_back({r.difficulty, hop::is_fall(r)});
  }
  if (trials.empty()) throw std::runtime_error(dir + "/runs.csv: no run outside flat ground to model");
  for (const auto& [key, t] : trials) {
    const hop::BoundaryRow b = hop::psi_boundary(g, t);
    if (!std::isfinite(b.d50))
      throw std::runtime_error(dir + "/runs.csv: " + key.second + " on " + key.first + " has no d50 (" + b.note +
                               "): the model needs a batch with difficulty levels (batch.levels > 0)");
    m.truth[key] = Curve{b.d50, b.slope, b.lapse};
    m.designs[key.first].push_back(key.second);
  }
  for (const auto& [key, c] : flat) m.share[key] = static_cast<double>(c.first) / c.second;
  return m;
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// the trials of every modelled (class, design) among `runs`
std::map<Key, std::vector<Trial>> trials_of(const Model& m, const std::vector<hop::RunRow>& runs) {
  std::map<Key, std::vector<Trial>> t;
  for (const hop::RunRow& r : runs)
    if (m.truth.count(key_of(r))) t[key_of(r)].push_back({r.difficulty, hop::is_fall(r)});
  return t;
}

// the adaptive choice of terrains [first, last) from the runs drawn so far (as choose_round)
void choose(const Model& m, const hop::PsiGrid& g, const std::vector<hop::RunRow>& drawn, int first, int last,
            std::vector<double>& d) {
  std::map<Key, std::vector<Trial>> trials = trials_of(m, drawn);
  for (const auto& [c, labels] : m.designs) {
    std::vector<int> idx;
    for (int i = first; i < last; ++i)
      if (m.cls[i] == c) idx.push_back(i);
    if (idx.empty()) continue;
    std::vector<std::vector<double>> post;
    for (const std::string& l : labels) post.push_back(hop::psi_posterior(g, hop::aggregate_levels(trials[{c, l}])));
    const std::vector<double> pick = hop::psi_choose(g, post, static_cast<int>(idx.size()));
    for (std::size_t k = 0; k < idx.size(); ++k) d[idx[k]] = pick[k];
  }
}

// one batch of the model (every d50 moved by -shift) with the grid's or the adaptive difficulties:
// DIR's runs with the difficulty drawn and the outcome a fall when the run's latent u (one per row of
// DIR) lies below its fall probability; adds the choice's CPU seconds
std::vector<hop::RunRow> draw_batch(const Model& m, const hop::PsiGrid& g, bool adaptive, int round, double shift,
                                    const std::vector<double>& u, double& choice_cpu,
                                    const std::vector<double>* fixed_d = nullptr) {
  std::vector<double> d = fixed_d ? *fixed_d : m.grid_d;
  std::vector<hop::RunRow> out;
  const int n = static_cast<int>(m.cls.size());
  std::size_t next = 0;  // the first row not yet drawn
  for (int first = 0; first < n; first += round) {
    const int last = std::min(n, first + round);
    if (adaptive) {
      const double t0 = cpu_seconds();
      choose(m, g, out, first, last, d);
      choice_cpu += cpu_seconds() - t0;
    }
    for (; next < m.rows.size() && m.rows[next].terrain < last; ++next) {
      hop::RunRow r = m.rows[next];
      const auto it = m.truth.find(key_of(r));
      if (it == m.truth.end() && !m.share.count(key_of(r))) continue;  // a cell without a model: left out
      r.difficulty = d[r.terrain];
      Curve c = it == m.truth.end() ? Curve{} : it->second;
      c.d50 -= shift;
      const bool fall = u[next] < (it == m.truth.end() ? m.share.at(key_of(r)) : c.p(r.difficulty));
      r.outcome = fall ? hop::Outcome::fell : hop::Outcome::completed;
      r.fall_cause = fall ? hop::FallCause::tilt : hop::FallCause::none;
      out.push_back(r);
    }
  }
  return out;
}

Posteriors posteriors_of(const Model& m, const hop::PsiGrid& g, const std::vector<hop::RunRow>& runs) {
  Posteriors out;
  std::map<Key, std::vector<Trial>> trials = trials_of(m, runs);
  for (const auto& [c, labels] : m.designs)
    for (const std::string& l : labels) out[{c, l}] = hop::psi_posterior(g, hop::aggregate_levels(trials[{c, l}]));
  return out;
}

double manifest_cpu_seconds(const std::string& dir) {
  std::ifstream in(dir + "/manifest.json");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  const std::size_t at = s.find("\"cpu_seconds\":");
  const double cpu = at == std::string::npos ? NAN : std::strtod(s.c_str() + at + 14, nullptr);
  if (!(cpu > 0)) throw std::runtime_error(dir + "/manifest.json: no positive cpu_seconds (a finished batch is needed)");
  return cpu;
}

// one seed's three batches: baseline, null, candidate; for adaptive also the null and the candidate
// run at the baseline's chosen difficulties (its design replayed)
struct Draws {
  std::vector<hop::RunRow> base, null, cand, replayed_null, replayed_cand;
};

// Each run's latent: the modelled cells' from `rng`, the flat ones' from `flat_rng`, in row order.
// `redraw` < 1 couples a batch to `base`: each latent is redrawn with probability `redraw`, else kept,
// so that a run on a terrain falls in both batches alike unless its model moved (a terrain's
// toughness for a design is its own; a jittered re-run changes some outcomes, not all).
std::vector<double> latents(const Model& m, hop::SplitMix64& rng, hop::SplitMix64& flat_rng, double redraw,
                            const std::vector<double>& base, hop::SplitMix64& coin) {
  std::vector<double> u(m.rows.size(), 1.0);
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    const Key k = key_of(m.rows[i]);
    hop::SplitMix64& r = m.truth.count(k) ? rng : flat_rng;
    if (!m.truth.count(k) && !m.share.count(k)) continue;
    u[i] = redraw >= 1 || base.empty() || coin.uniform() < redraw ? r.uniform() : base[i];
  }
  return u;
}

Draws draw_seed(const Model& m, const hop::PsiGrid& g, bool adaptive, int round, double shift, int s, double redraw,
                double& choice_cpu, bool replay = false) {
  hop::SplitMix64 rng(0x5eed0000u + static_cast<std::uint64_t>(s)), flat_rng(0xf1a70000u + static_cast<std::uint64_t>(s)),
      coin(0xc0de0000u + static_cast<std::uint64_t>(s));
  const std::vector<double> ub = latents(m, rng, flat_rng, redraw, {}, coin);
  const std::vector<double> un = latents(m, rng, flat_rng, redraw, ub, coin);
  const std::vector<double> uc = latents(m, rng, flat_rng, redraw, ub, coin);
  Draws d;
  d.base = draw_batch(m, g, adaptive, round, 0, ub, choice_cpu);
  d.null = draw_batch(m, g, adaptive, round, 0, un, choice_cpu);
  d.cand = draw_batch(m, g, adaptive, round, shift, uc, choice_cpu);
  if (adaptive && replay) {
    std::vector<double> chosen = m.grid_d;
    for (const hop::RunRow& r : d.base) chosen[static_cast<std::size_t>(r.terrain)] = r.difficulty;
    d.replayed_null = draw_batch(m, g, false, round, 0, un, choice_cpu, &chosen);
    d.replayed_cand = draw_batch(m, g, false, round, shift, uc, choice_cpu, &chosen);
  }
  return d;
}

void study(const Model& m, const hop::PsiGrid& g, bool adaptive, int seeds, double shift, int round, double sim_cpu) {
  int power = 0, alarms = 0, covered = 0, cells = 0;
  double choice_cpu = 0;
  std::vector<double> widths, batch_medians;  // every baseline cell's width; each baseline's median
  auto differs = [&](const std::vector<double>& a, const std::vector<double>& b) {
    const double p = hop::psi_prob_greater(g, a, b);
    return p >= 0.975 || p <= 0.025;
  };
  for (int s = 0; s < seeds; ++s) {
    const Draws d = draw_seed(m, g, adaptive, round, shift, s, 1.0, choice_cpu);
    const Posteriors base = posteriors_of(m, g, d.base), null = posteriors_of(m, g, d.null),
                     cand = posteriors_of(m, g, d.cand);
    const std::size_t first = widths.size();
    for (const auto& [key, post] : base) {
      ++cells;
      power += differs(post, cand.at(key));
      alarms += differs(post, null.at(key));
      const hop::PsiSummary sum = hop::summarize_posterior(g, post);
      const bool closed = std::isfinite(sum.d50_low) && std::isfinite(sum.d50_high);
      widths.push_back(closed ? sum.d50_high - sum.d50_low : 1.5);
      const double truth = m.truth.at(key).d50;
      // an open end bounds nothing on its side
      covered += !(sum.d50_low > truth) && !(truth > sum.d50_high);
    }
    std::vector<double> mine(widths.begin() + static_cast<std::ptrdiff_t>(first), widths.end());
    std::sort(mine.begin(), mine.end());
    batch_medians.push_back(mine[mine.size() / 2]);
  }
  std::sort(widths.begin(), widths.end());
  std::sort(batch_medians.begin(), batch_medians.end());
  const double batch_choice = choice_cpu / (3.0 * seeds), share = static_cast<double>(power) / cells;
  const auto at = [&](double q) { return batch_medians[static_cast<std::size_t>(q * (batch_medians.size() - 1))]; };
  std::printf("%s,%.2f,%d,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.5f\n", adaptive ? "adaptive" : "grid", shift, seeds,
              cells, share, static_cast<double>(alarms) / cells, widths[widths.size() / 2], at(0.1), at(0.9),
              static_cast<double>(covered) / cells, batch_choice, share / (sim_cpu + batch_choice));
}

// compare's verdicts of a reading over the seeds: [0] the null's, [1] the candidate's
struct Tally {
  int rates[2] = {0, 0}, d50[2] = {0, 0}, either[2] = {0, 0};
  double agreeing[2] = {0, 0};
  void add(int k, const std::vector<hop::RunRow>& base, const std::vector<hop::RunRow>& other,
           hop::CompareReading reading, int s) {
    hop::BoundaryParams bp;
    bp.seed = 20260101 + static_cast<std::uint64_t>(s);
    const hop::BatchComparison c = hop::compare_runs(base, other, reading, 0.05, 0.02, 0.05, bp);
    rates[k] += c.rates.regression, d50[k] += c.d50.regression, either[k] += c.regression();
    agreeing[k] += static_cast<double>(hop::agreeing_terrains(base, other).size());
  }
};

// the share of runs whose outcome differs between two draws of the same runs
double changed_share(const std::vector<hop::RunRow>& a, const std::vector<hop::RunRow>& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += hop::is_fall(a[i]) != hop::is_fall(b[i]);
  return a.empty() ? 0.0 : static_cast<double>(n) / static_cast<double>(a.size());
}

void verdict_study(const Model& m, const hop::PsiGrid& g, bool adaptive, int seeds, double shift, int round,
                   double redraw, double sim_cpu) {
  struct Reading {
    const char* sampler;
    const char* name;
    hop::CompareReading how;
    bool replayed;  // the null and the candidate at the baseline's chosen difficulties
  };
  const std::vector<Reading> readings =
      adaptive ? std::vector<Reading>{{"adaptive", "adaptive", hop::CompareReading::adaptive, false},
                                      {"replayed", "adaptive", hop::CompareReading::adaptive, true}}
               : std::vector<Reading>{{"grid", "logistic", hop::CompareReading::logistic, false},
                                      {"grid", "posterior", hop::CompareReading::posterior, false}};
  std::vector<Tally> t(readings.size());
  std::vector<double> changed(readings.size(), 0.0);
  double choice_cpu = 0;
  for (int s = 0; s < seeds; ++s) {
    const Draws d = draw_seed(m, g, adaptive, round, shift, s, redraw, choice_cpu, adaptive);
    for (std::size_t k = 0; k < readings.size(); ++k) {
      const std::vector<hop::RunRow>& null = readings[k].replayed ? d.replayed_null : d.null;
      const std::vector<hop::RunRow>& cand = readings[k].replayed ? d.replayed_cand : d.cand;
      changed[k] += changed_share(d.base, null);
      t[k].add(0, d.base, null, readings[k].how, s);
      t[k].add(1, d.base, cand, readings[k].how, s);
    }
  }
  const double n = seeds;
  for (std::size_t k = 0; k < readings.size(); ++k) {
    // a batch's CPU seconds: the simulation's and its own choice (a replayed batch chooses nothing)
    const double cpu = sim_cpu + (readings[k].replayed ? 0.0 : choice_cpu / (3.0 * seeds));
    std::printf("%s,%s,%.2f,%d,%.2f,%.3f,%.1f,%.1f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.1f,%.5f\n", readings[k].sampler,
                readings[k].name, shift, seeds, redraw, changed[k] / n, t[k].agreeing[0] / n, t[k].agreeing[1] / n,
                t[k].rates[0] / n, t[k].d50[0] / n, t[k].either[0] / n, t[k].rates[1] / n, t[k].d50[1] / n,
                t[k].either[1] / n, cpu, t[k].either[1] / n / cpu);
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) {
      std::fprintf(stderr, "usage: hopbench_psi_power DIR [SEEDS] [SHIFT] [ROUND] [verdict [REDRAW]]\n");
      return 2;
    }
    const std::string dir = argv[1];
    const int seeds = argc > 2 ? std::atoi(argv[2]) : 50;
    const double shift = argc > 3 ? std::atof(argv[3]) : 0.1;
    const int round = argc > 4 ? std::atoi(argv[4]) : 12;
    const bool verdict = argc > 5 && std::string(argv[5]) == "verdict";
    const double redraw = argc > 6 ? std::atof(argv[6]) : 1.0;
    if (seeds < 1 || round < 1 || !std::isfinite(shift) || (argc > 5 && !verdict) || !(redraw > 0 && redraw <= 1)) {
      std::fprintf(stderr, "hopbench_psi_power: SEEDS and ROUND must be >= 1, SHIFT a number, the fifth word verdict, "
                           "REDRAW in (0, 1]\n");
      return 2;
    }
    const hop::PsiGrid g;
    const Model m = load_model(dir, g);
    const double sim_cpu = manifest_cpu_seconds(dir);
    if (verdict) {
      std::printf("sampler,reading,shift,seeds,redraw,null_changed,agreeing_null,agreeing_cand,null_rates,null_d50,null_either,"
                  "power_rates,power_d50,power_either,cpu_s,power_per_cpu_s\n");
      verdict_study(m, g, false, seeds, shift, round, redraw, sim_cpu);
      verdict_study(m, g, true, seeds, shift, round, redraw, sim_cpu);
      return 0;
    }
    std::printf("sampler,shift,seeds,cells,power,false_alarms,median_width,batch_median_p10,batch_median_p90,coverage,"
                "choice_cpu_s,power_per_cpu_s\n");
    study(m, g, false, seeds, shift, round, sim_cpu);
    study(m, g, true, seeds, shift, round, sim_cpu);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hopbench_psi_power: %s\n", e.what());
    return 2;
  }
  return 0;
}
