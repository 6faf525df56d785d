// summary.cpp: summary rows and paired comparisons of (foot, variant) labels.
#include "summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include "stats.h"

namespace hop {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::string kAll = "all";

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// running totals of one summary group
struct Acc {
  int runs = 0, falls = 0, sim_errors = 0, valid = 0;
  long long hops = 0, slips = 0, skids = 0, limited = 0, touches = 0, stops = 0, backward = 0;
  bool backward_known = true;  ///< every counted run knows its backward hops
  double distance = 0;
  double loaded_s = 0, excess_s = 0, infeasible_s = 0;  ///< s, the cone over the runs' loaded time
  bool cone_known = true;                               ///< every counted run knows its cone shares
  int distance_n = 0, chaotic = 0, chaotic_n = 0;
  std::vector<double> cvs, peaks;

  void add(const RunRow& r) {
    ++runs;
    if (is_sim_error(r)) {
      ++sim_errors;
      return;
    }
    ++valid;
    if (is_fall(r)) ++falls;
    hops += r.hops;
    slips += r.slip_events;
    skids += r.skid_events;
    stops += r.stop_stances;
    if (r.backward_hops >= 0) backward += r.backward_hops;
    else backward_known = false;
    limited += r.torque_limited_stances;
    touches += r.arm_touches;
    if (std::isfinite(r.distance_m)) distance += r.distance_m, ++distance_n;
    if (std::isfinite(r.stride_cv)) cvs.push_back(r.stride_cv);
    if (std::isfinite(r.peak_force_bw)) peaks.push_back(r.peak_force_bw);
    if (r.chaotic >= 0) chaotic += r.chaotic, ++chaotic_n;
    add_cone(r);
  }

  // time-weighted: each run's shares times its loaded time (a run without loaded time adds none)
  void add_cone(const RunRow& r) {
    if (!std::isfinite(r.loaded_s)) {
      cone_known = false;
      return;
    }
    loaded_s += r.loaded_s;
    if (r.loaded_s > 0) {
      excess_s += r.cone_excess_share * r.loaded_s;
      infeasible_s += r.cone_infeasible_share * r.loaded_s;
    }
  }
};

}  // namespace

std::string run_label(const std::string& foot, const std::string& variant) { return foot + "/" + variant; }
bool is_fall(const RunRow& r) { return is_fall(r.outcome); }
bool is_sim_error(const RunRow& r) { return r.outcome == Outcome::sim_error; }

bool class_order(const std::string& a, const std::string& b) {
  bool aa = a == kAll, ba = b == kAll;
  if (aa != ba) return ba;  // "all" last
  return a < b;
}

std::vector<SummaryRow> summarize(const std::vector<RunRow>& runs) {
  // (foot, variant) -> class -> totals
  std::map<std::pair<std::string, std::string>, std::map<std::string, Acc>> groups;
  for (const RunRow& r : runs) {
    auto& g = groups[{r.foot, r.variant}];
    g[r.terrain_class].add(r);
    g[kAll].add(r);
  }
  std::vector<SummaryRow> out;
  for (auto& [key, classes] : groups) {
    std::vector<std::string> names;
    for (auto& c : classes) names.push_back(c.first);
    std::sort(names.begin(), names.end(), class_order);
    for (const std::string& cls : names) {
      const Acc& a = classes[cls];
      SummaryRow s;
      s.foot = key.first;
      s.variant = key.second;
      s.terrain_class = cls;
      s.runs = a.runs;
      s.falls = a.falls;
      s.sim_errors = a.sim_errors;
      s.hops = static_cast<int>(a.hops);
      s.fall_rate = a.valid > 0 ? static_cast<double>(a.falls) / a.valid : kNaN;
      Interval ci = wilson_interval(a.falls, a.valid);
      s.fall_ci_low = ci.low;
      s.fall_ci_high = ci.high;
      const double hops = static_cast<double>(a.hops);
      s.slips_per_100_hops = a.hops > 0 ? 100.0 * a.slips / hops : kNaN;
      s.torque_limited_share = a.hops > 0 ? a.limited / hops : kNaN;
      s.arm_touches_per_100_hops = a.hops > 0 ? 100.0 * a.touches / hops : kNaN;
      s.mean_distance_m = a.distance_n > 0 ? a.distance / a.distance_n : kNaN;
      s.median_stride_cv = median(a.cvs);
      s.chaotic_share = a.chaotic_n > 0 ? static_cast<double>(a.chaotic) / a.chaotic_n : kNaN;
      // model health: touchdown skids, stances on the end of travel, the typical run's peak force
      s.skids_per_100_hops = a.hops > 0 ? 100.0 * a.skids / hops : kNaN;
      s.stop_stance_share = a.hops > 0 ? a.stops / hops : kNaN;
      s.peak_force_bw = median(a.peaks);
      // backward hops: unknown when a run of the group does not know its count
      s.backward_hops = a.backward_known ? static_cast<int>(a.backward) : -1;
      s.backward_hops_per_100_hops = a.backward_known && a.hops > 0 ? 100.0 * a.backward / hops : kNaN;
      // the cone at the ground: unknown when a run of the group does not know its loaded time
      const bool cone = a.cone_known && a.loaded_s > 0;
      s.cone_excess_share = cone ? a.excess_s / a.loaded_s : kNaN;
      s.cone_infeasible_share = cone ? a.infeasible_s / a.loaded_s : kNaN;
      out.push_back(s);
    }
  }
  return out;
}

namespace {

using Fell = std::map<std::string, std::map<int, bool>>;

// The pairs of labels compared (a < b): every pair while there are at most kAllPairsMaxLabels
// labels; beyond, each variant against the reference variant (the first) with the same foot, and
// the feet against each other within each variant, so that the rows grow linearly in the variants.
std::vector<std::pair<Fell::const_iterator, Fell::const_iterator>> compared_pairs(
    const Fell& fell, const std::vector<std::string>& variants, const std::set<std::string>& feet) {
  std::vector<std::pair<Fell::const_iterator, Fell::const_iterator>> pairs;
  if (fell.size() <= static_cast<std::size_t>(kAllPairsMaxLabels)) {
    for (auto ia = fell.begin(); ia != fell.end(); ++ia)
      for (auto ib = std::next(ia); ib != fell.end(); ++ib) pairs.emplace_back(ia, ib);
    return pairs;
  }
  std::set<std::pair<std::string, std::string>> chosen;
  auto add = [&](const std::string& x, const std::string& y) {
    if (x != y && fell.count(x) && fell.count(y)) chosen.insert(x < y ? std::make_pair(x, y) : std::make_pair(y, x));
  };
  for (const std::string& f : feet)
    for (std::size_t v = 1; v < variants.size(); ++v) add(run_label(f, variants[0]), run_label(f, variants[v]));
  for (const std::string& v : variants)
    for (auto fa = feet.begin(); fa != feet.end(); ++fa)
      for (auto fb = std::next(fa); fb != feet.end(); ++fb) add(run_label(*fa, v), run_label(*fb, v));
  for (const auto& [a, b] : chosen) pairs.emplace_back(fell.find(a), fell.find(b));
  return pairs;
}

}  // namespace

std::vector<ComparisonRow> compare_pairs(const std::vector<RunRow>& runs, double alpha) {
  // label -> terrain -> fell?, and terrain -> class
  Fell fell;
  std::map<int, std::string> terrain_class;
  std::set<std::string> classes, feet;
  std::vector<std::string> variants;  // in order of first appearance (config order)
  std::set<std::string> seen_variants;
  std::map<std::string, std::pair<std::string, std::string>> parts;  // label -> (foot, variant)
  for (const RunRow& r : runs) {
    const std::string label = run_label(r.foot, r.variant);
    parts.emplace(label, std::make_pair(r.foot, r.variant));
    std::map<int, bool>& f = fell[label];
    terrain_class[r.terrain] = r.terrain_class;
    classes.insert(r.terrain_class);
    feet.insert(r.foot);
    if (seen_variants.insert(r.variant).second) variants.push_back(r.variant);
    if (!is_sim_error(r)) f[r.terrain] = is_fall(r);
  }
  std::vector<std::string> class_list(classes.begin(), classes.end());
  class_list.push_back(kAll);
  const auto pairs = compared_pairs(fell, variants, feet);

  std::vector<ComparisonRow> out;
  for (const std::string& cls : class_list) {
    std::vector<ComparisonRow> family;
    for (const auto& [ia, ib] : pairs) {
      ComparisonRow c;
      c.a = ia->first;
      c.b = ib->first;
      std::tie(c.a_foot, c.a_variant) = parts[c.a];
      std::tie(c.b_foot, c.b_variant) = parts[c.b];
      c.terrain_class = cls;
      // 2x2 table over terrains where both ran without sim_error
      for (const auto& [terrain, a_fell] : ia->second) {
        if (cls != kAll && terrain_class[terrain] != cls) continue;
        auto jb = ib->second.find(terrain);
        if (jb == ib->second.end()) continue;
        bool b_fell = jb->second;
        ++c.pairs;
        if (a_fell && b_fell) ++c.both_fall;
        else if (a_fell) ++c.a_only_falls;
        else if (b_fell) ++c.b_only_falls;
        else ++c.neither;
      }
      c.p_exact = mcnemar_exact_p(c.a_only_falls, c.b_only_falls);
      family.push_back(c);
    }
    // Holm within the class
    std::vector<double> p;
    for (const ComparisonRow& c : family) p.push_back(c.p_exact);
    std::vector<double> adj = holm_adjust(p);
    for (std::size_t k = 0; k < family.size(); ++k) {
      ComparisonRow& c = family[k];
      c.p_holm = adj[k];
      if (c.p_holm < alpha && c.a_only_falls != c.b_only_falls)
        c.verdict = c.a_only_falls < c.b_only_falls ? "a_better" : "b_better";
      else
        c.verdict = "no_difference";
      out.push_back(c);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const ComparisonRow& x, const ComparisonRow& y) {
    if (x.a != y.a) return x.a < y.a;
    if (x.b != y.b) return x.b < y.b;
    return class_order(x.terrain_class, y.terrain_class);
  });
  return out;
}

}  // namespace hop
