// chaos_null.cpp: hopbench_chaos_null DIR VARIANT [SURROGATES] — the false-alarm rate of the chaos
// flag (eval/chaos.h) on linear noise shaped like a batch's own stride series.
//
// For every run of VARIANT in DIR/strides.csv with at least eval.lyapunov_min_n strides, it flags
// the stride-length series as the evaluator does, then SURROGATES (default 4) linear surrogates of
// it: AR(2) with its residuals shuffled, rank-remapped onto the series' own values
// (linear_surrogate). A surrogate has the series' distribution and correlation and no nonlinear
// structure, so a flag on it is a false alarm. It also flags Gaussian AR(1) series of the same
// length (phi from -0.8 to 0.9, 25 each). docs/controller.md ("Finding 2 ...") quotes it:
//   build/tests/bench/hopbench_chaos_null OUT/slippery k008
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <string>
#include <vector>

#include "eval/chaos.h"
#include "eval/csv.h"
#include "eval/evaluate.h"
#include "eval/params.h"
#include "tests/eval/synthetic.h"


int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: hopbench_chaos_null DIR VARIANT [SURROGATES]\n");
    return 2;
  }
  const std::string dir = argv[1], variant = argv[2];
  const int k = argc > 3 ? std::atoi(argv[3]) : 4;
  if (k < 1) {
    std::fprintf(stderr, "hopbench_chaos_null: SURROGATES must be at least 1, not %s\n", argv[3]);
    return 2;
  }
  if (dir.empty()) {
    std::fprintf(stderr, "hopbench_chaos_null: DIR is empty\n");
    return 2;
  }
  std::map<std::pair<int, std::string>, std::vector<double>> series;  // (terrain, foot) -> lengths
  try {
    for (const hop::StrideRow& s : hop::read_strides_csv(dir + "/strides.csv"))
      if (s.variant == variant) series[{s.terrain, s.foot}].push_back(s.length_m);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hopbench_chaos_null: %s\n", e.what());
    return 2;
  }
  const hop::EvalParams p;
  int runs = 0, flagged = 0, sur = 0, sur_flagged = 0;
  std::size_t n_sum = 0;
  for (const auto& [key, x] : series) {
    if (static_cast<int>(x.size()) < p.lyapunov_min_n) continue;
    ++runs;
    n_sum += x.size();
    flagged += hop::stride_chaos(x, p, hop::chaos_seed(key.first, key.second, variant)).chaotic == 1;
    for (int j = 0; j < k; ++j) {
      const std::uint64_t seed = 1000003ull * static_cast<std::uint64_t>(key.first) + static_cast<std::uint64_t>(j);
      sur_flagged += hop::stride_chaos(hop::linear_surrogate(x, 2, seed), p, seed ^ 0x5bd1e995ull).chaotic == 1;
      ++sur;
    }
  }
  if (runs == 0) {
    std::fprintf(stderr, "hopbench_chaos_null: no run of variant %s in %s/strides.csv has %d strides\n",
                 variant.c_str(), dir.c_str(), p.lyapunov_min_n);
    return 2;
  }
  const std::size_t n = n_sum / static_cast<std::size_t>(runs);
  std::printf("series %s: %d runs (mean %zu strides), flagged chaotic %d (%.3f)\n", variant.c_str(), runs, n,
              flagged, static_cast<double>(flagged) / runs);
  std::printf("linear surrogates of them: %d, flagged %d (false-alarm rate %.3f)\n", sur, sur_flagged,
              static_cast<double>(sur_flagged) / sur);
  int ar_n = 0, ar_flagged = 0;
  for (double phi : {-0.8, -0.5, -0.2, 0.0, 0.2, 0.5, 0.8, 0.9})
    for (std::uint64_t s = 1; s <= 25; ++s, ++ar_n) ar_flagged += hop::stride_chaos(hop::synth::ar1(phi, n, s), p, s * 7).chaotic == 1;
  std::printf("Gaussian AR(1), %zu strides, phi -0.8 to 0.9: %d, flagged %d (false-alarm rate %.3f)\n", n, ar_n,
              ar_flagged, static_cast<double>(ar_flagged) / ar_n);
  return 0;
}
