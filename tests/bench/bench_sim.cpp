// bench_sim.cpp: bare ODE stepping of the hopper against one full harness step; their ratio is the
// harness overhead (sensors, controller, anti-slip, contact bookkeeping, evaluation checks, recording).
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "batch/batch.h"
#include "config/config.h"
#include "sim/run.h"
#include "sim/simulation.h"

namespace {

hop::Terrain bench_terrain() {
  hop::Terrain t;
  t.terrain_class = "flat";
  hop::Segment s;
  s.x0 = -5;
  s.x1 = 100000;  // never reached
  t.segments.push_back(s);
  return t;
}

hop::SimSetup bench_setup(hop::Foot foot, double duration_s = 300) {
  hop::Config c = hop::default_config();
  c.batch.duration_s = duration_s;
  return hop::sim_setup(c, foot);
}

// the hopper model alone: collide, dWorldStep, drift removal, contact feedback, no controller.
// The actuator commands of a full run are recorded first and replayed open-loop, so that the bare
// stepping goes through the same hops and contacts as BM_HarnessStep.
void BM_OdeStepOnly(benchmark::State& state) {
  hop::ode_init_process();
  hop::ode_init_thread();
  hop::Terrain t = bench_terrain();
  const hop::SimSetup c = bench_setup(static_cast<hop::Foot>(state.range(0)));
  const std::size_t n = 20000;  // 20 s of commands
  // each harness step's commands, step length (a flight step, sim.flight_dt, is longer) and count
  // (a landing's substeps, sim.touchdown_substeps, each sim.dt / k)
  struct Step {
    double tb, thrust, h;
    int k;
  };
  std::vector<Step> cmds;
  cmds.reserve(n);
  {
    hop::SimRun rec(t, c, hop::RunOptions{});
    while (cmds.size() < n && rec.harness_step())
      cmds.push_back({rec.state.act.tb, rec.state.act.thrust, rec.w.last_dt, rec.state.substeps});
  }
  auto run = std::make_unique<hop::SimRun>(t, c, hop::RunOptions{});
  std::size_t i = 0;
  long contacts = 0;
  for (auto _ : state) {
    if (i == cmds.size()) {
      state.PauseTiming();
      run = std::make_unique<hop::SimRun>(t, c, hop::RunOptions{});
      i = 0;
      state.ResumeTiming();
    }
    for (int k = 0; k < cmds[i].k; ++k) {
      hop::actuate(run->model, run->w, run->state, cmds[i].tb, cmds[i].thrust);
      run->w.physics_step(cmds[i].h, cmds[i].h > c.sim.dt * 1.5);
    }
    ++i;
    contacts += run->w.n_contacts;
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
  state.counters["contacts"] = static_cast<double>(contacts) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_OdeStepOnly)->DenseRange(0, 2)->ArgName("foot");

// one physics step of a full run
void BM_HarnessStep(benchmark::State& state) {
  hop::ode_init_process();
  hop::ode_init_thread();
  hop::Terrain t = bench_terrain();
  const hop::SimSetup c = bench_setup(static_cast<hop::Foot>(state.range(0)));
  auto run = std::make_unique<hop::SimRun>(t, c, hop::RunOptions{});
  for (auto _ : state) {
    if (!run->harness_step()) {
      state.PauseTiming();
      run = std::make_unique<hop::SimRun>(t, c, hop::RunOptions{});
      state.ResumeTiming();
    }
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HarnessStep)->DenseRange(0, 2)->ArgName("foot");

// a whole 10 s run through simulate_run (hops per second of wall time)
void BM_SimulateRun10s(benchmark::State& state) {
  hop::ode_init_process();
  hop::ode_init_thread();
  hop::Terrain t = bench_terrain();
  const hop::SimSetup c = bench_setup(hop::Foot::C, 10);
  for (auto _ : state) {
    hop::RunResult r = hop::simulate_run(t, c, hop::RunOptions{});
    benchmark::DoNotOptimize(r.record.samples.data());
  }
  state.counters["sim_s_per_s"] = benchmark::Counter(10.0 * static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulateRun10s)->Unit(benchmark::kMillisecond);

}  // namespace
