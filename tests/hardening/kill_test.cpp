// hardening_kill_test.cpp: SIGKILL a batch at 20 seeded-random moments and --resume it each time;
// the final CSVs must equal an uninterrupted run, and after every kill every CSV in the directory
// must be whole (header right, every line complete). SIGTERM and SIGINT stop cleanly: finished
// runs kept, a message that says how to resume, exit status 128 + signal.
#include <catch2/catch.hpp>

#include <chrono>
#include <random>
#include <thread>

#include "tests/hardening/signals.h"

using namespace hoptest;

namespace {

// a small batch: 6 terrains x 3 feet, 20 s runs, two threads (about 5 s on two busy cores)
const char* kConfig =
    "[batch]\n"
    "seed = 20261213\n"
    "terrains = 6\n"
    "duration_s = 20.0\n"
    "feet = [\"A\", \"B\", \"C\"]\n"
    "threads = 2\n";

// the files whose bytes must equal the uninterrupted run
const std::vector<std::string> kResultFiles = {"runs.csv", "strides.csv", "events.csv", "summary.csv",
                                               "comparisons.csv", "terrains.csv", "config.toml"};

struct Reference {
  std::string dir;
  double seconds = 0;
};

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::vector<std::string> run_args(const std::string& cfg, const std::string& out, bool resume) {
  std::vector<std::string> a = {"run", cfg, "--out", out, "--progress", "never"};
  if (resume) a.push_back("--resume");
  return a;
}

// every *.csv of dir is whole and has the reference's header; a final file equals the reference
void check_whole(const std::string& dir, const Reference& ref, const std::string& when) {
  for (const std::string& rel : files_with_suffix(dir, ".csv")) {
    std::string body = read_text(dir + "/" + rel), want = read_text(ref.dir + "/" + rel);
    std::string header = want.substr(0, want.find('\n'));
    INFO(when << ": " << dir << "/" << rel);
    CHECK(csv_problems(body, header) == "");
    CHECK(body == want);  // written under its final name only when complete
  }
}

void check_equal(const std::string& dir, const Reference& ref) {
  for (const std::string& f : kResultFiles) {
    INFO(dir << "/" << f);
    CHECK(read_text(dir + "/" + f) == read_text(ref.dir + "/" + f));
  }
  CHECK(files_with_suffix(dir, ".csv") == files_with_suffix(ref.dir, ".csv"));
}

}  // namespace

TEST_CASE("hardening: SIGKILL at random moments, --resume, results equal an uninterrupted run", "[kill]") {
  TempDir root;
  const std::string cfg = root.file("kill.toml");
  write_text(cfg, kConfig);
  Reference ref{root.file("ref")};
  double t0 = now_s();
  REQUIRE(wait_for(spawn_logged(hopbench_exe(), run_args(cfg, ref.dir, false), root.file("ref.log"))) == 0);
  ref.seconds = now_s() - t0;
  INFO(read_text(root.file("ref.log")));
  REQUIRE(read_text(ref.dir + "/runs.csv").size() > 0);

  std::mt19937_64 rng(20261213);
  int kills = 0, resumes = 0, campaigns = 0, finished_before_kill = 0;
  while (kills < 20) {
    const std::string dir = root.file("k" + std::to_string(campaigns++));
    bool resume = false;
    while (true) {
      const std::string log = dir + ".log";
      if (kills >= 20) {
        // finish the campaign without a kill
        REQUIRE(wait_for(spawn_logged(hopbench_exe(), run_args(cfg, dir, resume), log)) == 0);
        break;
      }
      std::uniform_real_distribution<double> moment(0.0, 0.8 * ref.seconds);
      double delay = moment(rng);
      pid_t pid = spawn_logged(hopbench_exe(), run_args(cfg, dir, resume), log);
      REQUIRE(pid > 0);
      std::this_thread::sleep_for(std::chrono::duration<double>(delay));
      int code = 0;
      if (has_ended(pid, code)) {
        INFO(read_text(log));
        REQUIRE(code == 0);
        ++finished_before_kill;
        break;
      }
      kill(pid, SIGKILL);
      const int status = wait_for(pid);
      if (status == 0) {  // it finished between the check above and the kill
        ++finished_before_kill;
        break;
      }
      REQUIRE(status == 128 + SIGKILL);
      ++kills;
      check_whole(dir, ref, "after kill " + std::to_string(kills) + " at " + std::to_string(delay) + " s");
      resume = true;
      ++resumes;
    }
    check_equal(dir, ref);
  }
  WARN("kill test: " << kills << " SIGKILLs, " << resumes << " resumes, " << campaigns << " batches, "
                     << finished_before_kill << " finished before their kill; reference run " << ref.seconds
                     << " s");
}

TEST_CASE("hardening: SIGTERM and SIGINT stop cleanly and the batch resumes", "[kill]") {
  TempDir root;
  const std::string cfg = root.file("kill.toml");
  write_text(cfg, kConfig);
  Reference ref{root.file("ref")};
  REQUIRE(wait_for(spawn_logged(hopbench_exe(), run_args(cfg, ref.dir, false), root.file("ref.log"))) == 0);

  for (int sig : {SIGTERM, SIGINT}) {
    DYNAMIC_SECTION("signal " << sig) {
      const std::string dir = root.file("s" + std::to_string(sig)), log = dir + ".log";
      pid_t pid = spawn_logged(hopbench_exe(), run_args(cfg, dir, false), log);
      REQUIRE(pid > 0);
      // wait until at least one run is in the journal, then stop the batch
      int code = 0;
      bool ended = false;
      for (int i = 0; i < 2000 && !ended; ++i) {
        struct stat st {};
        // a finished run's record (the journal's head is there from the start)
        if (stat((dir + "/journal.log").c_str(), &st) == 0 &&
            read_text(dir + "/journal.log").find("\n@run ") != std::string::npos)
          break;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        ended = has_ended(pid, code);
      }
      REQUIRE_FALSE(ended);
      kill(pid, sig);
      code = wait_for(pid);
      std::string text = read_text(log);
      INFO(text);
      CHECK(code == 128 + sig);
      CHECK(text.find("finished runs are kept") != std::string::npos);
      CHECK(text.find("--resume") != std::string::npos);
      check_whole(dir, ref, "after signal");
      // the journal kept the finished runs: resuming does only the rest and gives the same files
      REQUIRE(wait_for(spawn_logged(hopbench_exe(), run_args(cfg, dir, true), log + ".resume")) == 0);
      check_equal(dir, ref);
    }
  }
}
