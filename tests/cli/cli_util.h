// cli_util.h: helpers of the command-line tests — run hopbench in a folder, read the options a
// subcommand takes from its --help, and the flags a message names.
#pragma once

#include <regex>
#include <set>
#include <string>

#include "tests/test_util.h"

namespace hoptest {

/// hopbench ARGS run in folder `cwd` (stdout and stderr together in `out`); a run without its
/// progress line.
inline int hopbench_in(const std::string& cwd, const std::string& args, std::string* out = nullptr) {
  const bool run = args.rfind("run ", 0) == 0;
  return run_command("cd '" + cwd + "' && '" + hopbench_exe() + "' " + args + (run ? " --progress never" : ""), out);
}

/// hopbench ARGS; stdout only in `out` (stderr to `err` when given).
inline int hopbench_split(const std::string& cwd, const std::string& args, std::string* out, std::string* err) {
  TempDir scratch;
  const std::string e = scratch.file("stderr");
  int rc = run_command("(cd '" + cwd + "' && '" + hopbench_exe() + "' " + args + " 2>'" + e + "')", out);
  if (err) *err = read_text(e);
  return rc;
}

/// Whether nothing is at `path`.
inline bool path_kind_missing(const std::string& path) { return access(path.c_str(), F_OK) != 0; }

/// Every "--flag" in a text.
inline std::set<std::string> flags_in(const std::string& text) {
  std::set<std::string> out;
  static const std::regex flag("(^|[^A-Za-z0-9-])(--[a-z][a-z-]*[a-z])");
  for (std::sregex_iterator it(text.begin(), text.end(), flag), end; it != end; ++it) out.insert((*it)[2]);
  return out;
}

/// The options a subcommand takes, read from `hopbench CMD --help` (the lines that start with one).
inline std::set<std::string> options_of(const std::string& cmd) {
  std::string help;
  run_command("'" + hopbench_exe() + "' " + cmd + " --help", &help);
  std::set<std::string> out;
  static const std::regex opt("^\\s+(-h,)?(--[a-z][a-z-]*[a-z])");
  std::size_t pos = 0;
  while (pos < help.size()) {
    std::size_t nl = help.find('\n', pos);
    const std::string line = help.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    std::smatch m;
    if (std::regex_search(line, m, opt)) out.insert(m[2]);
    if (nl == std::string::npos) break;
    pos = nl + 1;
  }
  return out;
}

/// The help line of one option of a subcommand ("" when it has none).
inline std::string help_line(const std::string& cmd, const std::string& option) {
  std::string help;
  run_command("'" + hopbench_exe() + "' " + cmd + " --help", &help);
  std::size_t pos = 0;
  while (pos < help.size()) {
    std::size_t nl = help.find('\n', pos);
    std::string line = help.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    const std::size_t b = line.find_first_not_of(' ');
    if (b != std::string::npos && line.compare(b, option.size() + 1, option + " ") == 0) return line.substr(b);
    if (nl == std::string::npos) break;
    pos = nl + 1;
  }
  return "";
}

}  // namespace hoptest
