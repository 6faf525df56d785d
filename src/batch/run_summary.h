// run_summary.h: the last lines `hopbench run` prints (src/batch/run_summary.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "batch/batch.h"
#include "eval/rows.h"

namespace hop {

/// The last line on stderr (a Slurm task's log ends with it), after the line of what a comparison
/// of batches like this can flag. Returns the exit status (3 when every run failed).
int print_summary(const BatchPlan& plan, const std::vector<RunRow>& rows, double wall, const std::string& dir,
                  const Shard& shard, std::int64_t run_now);
/// print_summary when opt.print_summary, else only the exit status (an evaluation batch of a tune).
int print_summary_or_status(const BatchPlan& plan, const std::vector<RunRow>& rows, double wall,
                            const std::string& dir, const BatchOptions& opt, std::int64_t run_now);

}  // namespace hop
