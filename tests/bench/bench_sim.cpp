// bench_sim.cpp: bare ODE stepping of the hopper against one full harness step; their ratio is the
// harness overhead (sensors, controller, anti-slip, contact bookkeeping, evaluation checks, recording).
#include <benchmark/benchmark.h>

#include <algorithm>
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
// stepping goes through the same hops and contacts as BM_HarnessStep. A flight step the harness took
// back is replayed too, taken back the same way: ODE normalises a restored rotation, so the restored
// state can differ from the saved one in its last bit, and a replay that skipped it would leave the
// harness's path from there on (foot B's did, after 6 s: 0.83 contacts per step against 1.44).
// `off_track` counts the replayed steps that did not end where the harness's did (0 expected).
void BM_OdeStepOnly(benchmark::State& state) {
  hop::ode_init_process();
  hop::ode_init_thread();
  hop::Terrain t = bench_terrain();
  const hop::SimSetup c = bench_setup(static_cast<hop::Foot>(state.range(0)));
  const std::size_t n = 20000;  // 20 s of commands
  // each harness step's commands, step length (a flight step, sim.flight_dt, is longer), count (a
  // landing's substeps, sim.touchdown_substeps, each sim.dt / k), the flight steps taken back before
  // it, and where the body ended
  struct Step {
    double tb, thrust, h;
    int k;
    int n_back;
    long back[hop::RunState::kMaxTakenBack];
    double x, y;
  };
  std::vector<Step> cmds;
  cmds.reserve(n);
  {
    hop::SimRun rec(t, c, hop::RunOptions{});
    while (cmds.size() < n && rec.harness_step()) {
      const hop::RunState& s = rec.state;
      const dReal* p = dBodyGetPosition(rec.w.model.body);
      Step st{s.act.tb, s.act.thrust, rec.w.last_dt, s.substeps, s.n_taken_back, {}, p[0], p[1]};
      std::copy_n(s.taken_back, s.n_taken_back, st.back);
      cmds.push_back(st);
    }
  }
  auto run = std::make_unique<hop::SimRun>(t, c, hop::RunOptions{});
  std::size_t i = 0;
  long contacts = 0, off_track = 0;
  for (auto _ : state) {
    if (i == cmds.size()) {
      state.PauseTiming();
      run = std::make_unique<hop::SimRun>(t, c, hop::RunOptions{});
      i = 0;
      state.ResumeTiming();
    }
    const Step& st = cmds[i];
    for (int b = 0; b < st.n_back; ++b) {
      const hop::WorldSnapshot before = run->w.snapshot();
      hop::actuate(run->model, run->w, run->state, st.tb, st.thrust);
      run->w.physics_step(c.sim.dt * static_cast<double>(st.back[b]), true);
      run->w.restore(before);
    }
    for (int k = 0; k < st.k; ++k) {
      hop::actuate(run->model, run->w, run->state, st.tb, st.thrust);
      run->w.physics_step(st.h, st.h > c.sim.dt * 1.5);
    }
    const dReal* p = dBodyGetPosition(run->w.model.body);
    off_track += p[0] != st.x || p[1] != st.y;
    ++i;
    contacts += run->w.n_contacts;
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
  state.counters["contacts"] = static_cast<double>(contacts) / static_cast<double>(state.iterations());
  state.counters["off_track"] = static_cast<double>(off_track);
}
BENCHMARK(BM_OdeStepOnly)->DenseRange(0, 2)->ArgName("foot");

// one physics step of a full run
void BM_HarnessStep(benchmark::State& state) {
  hop::ode_init_process();
  hop::ode_init_thread();
  hop::Terrain t = bench_terrain();
  const hop::SimSetup c = bench_setup(static_cast<hop::Foot>(state.range(0)));
  auto run = std::make_unique<hop::SimRun>(t, c, hop::RunOptions{});
  long contacts = 0;
  for (auto _ : state) {
    if (!run->harness_step()) {
      state.PauseTiming();
      run = std::make_unique<hop::SimRun>(t, c, hop::RunOptions{});
      state.ResumeTiming();
    }
    contacts += run->w.n_contacts;
  }
  state.counters["contacts"] = static_cast<double>(contacts) / static_cast<double>(state.iterations());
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
