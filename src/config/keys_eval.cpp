// keys_eval.cpp: the [eval] keys (owner: evaluator). Reasons for the defaults:
// docs/evaluation.md.
#include "config/key_decl.h"

namespace hop {

void add_eval_keys(std::vector<KeyDef>& k) {
  // slips
  k.push_back(HOP_REAL_KEY("eval.slip_speed", "m/s", 0.001, 10,
                           "tangential foot speed in stance above which the foot slips", eval.slip_speed));
  k.push_back(
      HOP_REAL_KEY("eval.slip_min_s", "s", 0, 1, "shortest slipping that counts as a slip event", eval.slip_min_s));
  // touchdown skid vs stance slip (docs/evaluation.md: why the leg's force and why these defaults)
  k.push_back(HOP_REAL_KEY("eval.skid_load_fraction", "1", 0, 100,
                           "the leg is loaded once its axial force reaches this fraction of the hopper's weight; "
                           "a slip that starts before is a touchdown skid",
                           eval.skid_load_fraction));
  k.push_back(HOP_REAL_KEY("eval.skid_window_s", "s", 0, 1,
                           "the leg counts as loaded at the latest this long after touchdown (the whole rule for "
                           "records without the hopper's weight)",
                           eval.skid_window_s));

  // events and strides
  k.push_back(HOP_REAL_KEY("eval.contact_debounce_s", "s", 0, 0.1,
                           "the foot-contact flag must hold this long to make a touchdown or a liftoff",
                           eval.contact_debounce_s));
  k.push_back(HOP_REAL_KEY("eval.min_flight_s", "s", 0, 1,
                           "a break in foot contact shorter than this is a bounce within the stance, not a liftoff",
                           eval.min_flight_s));
  k.push_back(HOP_REAL_KEY("eval.friction_fn_floor", "N", 0, 1000,
                           "friction use |Ft|/Fn is taken only where the normal force is above this",
                           eval.friction_fn_floor));
  k.push_back(HOP_REAL_KEY("eval.ground_angle_window_s", "s", 0.001, 1,
                           "early-stance window over which the foot's ground-angle estimate is averaged",
                           eval.ground_angle_window_s));

  // stride chaos and statistics: read from the runs' strides and outcomes (report --set re-reads
  // a finished batch with them); the keys above are applied while a run is evaluated
  auto read = [&k](KeyDef d) { k.push_back(reading_key(std::move(d))); };
  // stride chaos
  read(HOP_INT_KEY("eval.stride_min_n", "1", 3, 100000, "strides needed for stride CV, return-map slope and period",
                   eval.stride_min_n));
  read(HOP_INT_KEY("eval.period_max", "1", 0, 100000,
                   "largest stride period tested in the second half of the series (0 = a quarter of the strides)",
                   eval.period_max));
  read(HOP_REAL_KEY("eval.period_tol", "1", 0, 1,
                    "period k when RMS(h[n+k] - h[n]) / SD(h) is below this, h the second half of the series",
                    eval.period_tol));
  read(HOP_INT_KEY("eval.sampen_m", "1", 1, 10, "sample entropy template length", eval.sampen_m));
  read(HOP_REAL_KEY("eval.sampen_r", "1", 0.001, 2, "sample entropy tolerance as a fraction of the SD", eval.sampen_r));
  read(HOP_INT_KEY("eval.sampen_min_n", "1", 10, 100000, "strides needed for sample entropy", eval.sampen_min_n));
  read(HOP_INT_KEY("eval.lyapunov_min_n", "1", 20, 100000, "strides needed for the Lyapunov exponent",
                   eval.lyapunov_min_n));
  read(HOP_INT_KEY("eval.lyapunov_dim", "1", 1, 10, "Lyapunov: embedding dimension", eval.lyapunov_dim));
  read(HOP_INT_KEY("eval.lyapunov_delay", "1", 1, 10, "Lyapunov: embedding delay, strides", eval.lyapunov_delay));
  read(HOP_INT_KEY("eval.lyapunov_theiler", "1", 0, 50,
                   "Lyapunov: nearest neighbours more than this many strides apart", eval.lyapunov_theiler));
  read(HOP_INT_KEY("eval.lyapunov_fit_start", "1", 0, 20, "Lyapunov: first divergence step of the slope fit",
                   eval.lyapunov_fit_start));
  read(HOP_INT_KEY("eval.lyapunov_fit_end", "1", 1, 50, "Lyapunov: last divergence step of the slope fit",
                   eval.lyapunov_fit_end));
  read(HOP_INT_KEY("eval.prediction_neighbours", "1", 1, 50,
                   "chaos test: neighbours averaged by the local-constant one-step prediction",
                   eval.prediction_neighbours));
  read(HOP_INT_KEY("eval.surrogates", "1", 0, 1000,
                   "chaos test: Gaussian-copula AR surrogates the exponent and the prediction error are ranked "
                   "against",
                   eval.surrogates));
  read(HOP_INT_KEY("eval.linear_surrogate_order", "1", 1, 10, "chaos test: AR order of the Gaussian-copula null",
                   eval.linear_surrogate_order));
  read(HOP_REAL_KEY("eval.chaos_alpha", "1", 1e-6, 0.5, "chaos test: chaotic when its p-value is at most this",
                    eval.chaos_alpha));

  // statistics
  read(HOP_REAL_KEY("eval.alpha", "1", 1e-6, 0.5, "significance level of the paired comparisons in comparisons.csv",
                    eval.alpha));

  // torque-limited stances (docs/evaluation.md: why a control period)
  k.push_back(HOP_REAL_KEY("eval.torque_limited_min_s", "s", 0, 10,
                           "a stance is torque-limited when the anti-slip layer clipped the balance torque this "
                           "long in all within it",
                           eval.torque_limited_min_s));
}

}  // namespace hop
