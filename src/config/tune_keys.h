// tune_keys.h: the parameters of [tune] read from tune.parameters ("KEY LO HI [log]").
#pragma once

#include <string>
#include <vector>

#include "config/config.h"

namespace hop {

/// One tuned key and its bounds; with `log`, the optimiser moves on log(value).
struct TuneParameter {
  std::string key;
  double lo = 0, hi = 0;
  bool log = false;
};

/// What is wrong with a tune.parameters list ("" when nothing is): an empty list, an entry that is
/// not "KEY LO HI [log]", a key that is not a tunable number key, bounds outside the key's range or
/// not lo < hi, a log scale with lo <= 0, a key listed twice.
std::string tune_parameters_problem(const std::vector<std::string>& entries);
/// The parsed tune.parameters of a config (validated when it was read).
std::vector<TuneParameter> tune_parameters(const Config& c);
/// The parameters tuned for `foot`: all but the feet.X keys of another foot X.
std::vector<TuneParameter> tune_parameters_for(const Config& c, const std::string& foot);
/// The config of the training terrains: batch.terrains, batch.seed and (unless "mix") the class
/// weights from [tune]; batch.levels and the rest of [terrain] as they are.
Config training_terrain_config(const Config& c);

}  // namespace hop
