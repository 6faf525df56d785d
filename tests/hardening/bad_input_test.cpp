// hardening_bad_input_test.cpp: the malformed-input tables tests/data/bad/cases*.tsv, run against
// build/hopbench. Each row: expected exit status and the words its message must contain; for
// exit 2 nothing may be written (the output directory stays as it was, nothing appears in the
// working directory) and the message is short and clean (no abort, no uncaught exception).
// Set-ups may plant a user's things (files, folders, fifos, sockets, devices, symbolic links, a held
// lock; `+` joins several): whatever the exit status, every planted thing must be left as it was.
#include <catch2/catch.hpp>

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/test_util.h"

namespace {

const std::string kSrc = HOPBENCH_SOURCE_DIR;

struct Case {
  std::string name, setup, words, args;
  int exit = 0;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

/// every row of tests/data/bad/cases.tsv and of its siblings cases_*.tsv (one file per area)
std::vector<Case> read_cases() {
  std::vector<std::string> files;
  const std::string dir = kSrc + "/tests/data/bad";
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      std::string n = e->d_name;
      if (n.rfind("cases", 0) == 0 && n.size() > 4 && n.compare(n.size() - 4, 4, ".tsv") == 0)
        files.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  std::sort(files.begin(), files.end());
  std::vector<Case> cases;
  for (const std::string& file : files) {
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::vector<std::string> f = split(line, '\t');
      if (f.size() == 4) f.emplace_back();  // no arguments
      INFO(file << ": " << line);
      REQUIRE(f.size() == 5);
      cases.push_back({f[0], f[1], f[3], f[4], std::stoi(f[2])});
    }
  }
  return cases;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
}

/// every entry under `dir`, recursively, as relative paths with their sizes and a hash of their
/// bytes (a symbolic link: its target)
std::vector<std::string> listing(const std::string& dir, const std::string& rel = "") {
  std::vector<std::string> out;
  DIR* d = opendir((dir + rel).c_str());
  if (!d) return out;
  while (dirent* e = readdir(d)) {
    std::string n = e->d_name;
    if (n == "." || n == "..") continue;
    std::string r = rel + "/" + n;
    struct stat st {};
    lstat((dir + r).c_str(), &st);
    std::string what = std::to_string(S_ISDIR(st.st_mode) ? -1 : st.st_size);
    if (S_ISREG(st.st_mode)) what += ":" + std::to_string(std::hash<std::string>()(hoptest::read_text(dir + r)));
    if (S_ISLNK(st.st_mode)) {
      char buf[4096];
      ssize_t n = readlink((dir + r).c_str(), buf, sizeof buf);
      what += ":link:" + std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
    }
    out.push_back(r + ":" + what);
    if (S_ISDIR(st.st_mode)) {
      auto sub = listing(dir, r);
      out.insert(out.end(), sub.begin(), sub.end());
    }
  }
  closedir(d);
  std::sort(out.begin(), out.end());
  return out;
}

const char* kGoodTerrain =
    "x0,y0,x1,y1,mu_s,mu_k,restitution,stiffness,damping\n"
    "0.000000,0.000000,30.000000,0.000000,0.900000,0.700000,0.000000,200000.0,2000.0\n";

// a run small enough to finish in seconds: used by the disk-full rows, which must get to writing
const char* kSmallRun = "--terrains 2 --feet A --duration 2 --threads 1 --progress never";

/// A finished batch of one run (terrain 0, foot A, 2 s), made once per test process.
std::string small_batch() {
  static hoptest::TempDir dir;
  static const std::string path = [] {
    std::string p = dir.file("batch"), text;
    int st = hoptest::run_command("'" + hoptest::hopbench_exe() +
                                      "' run --terrains 1 --feet A --duration 2 --threads 1 --progress never --out '" +
                                      p + "'",
                                  &text);
    INFO(text);
    REQUIRE(st == 0);
    return p;
  }();
  return path;
}

/// Set-up "batch_edit:FILE:LINE:COL=VALUE,COL=VALUE...": a copy of small_batch() in `out` with those
/// cells of line LINE of FILE replaced (by column name).
void batch_edit(const std::string& spec, const std::string& out) {
  std::vector<std::string> f = split(spec, ':');
  REQUIRE(f.size() == 4);
  REQUIRE(hoptest::run_command("cp -r '" + small_batch() + "' '" + out + "'") == 0);
  const std::string path = out + "/" + f[1];
  std::vector<std::string> lines = split(hoptest::read_text(path), '\n');
  const std::size_t line = std::stoul(f[2]) - 1;
  REQUIRE(line < lines.size());
  std::vector<std::string> header = split(lines[0], ','), cells = split(lines[line] + ",", ',');
  cells.resize(header.size());
  for (const std::string& kv : split(f[3], ',')) {
    std::size_t eq = kv.find('=');
    auto col = std::find(header.begin(), header.end(), kv.substr(0, eq));
    INFO("column " << kv);
    REQUIRE(col != header.end());
    cells[static_cast<std::size_t>(col - header.begin())] = kv.substr(eq + 1);
  }
  std::string row, text;
  for (std::size_t k = 0; k < cells.size(); ++k) row += (k ? "," : "") + cells[k];
  lines[line] = row;
  for (const std::string& l : lines) text += l + "\n";
  hoptest::write_text(path, text);
}

/// What is at a path, to compare before and after: kind, bytes, a folder's listing, a link's target
/// and what is there.
std::string signature(const std::string& path, int depth = 0) {
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0) return "missing";
  if (S_ISREG(st.st_mode)) return "file:" + hoptest::read_text(path);
  if (S_ISDIR(st.st_mode)) {
    std::string s = "dir:";
    for (const std::string& e : listing(path)) s += e + ";";
    return s;
  }
  if (S_ISLNK(st.st_mode)) {
    char buf[4096];
    ssize_t n = readlink(path.c_str(), buf, sizeof buf);
    std::string target(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
    std::string full = target.empty() || target[0] == '/' ? target : path.substr(0, path.rfind('/') + 1) + target;
    return "link:" + target + " -> " + (depth > 0 ? "?" : signature(full, depth + 1));
  }
  if (S_ISFIFO(st.st_mode)) return "fifo";
  if (S_ISSOCK(st.st_mode)) return "socket";
  if (S_ISCHR(st.st_mode)) return "chr:" + std::to_string(st.st_rdev);
  return "other";
}

/// A thing of a user's planted by a set-up: it must be as it was after the command.
struct Victim {
  std::string path, before;
};

/// Replaces whatever is at `path` (so a set-up can plant into a batch's own names).
void clear_path(const std::string& path) { std::system(("rm -rf '" + path + "'").c_str()); }

void make_parent(const std::string& path) {
  std::system(("mkdir -p '" + path.substr(0, path.rfind('/')) + "'").c_str());
}

/// What a row's set-up leaves for its command and for the checks after it.
struct Planted {
  std::vector<Victim> victims;  // a user's things, to be left as they were
  std::vector<int> held_locks;  // lock descriptors this test holds for "another process"
  std::string prefix;           // put before the command in the shell (a ulimit)
  bool mounted = false;         // a mount at the output path, undone after the command
  bool skip = false;            // the set-up needs what this machine lacks: the row is skipped
};

/// Plants one of a user's things, `kind:arg` of a row's set-up; false when `kind` is none of them.
bool plant_one(const std::string& kind, const std::string& arg, const std::string& path, const std::string& out,
               Planted& p) {
  if (kind == "batch_out" || kind == "batch") {
    // a finished batch of @SMALL_RUN@ at @OUT@ (or at REL)
    const std::string where = kind == "batch" ? path : out;
    REQUIRE(hoptest::run_command("'" + hoptest::hopbench_exe() + "' run " + kSmallRun + " --out '" + where + "'") == 0);
  } else if (kind == "file") {
    clear_path(path);
    make_parent(path);
    hoptest::write_text(path, "a user's file: " + arg + "\n");
    p.victims.push_back({path, ""});
  } else if (kind == "dir") {
    clear_path(path);
    std::system(("mkdir -p '" + path + "'").c_str());
    hoptest::write_text(path + "/keep.txt", "a user's file in a user's folder\n");
    p.victims.push_back({path, ""});
  } else if (kind == "fifo") {
    clear_path(path);
    make_parent(path);
    REQUIRE(mkfifo(path.c_str(), 0644) == 0);
    p.victims.push_back({path, ""});
  } else if (kind == "socket") {
    clear_path(path);
    make_parent(path);
    int fd = socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un a {};
    a.sun_family = AF_UNIX;
    REQUIRE(path.size() < sizeof a.sun_path);
    std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
    REQUIRE(bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    close(fd);
    p.victims.push_back({path, ""});
  } else if (kind == "chardev") {
    // a copy of /dev/full (needs root); never the real device node
    clear_path(path);
    if (mknod(path.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) {
      WARN("mknod needs root; row skipped");
      p.skip = true;
    }
    p.victims.push_back({path, ""});
  } else if (kind == "link") {
    // link:REL=TARGET; a relative TARGET that does not exist becomes a user's file
    const std::string target = arg.substr(arg.find('=') + 1);
    const std::string full = target[0] == '/' ? target : path.substr(0, path.rfind('/') + 1) + target;
    struct stat st {};
    if (target[0] != '/' && lstat(full.c_str(), &st) != 0) hoptest::write_text(full, "a user's precious file\n");
    clear_path(path);
    make_parent(path);
    REQUIRE(symlink(target.c_str(), path.c_str()) == 0);
    p.victims.push_back({path, ""});
  } else if (kind == "locked") {
    // another process holds the folder REL (default @OUT@): this test holds its lock
    const std::string dir = arg.empty() ? out : path;
    int fd = open((dir + "/.hopbench.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    REQUIRE(fd >= 0);
    REQUIRE(flock(fd, LOCK_EX | LOCK_NB) == 0);
    p.held_locks.push_back(fd);
  } else {
    return false;
  }
  return true;
}

/// Plants the user's things of a row's set-up (any of them, joined by '+'); true if it planted any,
/// and then the output path has no other set-up.
bool plant_users_things(const Case& c, const hoptest::TempDir& root, const std::string& out, Planted& p) {
  bool planted = false;
  for (const std::string& part : split(c.setup, '+')) {
    const std::size_t colon = part.find(':');
    const std::string kind = part.substr(0, colon);
    const std::string arg = colon == std::string::npos ? "" : part.substr(colon + 1);
    if (plant_one(kind, arg, root.file(arg.substr(0, arg.find('='))), out, p)) planted = true;
  }
  for (Victim& v : p.victims) v.before = signature(v.path);
  return planted;
}

/// Makes the folder `out` read-only: as root, a read-only tmpfs on it, or with `bind` itself bound
/// read-only onto itself (root ignores a folder's mode); else by its mode. Skips the row when root
/// cannot mount here.
void make_read_only(const std::string& out, bool bind, Planted& p) {
  if (geteuid() != 0) {
    chmod(out.c_str(), 0555);
    return;
  }
  if (bind) {
    p.mounted = mount(out.c_str(), out.c_str(), nullptr, MS_BIND, nullptr) == 0 &&
                mount(nullptr, out.c_str(), nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr) == 0;
    if (!p.mounted) umount(out.c_str());
  } else {
    // root ignores permissions: a read-only tmpfs is read-only for root too
    p.mounted = mount("tmpfs", out.c_str(), "tmpfs", MS_RDONLY, "size=64k") == 0;
  }
  if (!p.mounted) {
    WARN((bind ? "cannot bind-mount a folder read-only" : "cannot mount a read-only tmpfs")
         << " as root here; row skipped");
    p.skip = true;
  }
}

/// The set-up of the output path itself, for a row that planted nothing.
void prepare_out(const Case& c, const std::string& out, Planted& p) {
  if (c.setup == "nonempty_out") {
    mkdir(out.c_str(), 0755);
    hoptest::write_text(out + "/notes.txt", "a user's file\n");
  } else if (c.setup == "out_is_file") {
    hoptest::write_text(out, "a user's file\n");
  } else if (c.setup == "read_only_out") {
    mkdir(out.c_str(), 0755);
    make_read_only(out, false, p);
  } else if (c.setup == "read_only_batch") {
    // a finished batch in a folder nobody may write: a read-only bind mount of it when root
    REQUIRE(hoptest::run_command("cp -r '" + small_batch() + "' '" + out + "'") == 0);
    make_read_only(out, true, p);
  } else if (c.setup.rfind("tmpfs_out:", 0) == 0) {
    // a full disk: a tmpfs of the given size (tmpfs_out:24k fills while terrains are written,
    // tmpfs_out:112k while the results are)
    mkdir(out.c_str(), 0755);
    std::string opts = "size=" + c.setup.substr(10);
    p.mounted = geteuid() == 0 && mount("tmpfs", out.c_str(), "tmpfs", 0, opts.c_str()) == 0;
    if (!p.mounted) {
      WARN("mounting a tiny tmpfs needs root; row skipped (file_size_limit covers a full disk)");
      p.skip = true;
    }
  } else if (c.setup == "file_size_limit") {
    // files may not grow beyond 8 KiB; SIGXFSZ ignored, so write() fails with EFBIG
    p.prefix = "ulimit -f 8 && trap '' XFSZ && ";
  } else if (c.setup.rfind("batch_edit:", 0) == 0) {
    batch_edit(c.setup, out);
  } else {
    REQUIRE(c.setup == "-");
  }
}

/// Everything written anywhere: the working folder's and the output path's listings, and the
/// output path's text when it is a user's file.
struct Before {
  std::vector<std::string> root, out;
  std::string out_file;
};

/// The exit status and the message as the row says; for exit 2 nothing written anywhere; for exit 3
/// no half row in any CSV; a user's things as they were, whatever the status.
void check_outcome(const Case& c, int status, const std::string& text, const hoptest::TempDir& root,
                   const std::string& out, const Before& before, const Planted& p) {
  CHECK(status == c.exit);
  for (const std::string& w : split(c.words, '|')) {
    INFO("expected word: " << w);
    CHECK(text.find(w) != std::string::npos);
  }
  // never a crash, an abort or an uncaught exception
  for (const char* bad : {"terminate called", "Assertion", "AddressSanitizer", "runtime error", "Aborted"}) {
    INFO("unexpected: " << bad);
    CHECK(text.find(bad) == std::string::npos);
  }
  if (c.exit == 2) {
    // one clear message (plus CLI11's usage line), and nothing written anywhere
    CHECK(std::count(text.begin(), text.end(), '\n') <= 2);
    CHECK(listing(root.path) == before.root);
    CHECK(listing(out) == before.out);
    if (c.setup == "out_is_file") CHECK(hoptest::read_text(out) == before.out_file);
  }
  if (c.exit == 3 && c.setup != "read_only_out") {
    // a failed write leaves no half row in any CSV that exists under its final name
    for (const std::string& e : listing(out)) {
      std::string rel = e.substr(0, e.rfind(':'));
      if (rel.size() < 4 || rel.compare(rel.size() - 4, 4, ".csv") != 0) continue;
      std::string body = hoptest::read_text(out + rel);
      INFO("file " << rel);
      CHECK((body.empty() || body.back() == '\n'));
    }
  }
  for (const Victim& v : p.victims) {
    INFO("planted " << v.path);
    CHECK(signature(v.path) == v.before);
  }
}

}  // namespace

TEST_CASE("hardening: bad inputs exit with the documented status and message", "[hardening]") {
  std::vector<Case> cases = read_cases();
  REQUIRE(cases.size() >= 30);
  for (const Case& c : cases) {
    DYNAMIC_SECTION(c.name) {
      hoptest::TempDir root;
      const std::string out = root.file("out");
      Planted p;
      if (!plant_users_things(c, root, out, p)) prepare_out(c, out, p);
      if (p.skip) continue;
      hoptest::write_text(root.file("good.csv"), kGoodTerrain);
      const Before before{listing(root.path), listing(out), c.setup == "out_is_file" ? hoptest::read_text(out) : ""};

      std::string args = c.args;
      replace_all(args, "@BAD@", kSrc + "/tests/data/bad");
      replace_all(args, "@OUT@", out);
      replace_all(args, "@GOOD_TERRAIN@", root.file("good.csv"));
      replace_all(args, "@SMALL_RUN@", kSmallRun);
      replace_all(args, "@DIR@", root.path);
      std::string text;
      int status = hoptest::run_command(
          "cd '" + root.path + "' && " + p.prefix + "'" + hoptest::hopbench_exe() + "' " + args, &text);
      INFO("hopbench " << args << "\n-> exit " << status << ":\n" << text);
      check_outcome(c, status, text, root, out, before, p);
      for (int fd : p.held_locks) close(fd);
      if (p.mounted) umount(out.c_str());
    }
  }
}
