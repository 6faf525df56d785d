// out_dir.cpp: the output-directory rules (fresh, --resume, --force), the folder's lock, and the
// exact names a batch writes (the only files --force removes).
#include "batch/output.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <filesystem>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "config/config.h"
#include "terrain/terrain_io.h"

namespace hop {

namespace {

// the files a batch writes at the top of its folder
const char* const kOwnedNames[] = {"config.toml", "manifest.json", "terrains.csv", "runs.csv",
                                   "strides.csv", "events.csv", "summary.csv", "comparisons.csv",
                                   "boundaries.csv", "boundary_comparisons.csv",
                                   "report.html", "journal.log", "subsets.csv"};
constexpr const char* kWriteProbe = ".hopbench-write-test";

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool owned_file(const std::string& n) {
  for (const char* o : kOwnedNames)
    if (n == o) return true;
  return false;
}

bool owned_tmp(const std::string& n) { return ends_with(n, ".tmp") && owned_file(n.substr(0, n.size() - 4)); }

// what a run killed in its first moment leaves (before its journal exists): no result in it
bool scratch_name(const std::string& n) { return n == DirLock::kFileName || n == kWriteProbe || owned_tmp(n); }

// a name hopbench writes at the top of a batch folder (terrains/ aside)
bool owned_top_name(const std::string& n) { return owned_file(n) || scratch_name(n); }

// a terrain file hopbench writes in terrains/: the name of terrain i < `count` (T0000, T0001, ...,
// T12345: terrain_file_name's spelling, so T00001 is not one) with .csv, .obstacles.csv, .svg, or
// their .tmp
bool owned_terrain_name(std::string n, long count = LONG_MAX) {
  if (ends_with(n, ".tmp")) n.resize(n.size() - 4);
  std::string stem;
  for (const char* ext : {".obstacles.csv", ".csv", ".svg"})
    if (ends_with(n, ext)) {
      stem = n.substr(0, n.size() - std::string(ext).size());
      break;
    }
  if (stem.size() < 5 || stem.size() > 10 || stem[0] != 'T' || stem.find_first_not_of("0123456789", 1) != std::string::npos)
    return false;
  const long i = std::stol(stem.substr(1));
  return i < count && terrain_file_name(static_cast<int>(i)) == stem + ".csv";
}

// how many terrains the batch in `dir` has (its config.toml), LONG_MAX when that is not known yet
// (a batch stopped while it wrote its terrain files, before config.toml)
long batch_terrain_count(const std::string& dir) {
  if (path_kind(dir + "/config.toml") != PathKind::regular) return LONG_MAX;
  try {
    const Config c = load_config(dir + "/config.toml");
    return c.batch.terrain_files.empty() ? c.batch.terrains : static_cast<long>(c.batch.terrain_files.size());
  } catch (const std::exception&) {
    return LONG_MAX;
  }
}

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      std::string n = e->d_name;
      if (n != "." && n != "..") out.push_back(n);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// manifest.json of a batch: valid JSON with the keys every batch's manifest has
bool read_batch_manifest(const std::string& path, nlohmann::json& m) {
  if (path_kind(path) != PathKind::regular) return false;
  try {
    m = nlohmann::json::parse(read_file_nofollow(path), nullptr, false);
  } catch (const RuntimeFailure&) {
    return false;
  }
  return !m.is_discarded() && m.is_object() && m.contains("config_hash") && m["config_hash"].is_string() &&
         m.contains("terrain_set_hash") && m["terrain_set_hash"].is_string() && m.contains("shard") &&
         m["shard"].is_string() && m.contains("complete") && m["complete"].is_boolean();
}

// inside a batch, hopbench's own names must be what it writes there: never a link, never a device
void check_own_name(const std::string& path, PathKind want) {
  PathKind k = path_kind(path);
  if (k == PathKind::missing || k == want) return;
  if (k == PathKind::symlink)
    throw UsageError(path + ": is a symbolic link; hopbench never follows links inside its output folder "
                            "(remove it)");
  throw UsageError(path + ": is " + path_kind_name(k) + ", not " + path_kind_name(want) +
                   " as hopbench writes it there (remove it)");
}

void unlink_regular(const std::string& path) {
  if (path_kind(path) != PathKind::regular) return;
  if (::unlink(path.c_str()) != 0 && errno != ENOENT) throw RuntimeFailure(path + ": cannot remove: " + errno_text());
}

std::string advice(const std::string& command) {
  if (command == "run") return "use --resume to finish its missing runs, or --force to replace it";
  if (command == "merge") return "use --force to replace it";
  return "give a new or empty folder";
}

// a folder of `hopbench terrain`'s (finished or interrupted): only terrains.csv, terrains/ of the
// terrain files hopbench writes, and scratch files
bool terrain_set_only(const std::string& dir) {
  bool any = false;
  for (const std::string& n : entries(dir)) {
    if (n == "terrains" && path_kind(dir + "/terrains") == PathKind::directory) {
      for (const std::string& t : entries(dir + "/terrains"))
        if (!owned_terrain_name(t) || path_kind(dir + "/terrains/" + t) != PathKind::regular) return false;
      any = true;
    } else if ((n == "terrains.csv" || n == "terrains.csv.tmp" || scratch_name(n)) &&
               path_kind(dir + "/" + n) == PathKind::regular) {
      any = any || n == "terrains.csv";
    } else {
      return false;
    }
  }
  return any;
}

// the refusals that depend on what the folder holds
void check_contents(const std::string& dir, const FolderContents& c, OutDirMode mode, const std::string& command) {
  using S = FolderContents::State;
  if (c.state == S::absent || c.state == S::empty) return;
  if (c.state == S::foreign && command == "terrain" && terrain_set_only(dir)) {
    if (mode == OutDirMode::force) return;
    throw UsageError("--out " + dir + ": directory is not empty: it holds a terrain set of hopbench terrain "
                     "(perhaps interrupted); replace it with --force, or give a new or empty folder");
  }
  if (c.state == S::foreign) {
    const std::string what = "'" + c.foreign_entry + "'";
    if (mode == OutDirMode::resume)
      throw UsageError("--out " + dir + ": --resume: no batch here (it holds " + what +
                       ", and no journal.log or manifest.json of a hopbench batch); nothing changed");
    if (mode == OutDirMode::force)
      throw UsageError("--out " + dir + ": --force: not a hopbench batch (it holds " + what +
                       "); --force replaces only a batch's own files, refusing");
    throw UsageError("--out " + dir + ": directory is not empty and not a hopbench batch (it holds " + what +
                     "); give a new or empty folder");
  }
  // a batch
  if (command == "terrain" && mode == OutDirMode::force)
    throw UsageError("--out " + dir + ": --force: it holds a hopbench batch, not a terrain set; hopbench terrain "
                     "--force replaces only a terrain set (give a new or empty folder)");
  if (mode == OutDirMode::fresh && !(command == "merge" && c.journal.kind == "merge"))
    throw UsageError("--out " + dir + ": directory is not empty: it holds a hopbench batch (" + advice(command) + ")");
}

// the folders make_dirs(dir) is about to create, deepest first
std::vector<std::string> missing_dirs(const std::string& dir) {
  std::vector<std::string> out;
  std::string d = dir;
  while (!d.empty() && d != "/" && d != "." && path_kind(d) == PathKind::missing) {
    out.push_back(d);
    std::size_t slash = d.find_last_of('/');
    if (slash == std::string::npos) break;
    d = d.substr(0, slash);
    while (d.size() > 1 && d.back() == '/') d.pop_back();
  }
  return out;
}

// a folder that holds a hopbench batch (finished: manifest.json; running or stopped: journal.log)
bool holds_batch(const std::string& dir) {
  return path_kind(dir + "/manifest.json") == PathKind::regular || path_kind(dir + "/journal.log") == PathKind::regular;
}

}  // namespace

std::string output_file_beside_batches(const std::string& option, const std::string& path) {
  const std::string target = output_file_target(option, path);
  const std::filesystem::path t(target);
  std::error_code ec;
  // the folder it lands in, resolved: a link to a batch folder or a path through ".." is the same folder
  const std::filesystem::path folder = std::filesystem::canonical(t.has_parent_path() ? t.parent_path() : ".", ec);
  if (ec) return target;  // output_file_target has checked the folder; nothing to protect here
  const std::string name = t.filename().string();
  const bool own = (holds_batch(folder.string()) && owned_top_name(name)) ||
                   (folder.filename() == "terrains" && holds_batch(folder.parent_path().string()) &&
                    owned_terrain_name(name));
  if (own)
    throw UsageError(option + " '" + path + "': is one of the files of the hopbench batch in '" +
                     folder.string() + "'; refusing to replace it (name another file)");
  return target;
}

void require_writable_dir(const std::string& dir, const std::string& what) {
  const std::string probe = dir + "/" + kWriteProbe;
  unlink_regular(probe);
  int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) throw UsageError(what + " " + dir + ": not writable: " + errno_text());
  ::close(fd);
  ::unlink(probe.c_str());
}

FolderContents inspect_output_dir(const std::string& dir) {
  FolderContents c;
  struct stat st;
  if (stat(dir.c_str(), &st) != 0) {
    const int e = errno;
    if (path_kind(dir) == PathKind::symlink)
      throw UsageError("--out " + dir + ": a symbolic link to a missing folder; refusing to create it");
    if (e == ENOENT || e == ENOTDIR) return c;  // absent (under a file: creating it says so)
    errno = e;
    throw UsageError("--out " + dir + ": " + errno_text());
  }
  if (!S_ISDIR(st.st_mode)) throw UsageError("--out " + dir + ": exists and is not a directory");
  DIR* d = opendir(dir.c_str());
  if (!d) throw UsageError("--out " + dir + ": cannot open directory: " + errno_text());
  closedir(d);
  const std::vector<std::string> names = entries(dir);
  if (names.empty()) {
    c.state = FolderContents::State::empty;
    return c;
  }
  if (path_kind(dir + "/journal.log") == PathKind::regular) c.journal = read_journal_head(dir + "/journal.log");
  c.has_manifest = read_batch_manifest(dir + "/manifest.json", c.manifest);
  if (c.journal.version == 0 && !c.has_manifest) {
    c.state = FolderContents::State::empty;
    for (const std::string& n : names)
      if (!scratch_name(n) || path_kind(dir + "/" + n) != PathKind::regular) {
        c.state = FolderContents::State::foreign;
        c.foreign_entry = n;
        break;
      }
    return c;
  }
  c.state = FolderContents::State::batch;
  for (const std::string& n : names) {
    if (n == "terrains") check_own_name(dir + "/" + n, PathKind::directory);
    else if (owned_top_name(n)) check_own_name(dir + "/" + n, PathKind::regular);
  }
  if (path_kind(dir + "/terrains") == PathKind::directory)
    for (const std::string& n : entries(dir + "/terrains"))
      if (owned_terrain_name(n)) check_own_name(dir + "/terrains/" + n, PathKind::regular);
  return c;
}

void remove_batch_files(const std::string& dir) {
  const long count = batch_terrain_count(dir);  // before config.toml goes
  for (const char* n : kOwnedNames) {
    unlink_regular(dir + "/" + n);
    unlink_regular(dir + "/" + n + ".tmp");
  }
  unlink_regular(dir + "/" + kWriteProbe);
  const std::string terrains = dir + "/terrains";
  if (path_kind(terrains) != PathKind::directory) return;
  for (const std::string& n : entries(terrains))
    if (owned_terrain_name(n, count)) unlink_regular(terrains + "/" + n);
  ::rmdir(terrains.c_str());  // only when empty: a user's file in it keeps it
}

OutputDir::OutputDir(const std::string& dir, OutDirMode mode, const std::string& command) : dir_(dir) {
  if (dir.empty()) throw UsageError("--out: empty path (give a folder)");
  // first without writing anything: refuse what must be refused before the folder is touched
  found_ = inspect_output_dir(dir);
  check_contents(dir, found_, mode, command);
  std::vector<std::string> to_create = missing_dirs(dir);
  try {
    make_dirs(dir);
  } catch (const RuntimeFailure& e) {
    for (const std::string& d : to_create) ::rmdir(d.c_str());
    throw UsageError(std::string("--out: ") + e.what());  // an unusable --out is bad input
  }
  created_dirs_ = to_create;
  try {
    try {
      lock_ = std::make_unique<DirLock>(dir);
    } catch (const RuntimeFailure& e) {
      throw UsageError("--out " + dir + ": not writable (" + e.what() + ")");
    }
    // again under the lock: what another process may have done meanwhile counts
    found_ = inspect_output_dir(dir);
    check_contents(dir, found_, mode, command);
    // writable? (fail now, before any run, rather than after an hour)
    require_writable_dir(dir, "--out");
  } catch (...) {
    lock_.reset();
    for (const std::string& d : created_dirs_) ::rmdir(d.c_str());
    throw;
  }
  const bool own_merge = command == "merge" && found_.journal.kind == "merge";
  const bool terrain_set = command == "terrain" && found_.state == FolderContents::State::foreign;  // checked above
  if ((found_.state == FolderContents::State::batch || terrain_set) && (mode == OutDirMode::force || own_merge)) {
    writing();
    remove_batch_files(dir);
    found_ = FolderContents();
    found_.state = FolderContents::State::empty;
  }
}

void OutputDir::writing() {
  writing_ = true;
  if (lock_) lock_->remove_on_release(true);
}

void OutputDir::discard() {
  remove_batch_files(dir_);
  discarded_ = true;
}

OutputDir::~OutputDir() {
  lock_.reset();  // removes the lock file when this command wrote here or created it
  if (!writing_ || discarded_)
    for (const std::string& d : created_dirs_) ::rmdir(d.c_str());  // only when empty
}

}  // namespace hop
