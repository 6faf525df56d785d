// config_keys_hopper.cpp: the [hopper], [controller], [feet.*] and [sim] keys (owner: simulator).
#include "config.h"

namespace hop {

void add_hopper_keys(std::vector<KeyDef>& k) {
  k.push_back(variant_ok(real_key("hopper.body_mass", "kg", 0.1, 1000, "mass of the body (balance arm)",
                                  [](Config& c) -> double& { return c.hopper.body_mass; })));
  k.push_back(variant_ok(real_key("controller.control_period_s", "s", 0.001, 1,
                                  "period of the locomotion controller; commands are held between ticks",
                                  [](Config& c) -> double& { return c.controller.control_period_s; })));
  k.push_back(variant_ok(bool_key("controller.anti_slip", "the anti-slip torque constraint on or off",
                                  [](Config& c) -> bool& { return c.controller.anti_slip; })));
  KeyDef fe = real_key("controller.friction_estimate", "1", 0, 5,
                       "anti-slip friction estimate K, or \"adaptive\" (see controller.adaptive_*)",
                       [](Config& c) -> double& { return c.controller.friction_estimate; });
  fe.type = KeyType::RealOrAdaptive;
  fe.adaptive_flag = [](Config& c) -> bool& { return c.controller.friction_adaptive; };
  k.push_back(variant_ok(fe));
  k.push_back(variant_ok(real_key("controller.desired_speed", "m/s", -5, 5, "desired forward speed",
                                  [](Config& c) -> double& { return c.controller.desired_speed; })));
  k.push_back(variant_ok(real_key("sim.dt", "s", 1e-5, 0.01, "physics step",
                                  [](Config& c) -> double& { return c.sim.dt; })));
}

}  // namespace hop
