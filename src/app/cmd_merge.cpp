// cmd_merge.cpp: `hopbench merge` — shard directories into the unsharded batch's files.
#include <memory>

#include "app/commands.h"
#include "batch/batch.h"

namespace hop {

Subcommand add_merge_command(CLI::App& app) {
  struct Args {
    std::vector<std::string> dirs;
    std::string out;
    bool force = false, allow_mixed = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* mrg = app.add_subcommand("merge", "merge shard directories into the unsharded batch's files");
  mrg->add_option("SHARD_DIR", a->dirs, "shard directories")->type_name("DIR")->required();
  mrg->add_option("--out", a->out, "output directory")->type_name("DIR")->required();
  mrg->add_flag("--force", a->force,
                "replace a batch in --out (only its own files; a merge's own unfinished output is replaced anyway)");
  mrg->add_flag("--allow-mixed", a->allow_mixed,
                "merge shards made by different hopbench versions or commits (manifest.json names every one)");
  return {mrg, [a] { return merge_batches(a->dirs, a->out, a->force, a->allow_mixed); }};
}

}  // namespace hop
