// hardening_files_test.cpp: "never destroy a user's files" (docs/hardening.md) — the cases that need more than
// one command: a stopped batch resumed only as it started (a planted link, a damaged journal
// record, an edited terrain file, a config changed with manifest.json gone, an old journal), one
// writer per folder (a second process refused, a SIGKILLed holder's lock never blocks), merge
// checking every shard before it writes, a killed merge re-run, SIGTERM while report.html is
// written, output files written through a symbolic link; and the journal and file helpers as units.
// The single-command cases are rows of tests/data/bad/cases_files.tsv.
#include <catch2/catch.hpp>

#include <chrono>
#include <climits>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include <sys/file.h>

#include "batch/output.h"
#include "tests/hardening/signals.h"
#include "util/files.h"

using namespace hoptest;

namespace {

std::string hb() { return "'" + hopbench_exe() + "' "; }

int hopbench(const std::string& args, std::string* out = nullptr) { return run_command(hb() + args, out); }

const std::vector<std::string> kResultFiles = {"runs.csv", "strides.csv", "events.csv", "summary.csv",
                                               "comparisons.csv", "terrains.csv", "config.toml"};

void check_equal(const std::string& dir, const std::string& ref) {
  for (const std::string& f : kResultFiles) {
    INFO(dir << "/" << f);
    CHECK(read_text(dir + "/" + f) == read_text(ref + "/" + f));
  }
  CHECK(files_with_suffix(dir, ".csv") == files_with_suffix(ref, ".csv"));
}

bool exists(const std::string& p) {
  struct stat st {};
  return lstat(p.c_str(), &st) == 0;
}

void copy_dir(const std::string& from, const std::string& to) {
  REQUIRE(run_command("rm -rf '" + to + "' && cp -a '" + from + "' '" + to + "'") == 0);
}

// a batch on three of the reference terrain files, 3 feet, one thread: 9 runs of about 0.2 s
struct StoppedBatch {
  TempDir root;
  std::string ref, stopped;
  std::vector<std::string> args;  ///< the run's arguments without --out / --resume

  StoppedBatch() {
    const std::string data = std::string(HOPBENCH_SOURCE_DIR) + "/data/terrains/";
    for (const char* f : {"crest-10deg.csv", "slippery-flat.csv", "box-flat.csv", "box-flat.obstacles.csv"})
      write_text(root.file(f), read_text(data + f));
    args = {"run", "--terrain-file", root.file("crest-10deg.csv"), "--terrain-file", root.file("slippery-flat.csv"),
            "--terrain-file", root.file("box-flat.csv"), "--feet", "A,B,C", "--duration", "12", "--threads", "1",
            "--progress", "never"};
    ref = root.file("ref");
    stopped = root.file("stopped");
    REQUIRE(wait_for(spawn_logged(hopbench_exe(), with({"--out", ref}), root.file("ref.log"))) == 0);
    REQUIRE(run_and_stop(with({"--out", stopped}), stopped, 2, root.file("stopped.log")) == 128 + SIGTERM);
    REQUIRE(count_records(stopped + "/journal.log") < 9);
  }
  std::vector<std::string> with(const std::vector<std::string>& more) const {
    std::vector<std::string> a = args;
    a.insert(a.end(), more.begin(), more.end());
    return a;
  }
  std::string command(const std::string& dir, const std::string& extra = "--resume") const {
    std::string c;
    for (const std::string& a : args) c += "'" + a + "' ";
    return c + "--out '" + dir + "' " + extra;
  }
};

StoppedBatch& stopped_batch() {
  static StoppedBatch b;
  return b;
}

}  // namespace

TEST_CASE("hardening: a stopped batch resumes only as it started", "[hardening][resume]") {
  StoppedBatch& b = stopped_batch();
  const std::string dir = b.root.file("case");
  copy_dir(b.stopped, dir);
  std::string out;

  SECTION("a planted link at a temporary name is refused, the file it points to untouched") {
    write_text(b.root.file("victim.txt"), "precious\n");
    REQUIRE(symlink(b.root.file("victim.txt").c_str(), (dir + "/runs.csv.tmp").c_str()) == 0);
    CHECK(hopbench(b.command(dir), &out) == 2);
    CHECK_THAT(out, Catch::Contains("runs.csv.tmp") && Catch::Contains("symbolic link"));
    CHECK(read_text(b.root.file("victim.txt")) == "precious\n");
    unlink((dir + "/runs.csv.tmp").c_str());
    REQUIRE(hopbench(b.command(dir), &out) == 0);
    check_equal(dir, b.ref);
  }
  SECTION("a record header edited (@run 1 -> @run 2) is dropped and its runs done again") {
    std::string j = read_text(dir + "/journal.log");
    std::size_t p = j.find("\n@run 1 ");
    REQUIRE(p != std::string::npos);
    j[p + 6] = '2';
    write_text(dir + "/journal.log", j);
    REQUIRE(hopbench(b.command(dir), &out) == 0);
    check_equal(dir, b.ref);  // no row twice, none missing
  }
  SECTION("a damaged byte inside a record drops that record") {
    std::string j = read_text(dir + "/journal.log");
    std::size_t p = j.find("\n@run 0 ");
    REQUIRE(p != std::string::npos);
    std::size_t q = j.find(",completed,", p);
    if (q == std::string::npos) q = j.find(",fell,", p);
    REQUIRE(q != std::string::npos);
    j[q + 1] = 'X';
    write_text(dir + "/journal.log", j);
    REQUIRE(hopbench(b.command(dir), &out) == 0);
    check_equal(dir, b.ref);
  }
  SECTION("a terrain file edited since the batch started is refused, naming it") {
    const std::string f = b.root.file("slippery-flat.csv"), keep = read_text(f);
    std::string edited = keep;
    edited.replace(edited.find("0.200000"), 8, "0.500000");
    write_text(f, edited);
    const std::string before = read_text(dir + "/journal.log");
    CHECK(hopbench(b.command(dir), &out) == 2);
    CHECK_THAT(out, Catch::Contains("terrain 1") && Catch::Contains("slippery-flat.csv") &&
                        Catch::Contains("terrains/T0001.csv"));
    CHECK(read_text(dir + "/journal.log") == before);
    write_text(f, keep);
    REQUIRE(hopbench(b.command(dir), &out) == 0);
    check_equal(dir, b.ref);
  }
  SECTION("without manifest.json the journal still carries the config the batch started with") {
    REQUIRE(unlink((dir + "/manifest.json").c_str()) == 0);
    CHECK(hopbench(b.command(dir, "--resume --set controller.friction_estimate=0.5"), &out) == 2);
    CHECK_THAT(out, Catch::Contains("config differs") && Catch::Contains("journal.log"));
    REQUIRE(hopbench(b.command(dir), &out) == 0);
    check_equal(dir, b.ref);
  }
  SECTION("another shard's resume is refused") {
    CHECK(hopbench(b.command(dir, "--resume --shard 1/2"), &out) == 2);
    CHECK_THAT(out, Catch::Contains("holds shard 1/1"));
  }
  SECTION("a journal of the older format is refused with a clear message") {
    std::string j = read_text(dir + "/journal.log");
    j = j.substr(j.find("\n@run ") + 1);  // format 1 had no head: records only
    write_text(dir + "/journal.log", j);
    CHECK(hopbench(b.command(dir), &out) == 2);
    CHECK_THAT(out, Catch::Contains("older hopbench") && Catch::Contains("journal format 1") &&
                        Catch::Contains("--force"));
    REQUIRE(hopbench(b.command(dir, "--force"), &out) == 0);
    check_equal(dir, b.ref);
  }
}

TEST_CASE("hardening: one writer per folder, and a SIGKILLed holder's lock never blocks a resume", "[hardening][lock]") {
  StoppedBatch& b = stopped_batch();
  const std::string dir = b.root.file("locked");
  copy_dir(b.stopped, dir);
  // the first process resumes (the Slurm requeue case: the old task still runs)
  pid_t first = spawn_logged(hopbench_exe(), b.with({"--out", dir, "--resume"}), b.root.file("first.log"));
  REQUIRE(first > 0);
  for (int i = 0; i < 5000 && !exists(dir + "/" + hop::DirLock::kFileName); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::string out;
  CHECK(hopbench(b.command(dir), &out) == 2);
  CHECK_THAT(out, Catch::Contains("in use by another hopbench") && Catch::Contains(std::to_string(first)));
  CHECK(hopbench("merge '" + dir + "' --out '" + b.root.file("merged") + "'", &out) == 2);
  CHECK_THAT(out, Catch::Contains("in use"));
  CHECK_FALSE(exists(b.root.file("merged")));
  int code = 0;
  if (!has_ended(first, code)) {
    kill(first, SIGKILL);
    wait_for(first);
  }
  // its lock file may be left; the lock itself died with the process
  REQUIRE(hopbench(b.command(dir), &out) == 0);
  check_equal(dir, b.ref);
  CHECK_FALSE(exists(dir + "/" + hop::DirLock::kFileName));  // removed by the command that finished
}

/// A finished batch and its N shards, made once per test process.
struct Shards {
  TempDir d;
  Shards(const std::string& args, int n) {
    REQUIRE(hopbench("run " + args + " --out " + d.file("all")) == 0);
    for (int k = 1; k <= n; ++k)
      REQUIRE(hopbench("run " + args + " --shard " + std::to_string(k) + "/" + std::to_string(n) + " --out " +
                       d.file("s" + std::to_string(k))) == 0);
  }
};

namespace {

/// A text's lines, each with its newline.
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l + "\n");
  return v;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& l : v) s += l;
  return s;
}

}  // namespace

TEST_CASE("hardening: merge checks every shard before it writes anything", "[hardening][merge]") {
  static Shards shards("--terrains 3 --feet A,C --duration 6 --threads 1 --progress never", 3);
  const TempDir& d = shards.d;
  const std::string m = d.file("m"), x2 = d.file("x2");
  REQUIRE(run_command("rm -rf '" + m + "'") == 0);
  auto merge_with_x2 = [&](std::string* out) {
    return hopbench("merge " + d.file("s1") + " " + x2 + " " + d.file("s3") + " --out " + m, out);
  };
  std::string out;
  copy_dir(d.file("s2"), x2);

  SECTION("a deleted row") {
    std::vector<std::string> r = lines(read_text(x2 + "/runs.csv"));
    REQUIRE(r.size() >= 3);
    r.erase(r.begin() + 1);
    write_text(x2 + "/runs.csv", join(r));
    CHECK(merge_with_x2(&out) == 2);
    CHECK_THAT(out, Catch::Contains(x2 + "/runs.csv") && Catch::Contains("missing"));
  }
  SECTION("reordered rows") {
    std::vector<std::string> r = lines(read_text(x2 + "/runs.csv"));
    std::swap(r[1], r[2]);
    write_text(x2 + "/runs.csv", join(r));
    CHECK(merge_with_x2(&out) == 2);
    CHECK_THAT(out, Catch::Contains(x2 + "/runs.csv"));
  }
  SECTION("another shard's file copied in") {
    write_text(x2 + "/runs.csv", read_text(d.file("s1") + "/runs.csv"));
    CHECK(merge_with_x2(&out) == 2);
    CHECK_THAT(out, Catch::Contains(x2 + "/runs.csv:2") && Catch::Contains("not a run of shard 2/3"));
  }
  SECTION("a row repeated") {
    std::vector<std::string> r = lines(read_text(x2 + "/runs.csv"));
    r.insert(r.begin() + 1, r[1]);
    write_text(x2 + "/runs.csv", join(r));
    CHECK(merge_with_x2(&out) == 2);
    CHECK_THAT(out, Catch::Contains(x2 + "/runs.csv:3") && Catch::Contains("repeated"));
  }
  SECTION("a bad number names the shard's file and line, not the output") {
    std::vector<std::string> r = lines(read_text(x2 + "/runs.csv"));
    std::string& row = r[2];
    // the 11th column (hops) of the second row
    std::size_t p = 0;
    for (int i = 0; i < 10; ++i) p = row.find(',', p) + 1;
    row.replace(p, row.find(',', p) - p, "12x");
    write_text(x2 + "/runs.csv", join(r));
    CHECK(merge_with_x2(&out) == 2);
    CHECK_THAT(out, Catch::Contains(x2 + "/runs.csv:3") && Catch::Contains("hops"));
    CHECK_THAT(out, !Catch::Contains(m));
  }
  SECTION("a strides.csv edited since the shard finished") {
    std::string s = read_text(x2 + "/strides.csv");
    std::size_t p = s.find(".", s.find('\n'));
    REQUIRE(p != std::string::npos);
    s[p + 1] = s[p + 1] == '9' ? '8' : '9';
    write_text(x2 + "/strides.csv", s);
    CHECK(merge_with_x2(&out) == 2);
    CHECK_THAT(out, Catch::Contains(x2 + "/strides.csv") && Catch::Contains("changed since"));
  }
  SECTION("a config.toml edited since the shard ran") {
    std::string c = read_text(x2 + "/config.toml");
    c.replace(c.find("duration_s = "), 13, "duration_s = 7.0 #");
    write_text(x2 + "/config.toml", c);
    CHECK(merge_with_x2(&out) == 2);
    CHECK_THAT(out, Catch::Contains(x2 + "/config.toml"));
  }
  SECTION("unchanged shards merge to the unsharded bytes") {
    REQUIRE(merge_with_x2(&out) == 0);
    check_equal(m, d.file("all"));
  }
  if (!out.empty() && out.find("merged") == std::string::npos) {
    INFO(out);
    CHECK_FALSE(exists(m));  // refused: nothing written, no half merge left
  }
}

TEST_CASE("hardening: a killed merge is re-run, and --force replaces a merged batch", "[hardening][merge]") {
  static Shards shards("--terrains 3 --feet A,B,C --duration 12 --threads 2 --progress never", 2);
  const TempDir& d = shards.d;
  const std::string m = d.file("m");
  REQUIRE(run_command("rm -rf '" + m + "'") == 0);
  const std::vector<std::string> merge_args = {"merge", d.file("s1"), d.file("s2"), "--out", m};
  std::string out;

  SECTION("SIGKILL while it writes, then the same command again") {
    pid_t pid = spawn_logged(hopbench_exe(), merge_args, d.file("merge.log"));
    REQUIRE(pid > 0);
    int code = 0;
    bool ended = false;
    for (int i = 0; i < 20000 && !ended && !exists(m + "/runs.csv"); ++i) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      ended = has_ended(pid, code);
    }
    if (!ended) {
      kill(pid, SIGKILL);
      code = wait_for(pid);
    }
    if (code != 0) CHECK(exists(m + "/journal.log"));  // what marks the merge's own unfinished output
    else WARN("the merge finished before its SIGKILL");
    REQUIRE(hopbench("merge " + d.file("s1") + " " + d.file("s2") + " --out " + m, &out) == 0);
    check_equal(m, d.file("all"));
  }
  SECTION("a merge stopped before its manifest (constructed), then the same command again") {
    REQUIRE(hopbench("merge " + d.file("s1") + " " + d.file("s2") + " --out " + m) == 0);
    unlink((m + "/manifest.json").c_str());
    unlink((m + "/report.html").c_str());
    hop::Journal::create(m + "/journal.log", "merge", "0123456789abcdef", "1/1");
    REQUIRE(hopbench("merge " + d.file("s1") + " " + d.file("s2") + " --out " + m, &out) == 0);
    check_equal(m, d.file("all"));
    CHECK(exists(m + "/manifest.json"));
    CHECK_FALSE(exists(m + "/journal.log"));
  }
  SECTION("a finished merge is replaced only with --force, a user's file in it kept") {
    REQUIRE(hopbench("merge " + d.file("s1") + " " + d.file("s2") + " --out " + m) == 0);
    write_text(m + "/notes.txt", "mine\n");
    CHECK(hopbench("merge " + d.file("s1") + " " + d.file("s2") + " --out " + m, &out) == 2);
    CHECK_THAT(out, Catch::Contains("--force") && !Catch::Contains("--resume"));
    REQUIRE(hopbench("merge " + d.file("s1") + " " + d.file("s2") + " --out " + m + " --force", &out) == 0);
    check_equal(m, d.file("all"));
    CHECK(read_text(m + "/notes.txt") == "mine\n");
  }
}

TEST_CASE("hardening: SIGTERM while report.html is written stops at once, and the batch finishes", "[hardening][kill]") {
  TempDir d;
  const std::vector<std::string> args = {"run", "--terrains", "3", "--feet", "A,B,C", "--duration", "20",
                                         "--threads", "2", "--progress", "never", "--out"};
  std::vector<std::string> ref_args = args, run_args = args;
  ref_args.push_back(d.file("ref"));
  run_args.push_back(d.file("b"));
  REQUIRE(wait_for(spawn_logged(hopbench_exe(), ref_args, d.file("ref.log"))) == 0);
  const std::string dir = d.file("b");
  pid_t pid = spawn_logged(hopbench_exe(), run_args, d.file("b.log"));
  REQUIRE(pid > 0);
  int code = 0;
  bool ended = false;
  // runs.csv appears when the results are assembled; the report (strobe re-simulations) follows
  for (int i = 0; i < 200000 && !ended && !exists(dir + "/runs.csv"); ++i) {
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    ended = has_ended(pid, code);
  }
  REQUIRE_FALSE(ended);
  kill(pid, SIGTERM);
  code = wait_for(pid);
  const std::string log = read_text(d.file("b.log"));
  INFO(log);
  CHECK(code == 128 + SIGTERM);
  CHECK_FALSE(exists(dir + "/report.html"));
  CHECK_FALSE(exists(dir + "/report.html.tmp"));
  CHECK_THAT(log, Catch::Contains("report.html") && Catch::Contains("--resume"));
  // the results are whole; the resume writes the report only
  std::vector<std::string> resume = run_args;
  resume.push_back("--resume");
  REQUIRE(wait_for(spawn_logged(hopbench_exe(), resume, d.file("resume.log"))) == 0);
  check_equal(dir, d.file("ref"));
  CHECK(read_text(dir + "/report.html").find("</html>") != std::string::npos);
}

TEST_CASE("hardening: an output file that is a symbolic link is written through to its target", "[hardening]") {
  TempDir d;
  write_text(d.file("flat.csv"), read_text(std::string(HOPBENCH_SOURCE_DIR) + "/data/terrains/slippery-flat.csv"));
  write_text(d.file("trace-target.csv"), "old\n");
  REQUIRE(symlink("trace-target.csv", d.file("trace.csv").c_str()) == 0);
  write_text(d.file("old.svg"), "an old picture\n");
  std::string out;
  REQUIRE(hopbench("replay --terrain-file " + d.file("flat.csv") + " --foot A --trace " + d.file("trace.csv") +
                       " --svg " + d.file("old.svg"),
                   &out) == 0);
  struct stat st {};
  REQUIRE(lstat(d.file("trace.csv").c_str(), &st) == 0);
  CHECK(S_ISLNK(st.st_mode));  // the link stays a link
  CHECK(read_text(d.file("trace-target.csv")).rfind("t,body_x", 0) == 0);  // its target has the trace
  CHECK_THAT(read_text(d.file("old.svg")), Catch::Contains("<svg"));  // a regular file is replaced
  // no temporary file left beside them
  CHECK(files_with_suffix(d.path, ".tmp").empty());
  for (const std::string& f : files_with_suffix(d.path, "")) CHECK(f.find(".tmp-") == std::string::npos);
}

TEST_CASE("files: temporary files never follow a planted link, and output targets", "[hardening][files]") {
  TempDir d;
  write_text(d.file("victim.txt"), "precious\n");
  REQUIRE(symlink(d.file("victim.txt").c_str(), d.file("out.csv.tmp").c_str()) == 0);
  hop::write_file_atomic(d.file("out.csv"), "new\n");
  CHECK(read_text(d.file("victim.txt")) == "precious\n");
  CHECK(read_text(d.file("out.csv")) == "new\n");
  CHECK_FALSE(exists(d.file("out.csv.tmp")));

  // a writer that is not committed leaves nothing
  {
    hop::AtomicFileWriter w(d.file("never.csv"));
    w.write("x");
  }
  CHECK_FALSE(exists(d.file("never.csv")));
  CHECK_FALSE(exists(d.file("never.csv.tmp")));

  // a directory is never replaced, and no temporary file is left
  REQUIRE(mkdir(d.file("dir.csv").c_str(), 0755) == 0);
  CHECK_THROWS_AS(hop::write_file_atomic(d.file("dir.csv"), "x"), hop::RuntimeFailure);
  CHECK_FALSE(exists(d.file("dir.csv.tmp")));
  CHECK_THROWS_WITH(hop::output_file_target("--out", d.file("dir.csv")), Catch::Contains("is a directory"));
  CHECK_THROWS_WITH(hop::output_file_target("--out", ""), Catch::Contains("empty path"));
  CHECK_THROWS_WITH(hop::output_file_target("--out", d.file("no/such.csv")), Catch::Contains("does not exist"));
  CHECK(hop::output_file_target("--out", d.file("new.csv")) == d.file("new.csv"));
  REQUIRE(symlink("victim.txt", d.file("link.csv").c_str()) == 0);
  char real[PATH_MAX];
  REQUIRE(realpath(d.file("victim.txt").c_str(), real) != nullptr);
  CHECK(hop::output_file_target("--out", d.file("link.csv")) == std::string(real));
}

TEST_CASE("journal: records check their header, and a damaged record and what follows are dropped", "[hardening][journal]") {
  TempDir d;
  const std::string path = d.file("journal.log");
  hop::Journal::create(path, "run", "0123456789abcdef", "1/1");
  CHECK(hop::read_journal_head(path).version == hop::kJournalVersion);
  {
    hop::Journal j(path);
    j.set_terrain_set_hash("fedcba9876543210");
    for (int r = 0; r < 3; ++r) j.append(r, {"row " + std::to_string(r) + "\n", {"stride\n"}, {}});
  }
  hop::JournalHead h = hop::read_journal_head(path);
  CHECK(h.kind == "run");
  CHECK(h.config_hash == "0123456789abcdef");
  CHECK(h.shard == "1/1");
  CHECK(h.terrain_set_hash == "fedcba9876543210");
  {
    hop::Journal j(path);
    CHECK(j.done() == std::vector<std::int64_t>{0, 1, 2});
    CHECK(j.read(1).runs_line == "row 1\n");
  }
  // "@run 1" edited to "@run 5": its hash no longer matches; runs 1 and 2 are dropped, never moved
  std::string text = read_text(path);
  text[text.find("\n@run 1 ") + 6] = '5';
  write_text(path, text);
  {
    hop::Journal j(path);
    CHECK(j.done() == std::vector<std::int64_t>{0});
    j.append(1, {"row 1\n", {}, {}});
  }
  hop::Journal j(path);
  CHECK(j.done() == std::vector<std::int64_t>{0, 1});
  // format 1 (no head) and other text are told apart
  write_text(d.file("v1.log"), "@run 0 0 0 6 0123456789abcdef\nrow 0\n");
  CHECK(hop::read_journal_head(d.file("v1.log")).version == 1);
  write_text(d.file("other.log"), "my notes\n");
  CHECK(hop::read_journal_head(d.file("other.log")).version == 0);
}

TEST_CASE("hardening: an output file beside a batch never replaces one of the batch's own files", "[hardening][files]") {
  TempDir d;
  const std::string b = d.file("b");
  std::string out;
  REQUIRE(hopbench("run --terrains 2 --duration 1 --feet A --progress never --out " + b, &out) == 0);
  const std::string runs = read_text(b + "/runs.csv"), summary = read_text(b + "/summary.csv");
  // report --out, compare --out and replay --trace onto the batch's files: by name, through "..",
  // through a link to the file and through a link to the folder
  REQUIRE(symlink((b + "/summary.csv").c_str(), d.file("summary-link.csv").c_str()) == 0);
  REQUIRE(symlink(b.c_str(), d.file("b-link").c_str()) == 0);
  for (const std::string& cmd :
       {"report " + b + " --out " + b + "/runs.csv", "compare " + b + " " + b + " --out " + d.file("summary-link.csv"),
        "compare " + b + " " + b + " --out " + d.file("b-link") + "/../b/terrains/T0000.csv",
        "replay " + b + " --terrain 0 --foot A --trace " + d.file("b-link") + "/events.csv"}) {
    INFO(cmd);
    CHECK(hopbench(cmd, &out) == 2);
    CHECK_THAT(out, Catch::Contains("is one of the files of the hopbench batch"));
  }
  CHECK(read_text(b + "/runs.csv") == runs);
  CHECK(read_text(b + "/summary.csv") == summary);
  // a file of the user's own name beside the batch files is fine
  CHECK(hopbench("compare " + b + " " + b + " --out " + b + "/verdict.csv", &out) == 0);
  CHECK(read_text(b + "/verdict.csv").rfind("foot,variant", 0) == 0);
  // the same check as a function
  CHECK_THROWS_WITH(hop::output_file_beside_batches("--out", b + "/report.html"), Catch::Contains("hopbench batch"));
  CHECK(hop::output_file_beside_batches("--out", d.file("report.html")) == d.file("report.html"));
}
