// regression_adaptive.cpp: compare of batches whose terrains differ — the terrains both ran alike,
// and the d50 difference from two independent posteriors with Holm across designs.
#include "regression_adaptive.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "psi.h"
#include "stats.h"
#include "summary.h"

namespace hop {

const std::string kUnpairedNote = "unpaired";

namespace {

using Group = std::tuple<std::string, std::string, std::string>;  // foot, variant, class

// the (foot, variant) designs of a batch, and its runs by (terrain, foot, variant)
struct BatchRuns {
  std::set<std::pair<std::string, std::string>> designs;
  std::map<std::tuple<int, std::string, std::string>, const RunRow*> runs;
};

BatchRuns index_batch(const std::vector<RunRow>& rows, const char* which) {
  BatchRuns b;
  for (const RunRow& r : rows) {
    b.designs.insert({r.foot, r.variant});
    if (!b.runs.emplace(std::make_tuple(r.terrain, r.foot, r.variant), &r).second)
      throw NotComparable(std::string(which) + " holds terrain " + std::to_string(r.terrain) + " " +
                          run_label(r.foot, r.variant) + " twice");
  }
  return b;
}

// the trials of each (foot, variant, class) of a batch: not sim_error, known difficulty (terrains
// read from files have none)
std::map<Group, std::vector<Trial>> trials_of(const std::vector<RunRow>& rows) {
  std::map<Group, std::vector<Trial>> t;
  for (const RunRow& r : rows)
    if (std::isfinite(r.difficulty) && !is_sim_error(r))
      t[{r.foot, r.variant, r.terrain_class}].push_back({r.difficulty, is_fall(r)});
  return t;
}

}  // namespace

std::set<int> agreeing_terrains(const std::vector<RunRow>& baseline, const std::vector<RunRow>& candidate) {
  const BatchRuns base = index_batch(baseline, "baseline"), cand = index_batch(candidate, "candidate");
  if (base.designs != cand.designs)
    throw NotComparable("the batches ran other (foot, variant) designs");
  std::set<int> terrains, differ;
  for (const auto& [k, b] : base.runs) {
    auto it = cand.runs.find(k);
    const bool alike = it != cand.runs.end() && it->second->terrain_class == b->terrain_class &&
                       (it->second->difficulty == b->difficulty ||
                        (std::isnan(it->second->difficulty) && std::isnan(b->difficulty)));
    (alike ? terrains : differ).insert(std::get<0>(k));
  }
  for (const auto& [k, c] : cand.runs)
    if (!base.runs.count(k)) differ.insert(std::get<0>(k));
  for (int t : differ) terrains.erase(t);
  return terrains;
}

std::vector<RunRow> runs_on_terrains(const std::vector<RunRow>& runs, const std::set<int>& terrains) {
  std::vector<RunRow> out;
  for (const RunRow& r : runs)
    if (terrains.count(r.terrain)) out.push_back(r);
  return out;
}

BoundaryRegressionReport compare_boundaries_unpaired(const std::vector<RunRow>& baseline,
                                                     const std::vector<RunRow>& candidate, const std::set<int>& agree,
                                                     double margin_d, double alpha) {
  static const PsiGrid grid;  // the default grid, as boundaries.csv of an adaptive batch
  const auto base = trials_of(baseline), cand = trials_of(candidate);
  std::map<Group, int> pairs;
  const BatchRuns cruns = index_batch(candidate, "candidate");
  for (const RunRow& b : baseline) {
    auto it = cruns.runs.find({b.terrain, b.foot, b.variant});
    if (agree.count(b.terrain) && it != cruns.runs.end() && !is_sim_error(b) && !is_sim_error(*it->second))
      ++pairs[{b.foot, b.variant, b.terrain_class}];
  }
  std::set<Group> groups;
  for (const auto* side : {&base, &cand})
    for (const auto& [g, t] : *side) groups.insert(g);
  BoundaryRegressionReport rep;
  std::vector<std::size_t> tested;  // rows with a tail: one Holm family, the whole batch
  std::vector<double> p;
  for (const Group& g : groups) {
    BoundaryRegressionRow row;
    std::tie(row.foot, row.variant, row.terrain_class) = g;
    row.pairs = pairs.count(g) ? pairs.at(g) : 0;
    const std::vector<Trial> none;
    const std::vector<Trial>& tb = base.count(g) ? base.at(g) : none;
    const std::vector<Trial>& tc = cand.count(g) ? cand.at(g) : none;
    std::vector<double> mb, mc;  // the d50 marginals of the same posteriors
    const BoundaryRow fb = psi_boundary(grid, tb, &mb), fc = psi_boundary(grid, tc, &mc);
    row.base_d50 = fb.d50, row.cand_d50 = fc.d50;
    if (std::isnan(fb.d50) && !fb.note.empty()) row.note += "base_" + fb.note + ";";
    if (std::isnan(fc.d50) && !fc.note.empty()) row.note += "cand_" + fc.note + ";";
    row.note += kUnpairedNote;
    if (std::isfinite(fb.d50) && std::isfinite(fc.d50)) {
      const PsiDifference d = psi_difference(grid, mb, mc);
      row.diff = fc.d50 - fb.d50;
      row.diff_low = d.low, row.diff_high = d.high;
      tested.push_back(rep.rows.size());
      p.push_back(d.tail);
    } else {
      p.push_back(NAN);
    }
    rep.rows.push_back(std::move(row));
  }
  std::vector<double> q;
  for (std::size_t i : tested) q.push_back(p[i]);
  const std::vector<double> adj = holm_adjust(q);
  for (std::size_t k = 0; k < tested.size(); ++k) {
    BoundaryRegressionRow& r = rep.rows[tested[k]];
    r.p_holm = adj[k];
    r.verdict = r.p_holm < alpha && r.diff < -margin_d  ? "regression"
                : r.p_holm < alpha && r.diff > margin_d ? "improvement"
                                                        : "no_difference";
    rep.regression = rep.regression || r.verdict == "regression";
  }
  std::stable_sort(rep.rows.begin(), rep.rows.end(), [](const BoundaryRegressionRow& x, const BoundaryRegressionRow& y) {
    if (x.foot != y.foot) return x.foot < y.foot;
    if (x.variant != y.variant) return x.variant < y.variant;
    return class_order(x.terrain_class, y.terrain_class);
  });
  return rep;
}

BatchComparison compare_runs(const std::vector<RunRow>& baseline, const std::vector<RunRow>& candidate,
                             CompareReading reading, double alpha, double margin, double margin_d,
                             const BoundaryParams& bp) {
  BatchComparison c;
  switch (reading) {
    case CompareReading::adaptive:
      c.agree = agreeing_terrains(baseline, candidate);
      c.rates = compare_batches(runs_on_terrains(baseline, c.agree), runs_on_terrains(candidate, c.agree), alpha,
                                margin);
      c.d50 = compare_boundaries_unpaired(baseline, candidate, c.agree, margin_d, alpha);
      break;
    case CompareReading::posterior:
      c.agree = agreeing_terrains(baseline, candidate);
      c.rates = compare_batches(baseline, candidate, alpha, margin);
      c.d50 = compare_boundaries_unpaired(baseline, candidate, c.agree, margin_d, alpha);
      break;
    case CompareReading::logistic:
      c.rates = compare_batches(baseline, candidate, alpha, margin);
      c.d50 = compare_boundaries(baseline, candidate, margin_d, bp);  // failure boundaries: d50 against difficulty
      break;
  }
  return c;
}

}  // namespace hop
