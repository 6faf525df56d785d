// params.h: the [eval] section — thresholds of the evaluator (spec sections 7 and 8).
//
// Every field is a config key `eval.<name>` (src/config_keys_eval.cpp); docs/evaluation.md gives
// the reason for each default.
#pragma once

namespace hop {

/// Evaluator thresholds ([eval] in the config).
struct EvalParams {
  // --- falls (used by the simulator to end a run) ---
  double slip_speed = 0.05;   ///< m/s, tangential speed above which a stance foot slips, [0.001, 10]
  double slip_min_s = 0.01;   ///< s, shortest slip that counts as a slip event, [0, 1]
  double max_tilt_deg = 60;   ///< deg, body tilt beyond which the hopper has fallen, [5, 180]
  double collapse_fraction = 0.3;  ///< hip lower than this fraction of leg rest length above ground = collapse, [0, 1]
  double stall_s = 3.0;       ///< s without liftoff = stall, [0.1, 600]

  // --- events and strides ---
  double contact_debounce_s = 0.005;  ///< s, the contact flag must hold this long to make a touchdown or liftoff, [0, 0.1]
  double min_flight_s = 0.1;          ///< s, a break in contact shorter than this is a bounce within the stance, not a liftoff, [0, 1]
  double friction_fn_floor = 5.0;     ///< N, friction use |Ft|/Fn is taken only where Fn is above this, [0, 1000]
  double ground_angle_window_s = 0.05;  ///< s, early-stance window over which the foot's ground-angle estimate is averaged, [0.001, 1]

  // --- stride chaos ---
  int stride_min_n = 10;        ///< strides needed for CV, return-map slope and period, [3, 100000]
  int period_max = 8;           ///< largest period k tested, [1, 64]
  double period_tol = 0.05;     ///< period k when RMS(x[n+k] - x[n]) / SD below this, [0, 1]
  int sampen_m = 2;             ///< sample entropy template length, [1, 10]
  double sampen_r = 0.2;        ///< sample entropy tolerance as a fraction of the SD, (0, 2]
  int sampen_min_n = 100;       ///< strides needed for sample entropy, [10, 100000]
  int lyapunov_min_n = 50;      ///< strides needed for the Lyapunov exponent, [20, 100000]
  int lyapunov_dim = 2;         ///< embedding dimension, [1, 10]
  int lyapunov_delay = 1;       ///< embedding delay, strides, [1, 10]
  int lyapunov_theiler = 1;     ///< nearest neighbours at least this many strides apart (|i - j| > it), [0, 50]
  int lyapunov_fit_start = 1;   ///< first divergence step of the slope fit, strides, [0, 20]
  int lyapunov_fit_end = 4;     ///< last divergence step of the slope fit, strides, [1, 50]
  int surrogates = 19;          ///< shuffled surrogates for the Lyapunov comparison, [0, 1000]
  double surrogate_sigma = 2.0; ///< chaotic when the exponent exceeds surrogate mean + this many SD, [0, 10]
  int linear_surrogate_order = 2;  ///< AR order of the linear surrogates (also required to be exceeded), 0 = shuffles only, [0, 10]

  // --- statistics ---
  double alpha = 0.05;          ///< significance level of the paired comparisons in comparisons.csv, (0, 0.5]
};

}  // namespace hop
