// cmd_verify.cpp: `hopbench verify` — is a batch folder what its manifest.json and journal claim?
#include <memory>

#include "app/commands.h"
#include "batch/verify.h"

namespace hop {

Subcommand add_verify_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* ver = app.add_subcommand(
      "verify", "check a batch's files against its manifest.json and journal (exit 0: it is what it claims; 2: each "
                "problem named)");
  ver->add_option("DIR", *dir, "batch directory")->type_name("DIR")->required()->check(non_empty());
  return {ver, [dir] { return verify_command(*dir); }};
}

}  // namespace hop
