// hardening_signals.h: helpers for the kill and fault tests — start hopbench as a child process
// (its own pid, so that signals reach it and not a shell), wait for it, and check the CSV files of
// an output directory line by line.
#pragma once

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/test_util.h"

extern char** environ;

namespace hoptest {

/// Starts `exe args...` with stdout and stderr going to `log`; returns its pid.
inline pid_t spawn_logged(const std::string& exe, const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> all = {exe};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(&a[0]);
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

/// Exit status as the shell reports it: the code, or 128 + signal.
inline int status_code(int st) { return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st); }

/// Waits for pid; returns status_code.
inline int wait_for(pid_t pid) {
  int st = 0;
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  return status_code(st);
}

/// Whether pid has ended (then `code` gets its status) — without blocking.
inline bool has_ended(pid_t pid, int& code) {
  int st = 0;
  if (waitpid(pid, &st, WNOHANG) != pid) return false;
  code = status_code(st);
  return true;
}

/// Files under dir (relative paths, recursive, sorted) whose name ends with `suffix`.
inline std::vector<std::string> files_with_suffix(const std::string& dir, const std::string& suffix,
                                                  const std::string& rel = "") {
  std::vector<std::string> out;
  DIR* d = opendir((dir + "/" + rel).c_str());
  if (!d) return out;
  while (dirent* e = readdir(d)) {
    std::string n = e->d_name;
    if (n == "." || n == "..") continue;
    std::string r = rel.empty() ? n : rel + "/" + n;
    struct stat st {};
    stat((dir + "/" + r).c_str(), &st);
    if (S_ISDIR(st.st_mode)) {
      auto sub = files_with_suffix(dir, suffix, r);
      out.insert(out.end(), sub.begin(), sub.end());
    } else if (r.size() >= suffix.size() && r.compare(r.size() - suffix.size(), suffix.size(), suffix) == 0) {
      out.push_back(r);
    }
  }
  closedir(d);
  std::sort(out.begin(), out.end());
  return out;
}

/// Number of comma-separated fields of a CSV line (quotes respected).
inline int csv_fields(const std::string& line) {
  int n = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) ++n;
  }
  return n;
}

/// Problems of one CSV text: missing final newline, a line with another field count than the
/// header, a header other than `header`. Empty when the file is whole.
inline std::string csv_problems(const std::string& body, const std::string& header) {
  if (body.empty()) return "empty file";
  if (body.back() != '\n') return "last line has no newline (half row)";
  std::size_t nl = body.find('\n');
  std::string first = body.substr(0, nl);
  if (!header.empty() && first != header) return "header '" + first + "' is not '" + header + "'";
  int want = csv_fields(first);
  std::size_t start = nl + 1;
  int line = 2;
  while (start < body.size()) {
    std::size_t e = body.find('\n', start);
    std::string l = body.substr(start, e - start);
    if (csv_fields(l) != want)
      return "line " + std::to_string(line) + " has " + std::to_string(csv_fields(l)) + " fields, the header " +
             std::to_string(want);
    start = e + 1;
    ++line;
  }
  return "";
}

/// The number of finished-run records in a journal.
inline int count_records(const std::string& journal) {
  std::string j = read_text(journal);
  int n = 0;
  for (std::size_t p = j.find("\n@run "); p != std::string::npos; p = j.find("\n@run ", p + 1)) ++n;
  return n;
}

/// Starts hopbench with `args` and sends it `sig` once `ready()` says so (polled every millisecond,
/// at most 20 s). Returns its exit status.
template <class Ready>
int run_and_signal(const std::vector<std::string>& args, const std::string& log, Ready ready, int sig = SIGTERM) {
  pid_t pid = spawn_logged(hopbench_exe(), args, log);
  if (pid <= 0) return -1;
  int code = 0;
  for (int i = 0; i < 20000; ++i) {
    if (has_ended(pid, code)) return code;
    if (ready()) break;
    usleep(1000);
  }
  kill(pid, sig);
  return wait_for(pid);
}

/// Starts hopbench with `args` and SIGTERMs it once its journal in `dir` holds `records` runs.
inline int run_and_stop(const std::vector<std::string>& args, const std::string& dir, int records,
                        const std::string& log) {
  return run_and_signal(args, log, [&] { return count_records(dir + "/journal.log") >= records; });
}

}  // namespace hoptest
