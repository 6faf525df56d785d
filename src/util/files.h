// files.h: whole-file reads, atomic writes (temporary file in the same folder + rename), the checks
// for output files named on the command line, and the lock of an output folder.
//
// Never destroy a user's file: every temporary file is created with O_EXCL | O_NOFOLLOW (so a
// planted symbolic link or file is never written through), a rename only ever replaces a regular
// file, and an output path that is a directory, device, fifo or socket is refused.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include "util/errors.h"

namespace hop {

/// How AtomicFileWriter names its temporary file.
enum class TempName {
  fixed,   ///< PATH.tmp: for the files of hopbench's own (locked) folders; a leftover of a killed
           ///< run is removed first (unlinked: a symbolic link there is removed, never followed)
  unique,  ///< PATH.tmp-PID-N, a name that did not exist: for a file a user named on the command line
};

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so readers
/// see the old file or the whole new one, never a part. Throws RuntimeFailure.
void write_file_atomic(const std::string& path, const std::string& content, TempName tmp = TempName::fixed);
/// Whole file as a string. Throws RuntimeFailure naming the path.
std::string read_file(const std::string& path);
/// Whole file as a string, refusing a symbolic link (O_NOFOLLOW). Throws RuntimeFailure.
std::string read_file_nofollow(const std::string& path);
bool file_exists(const std::string& path);
bool is_directory(const std::string& path);
/// Creates `dir` and its parents. Throws RuntimeFailure.
void make_dirs(const std::string& dir);
/// strerror(errno) as a string.
std::string errno_text();
/// write(2) all of [p, p + n) to fd, retrying on EINTR. Throws RuntimeFailure naming path.
void write_all(int fd, const char* p, std::size_t n, const std::string& path);

/// What is at a path, without following a symbolic link.
enum class PathKind { missing, regular, directory, symlink, fifo, socket, char_device, block_device, other };
PathKind path_kind(const std::string& path);
/// "a directory", "a fifo", "a character device", ... for messages.
std::string path_kind_name(PathKind k);

/// Where an output file named by `option` (--trace, --svg, compare --out) is written: `path` itself
/// when it is a regular file or a new name in an existing folder; for a symbolic link the regular
/// file it points to (written through: the target is replaced, the link stays). Throws UsageError
/// (exit 2, before anything is written) for an empty path, a missing folder, a directory, device,
/// fifo or socket, and a link to anything but an existing regular file.
std::string output_file_target(const std::string& option, const std::string& path);
/// Writes an output file that output_file_target accepted (TempName::unique, renamed over). Throws
/// UsageError when something other than a regular file has appeared at `target` meanwhile.
void write_output_file(const std::string& target, const std::string& content);

/// Appends to a file as it is assembled, then renames it into place (commit()). Until commit the
/// final path is untouched; a writer destroyed without commit removes its temporary file.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path, TempName tmp = TempName::fixed);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  void write(const std::string& s);
  void commit();  ///< flush, fsync, rename over the final path (only ever over a regular file)
  /// FNV-1a of everything written so far, 16 hex digits (as manifest.json records a file).
  std::string hash_hex() const;

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
  std::uint64_t hash_;
  bool unique_ = false;
};

/// The lock of a folder: flock(LOCK_EX) on DIR/.hopbench.lock, held from construction to
/// destruction. A process that dies (also by SIGKILL) releases it with its file descriptors, so a
/// stale lock file never blocks anyone.
class DirLock {
 public:
  static constexpr const char* kFileName = ".hopbench.lock";
  enum class Mode {
    exclusive,  ///< a writer: creates the lock file when missing
    shared,     ///< a reader (merge of a shard): locks the lock file if there is one, creates nothing
  };
  /// Locks without waiting. Throws UsageError when another process holds the folder ("in use", with
  /// the pid of the writer) or the lock file is a symbolic link, and RuntimeFailure when it cannot
  /// be created (errno kept).
  explicit DirLock(const std::string& dir, Mode mode = Mode::exclusive);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;
  /// Whether this process created the lock file (it was not there before).
  bool created() const { return created_; }
  /// Remove the lock file when released (default: only when this process created it).
  void remove_on_release(bool yes) { remove_ = yes; }

 private:
  std::string path_;
  int fd_ = -1;
  bool created_ = false, remove_ = false;
};

}  // namespace hop
