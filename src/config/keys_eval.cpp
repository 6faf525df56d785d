// keys_eval.cpp: the [eval] keys (owner: evaluator). Reasons for the defaults:
// docs/evaluation.md.
#include "config/config.h"

namespace hop {

void add_eval_keys(std::vector<KeyDef>& k) {
  // falls (the simulator ends a run on them)
  k.push_back(real_key("eval.slip_speed", "m/s", 0.001, 10,
                       "tangential foot speed in stance above which the foot slips",
                       [](Config& c) -> double& { return c.eval.slip_speed; }));
  k.push_back(real_key("eval.slip_min_s", "s", 0, 1, "shortest slipping that counts as a slip event",
                       [](Config& c) -> double& { return c.eval.slip_min_s; }));
  // touchdown skid vs stance slip (docs/evaluation.md: why the leg's force and why these defaults)
  k.push_back(real_key("eval.skid_load_fraction", "1", 0, 100,
                       "the leg is loaded once its axial force reaches this fraction of the hopper's weight; "
                       "a slip that starts before is a touchdown skid",
                       [](Config& c) -> double& { return c.eval.skid_load_fraction; }));
  k.push_back(real_key("eval.skid_window_s", "s", 0, 1,
                       "the leg counts as loaded at the latest this long after touchdown (the whole rule for "
                       "records without the hopper's weight)",
                       [](Config& c) -> double& { return c.eval.skid_window_s; }));
  k.push_back(real_key("eval.max_tilt_deg", "deg", 5, 180, "body tilt beyond which the hopper has fallen",
                       [](Config& c) -> double& { return c.sim.max_tilt_deg; }));
  k.push_back(real_key("eval.collapse_fraction", "1", 0, 1,
                       "leg collapse: hip lower than this fraction of the leg rest length above the ground",
                       [](Config& c) -> double& { return c.sim.collapse_fraction; }));
  k.push_back(real_key("eval.stall_s", "s", 0.1, 600, "stall: no liftoff for this long",
                       [](Config& c) -> double& { return c.sim.stall_s; }));

  // events and strides
  k.push_back(real_key("eval.contact_debounce_s", "s", 0, 0.1,
                       "the foot-contact flag must hold this long to make a touchdown or a liftoff",
                       [](Config& c) -> double& { return c.eval.contact_debounce_s; }));
  k.push_back(real_key("eval.min_flight_s", "s", 0, 1,
                       "a break in foot contact shorter than this is a bounce within the stance, not a liftoff",
                       [](Config& c) -> double& { return c.eval.min_flight_s; }));
  k.push_back(real_key("eval.friction_fn_floor", "N", 0, 1000,
                       "friction use |Ft|/Fn is taken only where the normal force is above this",
                       [](Config& c) -> double& { return c.eval.friction_fn_floor; }));
  k.push_back(real_key("eval.ground_angle_window_s", "s", 0.001, 1,
                       "early-stance window over which the foot's ground-angle estimate is averaged",
                       [](Config& c) -> double& { return c.eval.ground_angle_window_s; }));

  // stride chaos
  k.push_back(int_key("eval.stride_min_n", "1", 3, 100000,
                      "strides needed for stride CV, return-map slope and period",
                      [](Config& c) -> int& { return c.eval.stride_min_n; }));
  k.push_back(int_key("eval.period_max", "1", 0, 100000,
                      "largest stride period tested in the second half of the series (0 = a quarter of the strides)",
                      [](Config& c) -> int& { return c.eval.period_max; }));
  k.push_back(real_key("eval.period_tol", "1", 0, 1,
                       "period k when RMS(h[n+k] - h[n]) / SD(h) is below this, h the second half of the series",
                       [](Config& c) -> double& { return c.eval.period_tol; }));
  k.push_back(int_key("eval.sampen_m", "1", 1, 10, "sample entropy template length",
                      [](Config& c) -> int& { return c.eval.sampen_m; }));
  k.push_back(real_key("eval.sampen_r", "1", 0.001, 2, "sample entropy tolerance as a fraction of the SD",
                       [](Config& c) -> double& { return c.eval.sampen_r; }));
  k.push_back(int_key("eval.sampen_min_n", "1", 10, 100000, "strides needed for sample entropy",
                      [](Config& c) -> int& { return c.eval.sampen_min_n; }));
  k.push_back(int_key("eval.lyapunov_min_n", "1", 20, 100000, "strides needed for the Lyapunov exponent",
                      [](Config& c) -> int& { return c.eval.lyapunov_min_n; }));
  k.push_back(int_key("eval.lyapunov_dim", "1", 1, 10, "Lyapunov: embedding dimension",
                      [](Config& c) -> int& { return c.eval.lyapunov_dim; }));
  k.push_back(int_key("eval.lyapunov_delay", "1", 1, 10, "Lyapunov: embedding delay, strides",
                      [](Config& c) -> int& { return c.eval.lyapunov_delay; }));
  k.push_back(int_key("eval.lyapunov_theiler", "1", 0, 50,
                      "Lyapunov: nearest neighbours more than this many strides apart",
                      [](Config& c) -> int& { return c.eval.lyapunov_theiler; }));
  k.push_back(int_key("eval.lyapunov_fit_start", "1", 0, 20, "Lyapunov: first divergence step of the slope fit",
                      [](Config& c) -> int& { return c.eval.lyapunov_fit_start; }));
  k.push_back(int_key("eval.lyapunov_fit_end", "1", 1, 50, "Lyapunov: last divergence step of the slope fit",
                      [](Config& c) -> int& { return c.eval.lyapunov_fit_end; }));
  k.push_back(int_key("eval.prediction_neighbours", "1", 1, 50,
                      "chaos test: neighbours averaged by the local-constant one-step prediction",
                      [](Config& c) -> int& { return c.eval.prediction_neighbours; }));
  k.push_back(int_key("eval.surrogates", "1", 0, 1000,
                      "chaos test: Gaussian-copula AR surrogates the exponent and the prediction error are ranked against",
                      [](Config& c) -> int& { return c.eval.surrogates; }));
  k.push_back(int_key("eval.linear_surrogate_order", "1", 1, 10, "chaos test: AR order of the Gaussian-copula null",
                      [](Config& c) -> int& { return c.eval.linear_surrogate_order; }));
  k.push_back(real_key("eval.chaos_alpha", "1", 1e-6, 0.5,
                       "chaos test: chaotic when its p-value is at most this",
                       [](Config& c) -> double& { return c.eval.chaos_alpha; }));

  // statistics
  k.push_back(real_key("eval.alpha", "1", 1e-6, 0.5,
                       "significance level of the paired comparisons in comparisons.csv",
                       [](Config& c) -> double& { return c.eval.alpha; }));
}

}  // namespace hop
