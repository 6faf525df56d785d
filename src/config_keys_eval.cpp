// config_keys_eval.cpp: the [eval] keys (owner: evaluator).
#include "config.h"

namespace hop {

void add_eval_keys(std::vector<KeyDef>& k) {
  k.push_back(real_key("eval.slip_speed", "m/s", 0.001, 10,
                       "tangential foot speed in stance above which the foot slips",
                       [](Config& c) -> double& { return c.eval.slip_speed; }));
  k.push_back(real_key("eval.slip_min_s", "s", 0, 1, "shortest slipping that counts as a slip event",
                       [](Config& c) -> double& { return c.eval.slip_min_s; }));
  k.push_back(real_key("eval.max_tilt_deg", "deg", 5, 180, "body tilt beyond which the hopper has fallen",
                       [](Config& c) -> double& { return c.eval.max_tilt_deg; }));
  k.push_back(real_key("eval.collapse_fraction", "1", 0, 1,
                       "leg collapse: hip lower than this fraction of the leg rest length above the ground",
                       [](Config& c) -> double& { return c.eval.collapse_fraction; }));
  k.push_back(real_key("eval.stall_s", "s", 0.1, 600, "stall: no liftoff for this long",
                       [](Config& c) -> double& { return c.eval.stall_s; }));
}

}  // namespace hop
