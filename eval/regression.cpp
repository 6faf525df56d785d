// regression.cpp: baseline vs candidate pairing, McNemar + Holm verdicts, CSV and table output.
#include "regression.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

#include "csv_columns.h"
#include "stats.h"
#include "summary.h"

namespace hop {

namespace {

using Key = std::tuple<int, std::string, std::string>;  // terrain, foot, variant

bool failed(const RunRow& r) { return is_fall(r) || is_sim_error(r); }

std::map<Key, const RunRow*> index_runs(const std::vector<RunRow>& runs, const char* which) {
  std::map<Key, const RunRow*> m;
  for (const RunRow& r : runs) {
    if (!m.emplace(Key{r.terrain, r.foot, r.variant}, &r).second)
      throw NotComparable(std::string(which) + " holds terrain " + std::to_string(r.terrain) + " " +
                          run_label(r.foot, r.variant) + " twice");
  }
  return m;
}

std::string key_text(const Key& k) {
  return "terrain " + std::to_string(std::get<0>(k)) + " " + run_label(std::get<1>(k), std::get<2>(k));
}

}  // namespace

RegressionReport compare_batches(const std::vector<RunRow>& baseline, const std::vector<RunRow>& candidate,
                                 double alpha, double margin) {
  auto base = index_runs(baseline, "baseline");
  auto cand = index_runs(candidate, "candidate");
  // the run sets must be the same
  for (const auto& [k, r] : base)
    if (!cand.count(k)) throw NotComparable(key_text(k) + " is in the baseline only");
  for (const auto& [k, r] : cand)
    if (!base.count(k)) throw NotComparable(key_text(k) + " is in the candidate only");
  for (const auto& [k, r] : base)
    if (cand[k]->terrain_class != r->terrain_class)
      throw NotComparable(key_text(k) + " is class " + r->terrain_class +
                          " in the baseline but " + cand[k]->terrain_class + " in the candidate");

  // (foot, variant) -> class -> row
  std::map<std::pair<std::string, std::string>, std::map<std::string, RegressionRow>> groups;
  for (const auto& [k, br] : base) {
    const RunRow& cr = *cand[k];
    auto& g = groups[{br->foot, br->variant}];
    for (const std::string& cls : {br->terrain_class, std::string("all")}) {
      RegressionRow& row = g[cls];
      row.foot = br->foot;
      row.variant = br->variant;
      row.terrain_class = cls;
      bool bf = failed(*br), cf = failed(cr);
      ++row.pairs;
      row.base_falls += bf;
      row.cand_falls += cf;
      row.base_only_falls += bf && !cf;
      row.cand_only_falls += cf && !bf;
    }
  }
  // p-values, then Holm within each class across the (foot, variant) rows
  std::map<std::string, std::vector<RegressionRow*>> by_class;
  for (auto& [fv, classes] : groups)
    for (auto& [cls, row] : classes) {
      row.base_fall_rate = static_cast<double>(row.base_falls) / row.pairs;
      row.cand_fall_rate = static_cast<double>(row.cand_falls) / row.pairs;
      row.p_exact = mcnemar_exact_p(row.base_only_falls, row.cand_only_falls);
      by_class[cls].push_back(&row);
    }
  RegressionReport rep;
  for (auto& [cls, rows] : by_class) {
    std::vector<double> p;
    for (RegressionRow* r : rows) p.push_back(r->p_exact);
    std::vector<double> adj = holm_adjust(p);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      RegressionRow& r = *rows[k];
      r.p_holm = adj[k];
      const double rise = r.cand_fall_rate - r.base_fall_rate;
      // a small tolerance so that a rise of exactly `margin` (e.g. 2 in 100) counts
      const double eps = 1e-12;
      if (r.p_holm < alpha && rise >= margin - eps) r.verdict = "regression";
      else if (r.p_holm < alpha && -rise >= margin - eps) r.verdict = "improvement";
      else r.verdict = "no_difference";
      if (cls == "all" && r.verdict == "regression") rep.regression = true;
    }
  }
  for (auto& [fv, classes] : groups)
    for (auto& [cls, row] : classes) rep.rows.push_back(row);
  std::stable_sort(rep.rows.begin(), rep.rows.end(), [](const RegressionRow& x, const RegressionRow& y) {
    if (x.foot != y.foot) return x.foot < y.foot;
    if (x.variant != y.variant) return x.variant < y.variant;
    return class_order(x.terrain_class, y.terrain_class);
  });
  return rep;
}

std::string format_regression_table(const RegressionReport& rep) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-14s %-9s %6s %10s %10s %9s %9s %9s %9s  %s\n", "label", "class", "pairs",
                "base_rate", "cand_rate", "base_only", "cand_only", "p_exact", "p_holm", "verdict");
  out += buf;
  for (const RegressionRow& r : rep.rows) {
    // the CSV cell formatter keeps numbers identical to the CSV (and locale independent)
    auto num = [](double v, int prec) {
      std::string s;
      csv_detail::append_real(s, v, prec, true, "table");
      return s.empty() ? std::string("-") : s;
    };
    std::snprintf(buf, sizeof buf, "%-14s %-9s %6d %10s %10s %9d %9d %9s %9s  %s\n",
                  run_label(r.foot, r.variant).c_str(), r.terrain_class.c_str(), r.pairs,
                  num(r.base_fall_rate, 4).c_str(), num(r.cand_fall_rate, 4).c_str(), r.base_only_falls, r.cand_only_falls,
                  num(r.p_exact, 6).c_str(), num(r.p_holm, 6).c_str(), r.verdict.c_str());
    out += buf;
  }
  out += rep.regression ? "REGRESSION\n" : "no regression\n";
  return out;
}

DetectableRise smallest_flaggable_rise(int pairs, int labels, double alpha, double margin) {
  DetectableRise d;
  // Holm's first step multiplies the smallest p by the number of rows
  for (int c = 1; c <= pairs; ++c)
    if (static_cast<double>(std::max(labels, 1)) * mcnemar_exact_p(0, c) < alpha) {
      d.falls = c;
      d.rise = std::max(static_cast<double>(c) / pairs, margin);
      return d;
    }
  return d;
}

std::string describe_detectable_rise(int pairs, int labels, double alpha, double margin) {
  constexpr double kUsefulRise = 0.25;
  const DetectableRise d = smallest_flaggable_rise(pairs, labels, alpha, margin);
  char buf[400];
  if (d.falls == 0) {
    std::snprintf(buf, sizeof buf,
                  "warning: with %d terrains per foot and variant no change of the fall rate can be flagged "
                  "(McNemar, Holm over %d at alpha %g): a comparison of such batches always says no regression; "
                  "run more terrains\n", pairs, labels, alpha);
  } else {
    std::snprintf(buf, sizeof buf,
                  "%sa comparison of batches like this can flag a fall-rate rise of %.1f points or more per foot "
                  "and variant (at least %d more falls of %d terrains; McNemar, Holm over %d at alpha %g): "
                  "smaller changes pass unseen%s\n",
                  d.rise > kUsefulRise ? "warning: " : "", 100 * d.rise, d.falls, pairs, labels, alpha,
                  d.rise > kUsefulRise ? "; run more terrains" : "");
  }
  return buf;
}

}  // namespace hop
