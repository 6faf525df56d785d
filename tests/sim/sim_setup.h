// sim_setup.h: run setups for the sim tests without the config and batch layers. The defaults of a
// batch are the parameter structs' own (Config{} holds HopperParams{}, FeetParams{}, ...), so a
// default SimSetup with a foot and a duration is what the batch's sim_setup(Config, foot) makes of
// the default config.
#pragma once

#include "sim/simulation.h"

namespace hop {

/// The default setup of a run that lasts at most `duration_s`.
inline SimSetup default_setup(double duration_s) {
  SimSetup s;
  s.duration_s = duration_s;
  return s;
}

/// `s` for foot `foot`.
inline SimSetup sim_setup(SimSetup s, Foot foot) {
  s.foot = foot;
  return s;
}

}  // namespace hop
