// config.h: the resolved configuration of a batch and the key table behind the TOML parser.
//
// Every config key is declared once, in a KeyDef (name, type, unit, range, doc, and the field it
// sets). The TOML reader, `--set`, `[[variants]]`, the resolved `config.toml` writer and
// docs/config.md all come from that one table. Module owners add their keys in
// src/config/keys_<module>.cpp, each key with one macro of src/config/key_decl.h.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "eval/params.h"
#include "terrain/params.h"
#include "control/params.h"
#include "model/params.h"
#include "sim/params.h"
#include "util/foot.h"
#include "util/hash.h"

namespace hop {

/// [batch]: what to run.
struct BatchParams {
  std::uint64_t seed = 1;         ///< batch seed
  int terrains = 120;             ///< number of generated terrains
  double duration_s = kDefaultRunDurationS;  ///< simulated seconds per run at most, s
  std::vector<std::string> feet = foot_names();  ///< foot designs to run (their letters, util/foot.h)
  int threads = 0;                ///< worker threads, 0 = all cores
  std::vector<std::string> terrain_files;  ///< user profiles to run instead of generated terrains
  int levels = 11;                ///< difficulty levels per terrain class (terrain/difficulty.h); 0 = none
  double jitter = 0;              ///< SD of each run's start position and height, m; 0 = off
  std::uint64_t jitter_seed = 0;  ///< mixed into each run's jitter draw (a new sample of the same batch)
  std::string sampler = "grid";   ///< grid: the fixed levels; adaptive: Psi-chosen difficulties in rounds
  int round_size = 12;            ///< adaptive: terrains per round (docs/evaluation.md, "Adaptive sampling")
  std::string boundary_fit = "auto";  ///< d50 by the logistic fit or the posterior; auto: the sampler's own
  /// a finished batch folder whose terrains.csv sets every terrain's difficulty ("" = off: the levels)
  std::string difficulties_from;
};

/// Whether a batch's failure boundaries come from the posterior over (d50, slope, lapse) (eval/psi.h)
/// rather than the logistic fit (eval/boundary.h): batch.boundary_fit, "auto" meaning the posterior
/// for the adaptive sampler and for difficulties from another batch, the logistic fit for the grid.
bool posterior_boundaries(const BatchParams& b);

/// The default tune.parameters: the controller's tuning parameters but desired_speed (the task),
/// each with its bounds (src/config/keys_tune.cpp).
std::vector<std::string> default_tune_parameters();

/// [tune]: `hopbench tune` — what to tune, for which feet, on which terrains, with which optimiser
/// (docs/tuning.md). `hopbench run` reads and writes these keys but does not use them.
struct TuneParams {
  /// "KEY LO HI" or "KEY LO HI log": a number key of [controller], [hopper], [feet.*] or [sim] and
  /// its bounds (within the key's range); a feet.X key is tuned for foot X only
  std::vector<std::string> parameters = default_tune_parameters();
  std::vector<std::string> feet = foot_names();  ///< feet to tune, each on its own
  double distance_weight = 0.25;  ///< 1, lambda of the objective: falls share + lambda * (1 - distance share)
  int terrains = 24;              ///< training terrains
  std::uint64_t terrain_seed = 1001;  ///< batch seed of the training terrains
  std::string terrain_class = "mix";  ///< training terrain class: mix (terrain.classes) or one class
  int budget = 40;                ///< evaluations per foot
  std::string optimizer = "LN_NELDERMEAD";  ///< NLopt algorithm or cmaes (docs/tuning.md, "Which optimiser")
  std::uint64_t optimizer_seed = 1;     ///< NLopt's random seed (GN_CRS2_LM draws its population)
  int validation_terrains = 48;         ///< held-out terrains: default against tuned, per foot
  std::uint64_t validation_seed = 2002; ///< batch seed of the held-out terrains (not tune.terrain_seed)
  int population = 0;  ///< cmaes: candidates per round (0: 4 + floor(3 ln n) for n tuned keys)
  int tiebreak_terrains = 0;           ///< terrains on which evaluations sharing the best objective run again (0: off)
  std::uint64_t tiebreak_seed = 3003;  ///< batch seed of the tie-break terrains (not a training or held-out seed)
};

/// A config value as written in TOML or on the command line.
using Value = std::variant<bool, std::int64_t, double, std::string, std::vector<std::string>>;

/// A named set of overrides ([[variants]]): one batch runs every (terrain, foot, variant).
struct Variant {
  std::string name = "base";
  std::vector<std::pair<std::string, Value>> overrides;  ///< key -> value, in file order
};

/// Every section of the configuration but [[variants]].
struct ConfigSections {
  BatchParams batch;
  TerrainParams terrain;
  HopperParams hopper;
  ControllerParams controller;
  FeetParams feet;
  SimParams sim;
  SolverParams solver;  ///< keyed sim.* with [sim]
  EvalParams eval;
  TuneParams tune;
};

/// The whole configuration. Model (what does not change during a run) only; no run state.
/// (A variant's resolved config copies the sections only: copying every variant for each of n
/// variants made a config of thousands of variants quadratic to resolve.)
struct Config : ConfigSections {
  std::vector<Variant> variants = {Variant{}};
};

/// Bad configuration: the message names the file, line and key. The CLI exits 2 on it. A source
/// with several errors throws one ConfigError holding all of them, one a line (ConfigErrors).
struct ConfigError : std::runtime_error {
  explicit ConfigError(const std::string& message) : std::runtime_error(message), listed_(message) {}
  /// The listed messages (one a line) and the number left out: what() ends "... and N more errors".
  ConfigError(const std::string& listed, std::size_t unlisted);
  const std::string& listed() const { return listed_; }  ///< what() without the "... and N more" line
  std::size_t unlisted() const { return unlisted_; }

 private:
  std::string listed_;
  std::size_t unlisted_ = 0;
};

/// At most this many errors of one source (a config file, the command line) are reported; the rest
/// are counted.
constexpr std::size_t kMaxConfigErrors = 20;

/// Collects the errors of one source, so that a file with two mistakes names both of them.
class ConfigErrors {
 public:
  /// Runs f(); a ConfigError it throws is recorded (every line of it, and the errors it left
  /// unlisted) instead of passed on.
  template <class F>
  void attempt(F&& f) {
    try {
      f();
    } catch (const ConfigError& e) {
      add(e.listed());
      unlisted_ += e.unlisted();
    }
  }
  /// Records one message (a message of several lines counts as that many errors).
  void add(const std::string& message);
  bool empty() const { return messages_.empty(); }
  std::size_t count() const { return messages_.size() + unlisted_; }
  /// Throws one ConfigError: the first kMaxConfigErrors messages, one a line, then
  /// "... and N more errors" when there were more. Does nothing when there were none.
  void throw_if_any() const;

 private:
  std::vector<std::string> messages_;
  std::size_t unlisted_ = 0;  ///< errors of a ConfigError recorded whole, counted but not listed
};

enum class KeyType { Bool, Int, Real, Choice, StringList, RealOrAdaptive, Seed };

/// One config key. `field` functions return a reference into a Config.
struct KeyDef {
  std::string name;    ///< dotted, e.g. "controller.friction_estimate"
  KeyType type = KeyType::Real;
  std::string unit;    ///< "m", "kg", "N/m", "1" (dimensionless), "" for bool/choice
  double min = 0;      ///< inclusive range for Int/Real/RealOrAdaptive
  double max = 0;
  std::string doc;     ///< one line
  std::vector<std::string> choices;  ///< Choice / StringList: allowed values (none: any string)
  bool in_variants = false;          ///< may be overridden in [[variants]]
  /// false for a key added after batches were made: at its default value it is left out of
  /// config_hash, so that those batches (whose config.toml lacks it) still verify and compare
  bool hashed_at_default = true;
  /// true for a key that only reads a batch's runs (its stride metrics, statistics, boundaries):
  /// `hopbench report DIR --set` re-reads a finished batch with another value
  bool rereads = false;

  // accessors; exactly one is set, matching `type`
  bool& (*bool_field)(Config&) = nullptr;
  int& (*int_field)(Config&) = nullptr;
  double& (*real_field)(Config&) = nullptr;
  std::string& (*string_field)(Config&) = nullptr;
  std::vector<std::string>& (*list_field)(Config&) = nullptr;
  std::uint64_t& (*seed_field)(Config&) = nullptr;
  bool& (*adaptive_flag)(Config&) = nullptr;  ///< RealOrAdaptive: set when the value is "adaptive"
  /// StringList: what is wrong with the whole list ("" when nothing is), beyond its choices
  std::string (*list_check)(const std::vector<std::string>&) = nullptr;
};

// builders behind the macros of config/key_decl.h (the keys_*.cpp files use those)
KeyDef real_key(const char* name, const char* unit, double lo, double hi, const char* doc,
                double& (*field)(Config&));
KeyDef int_key(const char* name, const char* unit, int lo, int hi, const char* doc,
               int& (*field)(Config&));
KeyDef bool_key(const char* name, const char* doc, bool& (*field)(Config&));
KeyDef seed_key(const char* name, const char* doc, std::uint64_t& (*field)(Config&));
KeyDef choice_key(const char* name, std::vector<std::string> choices, const char* doc,
                  std::string& (*field)(Config&));
KeyDef list_key(const char* name, std::vector<std::string> choices, const char* doc,
                std::vector<std::string>& (*field)(Config&));
KeyDef real_or_adaptive_key(const char* name, const char* unit, double lo, double hi, const char* doc,
                            double& (*field)(Config&), bool& (*adaptive)(Config&));

/// Marks a key as allowed in [[variants]] (any key of [controller], [hopper], [feet.*], [sim]).
KeyDef variant_ok(KeyDef k);
/// Marks a key added after batches were made: left out of config_hash while at its default, so
/// those batches verify and compare as they are (hashed_at_default = false).
KeyDef late_key(KeyDef k);
/// Marks a key that only reads the runs (rereads = true): report --set may change it.
KeyDef reading_key(KeyDef k);

/// The key table: every key of every section, in documentation order.
const std::vector<KeyDef>& key_table();
const KeyDef* find_key(const std::string& name);

// per-module key lists (src/config/keys_<module>.cpp)
void add_batch_keys(std::vector<KeyDef>& keys);
void add_terrain_keys(std::vector<KeyDef>& keys);
void add_hopper_keys(std::vector<KeyDef>& keys);  ///< [hopper], [controller], [feet.*], [sim]
void add_eval_keys(std::vector<KeyDef>& keys);
void add_tune_keys(std::vector<KeyDef>& keys);  ///< [tune] (src/config/keys_tune.cpp)

/// A key that was renamed: the old name is still read (with a deprecation message).
struct KeyRename {
  const char* old_name;
  const char* new_name;
};
const std::vector<KeyRename>& renamed_keys();
/// The current name of `name`: itself, or the new name of a renamed key, after a message on stderr
/// "WHERE: key 'OLD' is deprecated: it is now 'NEW'"; "" for a retired key (read and ignored, after a
/// message), which the caller skips.
std::string current_key_name(const std::string& name, const std::string& where);

/// Built-in defaults (the same values as data/configs/default.toml).
Config default_config();
/// Reads a TOML file on top of the defaults. Throws ConfigError naming file, line and key of every
/// bad key (a TOML syntax error stops the reading: only that one is named).
/// Relative paths in batch.terrain_files are taken relative to the file's folder.
Config load_config(const std::string& path);
/// Makes every path of batch.terrain_files absolute and canonical (symbolic links and "..", where
/// they exist, resolved); a relative one is taken relative to `base_dir` ("" = the working
/// directory). Then DIR/config.toml names the same files from any working directory.
void resolve_terrain_paths(Config& c, const std::string& base_dir);
/// Applies "KEY=VALUE" (from --set); `where` names the source in messages ("--set").
void apply_setting(Config& c, const std::string& key_equals_value, const std::string& where);
/// Sets one key to a value, validating type and range. Throws ConfigError prefixed by `where`.
void set_key(Config& c, const std::string& key, const Value& v, const std::string& where);
/// Checks relations between keys (e.g. feet names, variant names unique). Throws ConfigError
/// naming every relation that does not hold.
void validate(const Config& c, const std::string& where);
/// The config with one variant's overrides applied.
Config resolve_variant(const Config& base, const Variant& v);
/// The resolved config as TOML, every key written (re-reading it gives the same Config);
/// with `with_docs`, a comment with unit, range and description above each key.
std::string to_toml(const Config& c, bool with_docs = false);
/// A stable hash (hex) of to_toml(c) with batch.threads left out (it does not change results), and
/// every key of hashed_at_default = false that is at its default: FNV-1a from `basis` (util/hash.h:
/// kFnvOffset; kSeedBasis for batches of hash scheme 1).
std::string config_hash(const Config& c, std::uint64_t basis = kFnvOffset);
/// The keys (table order) whose values differ between a and b.
std::vector<std::string> changed_keys(const Config& a, const Config& b);
/// A key's value as config.toml writes it (`key` in the key table).
std::string key_value_text(const Config& c, const std::string& key);
/// The keys of rereads = true in table order, each between `quote`s, joined "a, b and c".
std::string reading_key_list(const std::string& quote);
/// docs/config.md: every key with type, unit, range, default and doc.
std::string config_markdown();

}  // namespace hop
