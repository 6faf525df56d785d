// run_summary.cpp: the last lines `hopbench run` prints — what a comparison of batches like this can
// flag, and the batch's totals (falls by foot, runs, wall time, where the report is).
#include <algorithm>
#include <cstdio>

#include "batch/run_summary.h"
#include "eval/regression.h"
#include "eval/summary.h"

namespace hop {

/// The last line on stderr (a Slurm task's log ends with it): the shard, its runs (how many this
/// invocation ran, how many an earlier one had kept), falls by foot, wall time. Returns the exit
/// status (3 when every run failed).
int print_summary(const BatchPlan& plan, const std::vector<RunRow>& rows, double wall, const std::string& dir,
                  const Shard& shard, std::int64_t run_now) {
  std::string by_foot;
  std::int64_t errors = 0;
  for (const std::string& f : plan.feet) {
    int n = 0, falls = 0;
    for (const RunRow& r : rows)
      if (r.foot == f) {
        ++n;
        falls += is_fall(r) ? 1 : 0;
      }
    if (n > 0) by_foot += " " + f + " " + std::to_string(falls) + "/" + std::to_string(n);  // a shard may lack a foot
  }
  for (const RunRow& r : rows) errors += is_sim_error(r) ? 1 : 0;
  const long long kept = static_cast<long long>(rows.size()) - static_cast<long long>(run_now);
  const std::string what = shard.count > 1 ? "shard " + shard.str() + " done" : "done";
  // what a nightly comparison of batches like this can see, before the last line (which names the report)
    const int labels = static_cast<int>(plan.feet.size() * plan.variant_configs.size());
  std::fputs(("hopbench: " + describe_detectable_rise(plan.terrain_count, labels, plan.config.eval.alpha,
                                                       kDefaultRegressionMargin)).c_str(),
             stderr);
  std::fprintf(stderr, "hopbench: %s, %zu runs (%lld run now, %lld kept from before; %lld sim_error), "
               "falls by foot:%s, %.1f s wall -> %s (open %s/report.html)\n",
               what.c_str(), rows.size(), static_cast<long long>(run_now), kept, static_cast<long long>(errors),
               by_foot.c_str(), wall, dir.c_str(), dir.c_str());
  return errors == static_cast<std::int64_t>(rows.size()) && !rows.empty() ? 3 : 0;
}

/// print_summary's exit status, the lines on stderr only with opt.print_summary.
int print_summary_or_status(const BatchPlan& plan, const std::vector<RunRow>& rows, double wall,
                            const std::string& dir, const BatchOptions& opt, std::int64_t run_now) {
  if (opt.print_summary) return print_summary(plan, rows, wall, dir, opt.shard, run_now);
  const bool all_failed = !rows.empty() && std::all_of(rows.begin(), rows.end(), [](const RunRow& r) {
    return is_sim_error(r);
  });
  return all_failed ? 3 : 0;
}

}  // namespace hop
