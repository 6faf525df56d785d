// params.h: the [eval] section — thresholds of the evaluator (spec section 7/8).
#pragma once

namespace hop {

/// Evaluator thresholds ([eval] in the config). The evaluator owner extends this.
struct EvalParams {
  double slip_speed = 0.05;   ///< m/s, tangential speed above which a stance foot slips
  double slip_min_s = 0.01;   ///< s, shortest slip that counts as a slip event
  double max_tilt_deg = 60;   ///< deg, body tilt beyond which the hopper has fallen
  double collapse_fraction = 0.3;  ///< hip lower than this fraction of leg rest length above ground = collapse
  double stall_s = 3.0;       ///< s without liftoff = stall
};

}  // namespace hop
