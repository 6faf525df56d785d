// hardening_bad_input_test.cpp: the malformed-input tables tests/data/bad/cases*.tsv, run against
// build/hopbench. Each row: expected exit status and the words its message must contain; for
// exit 2 nothing may be written (the output directory stays as it was, nothing appears in the
// working directory) and the message is short and clean (no abort, no uncaught exception).
#include <catch2/catch.hpp>

#include <dirent.h>
#include <sys/mount.h>
#include <sys/stat.h>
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

/// every entry under `dir`, recursively, as relative paths with their sizes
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
    out.push_back(r + ":" + std::to_string(S_ISDIR(st.st_mode) ? -1 : st.st_size));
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

}  // namespace

TEST_CASE("hardening: bad inputs exit with the documented status and message", "[hardening]") {
  std::vector<Case> cases = read_cases();
  REQUIRE(cases.size() >= 30);
  for (const Case& c : cases) {
    DYNAMIC_SECTION(c.name) {
      hoptest::TempDir root;
      const std::string out = root.file("out");
      std::string prefix;
      bool mounted = false;

      // set-up of the output path
      if (c.setup == "nonempty_out") {
        mkdir(out.c_str(), 0755);
        hoptest::write_text(out + "/notes.txt", "a user's file\n");
      } else if (c.setup == "out_is_file") {
        hoptest::write_text(out, "a user's file\n");
      } else if (c.setup == "read_only_out") {
        mkdir(out.c_str(), 0755);
        if (geteuid() == 0) {
          // root ignores permissions: a read-only tmpfs is read-only for root too
          mounted = mount("tmpfs", out.c_str(), "tmpfs", MS_RDONLY, "size=64k") == 0;
          if (!mounted) {
            WARN("cannot mount a read-only tmpfs as root here; row skipped");
            continue;
          }
        } else {
          chmod(out.c_str(), 0555);
        }
      } else if (c.setup.rfind("tmpfs_out:", 0) == 0) {
        // a full disk: a tmpfs of the given size (tmpfs_out:24k fills while terrains are written,
        // tmpfs_out:112k while the results are)
        mkdir(out.c_str(), 0755);
        std::string opts = "size=" + c.setup.substr(10);
        mounted = geteuid() == 0 && mount("tmpfs", out.c_str(), "tmpfs", 0, opts.c_str()) == 0;
        if (!mounted) {
          WARN("mounting a tiny tmpfs needs root; row skipped (file_size_limit covers a full disk)");
          continue;
        }
      } else if (c.setup == "file_size_limit") {
        // files may not grow beyond 8 KiB; SIGXFSZ ignored, so write() fails with EFBIG
        prefix = "ulimit -f 8 && trap '' XFSZ && ";
      } else {
        REQUIRE(c.setup == "-");
      }
      hoptest::write_text(root.file("good.csv"), kGoodTerrain);
      const std::vector<std::string> before = listing(root.path);
      const std::vector<std::string> out_before = listing(out);
      const std::string out_file_before = c.setup == "out_is_file" ? hoptest::read_text(out) : "";

      std::string args = c.args;
      replace_all(args, "@BAD@", kSrc + "/tests/data/bad");
      replace_all(args, "@OUT@", out);
      replace_all(args, "@GOOD_TERRAIN@", root.file("good.csv"));
      replace_all(args, "@SMALL_RUN@", kSmallRun);
      std::string text;
      int status = hoptest::run_command(
          "cd '" + root.path + "' && " + prefix + "'" + hoptest::hopbench_exe() + "' " + args, &text);
      INFO("hopbench " << args << "\n-> exit " << status << ":\n" << text);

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
        CHECK(listing(root.path) == before);
        CHECK(listing(out) == out_before);
        if (c.setup == "out_is_file") CHECK(hoptest::read_text(out) == out_file_before);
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
      if (mounted) umount(out.c_str());
    }
  }
}
