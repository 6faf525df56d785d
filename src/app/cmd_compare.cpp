// cmd_compare.cpp: `hopbench compare` — the nightly regression verdict.
#include <memory>

#include "app/commands.h"
#include "batch/batch.h"

namespace hop {

Subcommand add_compare_command(CLI::App& app) {
  struct Args {
    std::string base, cand;
    CompareOptions opt;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmp = app.add_subcommand("compare", "nightly regression verdict: candidate batch against a baseline");
  cmp->add_option("BASELINE_DIR", a->base, "baseline batch directory")->type_name("DIR")->required();
  cmp->add_option("CANDIDATE_DIR", a->cand, "candidate batch directory")->type_name("DIR")->required();
  cmp->add_option("--alpha", a->opt.alpha, "significance level after Holm adjustment (default 0.05)")
      ->check(non_empty());
  cmp->add_option("--margin", a->opt.margin, "smallest fall-rate increase that counts as a regression (default 0.02)")
      ->check(non_empty());
  cmp->add_option("--margin-d", a->opt.margin_d,
                  "smallest drop of a failure boundary d50 (difficulty units) that counts as a regression when "
                  "its 95 % interval excludes 0 (default 0.05)")
      ->check(non_empty());
  cmp->add_option("--out", a->opt.out_csv, "also write the verdict table as CSV")->type_name("FILE")->check(non_empty());
  cmp->add_option("--out-boundaries", a->opt.out_boundaries_csv, "also write the d50 verdict table as CSV")
      ->type_name("FILE")
      ->check(non_empty());
  return {cmp, [a] { return compare_dirs(a->base, a->cand, a->opt); }};
}

}  // namespace hop
