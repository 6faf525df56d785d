// main.cpp: the hopbench command line (CLI11). Parses, then runs the chosen subcommand (app/cmd_*.cpp).
//
// Exit status: 0 success; 1 `compare` found a regression (or a replay differs from its batch's row); 2 bad usage or bad input (nothing
// written); 3 runtime failure (I/O, every run failed); 128+signal when stopped by SIGINT/SIGTERM/SIGHUP.
#include <cstdio>
#include <string>
#include <vector>

#include "app/commands.h"
#include "util/errors.h"
#include "version.h"

using namespace hop;

namespace {

// one argument as a POSIX shell reads it back: as it is when it holds only safe characters, else in
// single quotes (a quote inside as '\''), so spaces, newlines and $ survive a copy into a shell
std::string shell_quoted(const std::string& a) {
  const bool safe = !a.empty() && a.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                      "0123456789_@%+=:,./-") == std::string::npos;
  if (safe) return a;
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// the command line for manifest.json and the resume hint, shell-quoted
std::string joined_args(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + shell_quoted(argv[i]);
  return s;
}

// a parse error: name an unknown subcommand rather than CLI11's "a subcommand is required"
int parse_failure(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
  std::string first = argc > 1 ? argv[1] : "";
  bool known = first.empty() || first[0] == '-';
  for (const CLI::App* sub : app.get_subcommands({})) known = known || sub->get_name() == first;
  if (!known)
    std::fprintf(stderr, "hopbench: unknown subcommand '%s'\n", first.c_str());
  else
    std::fprintf(stderr, "hopbench: %s\n", e.what());
  std::fprintf(stderr, "usage: hopbench {run|terrain|replay|report|compare|merge|config|chaos|verify|tune|subsets} [ARGS] "
                       "(see 'hopbench --help')\n");
  return 2;
}

// a message on stderr, "hopbench: " before each of its lines (a config with several errors)
void say(const std::string& prefix, const char* what) {
  std::string line;
  for (const char* p = what;; ++p) {
    if (*p == '\n' || *p == '\0') {
      if (!line.empty()) std::fprintf(stderr, "hopbench: %s%s\n", prefix.c_str(), line.c_str());
      line.clear();
      if (*p == '\0') break;
    } else {
      line += *p;
    }
  }
}

// runs the subcommand; every failure becomes a message and its exit status
int run_guarded(const std::function<int()>& run) {
  try {
    return run();
  } catch (const UsageError& e) {
    say("", e.what());
    return 2;
  } catch (const ConfigError& e) {
    say("", e.what());
    return 2;
  } catch (const RuntimeFailure& e) {
    say("", e.what());
    return 3;
  } catch (const std::exception& e) {
    say("error: ", e.what());
    return 3;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hopbench " HOPBENCH_VERSION
               " — batch terrain generator and evaluation harness for a planar one-legged hopper "
               "with anti-slip control (after Nagle 1995)"};
  app.set_version_flag("--version", std::string("hopbench " HOPBENCH_VERSION " (") + HOPBENCH_GIT_COMMIT + ")");
  app.require_subcommand(1);
  const std::vector<Subcommand> subcommands = {
      add_run_command(app, joined_args(argc, argv)), add_terrain_command(app), add_replay_command(app),
      add_report_command(app), add_compare_command(app), add_merge_command(app), add_config_command(app),
      add_chaos_command(app), add_verify_command(app), add_tune_command(app, joined_args(argc, argv)),
      add_subsets_command(app)};
  // after the subcommands: CLI11 copies a parent's footer into each subcommand made after it
  app.footer("Run 'hopbench SUBCOMMAND --help' for the flags of each subcommand.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    return parse_failure(app, e, argc, argv);
  }
  for (const Subcommand& s : subcommands)
    if (*s.cli) return run_guarded(s.run);
  return 2;
}
