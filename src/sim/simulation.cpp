// simulation.cpp: process and thread set-up for ODE, simulate_run and the record hash.
#include "sim/simulation.h"

#include <cstdarg>
#include <cstdio>
#include <stdexcept>

#include "model/terrain_collider.h"
#include "sim/run.h"
#include "util/hash.h"

namespace hop {

namespace {

/// An ODE error or debug message, turned into a C++ exception that ends the run as sim_error.
struct OdeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void ode_fail(int num, const char* msg, va_list ap) {
  char buf[400];
  std::vsnprintf(buf, sizeof buf, msg, ap);
  char out[480];
  std::snprintf(out, sizeof out, "ODE error %d: %s", num, buf);
  throw OdeError(out);
}
void ode_error_handler(int num, const char* msg, va_list ap) { ode_fail(num, msg, ap); }
void ode_message_handler(int, const char*, va_list) {}  // warnings: the run's own checks decide

}  // namespace

void ode_init_process() {
  static bool done = false;
  if (done) return;
  done = true;
  dInitODE2(0);
  dSetErrorHandler(&ode_error_handler);
  dSetDebugHandler(&ode_error_handler);
  dSetMessageHandler(&ode_message_handler);
  register_terrain_geom_class();
}

void ode_init_thread() { dAllocateODEDataForThread(dAllocateMaskAll); }

RunResult simulate_run(const Terrain& terrain, const SimSetup& setup, const RunOptions& opt) {
  RunResult out;
  try {
    SimRun run(terrain, setup, opt);
    try {
      run.run();
    } catch (const std::exception& e) {
      fail(run.w, run.state, e.what());
    }
    out = std::move(run.state.result);
  } catch (const std::exception& e) {
    out.record = sim_error_record(terrain.index, terrain.terrain_class, setup.foot, setup.variant, setup.sim.dt,
                                  std::string("set-up failed: ") + e.what());
  }
  return out;
}

std::uint64_t record_hash(const RunRecord& r) {
  Fnv f;
  for (const ServoSample& s : r.samples) {
    f.add(s.t); f.add(s.hip_x); f.add(s.hip_y); f.add(s.body_pitch); f.add(s.leg_angle);
    f.add(s.foot_x); f.add(s.foot_y); f.add(s.fn); f.add(s.ft); f.add(s.slip_speed);
    f.add(s.tb_cmd); f.add(s.tb_applied); f.add(s.fh); f.add(s.ground_angle_est);
    f.add(s.penetration); f.add(s.segment); f.add(s.flags);
  }
  f.add(static_cast<int>(r.end.outcome));
  f.add(static_cast<int>(r.end.cause));
  f.add(r.end.sim_time_s);
  return f.h;
}

}  // namespace hop
