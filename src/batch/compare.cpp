// compare.cpp: `hopbench compare` — the regression verdict of a candidate batch against a baseline.
#include <algorithm>
#include <cstdio>
#include <set>

#include "batch/batch.h"
#include "batch/batch_files.h"
#include "batch/output.h"
#include "batch/verify.h"
#include "eval/boundary.h"
#include "eval/csv.h"
#include "eval/regression.h"
#include "eval/regression_adaptive.h"
#include "terrain/terrain_io.h"
#include "util/files.h"

namespace hop {

namespace {

// a finished batch whose files are what its manifest.json claims (without a manifest nothing says
// which terrains its runs were made on)
BatchCheck verify_comparable(const std::string& dir) {
  BatchCheck c = verify_batch(dir);
  if (!c.has_manifest && c.ok())
    c.problems.push_back(dir + "/manifest.json: missing: nothing says what terrain set and config the runs were made on");
  else if (c.has_manifest && !c.complete && c.ok())
    c.problems.push_back(dir + "/manifest.json: the batch is unfinished (\"complete\": false); finish it with --resume");
  require_verified(c, "compare");
  return c;
}

// how a batch was sampled and its boundaries fitted (its config.toml)
struct DirMethod {
  bool adaptive;   // batch.sampler = "adaptive"
  bool posterior;  // d50 from the posterior (posterior_boundaries)
};
DirMethod dir_method(const std::string& dir) {
  const Config c = load_dir_config(dir);
  return {c.batch.sampler == "adaptive", posterior_boundaries(c.batch)};
}

// the terrains two batches pair are the same terrains: their copies hold the same bytes
void check_same_terrain_copies(const std::string& base, const std::string& cand, const std::set<int>& terrains) {
  for (int t : terrains) {
    const std::string name = terrain_file_name(t), stem = name.substr(0, name.size() - 4);
    for (const std::string& f : {name, stem + ".obstacles.csv"}) {
      const std::string x = base + "/terrains/" + f, y = cand + "/terrains/" + f;
      const bool hx = path_kind(x) == PathKind::regular, hy = path_kind(y) == PathKind::regular;
      if (hx != hy || (hx && read_file_nofollow(x) != read_file_nofollow(y)))
        throw UsageError("compare: not comparable: terrain " + std::to_string(t) + " has the same class and difficulty "
                         "in both batches but another profile (" + x + ", " + y + "): the terrain generator or its "
                         "settings differ");
    }
  }
}

}  // namespace

int compare_dirs(const std::string& baseline, const std::string& candidate, const CompareOptions& opt) {
  const double alpha = opt.alpha, margin = opt.margin;
  const std::string& out_csv = opt.out_csv;
  if (!(alpha > 0 && alpha < 1)) throw UsageError("--alpha must be in (0, 1)");
  if (!(margin >= 0 && margin <= 1)) throw UsageError("--margin must be in [0, 1]");
  if (!(opt.margin_d >= 0 && opt.margin_d <= 1)) throw UsageError("--margin-d must be in [0, 1]");
  // a directory, device, fifo or socket at --out is refused before anything is read
  const std::string out_target = out_csv.empty() ? "" : output_file_beside_batches("--out", out_csv);
  const std::string out_d_target =
      opt.out_boundaries_csv.empty() ? "" : output_file_beside_batches("--out-boundaries", opt.out_boundaries_csv);
  for (const std::string& d : {baseline, candidate})
    if (!file_exists(d + "/runs.csv")) throw UsageError(d + "/runs.csv: missing (not a finished batch?)");
  std::vector<RunRow> base, cand;
  try {
    base = read_runs_csv(baseline + "/runs.csv");
    cand = read_runs_csv(candidate + "/runs.csv");
  } catch (const CsvError& e) {
    throw UsageError(e.what());
  }
  // each batch is what its manifest claims, and the two ran on one terrain set (adaptive: on the
  // terrains they pair)
  const BatchCheck a = verify_comparable(baseline), b = verify_comparable(candidate);
  const DirMethod ma = dir_method(baseline), mb = dir_method(candidate);
  const bool adaptive = ma.adaptive || mb.adaptive, posterior = ma.posterior || mb.posterior;
  if (!adaptive && a.terrain_set_hash != b.terrain_set_hash)
    throw UsageError("compare: not comparable: the terrain sets differ (the terrain copies of " + baseline + " hash to " +
                     a.terrain_set_hash + ", of " + candidate + " to " + b.terrain_set_hash + ")");
  BatchComparison cmp;
  try {
    const CompareReading reading = adaptive    ? CompareReading::adaptive
                                   : posterior ? CompareReading::posterior
                                               : CompareReading::logistic;
    cmp = compare_runs(base, cand, reading, alpha, margin, opt.margin_d);
    if (adaptive) {
      check_same_terrain_copies(baseline, candidate, cmp.agree);
      std::printf("adaptive: %zu terrains ran alike in both batches (fall rates paired on them); d50 of every run "
                  "from the two posteriors (unpaired)\n\n", cmp.agree.size());
    } else if (posterior) {
      std::printf("posterior boundaries (batch.boundary_fit): fall rates paired on the terrain set; d50 from the two "
                  "posteriors (unpaired)\n\n");
    }
  } catch (const NotComparable& e) {
    throw UsageError(std::string("compare: not comparable: ") + e.what());
  }
  const RegressionReport& rep = cmp.rates;
  const BoundaryRegressionReport& brep = cmp.d50;
  std::fputs(format_regression_table(rep).c_str(), stdout);
  if (!brep.rows.empty()) std::fputs(("\n" + format_boundary_regression_table(brep)).c_str(), stdout);
  // what a comparison of this size can see at all: a "no regression" of a small batch says little
  int labels = 0, pairs = 0;
  for (const RegressionRow& r : rep.rows)
    if (r.terrain_class == "all") {
      pairs = labels++ == 0 ? r.pairs : std::min(pairs, r.pairs);
    }
  if (labels > 0) std::fputs(describe_detectable_rise(pairs, labels, alpha, margin).c_str(), stdout);
  if (!out_csv.empty()) {
    std::string s = regression_csv_header();
    for (const RegressionRow& r : rep.rows) s += format_csv(r);
    write_output_file(out_target, s);
    std::fprintf(stderr, "hopbench: compare: wrote %s\n", out_csv.c_str());
  }
  if (!out_d_target.empty()) {
    std::string s = boundary_regression_csv_header();
    for (const BoundaryRegressionRow& r : brep.rows) s += format_csv(r);
    write_output_file(out_d_target, s);
    std::fprintf(stderr, "hopbench: compare: wrote %s\n", opt.out_boundaries_csv.c_str());
  }
  return cmp.regression() ? 1 : 0;
}

}  // namespace hop
