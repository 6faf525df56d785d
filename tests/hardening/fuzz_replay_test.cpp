// hardening_fuzz_replay_test.cpp: replays the fuzz seed corpora, the saved crash inputs of
// tests/fuzz/regressions/ and the bad-input corpus through the fuzz harness, in the normal
// build (and under ASan/UBSan in a HOPBENCH_SANITIZE build). A documented error is fine; any
// other exception fails here, a broken invariant aborts.
#include <catch2/catch.hpp>

#include <dirent.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_harness.h"
#include "tests/test_util.h"

namespace {

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      std::string n = e->d_name;
      if (n == "." || n == ".." || n == "README.md") continue;
      out.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void replay(const std::string& target, const std::vector<std::string>& dirs,
            void (*one)(const std::uint8_t*, std::size_t)) {
  std::size_t n = 0;
  for (const std::string& dir : dirs)
    for (const std::string& f : files_in(dir)) {
      std::string bytes = hoptest::read_text(f);
      INFO(target << ": " << f);
      CHECK_NOTHROW(one(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
      ++n;
    }
  CHECK(n > 0);
}

const std::string kSrc = HOPBENCH_SOURCE_DIR;

}  // namespace

TEST_CASE("hardening: config fuzz corpus and regressions replay", "[hardening]") {
  replay("config",
         {kSrc + "/tests/fuzz/corpus/config", kSrc + "/tests/fuzz/regressions/config",
          kSrc + "/tests/data/bad/config", kSrc + "/data/configs", kSrc + "/data/scenarios"},
         hopfuzz::fuzz_config_one);
}

TEST_CASE("hardening: --set fuzz corpus and regressions replay", "[hardening]") {
  replay("set", {kSrc + "/tests/fuzz/corpus/set", kSrc + "/tests/fuzz/regressions/set"},
         hopfuzz::fuzz_set_one);
}

TEST_CASE("hardening: terrain fuzz corpus and regressions replay", "[hardening]") {
  replay("terrain",
         {kSrc + "/tests/fuzz/corpus/terrain", kSrc + "/tests/fuzz/regressions/terrain",
          kSrc + "/tests/data/bad/terrain"},
         hopfuzz::fuzz_terrain_one);
}

TEST_CASE("hardening: the fuzz harness accepts a good config and rejects a bad one", "[hardening]") {
  // the harness itself must tell a documented error from success: check both on load_config
  hopfuzz::ScratchFile good("good.toml"), bad("bad.toml");
  std::string g = "[batch]\nseed = 3\n", b = "[batch]\nseed = \"x\"\n";
  good.write(g.data(), g.size());
  bad.write(b.data(), b.size());
  CHECK(hop::load_config(good.path).batch.seed == 3);
  CHECK_THROWS_AS(hop::load_config(bad.path), hop::ConfigError);
}
