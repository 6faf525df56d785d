// psi.cpp: the grid posterior over (d50, slope, lapse), its summaries, and the Psi choice of the
// next difficulties by expected entropy of the (d50, slope) marginal.
#include "psi.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "summary.h"

namespace hop {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double sigmoid(double x) {
  if (x >= 0) return 1.0 / (1.0 + std::exp(-x));
  const double e = std::exp(x);
  return e / (1.0 + e);
}

double xlogx(double x) { return x > 0 ? x * std::log(x) : 0.0; }

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = n == 1 ? a : a + (b - a) * i / (n - 1);
  return v;
}

// The q-quantile of a distribution on equally spaced cells centred at x (mass m spread evenly over
// each cell); `cell` receives the cell it falls in.
double cell_quantile(const std::vector<double>& x, const std::vector<double>& m, double q, std::size_t& cell) {
  const double h = x.size() > 1 ? x[1] - x[0] : 0.0;
  double cum = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (cum + m[i] >= q && m[i] > 0) {
      cell = i;
      return x[i] - 0.5 * h + h * (q - cum) / m[i];
    }
    cum += m[i];
  }
  cell = m.size() - 1;
  return x.back() + 0.5 * h;
}

// log P(fall) and log P(no fall) of fall probabilities pf
void log_fall_safe(const std::vector<double>& pf, std::vector<double>& lf, std::vector<double>& ls) {
  lf.resize(pf.size()), ls.resize(pf.size());
  for (std::size_t t = 0; t < pf.size(); ++t) lf[t] = std::log(pf[t]), ls[t] = std::log1p(-pf[t]);
}

// One outcome combination of the pending picks of a design: its probability and the posterior
// given it (normalised).
struct Branch {
  double weight;
  std::vector<double> q;
};

// Sum over the branches of weight x sum over the two outcomes of Z H (Z the outcome's probability,
// H the entropy of the (d50, slope) marginal given it): the expected entropy after candidate c.
double expected_entropy(const PsiGrid& g, const std::vector<Branch>& branches, std::size_t c) {
  const std::vector<double>& pf = g.candidate_fall(c);
  // the cells of interest: d50 alone (slope and lapse summed out) or (d50, slope)
  const std::size_t nl = g.params().slope_of_interest ? g.lapses() : g.lapses() * g.slope_values().size();
  const std::size_t groups = g.size() / nl;
  double total = 0;
  for (const Branch& b : branches) {
    double zf = 0, zs = 0, sf = 0, ss = 0;
    for (std::size_t k = 0; k < groups; ++k) {
      double uf = 0, u = 0;
      for (std::size_t l = 0; l < nl; ++l) {
        const double q = b.q[k * nl + l];
        uf += q * pf[k * nl + l];
        u += q;
      }
      const double us = std::max(0.0, u - uf);
      zf += uf, zs += us, sf += xlogx(uf), ss += xlogx(us);
    }
    total += b.weight * (xlogx(zf) - sf + xlogx(zs) - ss);
  }
  return total;
}

// Each branch split by the outcome of a pick at candidate c; the most probable max_branches kept
// (ties in branch order), weights renormalised.
std::vector<Branch> split(const PsiGrid& g, const std::vector<Branch>& branches, std::size_t c) {
  const std::vector<double>& pf = g.candidate_fall(c);
  std::vector<Branch> out;
  for (const Branch& b : branches)
    for (int fall = 1; fall >= 0; --fall) {
      Branch n{0, b.q};
      double z = 0;
      for (std::size_t t = 0; t < n.q.size(); ++t) z += n.q[t] *= fall ? pf[t] : 1 - pf[t];
      if (!(z > 0)) continue;
      for (double& v : n.q) v /= z;
      n.weight = b.weight * z;
      out.push_back(std::move(n));
    }
  std::stable_sort(out.begin(), out.end(), [](const Branch& x, const Branch& y) { return x.weight > y.weight; });
  if (out.size() > static_cast<std::size_t>(g.params().max_branches))
    out.resize(static_cast<std::size_t>(g.params().max_branches));
  double w = 0;
  for (const Branch& b : out) w += b.weight;
  for (Branch& b : out) b.weight /= w;
  return out;
}

}  // namespace

PsiGrid::PsiGrid(const PsiParams& p) : p_(p) {
  if (p.d50_points < 2 || p.slope_points < 1 || p.lapse_points < 1 || p.candidates < 2 || p.max_branches < 1 ||
      !(p.d50_low < p.d50_high) || !(p.slope_low > 0 && p.slope_low <= p.slope_high) ||
      !(p.lapse_high >= 0 && p.lapse_high < 1) || !(p.ci_level > 0 && p.ci_level < 1))
    throw std::invalid_argument("PsiGrid: bad grid parameters");
  d50_ = linspace(p.d50_low, p.d50_high, p.d50_points);
  slope_ = linspace(std::log(p.slope_low), std::log(p.slope_high), p.slope_points);
  for (double& s : slope_) s = std::exp(s);
  lapse_ = linspace(0, p.lapse_high, p.lapse_points);
  cand_ = linspace(0, 1, p.candidates);
  for (double d : cand_) {
    cand_fall_.push_back(fall_probabilities(d));
    std::vector<double> lf, ls;
    log_fall_safe(cand_fall_.back(), lf, ls);
    cand_log_fall_.push_back(std::move(lf));
    cand_log_safe_.push_back(std::move(ls));
  }
}

int PsiGrid::candidate_of(double d) const {
  auto it = std::lower_bound(cand_.begin(), cand_.end(), d);
  return it != cand_.end() && *it == d ? static_cast<int>(it - cand_.begin()) : -1;
}

std::vector<double> PsiGrid::fall_probabilities(double d) const {
  std::vector<double> pf(size());
  for (std::size_t i = 0; i < d50_.size(); ++i)
    for (std::size_t j = 0; j < slope_.size(); ++j) {
      const double f = sigmoid(slope_[j] * (d - d50_[i]));
      for (std::size_t l = 0; l < lapse_.size(); ++l) pf[index(i, j, l)] = 0.5 * lapse_[l] + (1 - lapse_[l]) * f;
    }
  return pf;
}

std::vector<double> psi_posterior(const PsiGrid& g, const std::vector<DoseLevel>& levels) {
  std::vector<double> lp(g.size(), 0.0), own_lf, own_ls;
  for (const DoseLevel& lv : levels) {
    if (!std::isfinite(lv.d) || lv.n <= 0) continue;
    // log P(fall) and log P(no fall): a candidate's tables, else computed for this d (the same numbers)
    const int c = g.candidate_of(lv.d);
    if (c < 0) log_fall_safe(g.fall_probabilities(lv.d), own_lf, own_ls);
    const std::vector<double>& lf = c >= 0 ? g.candidate_log_fall(static_cast<std::size_t>(c)) : own_lf;
    const std::vector<double>& ls = c >= 0 ? g.candidate_log_safe(static_cast<std::size_t>(c)) : own_ls;
    // a probability of exactly 0 or 1 (lapse 0, saturated logistic) with the opposite outcome rules
    // the grid point out; a count of 0 adds nothing (not 0 x -inf)
    const double safe = lv.n - lv.k;
    for (std::size_t t = 0; t < lp.size(); ++t) lp[t] += (lv.k > 0 ? lv.k * lf[t] : 0.0) + (safe > 0 ? safe * ls[t] : 0.0);
  }
  const double mx = *std::max_element(lp.begin(), lp.end());
  double z = 0;
  for (double& v : lp) z += v = std::exp(v - mx);
  for (double& v : lp) v /= z;
  return lp;
}

std::vector<double> psi_d50_marginal(const PsiGrid& g, const std::vector<double>& post) {
  const std::size_t per = g.slope_values().size() * g.lapses();  // the lapse varies fastest, then the slope
  std::vector<double> md(g.d50_values().size(), 0.0);
  for (std::size_t t = 0; t < post.size(); ++t) md[t / per] += post[t];
  return md;
}

double psi_prob_greater(const PsiGrid& g, const std::vector<double>& a, const std::vector<double>& b) {
  const std::vector<double> ma = psi_d50_marginal(g, a), mb = psi_d50_marginal(g, b);
  double p = 0, below = 0;  // below: P(d50_a < the d50 value of cell i)
  for (std::size_t i = 0; i < ma.size(); ++i) {
    p += mb[i] * (below + 0.5 * ma[i]);
    below += ma[i];
  }
  return p;
}

PsiSummary summarize_posterior(const PsiGrid& g, const std::vector<double>& post) {
  const std::size_t nd = g.d50_values().size(), ns = g.slope_values().size(), nl = g.lapses();
  const std::vector<double> md = psi_d50_marginal(g, post);
  std::vector<double> ms(ns, 0.0), log_slope(ns);
  PsiSummary s;
  s.lapse = 0;
  for (std::size_t i = 0; i < nd; ++i)
    for (std::size_t j = 0; j < ns; ++j)
      for (std::size_t l = 0; l < nl; ++l) {
        const double v = post[g.index(i, j, l)];
        ms[j] += v, s.lapse += v * g.lapse_values()[l];
      }
  for (std::size_t j = 0; j < ns; ++j) log_slope[j] = std::log(g.slope_values()[j]);
  const double tail = 0.5 * (1 - g.params().ci_level);
  std::size_t cell = 0;
  s.d50 = cell_quantile(g.d50_values(), md, 0.5, cell);
  s.d50_low = cell_quantile(g.d50_values(), md, tail, cell);
  if (cell == 0) s.d50_low = kNaN;
  s.d50_high = cell_quantile(g.d50_values(), md, 1 - tail, cell);
  if (cell + 1 == nd) s.d50_high = kNaN;
  s.slope = ns > 1 ? std::exp(cell_quantile(log_slope, ms, 0.5, cell)) : g.slope_values().front();
  return s;
}

BoundaryRow psi_boundary(const PsiGrid& g, const std::vector<Trial>& trials, std::vector<double>* d50_marginal) {
  BoundaryRow row;
  row.method = "psi";
  const std::vector<DoseLevel> lv = aggregate_levels(trials);
  if (lv.empty()) {
    if (!trials.empty()) row.note = "unknown_difficulty";
    return row;
  }
  for (const DoseLevel& l : lv) row.runs += static_cast<int>(l.n), row.falls += static_cast<int>(l.k);
  if (lv.size() < 2) {
    row.note = "no_spread";  // one difficulty says nothing about where the falls begin
    return row;
  }
  const std::vector<double> post = psi_posterior(g, lv);
  const PsiSummary s = summarize_posterior(g, post);
  if (d50_marginal) *d50_marginal = psi_d50_marginal(g, post);
  row.d50 = s.d50, row.d50_low = s.d50_low, row.d50_high = s.d50_high;
  row.slope = s.slope, row.lapse = s.lapse;
  if (s.d50 < 0 || s.d50 > 1) row.note = "outside_range";
  if (std::isnan(s.d50_low) || std::isnan(s.d50_high)) row.note += row.note.empty() ? "open_interval" : ";open_interval";
  return row;
}

std::vector<BoundaryRow> compute_psi_boundaries(const std::vector<RunRow>& runs, const PsiGrid& g) {
  return compute_boundaries_by(runs, [&g](const std::vector<Trial>& t) { return psi_boundary(g, t); });
}

std::vector<BoundaryRow> fitted_boundaries(const std::vector<RunRow>& runs, bool posterior) {
  if (posterior) return compute_psi_boundaries(runs, PsiGrid{});
  return compute_boundaries(runs);
}

double psi_expected_entropy(const PsiGrid& g, const std::vector<double>& posterior, std::size_t c) {
  return expected_entropy(g, {Branch{1.0, posterior}}, c);
}

std::vector<double> psi_choose(const PsiGrid& g, const std::vector<std::vector<double>>& posteriors, int count) {
  std::vector<std::vector<Branch>> designs;
  for (const std::vector<double>& p : posteriors) {
    if (p.size() != g.size()) throw std::invalid_argument("psi_choose: a posterior is not on the grid");
    designs.push_back({Branch{1.0, p}});
  }
  std::vector<double> out;
  const std::size_t nc = g.candidates().size();
  for (int pick = 0; pick < count; ++pick) {
    std::size_t best = 0;
    double best_h = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < nc; ++c) {
      double h = 0;
      for (const std::vector<Branch>& b : designs) h += expected_entropy(g, b, c);
      if (h < best_h) best_h = h, best = c;
    }
    out.push_back(g.candidates()[best]);
    if (pick + 1 < count)
      for (std::vector<Branch>& b : designs) b = split(g, b, best);
  }
  return out;
}

}  // namespace hop
