// test_util.h: small helpers shared by the tests (temporary directories and files, running hopbench).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace hoptest {

/// A fresh temporary directory, removed at the end of the scope.
struct TempDir {
  std::string path;
  TempDir() {
    char tmpl[] = "/tmp/hopbench-test-XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() { std::system(("rm -rf '" + path + "'").c_str()); }
  std::string file(const std::string& name) const { return path + "/" + name; }
};

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs a shell command; returns its exit status and (in `out`) its stdout+stderr.
inline int run_command(const std::string& cmd, std::string* out = nullptr) {
  std::string full = cmd + " 2>&1";
  FILE* p = popen(full.c_str(), "r");
  if (!p) return -1;
  std::string text;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
  int st = pclose(p);
  if (out) *out = text;
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

/// The hopbench executable of this build.
inline std::string hopbench_exe() { return std::string(HOPBENCH_BINARY_DIR) + "/hopbench"; }

/// Runs `hopbench ARGS`; its exit status, and its stdout+stderr in `out`.
inline int run_hopbench(const std::string& args, std::string* out = nullptr) {
  return run_command(hopbench_exe() + " " + args, out);
}

/// Starts `args` (args[0] the executable) as a child process with stderr to /dev/null; its pid, or
/// -1 when fork fails.
inline pid_t spawn_quiet(std::vector<std::string> args) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  if (!std::freopen("/dev/null", "w", stderr)) _exit(126);
  execv(argv[0], argv.data());
  _exit(127);
}

/// The first of `files` that is empty in batch folder a or differs between a and b; "" when none.
inline std::string first_differing_file(const std::string& a, const std::string& b,
                                        const std::vector<std::string>& files) {
  for (const std::string& f : files) {
    const std::string x = read_text(a + "/" + f);
    if (x.empty() || x != read_text(b + "/" + f)) return f;
  }
  return "";
}

}  // namespace hoptest
