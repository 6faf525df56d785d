// out_dir.cpp: the output-directory rules (fresh, --resume, --force).
#include "batch/output.h"

#include <cerrno>
#include <cstdio>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hop {

namespace {

// the files and folders a batch writes; --force removes these and nothing else
const char* const kOwnedNames[] = {"config.toml", "manifest.json", "terrains.csv", "runs.csv",
                                   "strides.csv", "events.csv", "summary.csv", "comparisons.csv",
                                   "report.html", "journal.log"};

void remove_tree(const std::string& path) {
  struct stat st;
  if (lstat(path.c_str(), &st) != 0) return;
  if (S_ISDIR(st.st_mode)) {
    if (DIR* d = opendir(path.c_str())) {
      while (dirent* e = readdir(d)) {
        std::string n = e->d_name;
        if (n != "." && n != "..") remove_tree(path + "/" + n);
      }
      closedir(d);
    }
    if (rmdir(path.c_str()) != 0) throw RuntimeFailure(path + ": cannot remove: " + errno_text());
  } else if (unlink(path.c_str()) != 0) {
    throw RuntimeFailure(path + ": cannot remove: " + errno_text());
  }
}

// a name hopbench itself writes in an output directory (also the temporary ones of a killed run)
bool owned_name(const std::string& n) {
  if (n == "terrains" || n == ".hopbench-write-test") return true;
  for (const char* o : kOwnedNames)
    if (n == o || n == std::string(o) + ".tmp") return true;
  return false;
}

}  // namespace

bool prepare_output_dir(const std::string& dir, OutDirMode mode) {
  if (file_exists(dir) && !is_directory(dir))
    throw UsageError("--out " + dir + ": exists and is not a directory");
  bool non_empty = false, foreign = false;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      std::string n = e->d_name;
      if (n == "." || n == "..") continue;
      non_empty = true;
      if (!owned_name(n)) foreign = true;
    }
    closedir(d);
  } else if (file_exists(dir)) {
    throw UsageError("--out " + dir + ": cannot open directory: " + errno_text());
  }
  if (non_empty && mode == OutDirMode::fresh)
    throw UsageError("--out " + dir + ": directory is not empty (use --resume to finish its missing "
                     "runs, or --force to overwrite it)");
  // a batch killed before its config.toml was written left only hopbench's own files: resumable
  if (non_empty && mode == OutDirMode::resume && !file_exists(dir + "/config.toml") && foreign)
    throw UsageError("--out " + dir + ": --resume: no batch here (config.toml missing)");
  try {
    make_dirs(dir);
  } catch (const RuntimeFailure& e) {
    throw UsageError(std::string("--out: ") + e.what());  // an unusable --out is bad input
  }
  if (non_empty && mode == OutDirMode::force) {
    for (const char* n : kOwnedNames) remove_tree(dir + "/" + n);
    remove_tree(dir + "/terrains");
  }
  try {
    make_dirs(dir);
  } catch (const RuntimeFailure& e) {
    throw UsageError(std::string("--out ") + e.what());  // found before anything is written: exit 2
  }
  // writable? (fail now, before any run, rather than after an hour)
  std::string probe = dir + "/.hopbench-write-test";
  int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  if (fd < 0) throw UsageError("--out " + dir + ": not writable: " + errno_text());
  ::close(fd);
  ::unlink(probe.c_str());
  return non_empty && mode == OutDirMode::resume;
}

}  // namespace hop
