// journal.cpp: the append-only journal of finished runs.
#include "batch/output.h"

#include <cstdio>
#include <cstring>
#include <mutex>

#include <fcntl.h>
#include <unistd.h>

#include "util/hash.h"

namespace hop {

namespace {

std::mutex journal_mutex;  // appends from worker threads

}  // namespace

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
