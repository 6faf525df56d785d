// psi_difference.cpp: the difference of two designs' d50 posteriors — its interval and tail, and
// boundary_comparisons.csv of a batch whose boundaries are the posterior's (method psi).
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "psi.h"
#include "regression_adaptive.h"

namespace hop {

namespace {

// the posterior of b - a on the grid of differences (step of the d50 grid), from the two
// independent marginals: index j - i + (n - 1)
std::vector<double> difference_mass(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = a.size();
  std::vector<double> w(2 * n - 1, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) w[j + n - 1 - i] += a[i] * b[j];
  return w;
}

// the q-quantile of the difference, each value's mass spread evenly over its cell
double difference_quantile(const std::vector<double>& w, double step, double q) {
  const double n1 = static_cast<double>((w.size() - 1) / 2);
  double cum = 0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (w[k] > 0 && cum + w[k] >= q)
      return (static_cast<double>(k) - n1 - 0.5) * step + step * (q - cum) / w[k];
    cum += w[k];
  }
  return (static_cast<double>(w.size() - 1) - n1 + 0.5) * step;
}

// 2 min(P(< 0), P(> 0)), the mass at 0 split evenly
double two_sided_tail(const std::vector<double>& w) {
  const std::size_t zero = (w.size() - 1) / 2;
  double below = 0.5 * w[zero], above = 0.5 * w[zero];
  for (std::size_t k = 0; k < zero; ++k) below += w[k];
  for (std::size_t k = zero + 1; k < w.size(); ++k) above += w[k];
  return std::min(1.0, 2 * std::min(below, above));
}

std::vector<Trial> all_trials(const TrialsByTerrain& t) {
  std::vector<Trial> out;
  for (const auto& [terrain, trial] : t) out.push_back(trial);
  return out;
}

}  // namespace

PsiDifference psi_difference(const PsiGrid& g, const std::vector<double>& marginal_a,
                             const std::vector<double>& marginal_b) {
  const double step = g.d50_values()[1] - g.d50_values()[0];
  const double tail = (1 - g.params().ci_level) / 2;
  const std::vector<double> w = difference_mass(marginal_a, marginal_b);
  return {difference_quantile(w, step, tail), difference_quantile(w, step, 1 - tail), two_sided_tail(w)};
}

std::vector<D50ComparisonRow> compare_psi_d50(const std::vector<RunRow>& runs, const PsiGrid& g) {
  // each (label, class) posterior once, however many rows it enters: its boundary and d50 marginal
  struct Cell {
    BoundaryRow fit;
    std::vector<double> marginal;
  };
  std::map<std::string, Cell> cells;
  auto cell = [&](const std::string& label, const std::string& cls, const TrialsByTerrain& t) -> const Cell& {
    auto [it, added] = cells.try_emplace(label + "|" + cls);
    if (added) {
      it->second.fit = psi_boundary(g, all_trials(t), &it->second.marginal);
    }
    return it->second;
  };
  return compare_d50_by(runs, [&](D50ComparisonRow& row, const TrialsByTerrain& a, const TrialsByTerrain& b) {
    row.method = "psi";
    const Cell &ca = cell(row.a, row.terrain_class, a), &cb = cell(row.b, row.terrain_class, b);
    row.d50_a = ca.fit.d50, row.d50_b = cb.fit.d50;
    if (std::isnan(ca.fit.d50) && !ca.fit.note.empty()) row.note += "a_" + ca.fit.note + ";";
    if (std::isnan(cb.fit.d50) && !cb.fit.note.empty()) row.note += "b_" + cb.fit.note + ";";
    row.note += kUnpairedNote;
    if (std::isnan(ca.fit.d50) || std::isnan(cb.fit.d50)) return;
    const PsiDifference d = psi_difference(g, ca.marginal, cb.marginal);
    row.diff = cb.fit.d50 - ca.fit.d50;
    row.diff_low = d.low, row.diff_high = d.high;
  });
}

std::vector<D50ComparisonRow> fitted_d50_comparisons(const std::vector<RunRow>& runs, bool posterior) {
  if (posterior) return compare_psi_d50(runs, PsiGrid{});
  return compare_d50(runs);
}

}  // namespace hop
