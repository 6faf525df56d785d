// files.h: whole-file reads and atomic writes (temporary file in the same folder + rename).
#pragma once

#include <cstdio>
#include <string>

#include "util/errors.h"

namespace hop {

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so readers
/// see the old file or the whole new one, never a part. Throws RuntimeFailure.
void write_file_atomic(const std::string& path, const std::string& content);
/// Whole file as a string. Throws RuntimeFailure naming the path.
std::string read_file(const std::string& path);
bool file_exists(const std::string& path);
bool is_directory(const std::string& path);
/// Creates `dir` and its parents. Throws RuntimeFailure.
void make_dirs(const std::string& dir);
/// strerror(errno) as a string.
std::string errno_text();
/// write(2) all of [p, p + n) to fd, retrying on EINTR. Throws RuntimeFailure naming path.
void write_all(int fd, const char* p, std::size_t n, const std::string& path);

/// Appends lines to a file as it is assembled, then renames it into place (commit()).
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  void write(const std::string& s);
  void commit();  ///< flush, fsync, rename over the final path

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
};

}  // namespace hop
