// bench_parallel.cpp: a trivially parallel loop, the yardstick for the batch's parallel speed-up.
//
// Shared machines may not give 2x even for this; scripts/bench prints the batch's speed-up next to
// this loop's, so the harness is judged against what the machine can do.
#include <benchmark/benchmark.h>

#include <cmath>

#include <omp.h>

namespace {

// independent work items of about the cost of a short run's step loop
double work_item(int i) {
  double x = 1.0 + 1e-3 * i, acc = 0;
  for (int k = 0; k < 200000; ++k) {
    x = x * 1.0000001 + 1e-9;
    acc += std::sin(x);
  }
  return acc;
}

void BM_TrivialParallel(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const int items = 64;
  for (auto _ : state) {
    double total = 0;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) reduction(+ : total)
    for (int i = 0; i < items; ++i) total += work_item(i);
    benchmark::DoNotOptimize(total);
  }
  state.SetItemsProcessed(state.iterations() * items);
}
BENCHMARK(BM_TrivialParallel)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
