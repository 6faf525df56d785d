// journal.cpp: the append-only journal of finished runs.
//
// Format 3 (every line's last field is an FNV-1a over the rest of its record, header included):
//   hopbench-journal 3 <kind> <config hash> <K/N> <hash of "hopbench-journal 3 <kind> <config> <K/N>">
//   @terrains <terrain-set hash> <hash of "@terrains <terrain-set hash>">
//   @run <index> <strides> <events> <bytes> <hash of "@run <index> <strides> <events> <bytes>\n" + lines>
//   <bytes> bytes of lines: the runs.csv line, the strides.csv lines, the events.csv lines
// Format 2 was the same with FNV-1a from the older basis (util/hash.h, kSeedBasis); format 1
// (hopbench before December 2026) had no head and hashed only the lines of a record. Both are
// refused as an older hopbench's.
#include "batch/output.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

#include "util/hash.h"

namespace hop {

namespace {

std::mutex journal_mutex;  // appends from worker threads

constexpr const char* kMagic = "hopbench-journal";

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

bool is_hex16(const std::string& s) {
  return s.size() == 16 && s.find_first_not_of("0123456789abcdef") == std::string::npos;
}

bool is_count(const std::string& s) {
  return !s.empty() && s.size() < 19 && s.find_first_not_of("0123456789") == std::string::npos;
}

// the text a record's last field is the hash of: the line without its last field
std::string without_last_field(const std::string& line) { return line.substr(0, line.rfind(' ')); }

// the head line "hopbench-journal 2 kind config shard hash"; version 0 when it is not one
JournalHead parse_head_line(const std::string& line) {
  JournalHead h;
  if (line.rfind("@run ", 0) == 0) {
    h.version = 1;  // an older hopbench's journal: records only, no head
    return h;
  }
  std::vector<std::string> w = words(line);
  if (w.size() < 2 || w[0] != kMagic || !is_count(w[1])) return h;
  const int version = std::atoi(w[1].c_str());
  if (version != kJournalVersion) {
    h.version = version;  // another format: named in the message, never read
    return h;
  }
  if (w.size() != 6 || (w[2] != "run" && w[2] != "merge") || !is_hex16(w[3]) || !is_hex16(w[5]) ||
      fnv1a_hex(without_last_field(line)) != w[5])
    return h;
  h.version = version;
  h.kind = w[2];
  h.config_hash = w[3];
  h.shard = w[4];
  return h;
}

// "@terrains <hash> <check>": the terrain-set hash, or empty when the line is not such a record
std::string parse_terrains_line(const std::string& line) {
  std::vector<std::string> w = words(line);
  if (w.size() != 3 || w[0] != "@terrains" || !is_hex16(w[2]) || fnv1a_hex(without_last_field(line)) != w[2])
    return "";
  return w[1];
}

std::string head_line(const std::string& kind, const std::string& config_hash, const std::string& shard) {
  std::string body = std::string(kMagic) + " " + std::to_string(kJournalVersion) + " " + kind + " " + config_hash +
                     " " + shard;
  return body + " " + fnv1a_hex(body) + "\n";
}

}  // namespace

JournalHead read_journal_head(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return {};
  char buf[1024];
  ssize_t n = pread(fd, buf, sizeof buf, 0);
  ::close(fd);
  if (n <= 0) return {};
  std::string data(buf, static_cast<std::size_t>(n));
  std::size_t nl = data.find('\n');
  if (nl == std::string::npos) return {};
  JournalHead h = parse_head_line(data.substr(0, nl));
  if (h.version == kJournalVersion) {
    std::size_t nl2 = data.find('\n', nl + 1);
    if (nl2 != std::string::npos) h.terrain_set_hash = parse_terrains_line(data.substr(nl + 1, nl2 - nl - 1));
  }
  return h;
}

// --- Journal ----------------------------------------------------------------------------------

void Journal::create(const std::string& path, const std::string& kind, const std::string& config_hash,
                     const std::string& shard) {
  write_file_atomic(path, head_line(kind, config_hash, shard));
}

Journal::Journal(const std::string& path, bool read_only) : path_(path) {
  fd_ = ::open(path.c_str(), (read_only ? O_RDONLY : O_RDWR) | O_NOFOLLOW | O_CLOEXEC);
  if (fd_ < 0) throw RuntimeFailure(path + ": cannot open journal: " + errno_text());
  std::string data;
  {
    char buf[65536];
    for (;;) {
      ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw RuntimeFailure(path + ": cannot read journal: " + errno_text());
      if (n == 0) break;
      data.append(buf, static_cast<std::size_t>(n));
    }
  }
  std::size_t nl = data.find('\n');
  head_ = parse_head_line(nl == std::string::npos ? std::string() : data.substr(0, nl));
  if (head_.version != kJournalVersion)
    throw RuntimeFailure(path + ": not a journal of format " + std::to_string(kJournalVersion));
  std::size_t pos = nl + 1;
  while (pos < data.size()) {
    nl = data.find('\n', pos);
    if (nl == std::string::npos) break;
    const std::string line = data.substr(pos, nl - pos);
    if (line.rfind("@terrains ", 0) == 0) {
      std::string h = parse_terrains_line(line);
      if (h.empty()) break;
      head_.terrain_set_hash = h;
      pos = nl + 1;
      continue;
    }
    // "@run index strides events bytes hash": the hash covers this header and the lines
    std::vector<std::string> w = words(line);
    if (w.size() != 6 || w[0] != "@run" || !is_count(w[1]) || !is_count(w[2]) || !is_count(w[3]) ||
        !is_count(w[4]) || !is_hex16(w[5]))
      break;
    const long long bytes = std::atoll(w[4].c_str());
    const std::size_t start = nl + 1;
    if (start + static_cast<std::size_t>(bytes) > data.size()) break;
    const std::string payload = data.substr(start, static_cast<std::size_t>(bytes));
    if (fnv1a_hex(without_last_field(line) + "\n" + payload) != w[5]) break;
    const int ns = std::atoi(w[2].c_str()), ne = std::atoi(w[3].c_str());
    if (payload.empty() || payload.back() != '\n' || std::count(payload.begin(), payload.end(), '\n') != 1 + ns + ne)
      break;
    const std::int64_t idx = std::atoll(w[1].c_str());
    index_.emplace(idx, Where{static_cast<std::int64_t>(start), bytes, ns, ne});  // a repeat: the first counts
    pos = start + static_cast<std::size_t>(bytes);
  }
  end_ = static_cast<std::int64_t>(pos);
  if (read_only) return;  // a reader never cuts a record another process may be writing
  // drop a torn or damaged record and what follows (a run killed mid-write; its run is done again)
  if (static_cast<std::size_t>(end_) != data.size() && ftruncate(fd_, end_) != 0)
    throw RuntimeFailure(path + ": cannot truncate torn record: " + errno_text());
  if (lseek(fd_, end_, SEEK_SET) < 0) throw RuntimeFailure(path + ": seek failed: " + errno_text());
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::append_raw(const std::string& record) {
  write_all(fd_, record.data(), record.size(), path_);
  end_ += static_cast<std::int64_t>(record.size());
}

void Journal::set_terrain_set_hash(const std::string& hash) {
  const std::string body = "@terrains " + hash;
  std::lock_guard<std::mutex> lock(journal_mutex);
  append_raw(body + " " + fnv1a_hex(body) + "\n");
  head_.terrain_set_hash = hash;
}

void Journal::append(std::int64_t run_index, const JournalEntry& e) {
  std::string payload = e.runs_line;
  for (const auto& l : e.stride_lines) payload += l;
  for (const auto& l : e.event_lines) payload += l;
  char head[128];
  std::snprintf(head, sizeof head, "@run %lld %d %d %lld", static_cast<long long>(run_index),
                static_cast<int>(e.stride_lines.size()), static_cast<int>(e.event_lines.size()),
                static_cast<long long>(payload.size()));
  const std::string line = std::string(head) + " " + fnv1a_hex(std::string(head) + "\n" + payload) + "\n";
  const std::string record = line + payload;
  std::lock_guard<std::mutex> lock(journal_mutex);
  const std::int64_t start = end_ + static_cast<std::int64_t>(line.size());
  append_raw(record);
  index_[run_index] = {start, static_cast<std::int64_t>(payload.size()),
                       static_cast<int>(e.stride_lines.size()), static_cast<int>(e.event_lines.size())};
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
