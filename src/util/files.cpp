// files.cpp: whole-file reads, atomic writes, output-file checks, folder locks.
#include "util/files.h"

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/hash.h"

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

PathKind path_kind(const std::string& path) {
  struct stat st;
  if (lstat(path.c_str(), &st) != 0) return PathKind::missing;
  if (S_ISREG(st.st_mode)) return PathKind::regular;
  if (S_ISDIR(st.st_mode)) return PathKind::directory;
  if (S_ISLNK(st.st_mode)) return PathKind::symlink;
  if (S_ISFIFO(st.st_mode)) return PathKind::fifo;
  if (S_ISSOCK(st.st_mode)) return PathKind::socket;
  if (S_ISCHR(st.st_mode)) return PathKind::char_device;
  if (S_ISBLK(st.st_mode)) return PathKind::block_device;
  return PathKind::other;
}

std::string path_kind_name(PathKind k) {
  switch (k) {
    case PathKind::missing: return "missing";
    case PathKind::regular: return "a regular file";
    case PathKind::directory: return "a directory";
    case PathKind::symlink: return "a symbolic link";
    case PathKind::fifo: return "a fifo";
    case PathKind::socket: return "a socket";
    case PathKind::char_device: return "a character device";
    case PathKind::block_device: return "a block device";
    case PathKind::other: break;
  }
  return "not a regular file";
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

namespace {

std::string read_fd(int fd, const std::string& path) {
  std::string s;
  char buf[65536];
  for (;;) {
    ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      std::string e = errno_text();
      ::close(fd);
      throw RuntimeFailure(path + ": read error: " + e);
    }
    if (n == 0) break;
    s.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return s;
}

std::string folder_of(const std::string& path) {
  std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// the length of the last component of a path
std::size_t name_length(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return path.size() - (slash == std::string::npos ? 0 : slash + 1);
}

}  // namespace

std::string read_file(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw RuntimeFailure(path + ": cannot read: " + errno_text());
  return read_fd(fd, path);
}

std::string read_file_nofollow(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) throw RuntimeFailure(path + ": cannot read: " + errno_text());
  return read_fd(fd, path);
}

void write_file_atomic(const std::string& path, const std::string& content, TempName tmp) {
  AtomicFileWriter w(path, tmp);
  w.write(content);
  w.commit();
}

// --- output files named on the command line ----------------------------------------------------

std::string output_file_target(const std::string& option, const std::string& path) {
  const std::string what = option + " '" + path + "'";
  if (path.empty()) throw UsageError(option + ": empty path (give a file name)");
  if (path.back() == '/') throw UsageError(what + ": names a directory, not a file");
  const std::size_t name_len = name_length(path);
  if (name_len > NAME_MAX)
    throw UsageError(what.substr(0, option.size() + 40) + "...': a file name of " + std::to_string(name_len) +
                     " characters; a file system allows at most " + std::to_string(NAME_MAX));
  PathKind k = path_kind(path);
  if (k == PathKind::missing) {
    const std::string folder = folder_of(path);
    if (!is_directory(folder)) throw UsageError(what + ": folder '" + folder + "' does not exist");
    if (access(folder.c_str(), W_OK) != 0) throw UsageError(what + ": folder '" + folder + "' is not writable");
    return path;
  }
  if (k == PathKind::regular) return path;
  if (k == PathKind::symlink) {
    // written through: the file the link points to is replaced, the link itself stays
    char buf[PATH_MAX];
    if (!realpath(path.c_str(), buf))
      throw UsageError(what + ": a symbolic link to a missing file (" + errno_text() + "); refusing to write");
    const std::string target = buf;
    PathKind tk = path_kind(target);
    if (tk != PathKind::regular)
      throw UsageError(what + ": a symbolic link to " + path_kind_name(tk) + " (" + target +
                       "), not a regular file; refusing to replace it");
    return target;
  }
  throw UsageError(what + ": exists and is " + path_kind_name(k) + ", not a regular file; refusing to replace it");
}

void write_output_file(const std::string& target, const std::string& content) {
  write_file_atomic(target, content, TempName::unique);
}

// --- AtomicFileWriter --------------------------------------------------------------------------

AtomicFileWriter::AtomicFileWriter(std::string path, TempName tmp) : path_(std::move(path)), hash_(kFnvOffset) {
  const int flags = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
  int fd = -1;
  if (tmp == TempName::fixed) {
    tmp_ = path_ + ".tmp";
    // a leftover of a killed run (or anything planted there): unlink never follows a link
    if (path_kind(tmp_) != PathKind::missing && path_kind(tmp_) != PathKind::directory) ::unlink(tmp_.c_str());
    fd = ::open(tmp_.c_str(), flags, 0666);
  } else {
    unique_ = true;
    static std::atomic<unsigned> counter{0};
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
      // NAME.tmp-PID-N, or .hopbench-PID-N.tmp beside it when NAME leaves no room for the suffix
      const std::string suffix = std::to_string(getpid()) + "-" + std::to_string(counter++);
      tmp_ = name_length(path_) + suffix.size() + 5 <= NAME_MAX ? path_ + ".tmp-" + suffix
                                                      : folder_of(path_) + "/.hopbench-" + suffix + ".tmp";
      fd = ::open(tmp_.c_str(), flags, 0666);
      if (fd < 0 && errno != EEXIST) break;
    }
  }
  if (fd < 0) throw RuntimeFailure(tmp_ + ": cannot write: " + errno_text());
  f_ = fdopen(fd, "wb");
  if (!f_) {
    ::close(fd);
    ::unlink(tmp_.c_str());
    throw RuntimeFailure(tmp_ + ": cannot write: " + errno_text());
  }
}

AtomicFileWriter::~AtomicFileWriter() {
  if (f_) {
    std::fclose(f_);
    ::unlink(tmp_.c_str());
  }
}

void AtomicFileWriter::write(const std::string& s) {
  hash_ = fnv1a(s, hash_);
  if (std::fwrite(s.data(), 1, s.size(), f_) != s.size())
    throw RuntimeFailure(tmp_ + ": write failed: " + errno_text());
}

std::string AtomicFileWriter::hash_hex() const { return hex64(hash_); }

void AtomicFileWriter::commit() {
  if (std::fflush(f_) != 0 || fsync(fileno(f_)) != 0)
    throw RuntimeFailure(tmp_ + ": write failed: " + errno_text());
  // only ever replace a regular file (or nothing): never a directory, device, fifo, socket or link
  PathKind k = path_kind(path_);
  if (k != PathKind::missing && k != PathKind::regular) {
    const std::string m = path_ + ": is " + path_kind_name(k) + ", not a regular file; refusing to replace it";
    if (unique_) throw UsageError(m);  // a user's output path changed under us: nothing written
    throw RuntimeFailure(m);
  }
  if (std::fclose(f_) != 0) {
    f_ = nullptr;
    ::unlink(tmp_.c_str());
    throw RuntimeFailure(tmp_ + ": write failed: " + errno_text());
  }
  f_ = nullptr;
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::string e = errno_text();
    ::unlink(tmp_.c_str());
    throw RuntimeFailure(path_ + ": cannot rename into place: " + e);
  }
}

// --- DirLock -----------------------------------------------------------------------------------

DirLock::DirLock(const std::string& dir, Mode mode) : path_(dir + "/" + kFileName) {
  for (int attempt = 0; attempt < 10; ++attempt) {
    bool created = false;
    int fd = -1;
    if (mode == Mode::exclusive) {
      fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
      created = fd >= 0;
      if (fd < 0 && errno == EEXIST) fd = ::open(path_.c_str(), O_RDWR | O_NOFOLLOW | O_CLOEXEC);
    } else {
      fd = ::open(path_.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
      if (fd < 0 && errno == ENOENT) return;  // no writer has ever held it: nothing to share
    }
    if (fd < 0) {
      if (errno == ENOENT) continue;  // removed by a holder that just finished: try again
      if (errno == ELOOP) throw UsageError(path_ + ": is a symbolic link; refusing to use it as the lock");
      throw RuntimeFailure(path_ + ": cannot create the lock file: " + errno_text());
    }
    if (flock(fd, (mode == Mode::exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
      const int e = errno;
      char pid[32] = {0};
      ssize_t n = pread(fd, pid, sizeof pid - 1, 0);
      std::string holder = n > 0 ? std::string(pid, static_cast<std::size_t>(n)) : std::string();
      while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
      ::close(fd);
      if (e == EWOULDBLOCK)
        throw UsageError(dir + ": in use by another hopbench" + (holder.empty() ? "" : " (pid " + holder + ")") +
                         ", which holds " + path_ + "; wait for it to end");
      errno = e;
      throw RuntimeFailure(path_ + ": cannot lock: " + errno_text());
    }
    // the file locked must still be the one at the path (a holder that ends removes it)
    struct stat a {}, b {};
    if (fstat(fd, &a) == 0 && lstat(path_.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino) {
      fd_ = fd;
      created_ = created;
      remove_ = created;
      if (mode == Mode::exclusive) {
        std::string me = std::to_string(getpid()) + "\n";
        if (ftruncate(fd_, 0) == 0) (void)!pwrite(fd_, me.data(), me.size(), 0);
      }
      return;
    }
    ::close(fd);
  }
  throw RuntimeFailure(path_ + ": cannot lock: the lock file keeps changing");
}

DirLock::~DirLock() {
  if (fd_ < 0) return;
  if (remove_) ::unlink(path_.c_str());  // before the unlock: a waiter then sees a new file
  ::close(fd_);
}

}  // namespace hop
