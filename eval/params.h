// params.h: the [eval] section — thresholds of the evaluator (docs/evaluation.md).
//
// Every field is a config key `eval.<name>` (src/config/keys_eval.cpp); docs/evaluation.md gives
// the reason for each default.
#pragma once

namespace hop {

/// Evaluator thresholds ([eval] in the config).
struct EvalParams {
  // --- slips (the fall thresholds keyed eval.* live in the simulator's SimParams) ---
  double slip_speed = 0.05;   ///< m/s, tangential speed above which a stance foot slips
  double slip_min_s = 0.01;   ///< s, shortest slip that counts as a slip event
  // an episode that starts before the leg is loaded is a touchdown skid, not a stance slip
  double skid_load_fraction = 1.0;  ///< the leg is loaded once its axial force Fh reaches this fraction of the weight
  double skid_window_s = 0.06;      ///< s, the leg counts as loaded at the latest this long after touchdown

  // --- events and strides ---
  double contact_debounce_s = 0.005;  ///< s, the contact flag must hold this long to make a touchdown or liftoff
  double min_flight_s = 0.1;          ///< s, a break in contact shorter than this is a bounce within the stance, not a liftoff
  double friction_fn_floor = 5.0;     ///< N, friction use |Ft|/Fn is taken only where Fn is above this
  double ground_angle_window_s = 0.05;  ///< s, early-stance window over which the foot's ground-angle estimate is averaged
  double torque_limited_min_s = 0.05;  ///< s, a stance is torque-limited when Tb is clipped this long in all (a control period)

  // --- stride chaos ---
  int stride_min_n = 10;        ///< strides needed for CV, return-map slope and period
  int period_max = 0;           ///< largest period tested, 0 = N/4 (periods are sought in the second half)
  double period_tol = 0.05;     ///< period k when RMS(h[n+k] - h[n]) / SD(h) below this, h the second half
  int sampen_m = 2;             ///< sample entropy template length
  double sampen_r = 0.2;        ///< sample entropy tolerance as a fraction of the SD
  int sampen_min_n = 100;       ///< strides needed for sample entropy
  int lyapunov_min_n = 50;      ///< strides needed for the Lyapunov exponent
  int lyapunov_dim = 2;         ///< embedding dimension
  int lyapunov_delay = 1;       ///< embedding delay, strides
  int lyapunov_theiler = 1;     ///< nearest neighbours at least this many strides apart (|i - j| > it)
  int lyapunov_fit_start = 1;   ///< first divergence step of the slope fit, strides
  int lyapunov_fit_end = 4;     ///< last divergence step of the slope fit, strides
  int prediction_neighbours = 4;  ///< neighbours averaged by the local-constant one-step prediction
  int surrogates = 39;          ///< Gaussian-copula AR surrogates of the chaos test (19 or more for chaos_alpha 0.05)
  int linear_surrogate_order = 2;  ///< AR order of the Gaussian-copula null
  double chaos_alpha = 0.05;    ///< chaotic when the test's p-value is at most this (39 surrogates: at most one beats the series)

  // --- statistics ---
  double alpha = 0.05;          ///< significance level of the paired comparisons in comparisons.csv
};

}  // namespace hop
