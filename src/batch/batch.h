// batch.h: the batch runner — every (terrain, foot, variant) of a config, in parallel (OpenMP),
// deterministic, durable (journal + --resume), shardable — and the commands built on its files
// (merge, compare, report, replay, terrain). This is the interface the hopbench executable calls.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "config/config.h"
#include "eval/regression.h"
#include "sim/simulation.h"
#include "terrain/terrain.h"

namespace hop {

/// Which part of a batch a process runs: runs whose index i has i % count == index - 1.
struct Shard {
  int index = 1;  ///< 1-based, K of K/N
  int count = 1;  ///< N
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};
/// Parses "K/N" (1 <= K <= N). Throws UsageError.
Shard parse_shard(const std::string& s);
/// The shard of a Slurm array task: K = SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1,
/// N = SLURM_ARRAY_TASK_COUNT (and SLURM_ARRAY_TASK_MAX - MIN + 1 = N when MAX is set: a stepped or
/// sparse --array does not number its tasks 1..N). `env` returns a variable's value, null when unset.
/// Throws UsageError naming the variable that is missing (outside an array job) or wrong.
Shard slurm_array_shard(const std::function<const char*(const char*)>& env);
/// `--shard`: "K/N", or "auto" for slurm_array_shard() of the process environment.
Shard shard_option(const std::string& s);

/// Where the shards of a batch write (`--shard-dirs`, "%K" standing for the shard number) and how
/// long a shard waits for the others before each round.
struct ShardDirs {
  std::string pattern;
  double wait_s = 3600;
  /// The folder of shard k (1-based).
  std::string dir(int k) const;
};

/// `--progress`: automatic = live on a terminal, plain lines elsewhere; always = live; plain = plain
/// lines (one every progress_interval_s, for log files such as a Slurm job's); never.
enum class ProgressMode { automatic, always, plain, never };

struct BatchOptions {
  std::string out_dir = "hopbench-out";
  int threads = 0;  ///< 0 = batch.threads, and 0 there = all cores
  Shard shard;
  ShardDirs shard_dirs;  ///< --shard-dirs, --shard-wait (an adaptive batch in shards)
  bool resume = false;
  bool force = false;
  ProgressMode progress = ProgressMode::automatic;
  double progress_interval_s = 10;  ///< between two plain progress lines
  std::string command_line;  ///< for manifest.json and the resume hint
  bool allow_large = false;  ///< --allow-large: skip check_batch_size
  bool write_report = true;  ///< false: no report.html (a batch that is part of a tune)
  bool print_summary = true; ///< false: no closing lines on stderr (the caller reports)
};

/// What the runs of a batch are: terrains × feet (by letter) × variants (config order).
/// Run index = (terrain · feet + foot) · variants + variant, which is also the order of the CSV rows.
struct BatchPlan {
  Config config;
  std::vector<std::string> feet;      ///< sorted letters
  std::vector<Config> variant_configs;  ///< config resolved for each variant
  int terrain_count = 0;
  bool from_files = false;
  std::vector<double> difficulties;   ///< per generated terrain with batch.levels > 0, else empty

  std::int64_t run_count() const {
    return static_cast<std::int64_t>(terrain_count) * static_cast<std::int64_t>(feet.size()) *
           static_cast<std::int64_t>(variant_configs.size());
  }
  struct RunId {
    int terrain, foot, variant;
  };
  RunId decode(std::int64_t run) const;
  /// The shard (0-based, of `count`) that holds run `run`: (place in its terrain's block + terrain)
  /// mod count. Consecutive runs go to consecutive shards, and the block's start moves one shard on
  /// with each terrain, so every foot and variant spreads evenly over the shards (with run mod N,
  /// three feet in three shards put one foot in each, and the slowest foot's shard kept an array
  /// waiting).
  int shard_of(std::int64_t run, int count) const;
  bool in_shard(std::int64_t run, const Shard& shard) const { return shard_of(run, shard.count) == shard.index - 1; }
  /// The runs of `shard`, in run order.
  std::vector<std::int64_t> shard_runs(const Shard& shard) const;
  /// Terrain i of the batch: generated from (seed, i) or read from the i-th terrain file.
  Terrain terrain(int i) const;
  /// What the simulator needs for run `id`: its variant's model, controller and solver, its foot,
  /// and its start jitter (batch.jitter) drawn from the run's own seed.
  SimSetup setup(const RunId& id) const;
};

/// Builds the plan; validates the config, terrain params and every terrain file (UsageError).
BatchPlan make_plan(const Config& cfg);

/// The simulator's set-up from a variant-resolved config and a foot.
SimSetup sim_setup(const Config& cfg, Foot foot);

/// The least ground a run needs between its start and sim.end_margin_m before the profile's end.
constexpr double kMinRunTravelM = 2.0;
/// Refuses (UsageError naming `path`) a terrain too short for a run with these sim margins: the start
/// within sim.start_margin_m of the profile's start, or less than kMinRunTravelM between the start
/// and sim.end_margin_m before its end. The message gives the length a level profile needs.
void check_terrain_room(const Terrain& t, const SimParams& sim, const std::string& path);

/// Refuses (UsageError naming `path`) a profile whose copy in a batch's terrains/ (segments or
/// obstacles, as the batch writes them) would be larger than `limit` bytes — the largest terrain file
/// hopbench reads (kMaxTerrainFileBytes) — so that the batch can always be replayed from its copy.
void check_terrain_copy_size(const Terrain& t, const std::string& path, std::uint64_t limit);

/// The start perturbation of run (terrain, foot, variant) for batch.jitter (none when it is 0):
/// x and height with SD = jitter, pitch and leg angle jitter / leg length, speed jitter / 0.1 s.
StartJitter start_jitter(const Config& cfg, int terrain, Foot foot, const std::string& variant);

/// What a batch (its shard) will take, estimated from its plan before it runs.
struct BatchSize {
  std::int64_t runs = 0;
  double disk_bytes = 0;    ///< runs.csv, strides.csv, events.csv and the terrain files
  double memory_bytes = 0;  ///< the journal index of its runs
};
BatchSize estimate_batch_size(const BatchPlan& plan, const Shard& shard);
/// The most runs a batch (shard) may have without --allow-large.
constexpr std::int64_t kMaxRunsWithoutOverride = 10'000'000;
/// Refuses (UsageError, before anything is written) a batch of more than kMaxRunsWithoutOverride
/// runs, more estimated bytes (from 1 GB on) than its output file system has free, or more
/// estimated memory than half of the machine's, unless opt.allow_large.
void check_batch_size(const BatchPlan& plan, const BatchOptions& opt);

/// `hopbench run`. Returns the exit status (0 ok, 3 every run failed or I/O, 130 interrupted).
/// Throws UsageError (exit 2) for bad input found before anything is written.
int run_batch(const Config& cfg, const BatchOptions& opt);

/// `hopbench merge`: shard directories → one directory with the bytes of the unsharded batch. Every
/// shard is checked first (its rows exactly its runs, in order, its files what its manifest claims,
/// one hopbench build for all unless `allow_mixed`); `force` replaces a batch in out_dir (a merge's
/// own unfinished output is replaced anyway).
int merge_batches(const std::vector<std::string>& shard_dirs, const std::string& out_dir, bool force = false,
                  bool allow_mixed = false);

/// `hopbench compare` options (docs/evaluation.md, "Regression verdict").
struct CompareOptions {
  double alpha = 0.05;             ///< significance after Holm
  double margin = kDefaultRegressionMargin;  ///< smallest fall-rate increase that counts
  double margin_d = 0.05;          ///< smallest d50 drop that counts (its interval must exclude 0)
  std::string out_csv;             ///< --out: the fall-rate verdicts as CSV
  std::string out_boundaries_csv;  ///< --out-boundaries: the d50 verdicts as CSV
};

/// `hopbench compare`: exit 0 (no regression), 1 (a fall-rate or a d50 regression); UsageError when
/// not comparable.
int compare_dirs(const std::string& baseline, const std::string& candidate, const CompareOptions& opt);

/// `hopbench report` options.
struct ReportDirOptions {
  std::string out_file;  ///< --out: the page here instead of DIR/report.html (DIR/report-partial.html)
  int strobes = 6;       ///< --strobes: sample runs re-simulated for strobe pictures, [0, 100]
  /// --set KEY=VALUE: a finished batch re-read with these values of keys that only read the runs
  /// (KeyDef::rereads), config.toml and manifest.json rewritten to say so
  std::vector<std::string> sets;
};

/// `hopbench report`. A finished batch: re-evaluates the stride metrics and rewrites runs.csv,
/// summary.csv, comparisons.csv, boundaries.csv and report.html (holding the folder's lock). An
/// unfinished one (a journal: running, or killed): a page of the runs done so far, marked partial,
/// read from the journal without the lock and without writing anything of the batch's
/// (docs/report.md, "Partial report"). Prints what it wrote.
int report_dir(const std::string& dir, const ReportDirOptions& opt = {});

/// `hopbench replay`: one run with a trace; prints its runs.csv line to stdout.
struct ReplayOptions {
  std::string dir;           ///< batch directory (with terrain_index), or empty
  int terrain_index = -1;
  std::string terrain_file;  ///< or a user's profile
  std::string config_file;   ///< with terrain_file: optional config
  std::string foot = "C";
  std::string variant;       ///< empty = the first variant
  std::vector<std::string> settings;  ///< --set KEY=VALUE
  std::string svg_file, trace_file;
  double strobe_ms = 50;
  double trace_ms = 0;   ///< period of the trace CSV, ms, positive; 0 = not given: strobe_ms
  bool new_run = false;  ///< --new-run: simulate a run the batch did not make (another foot, --set)
};
/// Returns 0, or 1 when the run is the batch's and differs from its row of runs.csv; UsageError for
/// bad options (a period below the physics step, ...).
int replay_run(const ReplayOptions& opt);

/// `hopbench terrain`; `force` replaces a terrain set (finished or interrupted) in out_dir.
int terrain_command(const Config& cfg, std::uint64_t seed, int count, const std::string& out_dir,
                    bool svg, bool force = false);

}  // namespace hop
