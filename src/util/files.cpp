// files.cpp: whole-file reads, atomic writes.
#include "util/files.h"

#include <cerrno>
#include <cstring>

#include <sys/stat.h>
#include <unistd.h>

namespace hop {

std::string errno_text() { return std::strerror(errno); }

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

}  // namespace hop
