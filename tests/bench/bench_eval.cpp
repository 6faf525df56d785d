// bench_eval.cpp: cost of evaluating one 40 s run, of stride chaos, of a 10 000-run summary, of
// the failure boundaries of 100 000 runs, and of an adaptive round's choice.
#include <benchmark/benchmark.h>

#include "batch/adaptive.h"
#include "eval/boundary.h"
#include "eval/chaos.h"
#include "eval/evaluate.h"
#include "eval/regression.h"
#include "eval/summary.h"
#include "tests/eval/synthetic.h"
#include "terrain/generator.h"
#include "util/hash.h"

using namespace hop;

namespace {

// 40 s of hopping at 1 kHz: 50 strides of 0.8 s, with slips and clipped torque in some stances
RunRecord forty_second_run(const Terrain& t) {
  std::vector<double> lengths;
  double x = 0.3;
  for (int i = 0; i < 49; ++i) lengths.push_back(0.4 + 0.2 * (x = 3.9 * x * (1 - x)));
  RunRecord rec = synth::hopping_run(lengths, t);
  for (std::size_t i = 0; i < rec.samples.size(); ++i) {
    ServoSample& s = rec.samples[i];
    if (!(s.flags & kFootContact)) continue;
    s.ft = 0.3f * s.fn;
    if (i % 4000 < 30) s.slip_speed = 0.2f;
    if (i % 2400 < 10) s.flags |= kTbClipped;
  }
  return rec;
}

std::vector<RunRow> many_runs(int n) {
  const char* classes[] = {"flat", "hills", "rough", "steps", "slippery", "obstacles"};
  const char* feet[] = {"A", "B", "C"};
  std::vector<RunRow> runs;
  for (int k = 0; k < n; ++k) {
    int terrain = k / 3;
    const char* out = (k * 7919) % 10 < 3 ? "fell" : "completed";
    runs.push_back(synth::run_row(terrain, classes[terrain % 6], feet[k % 3], "base", out));
  }
  return runs;
}

}  // namespace

static void BM_EvaluateRun40s(benchmark::State& state) {
  Terrain t = synth::flat_terrain();
  RunRecord rec = forty_second_run(t);
  EvalParams p;
  for (auto _ : state) benchmark::DoNotOptimize(evaluate_run(rec, t, p));
  state.counters["samples"] = static_cast<double>(rec.samples.size());
  state.SetItemsProcessed(state.iterations() * static_cast<long>(rec.samples.size()));
}
BENCHMARK(BM_EvaluateRun40s)->Unit(benchmark::kMillisecond);

static void BM_StrideChaos(benchmark::State& state) {
  std::vector<double> x;
  double v = 0.3;
  for (long i = 0; i < state.range(0); ++i) x.push_back(v = 4 * v * (1 - v));
  EvalParams p;
  for (auto _ : state) benchmark::DoNotOptimize(stride_chaos(x, p, 1));
}
BENCHMARK(BM_StrideChaos)->Arg(50)->Arg(100)->Arg(500)->Unit(benchmark::kMillisecond);

static void BM_Summary10k(benchmark::State& state) {
  std::vector<RunRow> runs = many_runs(10000);
  for (auto _ : state) benchmark::DoNotOptimize(summarize(runs));
}
BENCHMARK(BM_Summary10k)->Unit(benchmark::kMillisecond);

static void BM_ComparePairs10k(benchmark::State& state) {
  std::vector<RunRow> runs = many_runs(10000);
  for (auto _ : state) benchmark::DoNotOptimize(compare_pairs(runs, 0.05));
}
BENCHMARK(BM_ComparePairs10k)->Unit(benchmark::kMillisecond);

static void BM_CompareBatches10k(benchmark::State& state) {
  std::vector<RunRow> base = many_runs(10000), cand = base;
  for (std::size_t k = 0; k < cand.size(); k += 17) cand[k].outcome = hop::Outcome::fell;
  for (auto _ : state) benchmark::DoNotOptimize(compare_batches(base, cand, 0.05, 0.02));
}
BENCHMARK(BM_CompareBatches10k)->Unit(benchmark::kMillisecond);

// --- failure boundaries (eval/boundary.h) ---

namespace {

// 100 000 runs: 3 feet x 2 variants x 16 667 terrains of 6 classes, difficulties on 10 levels; falls
// drawn (a hash, no RNG state) from a logistic curve whose d50 depends on the foot and the class
std::vector<RunRow> boundary_runs(int n) {
  const char* classes[] = {"flat", "hills", "rough", "steps", "slippery", "obstacles"};
  const char* feet[] = {"A", "B", "C"};
  const char* variants[] = {"base", "soft"};
  std::vector<RunRow> runs;
  runs.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const int terrain = k / 6, foot = k % 3, variant = (k / 3) % 2, cls = terrain % 6;
    const double d = (terrain / 6 % 10) / 9.0;
    const double d50 = 0.35 + 0.1 * foot + 0.03 * cls + 0.02 * variant;
    const double p = 1 / (1 + std::exp(-10 * (d - d50)));
    const double u = static_cast<double>(seed_hash(std::to_string(k)) >> 11) * 0x1.0p-53;
    RunRow r = synth::run_row(terrain, classes[cls], feet[foot], variants[variant], u < p ? "fell" : "completed");
    r.difficulty = d;
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace

static void BM_BoundaryFits100k(benchmark::State& state) {
  std::vector<RunRow> runs = boundary_runs(100000);
  for (auto _ : state) benchmark::DoNotOptimize(compute_boundaries(runs));
}
BENCHMARK(BM_BoundaryFits100k)->Unit(benchmark::kMillisecond);

// 9 label pairs (feet within a variant, variants within a foot) x 6 classes, 2 778 terrains each, B = 1000
static void BM_BoundaryCompareD50_100k(benchmark::State& state) {
  std::vector<RunRow> runs = boundary_runs(100000);
  for (auto _ : state) benchmark::DoNotOptimize(compare_d50(runs));
}
BENCHMARK(BM_BoundaryCompareD50_100k)->Unit(benchmark::kMillisecond);

// 6 labels x 6 classes, B = 1000
static void BM_BoundaryRegression100k(benchmark::State& state) {
  std::vector<RunRow> base = boundary_runs(100000), cand = base;
  for (std::size_t k = 0; k < cand.size(); k += 17) cand[k].outcome = hop::Outcome::fell;
  for (auto _ : state) benchmark::DoNotOptimize(compare_boundaries(base, cand, 0.02));
}
BENCHMARK(BM_BoundaryRegression100k)->Unit(benchmark::kMillisecond);

// The adaptive sampler's work before the last round of the default batch (120 terrains, feet A, B,
// C, rounds of 12): the posteriors of every (class, foot) from the 108 earlier terrains' runs, and
// the Psi choice of the round's difficulties. Compare with a round's simulation: 36 runs of the
// default batch, about 0.15 CPU s each (manifest.json cpu_seconds / runs).
static void BM_AdaptiveRoundChoice(benchmark::State& state) {
  Config cfg;
  cfg.batch.sampler = "adaptive";
  const BatchPlan plan = make_plan(cfg);
  const int round = cfg.batch.round_size, first = cfg.batch.terrains - round;
  std::vector<RunRow> earlier;
  for (int t = 0; t < first; ++t) {
    const std::string cls = terrain_class_of(cfg.terrain, cfg.batch.seed, t);
    const double d = cls == "flat" ? 0.0 : (t * 7 % 21) / 20.0;
    for (const std::string& f : plan.feet) {
      const bool fall = (t * 7919 + f[0]) % 100 < 100 * d;  // falls growing with d
      RunRow r = synth::run_row(t, cls, f, "base", fall ? "fell" : "completed");
      r.difficulty = d;
      earlier.push_back(r);
    }
  }
  for (auto _ : state) benchmark::DoNotOptimize(choose_round(plan, earlier, first, cfg.batch.terrains));
}
BENCHMARK(BM_AdaptiveRoundChoice)->Unit(benchmark::kMillisecond);
