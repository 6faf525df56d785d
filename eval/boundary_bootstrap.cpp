// boundary_bootstrap.cpp: the paired bootstrap of d50 differences (resampling terrains with
// replacement, drawn from the project's one generator) and the paired comparison built on it.
#include "boundary_bootstrap.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "util/hash.h"
#include "util/rng.h"

namespace hop {
namespace boundary_detail {

namespace {

// 32-bit draws, the upper then the lower half of each 64-bit output (half the generator calls)
struct Draw32 {
  SplitMix64 g;
  std::uint64_t held = 0;
  bool have = false;
  std::uint32_t next() {
    if (have) {
      have = false;
      return static_cast<std::uint32_t>(held);
    }
    held = g.next(), have = true;
    return static_cast<std::uint32_t>(held >> 32);
  }
};

// uniform in [0, n), 0 < n < 2^32: Lemire's multiply-and-reject (no division in the common case, no bias)
std::uint32_t uniform_below(Draw32& g, std::uint32_t n) {
  std::uint64_t m = std::uint64_t{g.next()} * n;
  auto low = static_cast<std::uint32_t>(m);
  if (low < n) {
    const std::uint32_t t = (0u - n) % n;  // 2^32 mod n
    while (low < t) {
      m = std::uint64_t{g.next()} * n;
      low = static_cast<std::uint32_t>(m);
    }
  }
  return static_cast<std::uint32_t>(m >> 32);
}


// The paired terrains of one comparison as cells (level of a, level of b, fall a, fall b): a
// replicate only needs how often each cell was drawn, so it costs O(terrains) draws plus O(cells).
class PairedSample {
 public:
  explicit PairedSample(const std::vector<Pair>& pairs) {
    std::vector<Trial> ta, tb;
    for (const Pair& q : pairs) ta.push_back(q.a), tb.push_back(q.b);
    a_ = aggregate_levels(ta);
    b_ = aggregate_levels(tb);
    std::map<std::tuple<int, int, bool, bool>, std::uint32_t> index;
    for (const Pair& q : pairs) {
      Cell c{level_of(a_, q.a.difficulty), level_of(b_, q.b.difficulty), q.a.fall, q.b.fall};
      auto it = index.emplace(std::make_tuple(c.la, c.lb, c.fa, c.fb), static_cast<std::uint32_t>(cells_.size()));
      if (it.second) cells_.push_back(c);
      cell_of_.push_back(it.first->second);
    }
  }
  const std::vector<DoseLevel>& a_levels() const { return a_; }
  const std::vector<DoseLevel>& b_levels() const { return b_; }

  // one resample of the terrains with replacement, as multiplicity-weighted levels of a and b
  void resample(Draw32& g, std::vector<DoseLevel>& a, std::vector<DoseLevel>& b) {
    counts_.assign(cells_.size(), 0);
    const auto n = static_cast<std::uint32_t>(cell_of_.size());
    for (std::uint32_t i = 0; i < n; ++i) ++counts_[cell_of_[uniform_below(g, n)]];
    a = a_, b = b_;
    for (DoseLevel& l : a) l.n = l.k = 0;
    for (DoseLevel& l : b) l.n = l.k = 0;
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      const double w = counts_[c];
      a[cells_[c].la].n += w, a[cells_[c].la].k += cells_[c].fa ? w : 0;
      b[cells_[c].lb].n += w, b[cells_[c].lb].k += cells_[c].fb ? w : 0;
    }
  }

 private:
  struct Cell {
    int la, lb;
    bool fa, fb;
  };
  static int level_of(const std::vector<DoseLevel>& lv, double d) {
    d += 0.0;  // -0 as +0, as aggregate_levels does
    auto it = std::lower_bound(lv.begin(), lv.end(), d, [](const DoseLevel& l, double v) { return l.d < v; });
    return static_cast<int>(it - lv.begin());
  }
  std::vector<DoseLevel> a_, b_;
  std::vector<Cell> cells_;
  std::vector<std::uint32_t> cell_of_;  // per terrain, in terrain order
  std::vector<std::uint32_t> counts_;
};

bool usable(const LogisticFit& f) { return f.note.empty() && std::isfinite(f.d50); }

// quantile of sorted values, linear interpolation between order statistics (R's type 7)
double quantile_sorted(const std::vector<double>& x, double prob) {
  const double h = (static_cast<double>(x.size()) - 1) * prob;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= x.size()) return x.back();
  return x[lo] + (h - static_cast<double>(lo)) * (x[lo + 1] - x[lo]);
}

// Percentile interval of d50_b - d50_a over replicates; replicates where either fit has no d50 are
// dropped, and with more than p.max_dropped_share of them dropped there is no interval.
BootstrapResult paired_bootstrap(PairedSample& s, const LogisticFit& fa, const LogisticFit& fb,
                                 const BoundaryParams& p, std::uint64_t seed) {
  BootstrapResult res;
  if (p.replicates <= 0) return res;
  Draw32 g{SplitMix64{seed}};
  std::vector<DoseLevel> la, lb;
  std::vector<double> diffs;
  diffs.reserve(static_cast<std::size_t>(p.replicates));
  for (int r = 0; r < p.replicates; ++r) {
    s.resample(g, la, lb);
    const LogisticFit ra = fit_logistic(la, p), rb = fit_logistic(lb, p);
    if (usable(ra) && usable(rb)) diffs.push_back(rb.d50 - ra.d50);
  }
  res.kept = static_cast<int>(diffs.size());
  const int dropped = p.replicates - res.kept;
  if (res.kept == 0 || dropped > p.max_dropped_share * p.replicates) {
    res.too_many_dropped = true;
    return res;
  }
  std::sort(diffs.begin(), diffs.end());
  const double tail = 0.5 * (1 - p.ci_level);
  res.low = quantile_sorted(diffs, tail);
  res.high = quantile_sorted(diffs, 1 - tail);
  return res;
}

}  // namespace

// one seed per output row, from the base seed and the row's names (so a row does not depend on
// which other rows exist)
std::uint64_t row_seed(std::uint64_t base, const std::string& key) {
  SplitMix64 g{base};
  return seed_hash(key) ^ g.next();
}

void add_note(std::string& note, const std::string& n) {
  if (n.empty()) return;
  if (!note.empty()) note += ';';
  note += n;
}

PairedResult paired_comparison(const std::vector<Pair>& pairs, const BoundaryParams& p, std::uint64_t seed,
                               const std::string& prefix_a, const std::string& prefix_b) {
  PairedResult res;
  PairedSample sample(pairs);
  const LogisticFit fa = fit_logistic(sample.a_levels(), p), fb = fit_logistic(sample.b_levels(), p);
  res.d50_a = fa.d50;
  res.d50_b = fb.d50;
  if (!usable(fa) || !usable(fb)) {
    if (!fa.note.empty()) add_note(res.note, prefix_a + "_" + fa.note);
    if (!fb.note.empty()) add_note(res.note, prefix_b + "_" + fb.note);
    return res;
  }
  res.diff = fb.d50 - fa.d50;
  res.boot = paired_bootstrap(sample, fa, fb, p, seed);
  if (res.boot.too_many_dropped) add_note(res.note, kBootstrapNote);
  return res;
}

}  // namespace boundary_detail
}  // namespace hop
