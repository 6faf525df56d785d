// cmd_compare.cpp: `hopbench compare` — the nightly regression verdict.
#include <memory>

#include "app/commands.h"
#include "batch/batch.h"

namespace hop {

Subcommand add_compare_command(CLI::App& app) {
  struct Args {
    std::string base, cand, out;
    double alpha = 0.05, margin = 0.02;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmp = app.add_subcommand("compare", "nightly regression verdict: candidate batch against a baseline");
  cmp->add_option("BASELINE_DIR", a->base, "baseline batch directory")->required();
  cmp->add_option("CANDIDATE_DIR", a->cand, "candidate batch directory")->required();
  cmp->add_option("--alpha", a->alpha, "significance level after Holm adjustment (default 0.05)");
  cmp->add_option("--margin", a->margin, "smallest fall-rate increase that counts as a regression (default 0.02)");
  cmp->add_option("--out", a->out, "also write the verdict table as CSV");
  return {cmp, [a] { return compare_dirs(a->base, a->cand, a->alpha, a->margin, a->out); }};
}

}  // namespace hop
