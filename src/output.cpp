// output.cpp: atomic file writes, output-directory rules, and the run journal.
#include "output.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hop {

namespace {

std::mutex journal_mutex;  // appends from worker threads

std::string errno_text() { return std::strerror(errno); }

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

void write_all(int fd, const char* p, std::size_t n, const std::string& path) {
  while (n > 0) {
    ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw RuntimeFailure(path + ": write failed: " + errno_text());
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

}  // namespace

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h) {
  for (unsigned char ch : bytes) h = (h ^ ch) * 1099511628211ull;
  return h;
}

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string fnv1a_hex(const std::string& bytes) { return hex64(fnv1a(bytes)); }

bool file_exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

bool is_directory(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

void make_dirs(const std::string& dir) {
  std::string cur;
  std::size_t pos = 0;
  while (pos != std::string::npos) {
    pos = dir.find('/', pos + 1);
    cur = dir.substr(0, pos);
    if (cur.empty() || is_directory(cur)) continue;
    if (mkdir(cur.c_str(), 0777) != 0 && errno != EEXIST)
      throw RuntimeFailure(cur + ": cannot create directory: " + errno_text());
  }
}

std::string read_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw RuntimeFailure(path + ": cannot read: " + errno_text());
  std::string s;
  char buf[65536];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  bool err = std::ferror(f);
  std::fclose(f);
  if (err) throw RuntimeFailure(path + ": read error");
  return s;
}

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFileWriter w(path);
  w.write(content);
  w.commit();
}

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

// --- AtomicFileWriter -------------------------------------------------------------------------

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) throw RuntimeFailure(tmp_ + ": cannot write: " + errno_text());
}

AtomicFileWriter::~AtomicFileWriter() {
  if (f_) {
    std::fclose(f_);
    std::remove(tmp_.c_str());
  }
}

void AtomicFileWriter::write(const std::string& s) {
  if (std::fwrite(s.data(), 1, s.size(), f_) != s.size())
    throw RuntimeFailure(tmp_ + ": write failed: " + errno_text());
}

void AtomicFileWriter::commit() {
  if (std::fflush(f_) != 0 || fsync(fileno(f_)) != 0)
    throw RuntimeFailure(tmp_ + ": write failed: " + errno_text());
  std::fclose(f_);
  f_ = nullptr;
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
    throw RuntimeFailure(path_ + ": cannot rename into place: " + errno_text());
}

// --- Journal ----------------------------------------------------------------------------------
// record: "@run <index> <strides> <events> <bytes> <hash>\n" then <bytes> bytes of lines

Journal::Journal(const std::string& path) : path_(path) {
  std::string data = file_exists(path) ? read_file(path) : std::string();
  std::size_t pos = 0;
  while (pos < data.size()) {
    std::size_t nl = data.find('\n', pos);
    if (nl == std::string::npos) break;
    long long idx, bytes;
    int ns, ne;
    char hash[17] = {0};
    std::string head = data.substr(pos, nl - pos);
    if (std::sscanf(head.c_str(), "@run %lld %d %d %lld %16s", &idx, &ns, &ne, &bytes, hash) != 5) break;
    std::size_t start = nl + 1;
    if (bytes < 0 || start + static_cast<std::size_t>(bytes) > data.size()) break;
    std::string payload = data.substr(start, static_cast<std::size_t>(bytes));
    if (fnv1a_hex(payload) != hash) break;
    index_[idx] = {static_cast<std::int64_t>(start), bytes, ns, ne};
    pos = start + static_cast<std::size_t>(bytes);
  }
  end_ = static_cast<std::int64_t>(pos);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT, 0666);
  if (fd_ < 0) throw RuntimeFailure(path + ": cannot open journal: " + errno_text());
  // drop a torn tail (a run killed mid-write) so new records follow the last whole one
  if (static_cast<std::size_t>(end_) != data.size() && ftruncate(fd_, end_) != 0)
    throw RuntimeFailure(path + ": cannot truncate torn record: " + errno_text());
  if (lseek(fd_, end_, SEEK_SET) < 0) throw RuntimeFailure(path + ": seek failed: " + errno_text());
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::append(std::int64_t run_index, const JournalEntry& e) {
  std::string payload = e.runs_line;
  for (const auto& l : e.stride_lines) payload += l;
  for (const auto& l : e.event_lines) payload += l;
  char head[128];
  std::snprintf(head, sizeof head, "@run %lld %d %d %lld %s\n", static_cast<long long>(run_index),
                static_cast<int>(e.stride_lines.size()), static_cast<int>(e.event_lines.size()),
                static_cast<long long>(payload.size()), fnv1a_hex(payload).c_str());
  std::string record = head + payload;
  std::lock_guard<std::mutex> lock(journal_mutex);
  write_all(fd_, record.data(), record.size(), path_);
  std::int64_t start = end_ + static_cast<std::int64_t>(std::strlen(head));
  index_[run_index] = {start, static_cast<std::int64_t>(payload.size()),
                       static_cast<int>(e.stride_lines.size()), static_cast<int>(e.event_lines.size())};
  end_ += static_cast<std::int64_t>(record.size());
}

std::vector<std::int64_t> Journal::done() const {
  std::lock_guard<std::mutex> lock(journal_mutex);
  std::vector<std::int64_t> out;
  for (const auto& kv : index_) out.push_back(kv.first);
  return out;
}

bool Journal::has(std::int64_t run_index) const {
  std::lock_guard<std::mutex> lock(journal_mutex);
  return index_.count(run_index) != 0;
}

JournalEntry Journal::read(std::int64_t run_index) const {
  Where w;
  {
    std::lock_guard<std::mutex> lock(journal_mutex);
    w = index_.at(run_index);
  }
  std::string buf(static_cast<std::size_t>(w.length), '\0');
  ssize_t got = pread(fd_, buf.data(), buf.size(), w.offset);
  if (got != static_cast<ssize_t>(buf.size())) throw RuntimeFailure(path_ + ": short read");
  JournalEntry e;
  std::size_t pos = 0;
  auto next_line = [&] {
    std::size_t nl = buf.find('\n', pos);
    std::string l = buf.substr(pos, nl - pos + 1);
    pos = nl + 1;
    return l;
  };
  e.runs_line = next_line();
  for (int i = 0; i < w.strides; ++i) e.stride_lines.push_back(next_line());
  for (int i = 0; i < w.events; ++i) e.event_lines.push_back(next_line());
  return e;
}

}  // namespace hop
