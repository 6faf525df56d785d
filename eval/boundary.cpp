// boundary.cpp: logistic fits of falls against difficulty (IRLS), profile-likelihood intervals of
// d50, paired terrain bootstraps, and the CSV tables of boundaries, comparisons and regressions.
#include "boundary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

#include <Eigen/Dense>

#include "boundary_bootstrap.h"
#include "csv_columns.h"
#include "regression.h"
#include "summary.h"

namespace hop {

using namespace boundary_detail;

// the notes a fit gives instead of a number (docs/evaluation.md)
const std::vector<std::string> kFitNotes = {"unknown_difficulty", "too_few_runs", "no_falls", "all_falls",
                                            "no_spread", "separation", "not_converged", "not_increasing"};
const std::string kBootstrapNote = "bootstrap_degenerate";

namespace {

constexpr int kMaxNewton = 100;       // Newton converges in < 10 steps on data with a finite maximum
constexpr double kLoglikTolerance = 1e-12;  // relative rounding of a log-likelihood sum
constexpr double kProfileStep = 0.025;  // difficulty step of the interval bracketing
const std::string kFileClass = "file";  // terrains read from files: no difficulty

// --- the likelihood ---

// log(1 + e^x) without overflow
double softplus(double x) { return x > 0 ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x)); }

double sigmoid(double x) {
  if (x >= 0) return 1.0 / (1.0 + std::exp(-x));
  const double e = std::exp(x);
  return e / (1.0 + e);
}

// binomial log-likelihood of logit p = a0 + a1 (d - c), without the constant binomial coefficients:
// k log p + (n - k) log(1 - p) = k eta - n softplus(eta)
double loglik(const std::vector<DoseLevel>& lv, double a0, double a1, double c) {
  double ll = 0;
  for (const DoseLevel& l : lv) {
    const double eta = a0 + a1 * (l.d - c);
    ll += l.k * eta - l.n * softplus(eta);
  }
  return ll;
}

// True when one difficulty splits the falls from the non-falls, with at most the level at the split
// holding both (complete or quasi-complete separation, either direction): the likelihood then keeps
// growing as |b1| goes to infinity and has no maximum, so any fitted number would be made up.
bool separated(const std::vector<DoseLevel>& lv) {
  const double inf = std::numeric_limits<double>::infinity();
  double min_fall = inf, max_fall = -inf, min_ok = inf, max_ok = -inf;
  for (const DoseLevel& l : lv) {
    if (l.n <= 0) continue;
    if (l.k > 0) min_fall = std::min(min_fall, l.d), max_fall = std::max(max_fall, l.d);
    if (l.n - l.k > 0) min_ok = std::min(min_ok, l.d), max_ok = std::max(max_ok, l.d);
  }
  return min_fall >= max_ok || max_fall <= min_ok;
}

// the note of data that cannot be fitted, checked in this order; "" when they can
std::string degenerate_note(const std::vector<DoseLevel>& lv, const LogisticFit& totals, int min_runs) {
  int distinct = 0;
  for (const DoseLevel& l : lv) distinct += l.n > 0;
  if (totals.runs < min_runs) return "too_few_runs";
  if (totals.falls <= 0) return "no_falls";
  if (totals.falls >= totals.runs) return "all_falls";
  if (distinct < 2) return "no_spread";
  if (separated(lv)) return "separation";
  return "";
}

// Newton on the centred model logit p = a0 + a1 x, x = d - c (centring keeps the 2x2 system well
// conditioned; Newton itself is affine invariant). Returns false when the Hessian is singular.
bool irls(const std::vector<DoseLevel>& lv, double c, Eigen::Vector2d& a, double& ll, int& iterations) {
  ll = loglik(lv, a[0], a[1], c);
  for (iterations = 0; iterations < kMaxNewton;) {
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    Eigen::Matrix2d h = Eigen::Matrix2d::Zero();
    for (const DoseLevel& l : lv) {
      const double x = l.d - c, pr = sigmoid(a[0] + a[1] * x);
      const double w = l.n * pr * (1 - pr), r = l.k - l.n * pr;
      g += r * Eigen::Vector2d(1, x);
      h(0, 0) += w, h(0, 1) += w * x, h(1, 1) += w * x * x;
    }
    h(1, 0) = h(0, 1);
    Eigen::LLT<Eigen::Matrix2d> llt(h);
    if (llt.info() != Eigen::Success) return false;
    const Eigen::Vector2d step = llt.solve(g);
    ++iterations;
    const bool small = step.cwiseAbs().maxCoeff() < 1e-10 * (1 + a.cwiseAbs().maxCoeff());
    // the log-likelihood is concave, so a short enough step along the Newton direction gains
    // unless a is already its maximum to rounding; near the maximum the gain of a Newton step is
    // below the rounding of the sum, hence the tolerance
    bool moved = false;
    for (double t = 1; t > 0x1.0p-60 && !moved; t *= 0.5) {
      const Eigen::Vector2d next = a + t * step;
      const double ll_next = loglik(lv, next[0], next[1], c);
      if (ll_next >= ll - kLoglikTolerance * (1 + std::abs(ll))) a = next, ll = ll_next, moved = true;
    }
    if (small || !moved) return true;
  }
  return false;
}

// --- the profile interval ---

// The d50 nearest the fit on one side (dir -1 low, +1 high) where the profile deviance reaches chi2;
// NaN when it does not within the search range.
double interval_end(const std::vector<DoseLevel>& lv, const LogisticFit& fit, const BoundaryParams& p, int dir) {
  const double far_end = dir < 0 ? p.search_low : p.search_high;
  const double near_end = dir < 0 ? p.search_high : p.search_low;
  if ((fit.d50 - far_end) * dir >= 0) return kNaN;  // d50 itself is beyond the range on this side
  double s = fit.b1;
  auto rises = [&](double theta) { return d50_profile_deviance(lv, fit, theta, s) >= p.profile_chi2; };
  // bisection between a d50 below the threshold and one at or above it
  auto bisect = [&](double inside, double outside) {
    for (int k = 0; k < 100 && std::abs(outside - inside) > 1e-9; ++k) {
      const double mid = 0.5 * (inside + outside);
      (rises(mid) ? outside : inside) = mid;
    }
    return 0.5 * (inside + outside);
  };
  double inside = fit.d50, theta = fit.d50;
  if ((fit.d50 - near_end) * dir < 0) {  // d50 beyond the other end: the steps begin at that end
    theta = near_end;
    if (rises(theta)) return bisect(inside, theta);
    inside = theta;
  }
  // step outwards from the fit so that the crossing found is the one nearest to it
  while (theta != far_end) {
    theta = dir < 0 ? std::max(far_end, theta - kProfileStep) : std::min(far_end, theta + kProfileStep);
    if (rises(theta)) return bisect(inside, theta);
    inside = theta;
  }
  return kNaN;
}

// --- grouping runs ---

bool same(double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); }

// the classes that have a boundary: not "file", and some run with a known difficulty
std::set<std::string> boundary_classes(const std::vector<RunRow>& runs) {
  std::set<std::string> classes;
  for (const RunRow& r : runs)
    if (r.terrain_class != kFileClass && std::isfinite(r.difficulty)) classes.insert(r.terrain_class);
  return classes;
}

Trial trial_of(const RunRow& r) { return {r.difficulty, is_fall(r)}; }

// a run that can enter a paired fit
bool pairable(const RunRow& r) { return !is_sim_error(r) && std::isfinite(r.difficulty); }

// rows by foot, variant, then class (class_order)
template <class Row>
bool foot_variant_class_order(const Row& x, const Row& y) {
  if (x.foot != y.foot) return x.foot < y.foot;
  if (x.variant != y.variant) return x.variant < y.variant;
  return class_order(x.terrain_class, y.terrain_class);
}

using RunKey = std::tuple<int, std::string, std::string>;  // terrain, foot, variant

std::string key_text(const RunKey& k) {
  return "terrain " + std::to_string(std::get<0>(k)) + " " + run_label(std::get<1>(k), std::get<2>(k));
}

// one label's runs that can enter a paired fit: class -> terrain -> trial
struct LabelRuns {
  std::string foot, variant;
  std::map<std::string, TrialsByTerrain> by_class;
};

// by label text (the order of a < b); a (terrain, foot, variant) twice is an error
std::map<std::string, LabelRuns> index_labels(const std::vector<RunRow>& runs) {
  std::map<std::string, LabelRuns> labels;
  std::set<RunKey> seen;
  for (const RunRow& r : runs) {
    const RunKey key{r.terrain, r.foot, r.variant};
    if (!seen.insert(key).second) throw std::invalid_argument("compare_d50: " + key_text(key) + " twice");
    if (r.terrain_class == kFileClass || !pairable(r)) continue;
    LabelRuns& l = labels[run_label(r.foot, r.variant)];
    l.foot = r.foot, l.variant = r.variant;
    l.by_class[r.terrain_class][r.terrain] = trial_of(r);
  }
  return labels;
}

// the terrains that both labels ran, in terrain order
std::vector<Pair> paired_terrains(const TrialsByTerrain& a, const TrialsByTerrain& b) {
  std::vector<Pair> pairs;
  for (const auto& [terrain, ta] : a) {
    auto tb = b.find(terrain);
    if (tb != b.end()) pairs.push_back({ta, tb->second});
  }
  return pairs;
}

// baseline and candidate runs by (terrain, foot, variant); NotComparable unless both batches hold
// the same runs on the same terrains (index, class, difficulty)
std::map<RunKey, std::pair<const RunRow*, const RunRow*>> pair_batches(const std::vector<RunRow>& baseline,
                                                                        const std::vector<RunRow>& candidate) {
  std::map<RunKey, std::pair<const RunRow*, const RunRow*>> m;
  for (const RunRow& r : baseline)
    if (!m.emplace(RunKey{r.terrain, r.foot, r.variant}, std::make_pair(&r, nullptr)).second)
      throw NotComparable("baseline holds " + key_text(RunKey{r.terrain, r.foot, r.variant}) + " twice");
  for (const RunRow& r : candidate) {
    const RunKey k{r.terrain, r.foot, r.variant};
    auto it = m.find(k);
    if (it == m.end()) throw NotComparable(key_text(k) + " is in the candidate only");
    if (it->second.second) throw NotComparable("candidate holds " + key_text(k) + " twice");
    const RunRow& b = *it->second.first;
    if (r.terrain_class != b.terrain_class || !same(r.difficulty, b.difficulty))
      throw NotComparable(key_text(k) + " has class/difficulty " + b.terrain_class + "/" +
                          std::to_string(b.difficulty) + " in the baseline but " + r.terrain_class + "/" +
                          std::to_string(r.difficulty) + " in the candidate");
    it->second.second = &r;
  }
  for (const auto& [k, runs] : m)
    if (!runs.second) throw NotComparable(key_text(k) + " is in the baseline only");
  return m;
}

// regression: the boundary moved to easier terrain by more than the margin, and surely so
std::string regression_verdict(const BoundaryRegressionRow& r, double margin_d) {
  if (!std::isfinite(r.diff_low) || !std::isfinite(r.diff_high)) return "";
  if (r.diff < -margin_d && r.diff_high < 0) return "regression";
  if (r.diff > margin_d && r.diff_low > 0) return "improvement";
  return "no_difference";
}

}  // namespace

// --- fits ---

std::vector<DoseLevel> aggregate_levels(const std::vector<Trial>& trials) {
  std::unordered_map<double, std::size_t> index;
  std::vector<DoseLevel> lv;
  for (const Trial& t : trials) {
    if (!std::isfinite(t.difficulty)) continue;
    const double d = t.difficulty + 0.0;  // -0 and +0 are one level
    auto it = index.emplace(d, lv.size());
    if (it.second) lv.push_back({d, 0, 0});
    DoseLevel& l = lv[it.first->second];
    l.n += 1;
    l.k += t.fall ? 1 : 0;
  }
  std::sort(lv.begin(), lv.end(), [](const DoseLevel& x, const DoseLevel& y) { return x.d < y.d; });
  return lv;
}

LogisticFit fit_logistic(const std::vector<DoseLevel>& levels, const BoundaryParams& p) {
  LogisticFit f;
  double sum_nd = 0;
  for (const DoseLevel& l : levels) f.runs += l.n, f.falls += l.k, sum_nd += l.n * l.d;
  f.note = degenerate_note(levels, f, p.min_runs);
  if (!f.note.empty()) return f;

  // always the same start (the fall share, no slope), so that the fit is a function of the data
  // alone: a bootstrap replicate identical for both designs gives a difference of exactly 0
  const double c = sum_nd / f.runs;
  Eigen::Vector2d a(std::log(f.falls / (f.runs - f.falls)), 0);
  double ll = 0;
  if (!irls(levels, c, a, ll, f.iterations)) {
    f.note = "not_converged";  // not seen on data without separation; reported rather than guessed
    return f;
  }
  f.converged = true;
  f.b1 = a[1];
  f.b0 = a[0] - a[1] * c;
  f.loglik = ll;
  if (!(f.b1 > 0)) {
    f.note = "not_increasing";  // falls do not grow with difficulty: no failure boundary
    return f;
  }
  f.d50 = c - a[0] / a[1];
  return f;
}

double d50_profile_deviance(const std::vector<DoseLevel>& levels, const LogisticFit& fit, double theta, double& s) {
  // maximise l(s) = sum k s x - n softplus(s x), x = d - theta: concave in s, one Newton search
  auto ll_at = [&](double v) { return loglik(levels, 0, v, theta); };
  double ll = ll_at(s);
  for (int it = 0; it < kMaxNewton; ++it) {
    double g = 0, h = 0;
    for (const DoseLevel& l : levels) {
      const double x = l.d - theta, pr = sigmoid(s * x);
      g += x * (l.k - l.n * pr);
      h += l.n * pr * (1 - pr) * x * x;
    }
    if (!(h > 0)) break;  // every level at theta, or the curve saturated: no better s to find
    const double step = g / h;
    bool moved = false;
    for (double t = 1; t > 0x1.0p-60 && !moved; t *= 0.5) {  // step halving, as in irls
      const double ll_next = ll_at(s + t * step);
      if (ll_next >= ll - kLoglikTolerance * (1 + std::abs(ll))) s += t * step, ll = ll_next, moved = true;
    }
    if (!moved || std::abs(step) < 1e-12 * (1 + std::abs(s))) break;
  }
  return 2 * (fit.loglik - ll);
}

D50Interval d50_profile_interval(const std::vector<DoseLevel>& levels, const LogisticFit& fit,
                                 const BoundaryParams& p) {
  D50Interval ci;
  if (!std::isfinite(fit.d50)) return ci;
  ci.low = interval_end(levels, fit, p, -1);
  ci.high = interval_end(levels, fit, p, +1);
  return ci;
}

BoundaryRow fit_boundary(const std::vector<Trial>& trials, const BoundaryParams& p) {
  BoundaryRow row;
  const std::vector<DoseLevel> lv = aggregate_levels(trials);
  if (lv.empty() && !trials.empty()) {
    row.note = "unknown_difficulty";
    return row;
  }
  const LogisticFit f = fit_logistic(lv, p);
  row.runs = static_cast<int>(f.runs);
  row.falls = static_cast<int>(f.falls);
  if (f.converged) row.slope = f.b1;  // also for not_increasing: a real fitted number
  if (!f.note.empty()) {
    row.note = f.note;
    return row;
  }
  row.d50 = f.d50;
  const D50Interval ci = d50_profile_interval(lv, f, p);
  row.d50_low = ci.low;
  row.d50_high = ci.high;
  if (f.d50 < 0 || f.d50 > 1) add_note(row.note, "outside_range");
  if (std::isnan(ci.low) || std::isnan(ci.high)) add_note(row.note, "open_interval");
  return row;
}

std::vector<BoundaryRow> compute_boundaries(const std::vector<RunRow>& runs, const BoundaryParams& p) {
  return compute_boundaries_by(runs, [&p](const std::vector<Trial>& t) { return fit_boundary(t, p); });
}

std::vector<BoundaryRow> compute_boundaries_by(const std::vector<RunRow>& runs,
                                               const std::function<BoundaryRow(const std::vector<Trial>&)>& fit) {
  const std::set<std::string> classes = boundary_classes(runs);
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<Trial>> groups;
  for (const RunRow& r : runs) {
    if (!classes.count(r.terrain_class)) continue;
    std::vector<Trial>& g = groups[{r.foot, r.variant, r.terrain_class}];
    if (!is_sim_error(r)) g.push_back(trial_of(r));  // a group of sim_errors only still gets its row
  }
  std::vector<BoundaryRow> out;
  for (const auto& [key, trials] : groups) {
    BoundaryRow row = fit(trials);
    std::tie(row.foot, row.variant, row.terrain_class) = key;
    out.push_back(std::move(row));
  }
  std::stable_sort(out.begin(), out.end(), foot_variant_class_order<BoundaryRow>);
  return out;
}

// --- paired comparisons ---

std::vector<D50ComparisonRow> compare_d50_by(const std::vector<RunRow>& runs, const D50PairFit& fit) {
  const std::map<std::string, LabelRuns> labels = index_labels(runs);
  // many labels (as compare_pairs): variants of a foot only against the reference variant, the
  // first in runs.csv (config) order, so that the rows grow linearly in the variants
  const bool all_pairs = labels.size() <= static_cast<std::size_t>(kAllPairsMaxLabels);
  const std::string reference = runs.empty() ? std::string() : runs.front().variant;
  const TrialsByTerrain none;
  std::vector<D50ComparisonRow> out;
  for (auto ia = labels.begin(); ia != labels.end(); ++ia)
    for (auto ib = std::next(ia); ib != labels.end(); ++ib) {
      const LabelRuns &la = ia->second, &lb = ib->second;
      // feet compared within a variant, variants within a foot
      if (la.foot != lb.foot && la.variant != lb.variant) continue;
      if (!all_pairs && la.foot == lb.foot && la.variant != reference && lb.variant != reference) continue;
      std::set<std::string> classes;
      for (const auto& c : la.by_class) classes.insert(c.first);
      for (const auto& c : lb.by_class) classes.insert(c.first);
      for (const std::string& cls : classes) {
        D50ComparisonRow row;
        row.a = ia->first, row.b = ib->first, row.terrain_class = cls;
        auto ia_cls = la.by_class.find(cls), ib_cls = lb.by_class.find(cls);
        const TrialsByTerrain& ta = ia_cls == la.by_class.end() ? none : ia_cls->second;
        const TrialsByTerrain& tb = ib_cls == lb.by_class.end() ? none : ib_cls->second;
        row.terrains = static_cast<int>(
            std::count_if(ta.begin(), ta.end(), [&tb](const auto& t) { return tb.count(t.first) > 0; }));
        fit(row, ta, tb);
        out.push_back(std::move(row));
      }
    }
  return out;
}

std::vector<D50ComparisonRow> compare_d50(const std::vector<RunRow>& runs, const BoundaryParams& p) {
  return compare_d50_by(runs, [&p](D50ComparisonRow& row, const TrialsByTerrain& a, const TrialsByTerrain& b) {
    const std::vector<Pair> pairs = paired_terrains(a, b);
    const std::uint64_t seed = row_seed(p.seed, "d50|" + row.a + "|" + row.b + "|" + row.terrain_class);
    const PairedResult res = paired_comparison(pairs, p, seed, "a", "b");
    row.d50_a = res.d50_a, row.d50_b = res.d50_b, row.diff = res.diff;
    row.diff_low = res.boot.low, row.diff_high = res.boot.high;
    row.replicates = res.boot.kept;
    row.note = res.note;
  });
}

BoundaryRegressionReport compare_boundaries(const std::vector<RunRow>& baseline,
                                            const std::vector<RunRow>& candidate, double margin_d,
                                            const BoundaryParams& p) {
  const auto runs = pair_batches(baseline, candidate);
  // (foot, variant, class) -> paired terrains, in terrain order
  const std::set<std::string> classes = boundary_classes(baseline);
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<Pair>> groups;
  for (const auto& [k, br] : runs) {
    const RunRow &b = *br.first, &c = *br.second;
    if (!classes.count(b.terrain_class)) continue;
    std::vector<Pair>& g = groups[{b.foot, b.variant, b.terrain_class}];
    if (pairable(b) && pairable(c)) g.push_back({trial_of(b), trial_of(c)});
  }
  BoundaryRegressionReport rep;
  for (const auto& [key, pairs] : groups) {
    BoundaryRegressionRow row;
    std::tie(row.foot, row.variant, row.terrain_class) = key;
    row.pairs = static_cast<int>(pairs.size());
    const std::string label = run_label(row.foot, row.variant);
    const std::uint64_t seed = row_seed(p.seed, "regression|" + label + "|" + row.terrain_class);
    const PairedResult res = paired_comparison(pairs, p, seed, "base", "cand");
    row.base_d50 = res.d50_a, row.cand_d50 = res.d50_b, row.diff = res.diff;
    row.diff_low = res.boot.low, row.diff_high = res.boot.high;
    row.note = res.note;
    row.verdict = regression_verdict(row, margin_d);
    rep.regression = rep.regression || row.verdict == "regression";
    rep.rows.push_back(std::move(row));
  }
  std::stable_sort(rep.rows.begin(), rep.rows.end(), foot_variant_class_order<BoundaryRegressionRow>);
  return rep;
}

std::string format_boundary_regression_table(const BoundaryRegressionReport& rep) {
  // the CSV cell formatter keeps numbers identical to the CSV (and locale independent)
  auto num = [](double v) {
    std::string s;
    csv_detail::append_real(s, v, 4, true, "table");
    return s.empty() ? std::string("-") : s;
  };
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-14s %-9s %6s %9s %9s %9s %9s %9s  %-13s %s\n", "label", "class", "pairs",
                "base_d50", "cand_d50", "diff", "diff_low", "diff_high", "verdict", "note");
  out += buf;
  for (const BoundaryRegressionRow& r : rep.rows) {
    std::snprintf(buf, sizeof buf, "%-14s %-9s %6d %9s %9s %9s %9s %9s  %-13s ",
                  run_label(r.foot, r.variant).c_str(), r.terrain_class.c_str(), r.pairs, num(r.base_d50).c_str(),
                  num(r.cand_d50).c_str(), num(r.diff).c_str(), num(r.diff_low).c_str(), num(r.diff_high).c_str(),
                  r.verdict.empty() ? "-" : r.verdict.c_str());
    out += buf;
    out += r.note + (std::isfinite(r.p_holm) ? " (p_holm " + num(r.p_holm) + ")" : "") + "\n";
  }
  out += rep.regression ? "d50 REGRESSION\n" : "no d50 regression\n";
  return out;
}

}  // namespace hop
