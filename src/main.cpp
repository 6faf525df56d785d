// main.cpp: the hopbench command line (CLI11). Parses, then calls the plain C++ commands of hopcore.
//
// Exit status: 0 success; 1 `compare` found a regression; 2 bad usage or bad input (nothing
// written); 3 runtime failure (I/O, every run failed); 128+signal when stopped by SIGINT/SIGTERM.
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "batch.h"
#include "config.h"
#include "output.h"
#include "version.h"

using namespace hop;

namespace {

std::string joined_args(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

// config file (if any), then shorthands, then --set, in that order
Config build_config(const std::string& file, const std::vector<std::string>& shorthands,
                    const std::vector<std::string>& sets) {
  Config c = file.empty() ? default_config() : load_config(file);
  for (const std::string& s : shorthands) apply_setting(c, s, "command line (" + s + ")");
  for (const std::string& s : sets) apply_setting(c, s, "--set " + s);
  validate(c, "command line");
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hopbench " HOPBENCH_VERSION
               " — batch terrain generator and evaluation harness for a planar one-legged hopper "
               "with anti-slip control (after Nagle 1995)"};
  app.set_version_flag("--version", std::string("hopbench " HOPBENCH_VERSION " (") + HOPBENCH_GIT_COMMIT + ")");
  app.require_subcommand(1);
  app.footer("Run 'hopbench SUBCOMMAND --help' for the flags of each subcommand.");

  // run
  std::string run_config, out_dir = "hopbench-out", shard = "1/1", progress = "auto";
  int threads = 0;
  std::string terrains, seed, duration, feet;  // validated by the config reader (range, type)
  bool resume = false, force = false;
  std::vector<std::string> terrain_files, sets;
  auto* run = app.add_subcommand("run", "run a batch: every (terrain, foot, variant) of the config");
  run->add_option("CONFIG", run_config, "config file (TOML); default: the built-in default batch")
      ->check(CLI::ExistingFile);
  run->add_option("--out", out_dir, "output directory (default ./hopbench-out)");
  run->add_option("--terrains", terrains, "number of generated terrains (batch.terrains)");
  run->add_option("--seed", seed, "batch seed (batch.seed)");
  run->add_option("--duration", duration, "simulated seconds per run at most (batch.duration_s)");
  run->add_option("--feet", feet, "foot designs, e.g. A,B,C (batch.feet)");
  run->add_option("--threads", threads, "worker threads (default: batch.threads, 0 = all cores)")
      ->check(CLI::Range(0, 4096));  // the range of batch.threads; 100000 crashed in libgomp
  run->add_option("--shard", shard, "run the K-th of N disjoint parts of the batch, e.g. 2/8");
  run->add_flag("--resume", resume, "finish the missing runs of an existing output directory");
  run->add_flag("--force", force, "overwrite an existing output directory");
  run->add_option("--terrain-file", terrain_files, "run on this profile (CSV) instead of generated terrains; repeatable");
  run->add_option("--set", sets, "override any config key, KEY=VALUE; repeatable");
  run->add_option("--progress", progress, "progress line on stderr")->check(CLI::IsMember({"auto", "always", "never"}));
  run->get_option("--resume")->excludes("--force");

  // terrain
  std::string terrain_config, terrain_out = "hopbench-terrains", terrain_seed;
  int terrain_count = -1;  // -1: batch.terrains
  bool terrain_svg = false;
  auto* ter = app.add_subcommand("terrain", "generate terrains only (terrains.csv, terrains/T*.csv, --svg pictures)");
  ter->add_option("CONFIG", terrain_config, "config file (TOML); its [terrain] and [batch] are used")
      ->check(CLI::ExistingFile);
  ter->add_option("--seed", terrain_seed, "batch seed");
  ter->add_option("--count", terrain_count, "number of terrains (default batch.terrains)");
  ter->add_option("--out", terrain_out, "output directory (default ./hopbench-terrains)");
  ter->add_flag("--svg", terrain_svg, "also write terrains/T0000.svg: ground coloured by friction, obstacles");

  // replay
  ReplayOptions ro;
  std::vector<std::string> replay_pos;
  auto* rep = app.add_subcommand("replay", "replay one run with a trace and a strobe picture");
  rep->add_option("DIR_OR_CONFIG", replay_pos, "batch directory (with --terrain), or a config file (with --terrain-file)");
  rep->add_option("--terrain", ro.terrain_index, "terrain index in the batch directory");
  rep->add_option("--terrain-file", ro.terrain_file, "a terrain profile (CSV)")->check(CLI::ExistingFile);
  rep->add_option("--foot", ro.foot, "foot design A, B or C")->required();
  rep->add_option("--variant", ro.variant, "variant name (default: the first)");
  rep->add_option("--set", ro.settings, "override any config key, KEY=VALUE; repeatable");
  rep->add_option("--svg", ro.svg_file, "write the strobe picture (outline every --strobe-ms) here");
  rep->add_option("--trace", ro.trace_file, "write the trace CSV here");
  rep->add_option("--strobe-ms", ro.strobe_ms, "strobe and trace period, ms (default 50)");

  // report
  std::string report_dir_arg;
  auto* repo = app.add_subcommand("report", "rewrite summary.csv, comparisons.csv and report.html from the run files");
  repo->add_option("DIR", report_dir_arg, "batch directory")->required();

  // compare
  std::string base_dir, cand_dir, compare_out;
  double alpha = 0.05, margin = 0.02;
  auto* cmp = app.add_subcommand("compare", "nightly regression verdict: candidate batch against a baseline");
  cmp->add_option("BASELINE_DIR", base_dir, "baseline batch directory")->required();
  cmp->add_option("CANDIDATE_DIR", cand_dir, "candidate batch directory")->required();
  cmp->add_option("--alpha", alpha, "significance level after Holm adjustment (default 0.05)");
  cmp->add_option("--margin", margin, "smallest fall-rate increase that counts as a regression (default 0.02)");
  cmp->add_option("--out", compare_out, "also write the verdict table as CSV");

  // merge
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  auto* mrg = app.add_subcommand("merge", "merge shard directories into the unsharded batch's files");
  mrg->add_option("SHARD_DIR", merge_dirs, "shard directories")->required();
  mrg->add_option("--out", merge_out, "output directory")->required();

  // config
  std::string cfg_file;
  bool cfg_markdown = false;
  std::vector<std::string> cfg_sets;
  auto* cfgc = app.add_subcommand("config", "print the resolved config (all keys), or the key reference");
  cfgc->add_option("CONFIG", cfg_file, "config file (TOML)")->check(CLI::ExistingFile);
  cfgc->add_option("--set", cfg_sets, "override any config key, KEY=VALUE; repeatable");
  cfgc->add_flag("--markdown", cfg_markdown, "print docs/config.md: every key with unit, range, default");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    // name an unknown subcommand rather than CLI11's "a subcommand is required"
    std::string first = argc > 1 ? argv[1] : "";
    bool known = first.empty() || first[0] == '-';
    for (const CLI::App* sub : app.get_subcommands({})) known = known || sub->get_name() == first;
    if (!known)
      std::fprintf(stderr, "hopbench: unknown subcommand '%s'\n", first.c_str());
    else
      std::fprintf(stderr, "hopbench: %s\n", e.what());
    std::fprintf(stderr, "usage: hopbench {run|terrain|replay|report|compare|merge|config} [ARGS] "
                         "(see 'hopbench --help')\n");
    return 2;
  }

  try {
    if (*run) {
      std::vector<std::string> sh;
      if (!terrains.empty()) sh.push_back("batch.terrains=" + terrains);
      if (!seed.empty()) sh.push_back("batch.seed=" + seed);
      if (!duration.empty()) sh.push_back("batch.duration_s=" + duration);
      if (!feet.empty()) sh.push_back("batch.feet=" + feet);
      if (!terrain_files.empty()) {
        std::string list;
        for (const std::string& f : terrain_files) list += (list.empty() ? "" : ",") + f;
        sh.push_back("batch.terrain_files=" + list);
      }
      BatchOptions bo;
      bo.out_dir = out_dir;
      bo.threads = threads;
      bo.shard = parse_shard(shard);
      bo.resume = resume;
      bo.force = force;
      bo.progress = progress == "always" ? ProgressMode::always
                    : progress == "never" ? ProgressMode::never : ProgressMode::automatic;
      bo.command_line = joined_args(argc, argv);
      return run_batch(build_config(run_config, sh, sets), bo);
    }
    if (*ter) {
      std::vector<std::string> sh;
      if (!terrain_seed.empty()) sh.push_back("batch.seed=" + terrain_seed);
      Config c = build_config(terrain_config, sh, {});
      return terrain_command(c, c.batch.seed, terrain_count >= 0 ? terrain_count : c.batch.terrains,
                             terrain_out, terrain_svg);
    }
    if (*rep) {
      if (ro.terrain_file.empty()) {
        if (replay_pos.size() != 1 || ro.terrain_index < 0)
          throw UsageError("replay: give a batch directory and --terrain I, or --terrain-file FILE.csv [CONFIG.toml]");
        ro.dir = replay_pos[0];
      } else {
        if (replay_pos.size() > 1 || ro.terrain_index >= 0)
          throw UsageError("replay: with --terrain-file give at most a config file, and no --terrain");
        if (!replay_pos.empty()) ro.config_file = replay_pos[0];
      }
      return replay_run(ro);
    }
    if (*repo) return report_dir(report_dir_arg);
    if (*cmp) return compare_dirs(base_dir, cand_dir, alpha, margin, compare_out);
    if (*mrg) return merge_batches(merge_dirs, merge_out);
    if (*cfgc) {
      if (cfg_markdown) {
        std::fputs(config_markdown().c_str(), stdout);
        return 0;
      }
      std::fputs(to_toml(build_config(cfg_file, {}, cfg_sets), true).c_str(), stdout);
      return 0;
    }
  } catch (const UsageError& e) {
    std::fprintf(stderr, "hopbench: %s\n", e.what());
    return 2;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "hopbench: %s\n", e.what());
    return 2;
  } catch (const RuntimeFailure& e) {
    std::fprintf(stderr, "hopbench: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hopbench: error: %s\n", e.what());
    return 3;
  }
  return 2;
}
