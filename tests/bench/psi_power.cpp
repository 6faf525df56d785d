// psi_power.cpp: hopbench_psi_power DIR [SEEDS] [SHIFT] [ROUND] — the power per CPU second of the
// two samplers (batch.sampler grid and adaptive) on the model of a finished grid batch.
//
// The model: each (foot, variant, class) cell of DIR/runs.csv outside flat falls as the posterior
// fit of its own runs says (eval/psi.h: d50, slope, lapse), on DIR's terrains (their classes in index
// order). Per seed and sampler it draws three batches of the same size as DIR: a baseline, a re-run of
// the same model (null) and a candidate whose every d50 is SHIFT lower (default 0.1). The grid sampler
// runs each terrain at DIR's own difficulty; the adaptive one chooses them in rounds of ROUND terrains
// (default 12) by psi_choose from the draws so far, as an adaptive batch does. Each cell's d50 of two
// batches is "different" when the 95 % credible interval of the difference excludes 0
// (psi_prob_greater), the same method for both samplers. It prints per sampler: power (share of
// cells x seeds where baseline and candidate differ), false alarms (baseline and null differ), the
// median 95 % interval width of the baselines (open: 1.5) and the 10 % and 90 % quantiles of each
// baseline's own median over its cells, how often the interval (an open end unbounded) covers the true d50, the
// choice's CPU seconds per batch, and power per CPU second with DIR's manifest cpu_seconds as the
// simulation's cost. docs/evaluation.md ("Adaptive sampling") quotes it.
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
#include "eval/summary.h"
#include "util/rng.h"

namespace {

using hop::Trial;

struct Curve {
  double d50, slope, lapse;
  double p(double d) const { return 0.5 * lapse + (1 - lapse) / (1 + std::exp(-slope * (d - d50))); }
};

// the model of DIR: terrain classes and grid difficulties in index order, each class's designs
struct Model {
  std::vector<std::string> cls;
  std::vector<double> grid_d;
  std::map<std::string, std::vector<std::string>> designs;      // class -> labels
  std::map<std::pair<std::string, std::string>, Curve> truth;  // (class, label) -> curve
};

using Posteriors = std::map<std::pair<std::string, std::string>, std::vector<double>>;

Model load_model(const std::string& dir, const hop::PsiGrid& g) {
  Model m;
  std::map<std::pair<std::string, std::string>, std::vector<Trial>> trials;
  for (const hop::RunRow& r : hop::read_runs_csv(dir + "/runs.csv")) {
    if (r.terrain >= static_cast<int>(m.cls.size())) m.cls.resize(r.terrain + 1), m.grid_d.resize(r.terrain + 1);
    m.cls[r.terrain] = r.terrain_class, m.grid_d[r.terrain] = r.difficulty;
    if (r.terrain_class == "flat" || hop::is_sim_error(r)) continue;
    trials[{r.terrain_class, hop::run_label(r.foot, r.variant)}].push_back({r.difficulty, hop::is_fall(r)});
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
  return m;
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// one batch of the model (every d50 moved by -shift) with the grid's or the adaptive difficulties;
// returns each cell's posterior, adds the choice's CPU seconds
Posteriors draw_batch(const Model& m, const hop::PsiGrid& g, bool adaptive, int round, double shift,
                      hop::SplitMix64& rng, double& choice_cpu) {
  std::map<std::pair<std::string, std::string>, std::vector<Trial>> trials;
  auto posterior = [&](const std::string& c, const std::string& label) {
    return hop::psi_posterior(g, hop::aggregate_levels(trials[{c, label}]));
  };
  const int n = static_cast<int>(m.cls.size());
  for (int first = 0; first < n; first += round) {
    const int last = std::min(n, first + round);
    std::vector<double> d(m.grid_d.begin() + first, m.grid_d.begin() + last);
    if (adaptive) {
      const double t0 = cpu_seconds();
      for (const auto& [c, labels] : m.designs) {
        std::vector<int> idx;
        for (int i = first; i < last; ++i)
          if (m.cls[i] == c) idx.push_back(i - first);
        if (idx.empty()) continue;
        std::vector<std::vector<double>> post;
        for (const std::string& l : labels) post.push_back(posterior(c, l));
        const std::vector<double> pick = hop::psi_choose(g, post, static_cast<int>(idx.size()));
        for (std::size_t k = 0; k < idx.size(); ++k) d[idx[k]] = pick[k];
      }
      choice_cpu += cpu_seconds() - t0;
    }
    for (int i = first; i < last; ++i) {
      const auto it = m.designs.find(m.cls[i]);
      if (it == m.designs.end()) continue;
      for (const std::string& l : it->second) {
        Curve c = m.truth.at({m.cls[i], l});
        c.d50 -= shift;
        trials[{m.cls[i], l}].push_back({d[i - first], rng.uniform() < c.p(d[i - first])});
      }
    }
  }
  Posteriors out;
  for (const auto& [c, labels] : m.designs)
    for (const std::string& l : labels) out[{c, l}] = posterior(c, l);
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

void study(const Model& m, const hop::PsiGrid& g, bool adaptive, int seeds, double shift, int round, double sim_cpu) {
  int power = 0, alarms = 0, covered = 0, cells = 0;
  double choice_cpu = 0;
  std::vector<double> widths, batch_medians;  // every baseline cell's width; each baseline's median
  auto differs = [&](const std::vector<double>& a, const std::vector<double>& b) {
    const double p = hop::psi_prob_greater(g, a, b);
    return p >= 0.975 || p <= 0.025;
  };
  for (int s = 0; s < seeds; ++s) {
    hop::SplitMix64 rng(0x5eed0000u + static_cast<std::uint64_t>(s));
    const Posteriors base = draw_batch(m, g, adaptive, round, 0, rng, choice_cpu);
    const Posteriors null = draw_batch(m, g, adaptive, round, 0, rng, choice_cpu);
    const Posteriors cand = draw_batch(m, g, adaptive, round, shift, rng, choice_cpu);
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

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) {
      std::fprintf(stderr, "usage: hopbench_psi_power DIR [SEEDS] [SHIFT] [ROUND]\n");
      return 2;
    }
    const std::string dir = argv[1];
    const int seeds = argc > 2 ? std::atoi(argv[2]) : 50;
    const double shift = argc > 3 ? std::atof(argv[3]) : 0.1;
    const int round = argc > 4 ? std::atoi(argv[4]) : 12;
    if (seeds < 1 || round < 1 || !std::isfinite(shift)) {
      std::fprintf(stderr, "hopbench_psi_power: SEEDS and ROUND must be >= 1, SHIFT a number\n");
      return 2;
    }
    const hop::PsiGrid g;
    const Model m = load_model(dir, g);
    const double sim_cpu = manifest_cpu_seconds(dir);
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
