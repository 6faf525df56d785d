// keys_tune.cpp: the [tune] keys (`hopbench tune`, docs/tuning.md) and the parsing of
// tune.parameters.
#include <cmath>
#include <sstream>

#include "config/format.h"
#include "config/key_decl.h"
#include "config/set_number.h"
#include "config/tune_keys.h"

namespace hop {

namespace {

constexpr const char* kClassPrefix = "terrain.classes.";

// one entry "KEY LO HI [log]" into `p`; "" or what is wrong with it
std::string parse_entry(const std::string& entry, TuneParameter& p) {
  std::istringstream in(entry);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  const std::string what = "entry '" + entry + "'";
  if (w.size() < 3 || w.size() > 4 || (w.size() == 4 && w[3] != "log"))
    return what + " is not \"KEY LO HI\" or \"KEY LO HI log\"";
  p.key = w[0];
  p.log = w.size() == 4;
  if (toml_float(w[1], p.lo) != NumberRead::ok || toml_float(w[2], p.hi) != NumberRead::ok ||
      !std::isfinite(p.lo) || !std::isfinite(p.hi))
    return what + ": the bounds must be finite numbers";
  const KeyDef* k = find_key(p.key);
  if (!k) return what + ": '" + p.key + "' is not a config key";
  if (k->type != KeyType::Real || !k->in_variants)
    return what + ": '" + p.key + "' cannot be tuned (only a number key of [controller], [hopper], [feet.*] or [sim])";
  if (!(p.lo < p.hi)) return what + ": the lower bound must be below the upper bound";
  if (p.lo < k->min || p.hi > k->max)
    return what + ": bounds [" + format_real(p.lo) + ", " + format_real(p.hi) + "] are outside the key's range " +
           format_range(*k);
  if (p.log && p.lo <= 0) return what + ": a log scale needs a positive lower bound";
  return "";
}

}  // namespace

std::vector<std::string> default_tune_parameters() {
  // about a factor 5 each way of the hand-tuned defaults (src/control/params.h), gains on a log scale
  return {"controller.hop_height_m 0.15 0.5",   "controller.hop_slope_gain 0 2",
          "controller.stance_kp 30 750 log",    "controller.stance_kd 15 375 log",
          "controller.flight_kp 8 200 log",     "controller.flight_kd 0.8 20 log",
          "controller.stance_time 0.12 0.45",   "controller.speed_gain 0.05 0.6",
          "controller.touchdown_load 5 80 log", "controller.max_leg_angle 0.25 0.9"};
}

std::string tune_parameters_problem(const std::vector<std::string>& entries) {
  if (entries.empty()) return "the list is empty (give at least one \"KEY LO HI\")";
  std::vector<std::string> seen;
  for (const std::string& e : entries) {
    TuneParameter p;
    if (std::string why = parse_entry(e, p); !why.empty()) return why;
    for (const std::string& s : seen)
      if (s == p.key) return "'" + p.key + "' is listed twice";
    seen.push_back(p.key);
  }
  return "";
}

std::vector<TuneParameter> tune_parameters(const Config& c) {
  std::vector<TuneParameter> out;
  for (const std::string& e : c.tune.parameters) {
    TuneParameter p;
    if (std::string why = parse_entry(e, p); !why.empty()) throw ConfigError("key 'tune.parameters': " + why);
    out.push_back(p);
  }
  return out;
}

std::vector<TuneParameter> tune_parameters_for(const Config& c, const std::string& foot) {
  std::vector<TuneParameter> out;
  for (const TuneParameter& p : tune_parameters(c))
    if (p.key.rfind("feet.", 0) != 0 || p.key.rfind("feet." + foot + ".", 0) == 0) out.push_back(p);
  return out;
}

Config training_terrain_config(const Config& c) {
  Config t = c;
  t.batch.terrains = c.tune.terrains;
  t.batch.seed = c.tune.terrain_seed;
  if (c.tune.terrain_class != "mix")
    for (const KeyDef& k : key_table())
      if (k.name.rfind(kClassPrefix, 0) == 0)
        k.real_field(t) = k.name == kClassPrefix + c.tune.terrain_class ? 1.0 : 0.0;
  return t;
}

void add_tune_keys(std::vector<KeyDef>& k) {
  KeyDef params = HOP_LIST_KEY("tune.parameters",
                               "the keys to tune, each \"KEY LO HI\" or \"KEY LO HI log\" (bounds within the key's "
                               "range; log: the optimiser moves on log(value)); a feet.X key is tuned for foot X only; "
                               "default: the controller's tuning parameters but desired_speed (the task)",
                               tune.parameters);
  params.list_check = tune_parameters_problem;
  k.push_back(params);
  k.push_back(HOP_LIST_KEY("tune.feet", "the feet to tune, each on its own (either case: stored as A, B, C)",
                           tune.feet, "A", "B", "C"));
  k.push_back(HOP_REAL_KEY("tune.distance_weight", "1", 0, 10,
                           "lambda of the objective: falls share + lambda * (1 - distance share), the distance share "
                           "being each run's distance over controller.desired_speed * batch.duration_s, at most 1",
                           tune.distance_weight));
  k.push_back(HOP_INT_KEY("tune.terrains", "", 1, 100000, "training terrains: every candidate runs on all of them",
                          tune.terrains));
  k.push_back(HOP_SEED_KEY("tune.terrain_seed", "batch seed of the training terrains", tune.terrain_seed));
  std::vector<std::string> classes = {"mix"};
  for (const KeyDef& d : k)
    if (d.name.rfind(kClassPrefix, 0) == 0) classes.push_back(d.name.substr(std::string(kClassPrefix).size()));
  k.push_back(::hop::choice_key("tune.terrain_class", classes,
                                "class of the training (and held-out) terrains: mix = terrain.classes as set, or one "
                                "class",
                                [](Config& c) -> std::string& { return c.tune.terrain_class; }));
  k.push_back(HOP_INT_KEY("tune.budget", "", 1, 100000, "evaluations per foot (each one batch of the training terrains)",
                          tune.budget));
  k.push_back(::hop::choice_key("tune.optimizer", {"LN_BOBYQA", "LN_SBPLX", "LN_NELDERMEAD", "LN_COBYLA", "GN_CRS2_LM", "cmaes"},
                                "NLopt's derivative-free algorithm, or cmaes (CMA-ES, rounds of tune.population "
                                "candidates; docs/tuning.md, \"Which optimiser\")",
                                [](Config& c) -> std::string& { return c.tune.optimizer; }));
  k.push_back(HOP_SEED_KEY("tune.optimizer_seed", "the optimiser's random seed (NLopt's, or CMA-ES's draws)",
                           tune.optimizer_seed));
  k.push_back(HOP_INT_KEY("tune.validation_terrains", "", 1, 100000,
                          "held-out terrains on which the default and the tuned config are compared per foot",
                          tune.validation_terrains));
  k.push_back(HOP_SEED_KEY("tune.validation_seed",
                           "batch seed of the held-out terrains (must differ from tune.terrain_seed)",
                           tune.validation_seed));
  k.push_back(HOP_INT_KEY("tune.population", "", 0, 10000,
                          "candidates per round of cmaes, run in parallel together (0: 4 + floor(3 ln n), n the "
                          "keys tuned for the foot); the NLopt methods ask one candidate per round",
                          tune.population));
  k.push_back(late_key(HOP_INT_KEY("tune.tiebreak_terrains", "", 0, 100000,
                                   "when several evaluations of a foot share the best objective, each runs again on "
                                   "this many other terrains (tune.tiebreak_seed) and the best there is kept; 0: the "
                                   "first is kept (docs/tuning.md, \"The tie-break\")",
                                   tune.tiebreak_terrains)));
  k.push_back(late_key(HOP_SEED_KEY("tune.tiebreak_seed",
                                    "batch seed of the tie-break terrains (must differ from tune.terrain_seed and "
                                    "tune.validation_seed)",
                                    tune.tiebreak_seed)));
}

}  // namespace hop
