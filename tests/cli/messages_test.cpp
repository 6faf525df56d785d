// messages_test.cpp: what the refusals of each command say (docs/cli.md, messages): a message
// suggests only flags its command takes (a command line it quotes, only flags of that command).
#include <catch2/catch.hpp>

#include <regex>
#include <string>

#include "tests/cli/cli_util.h"

using namespace hoptest;

namespace {

// Every flag `message` suggests is one `cmd` takes; a quoted "hopbench SUB ..." is checked against SUB.
void check_suggestions(const std::string& cmd, const std::string& message) {
  INFO(cmd << ": " << message);
  static const std::regex quoted("hopbench (run|terrain|replay|report|compare|merge|config|chaos)([^'\\n]*)");
  std::string rest;
  std::size_t from = 0;
  for (std::sregex_iterator it(message.begin(), message.end(), quoted), end; it != end; ++it) {
    const std::set<std::string> takes = options_of((*it)[1]);
    for (const std::string& f : flags_in((*it)[2])) {
      INFO("quoted 'hopbench " << (*it)[1] << "' suggests " << f);
      CHECK(takes.count(f) == 1);
    }
    rest += message.substr(from, static_cast<std::size_t>(it->position()) - from);
    from = static_cast<std::size_t>(it->position() + it->length());
  }
  rest += message.substr(from);
  const std::set<std::string> takes = options_of(cmd);
  REQUIRE(takes.count("--help") == 1);  // the help was read
  for (const std::string& f : flags_in(rest)) {
    INFO(cmd << " suggests " << f);
    CHECK(takes.count(f) == 1);
  }
}

}  // namespace

TEST_CASE("cli: the flag parser of these tests finds what a message suggests", "[cli][messages]") {
  CHECK(flags_in("use --resume to finish, or --force; --out DIR") ==
        std::set<std::string>{"--resume", "--force", "--out"});
  CHECK(options_of("merge").count("--force") == 1);
  CHECK(options_of("replay").count("--force") == 0);
  CHECK(options_of("terrain").count("--resume") == 0);
  CHECK(options_of("terrain").count("--terrains") == 1);
}

TEST_CASE("cli: an output folder that is in use suggests only the command's own flags", "[cli][messages]") {
  TempDir d;
  std::string out;
  REQUIRE(hopbench_in(d.path, "run --terrains 1 --feet A --duration 1 --out b", &out) == 0);
  REQUIRE(hopbench_in(d.path, "terrain --terrains 1 --out t", &out) == 0);
  REQUIRE(hopbench_in(d.path, "merge b --out m", &out) == 0);

  SECTION("run into a batch: --resume or --force") {
    CHECK(hopbench_in(d.path, "run --terrains 1 --feet A --duration 1 --out b", &out) == 2);
    CHECK_THAT(out, Catch::Contains("--resume") && Catch::Contains("--force"));
    check_suggestions("run", out);
  }
  SECTION("terrain, a second time: --force (its own), not --resume, which it does not take") {
    CHECK(hopbench_in(d.path, "terrain --terrains 1 --out t", &out) == 2);
    CHECK_THAT(out, Catch::Contains("--out t") && Catch::Contains("--force"));
    CHECK(out.find("--resume") == std::string::npos);
    check_suggestions("terrain", out);
  }
  SECTION("terrain into a batch") {
    CHECK(hopbench_in(d.path, "terrain --terrains 1 --out b", &out) == 2);
    CHECK(out.find("--resume") == std::string::npos);
    check_suggestions("terrain", out);
  }
  SECTION("merge, a second time: --force only") {
    CHECK(hopbench_in(d.path, "merge b --out m", &out) == 2);
    CHECK_THAT(out, Catch::Contains("--force"));
    CHECK(out.find("--resume") == std::string::npos);
    check_suggestions("merge", out);
  }
  SECTION("merge into a batch run") {
    REQUIRE(hopbench_in(d.path, "run --terrains 1 --feet B --duration 1 --out b2", &out) == 0);
    CHECK(hopbench_in(d.path, "merge b --out b2", &out) == 2);
    check_suggestions("merge", out);
  }
  SECTION("run --resume of a folder that is not a batch, --force of one") {
    CHECK(hopbench_in(d.path, "run --terrains 1 --out t --resume", &out) == 2);
    check_suggestions("run", out);
    CHECK(hopbench_in(d.path, "run --terrains 1 --out t --force", &out) == 2);
    check_suggestions("run", out);
  }
  SECTION("run --resume with another config: the command line it quotes is run's") {
    CHECK(hopbench_in(d.path, "run --terrains 1 --feet A --duration 2 --out b --resume", &out) == 2);
    CHECK_THAT(out, Catch::Contains("hopbench run"));
    check_suggestions("run", out);
  }
  SECTION("replay of a run the batch did not make: --new-run") {
    CHECK(hopbench_in(d.path, "replay b --terrain 0 --foot C", &out) == 2);
    CHECK_THAT(out, Catch::Contains("--new-run"));
    check_suggestions("replay", out);
  }
  SECTION("report of a folder that is not a batch") {
    CHECK(hopbench_in(d.path, "report t", &out) == 2);
    check_suggestions("report", out);
  }
  SECTION("bad usage: the usage line") {
    CHECK(hopbench_in(d.path, "terrain --resume", &out) == 2);
    check_suggestions("terrain", out.substr(out.find('\n') + 1));  // the line after CLI11's own
  }
}

TEST_CASE("cli: manifest.json's command is shell-quoted, so a shell reads back the same arguments",
          "[cli][messages]") {
  TempDir d;
  std::string out;
  REQUIRE(hopbench_in(d.path, "run --terrains 1 --feet A --duration 1 --out \"it's a dir\"", &out) == 0);
  // a batch of one terrain cannot see any change, and says so before its last line
  CHECK_THAT(out, Catch::Contains("warning: with 1 terrains per foot and variant no change of the fall rate can be flagged"));
  const std::string manifest = read_text(d.file("it's a dir") + "/manifest.json");
  // JSON's escaping of the quoted argument 'it'\''s a dir'
  CHECK_THAT(manifest, Catch::Contains(R"(--out 'it'\\''s a dir')"));
  CHECK_THAT(manifest, Catch::Contains("run --terrains 1 --feet A --duration 1"));  // safe words as they are
}
