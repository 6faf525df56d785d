// integrity_test.cpp: a batch's files vouch for each other — `hopbench verify`, and what merge,
// compare, report and --resume check first (the cases of docs/hardening.md, "Integrity across
// files"); the hash scheme (FNV-1a's standard basis) and signals in the terrain phase.
#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>

#include <nlohmann/json.hpp>

#include "batch/batch_files.h"
#include "terrain/terrain_io.h"
#include "batch/verify.h"
#include "tests/hardening/signals.h"
#include "util/hash.h"

using namespace hoptest;

namespace {

int hopbench(const std::string& args, std::string* out = nullptr) {
  return run_command("'" + hopbench_exe() + "' " + args, out);
}

const std::string kSmall = "--feet A --duration 3 --threads 1 --progress never";

/// A terrain file of the reference profiles, copied into `d` as `name`.
std::string terrain_copy(const TempDir& d, const std::string& name) {
  write_text(d.file(name), read_text(std::string(HOPBENCH_SOURCE_DIR) + "/data/terrains/crest-10deg.csv"));
  return d.file(name);
}

/// One changed digit in the second line of a file (a value a batch could have written).
void edit_second_line(const std::string& path) {
  std::string s = read_text(path);
  std::size_t p = s.find_first_of("123456789", s.find('\n'));
  REQUIRE(p != std::string::npos);
  s[p] = s[p] == '9' ? '8' : '9';
  write_text(path, s);
}

nlohmann::json manifest_of(const std::string& dir) { return nlohmann::json::parse(read_text(dir + "/manifest.json")); }

/// A batch of two shards on one terrain file, made once per test process.
struct FileShards {
  TempDir d;
  std::string terrain, all, s1, s2;
  FileShards() {
    terrain = terrain_copy(d, "a.csv");
    const std::string args = "run --terrain-file " + terrain + " --feet A,B --duration 3 --threads 1 --progress never";
    all = d.file("all");
    s1 = d.file("s1");
    s2 = d.file("s2");
    REQUIRE(hopbench(args + " --out " + all) == 0);
    REQUIRE(hopbench(args + " --shard 1/2 --out " + s1) == 0);
    REQUIRE(hopbench(args + " --shard 2/2 --out " + s2) == 0);
  }
};

FileShards& file_shards() {
  static FileShards s;
  return s;
}

/// Whether nothing is at `path`.
bool absent(const std::string& path) { return access(path.c_str(), F_OK) != 0; }

void copy_dir(const std::string& from, const std::string& to) {
  REQUIRE(run_command("rm -rf '" + to + "' && cp -a '" + from + "' '" + to + "'") == 0);
}

}  // namespace

TEST_CASE("integrity: case 8, FNV-1a has its standard offset basis, and seeds keep theirs", "[hardening][integrity]") {
  // known answers of FNV-1a 64 (the reference test vectors)
  CHECK(hop::kFnvOffset == 14695981039346656037ull);
  CHECK(hop::fnv1a(std::string()) == 0xcbf29ce484222325ull);
  CHECK(hop::fnv1a(std::string("a")) == 0xaf63dc4c8601ec8cull);
  CHECK(hop::fnv1a(std::string("foobar")) == 0x85944171f73967e8ull);
  CHECK(hop::fnv1a_hex("foobar") == "85944171f73967e8");
  // seeds are drawn as they always were: the older basis, so a batch's runs do not change
  CHECK(hop::seed_hash("") == 1469598103934665603ull);
  CHECK(hop::seed_hash("a") == hop::fnv1a(std::string("a"), hop::kSeedBasis));
}

TEST_CASE("integrity: case 8, a batch says its hash scheme, and an older hopbench's batch is read with its own",
          "[hardening][integrity]") {
  TempDir d;
  const std::string b = d.file("b");
  REQUIRE(hopbench("run --terrains 1 " + kSmall + " --out " + b) == 0);
  nlohmann::json m = manifest_of(b);
  CHECK(m["hash_scheme"] == 2);
  CHECK(m["files"]["runs.csv"] == hop::fnv1a_hex(read_text(b + "/runs.csv")));
  CHECK(m["config_hash"] == hop::config_hash(hop::load_dir_config(b)));

  // the same batch as an older hopbench wrote it: no hash_scheme, every hash from the older basis
  m.erase("hash_scheme");
  m["config_hash"] = hop::config_hash(hop::load_dir_config(b), hop::kSeedBasis);
  m["terrain_set_hash"] = hop::terrain_copies_hash(b, 1, hop::kSeedBasis);
  for (const char* f : {"runs.csv", "strides.csv", "events.csv"})
    m["files"][f] = hop::fnv1a_hex(read_text(b + "/" + f), hop::kSeedBasis);
  write_text(b + "/manifest.json", m.dump(2) + "\n");
  std::string out;
  CHECK(hopbench("verify " + b, &out) == 0);
  CHECK_THAT(out, Catch::Contains("hash scheme 1"));
  CHECK(hopbench("run --terrains 1 " + kSmall + " --out " + b + " --resume", &out) == 0);
  CHECK_THAT(out, Catch::Contains("nothing to resume"));
  // report rewrites runs.csv and restamps the manifest in the standard scheme
  REQUIRE(hopbench("report " + b + " --strobes 0", &out) == 0);
  CHECK(manifest_of(b)["hash_scheme"] == 2);
  CHECK(hopbench("verify " + b, &out) == 0);
  CHECK_THAT(out, Catch::Contains("hash scheme 2"));

  // an unfinished batch of an older hopbench: its journal format is named, never resumed
  const std::string u = d.file("u");
  REQUIRE(run_command("mkdir '" + u + "'") == 0);
  write_text(u + "/journal.log", "hopbench-journal 2 run 0123456789abcdef 1/1 0123456789abcdef\n");
  CHECK(hopbench("run --terrains 1 " + kSmall + " --out " + u + " --resume", &out) == 2);
  CHECK_THAT(out, Catch::Contains("older hopbench") && Catch::Contains("journal format 2"));
  CHECK(hopbench("verify " + u, &out) == 2);
  CHECK_THAT(out, Catch::Contains("made by an older hopbench"));
}

TEST_CASE("integrity: verify says a batch is what it claims, or names each problem", "[hardening][integrity]") {
  TempDir d;
  const std::string ref = d.file("ref"), b = d.file("b");
  REQUIRE(hopbench("run --terrains 2 " + kSmall + " --out " + ref) == 0);
  std::string out;
  REQUIRE(hopbench("verify " + ref, &out) == 0);
  CHECK_THAT(out, Catch::Contains("is what it claims") && Catch::Contains("complete"));
  copy_dir(ref, b);

  SECTION("an edited runs.csv, a missing strides.csv and an edited terrain copy: all three named") {
    edit_second_line(b + "/runs.csv");
    REQUIRE(std::remove((b + "/strides.csv").c_str()) == 0);
    edit_second_line(b + "/terrains/T0001.csv");
    CHECK(hopbench("verify " + b, &out) == 2);
    CHECK_THAT(out, Catch::Contains("3 problems") && Catch::Contains(b + "/runs.csv has changed") &&
                        Catch::Contains(b + "/strides.csv: missing") && Catch::Contains("terrain copies"));
  }
  SECTION("a config.toml edited") {
    std::string c = read_text(b + "/config.toml");
    c.replace(c.find("duration_s = "), 13, "duration_s = 4.0 #");
    write_text(b + "/config.toml", c);
    CHECK(hopbench("verify " + b, &out) == 2);
    CHECK_THAT(out, Catch::Contains(b + "/config.toml is not the one manifest.json names"));
  }
  SECTION("a terrain copy removed") {
    REQUIRE(std::remove((b + "/terrains/T0000.csv").c_str()) == 0);
    CHECK(hopbench("verify " + b, &out) == 2);
    CHECK_THAT(out, Catch::Contains(b + "/terrains/T0000.csv: missing"));
  }
  SECTION("not a batch") {
    CHECK(hopbench("verify " + d.path, &out) == 2);
    CHECK_THAT(out, Catch::Contains("not a hopbench batch"));
    CHECK(hopbench("verify ''", &out) == 2);
  }
}

TEST_CASE("integrity: case 1, merge uses the shards' own terrain copies, not a terrain file edited since",
          "[hardening][integrity][merge]") {
  FileShards& s = file_shards();
  TempDir d;
  const std::string a1 = d.file("a1"), a2 = d.file("a2"), m = d.file("m");
  copy_dir(s.s1, a1);
  copy_dir(s.s2, a2);
  const std::string original = read_text(s.terrain);
  edit_second_line(s.terrain);  // the user's file, after the shards ran
  std::string out;
  const int rc = hopbench("merge " + a1 + " " + a2 + " --out " + m, &out);
  write_text(s.terrain, original);
  REQUIRE(rc == 0);
  for (const char* f : {"terrains/T0000.csv", "terrains.csv", "runs.csv", "strides.csv", "events.csv"}) {
    INFO(f);
    CHECK(read_text(m + "/" + f) == read_text(s.all + "/" + f));
  }
  CHECK(manifest_of(m)["terrain_set_hash"] == manifest_of(s.all)["terrain_set_hash"]);
  CHECK(hopbench("verify " + m, &out) == 0);

  // a shard's own copy edited: refused, nothing written
  const std::string m2 = d.file("m2");
  edit_second_line(a2 + "/terrains/T0000.csv");
  CHECK(hopbench("merge " + a1 + " " + a2 + " --out " + m2, &out) == 2);
  CHECK_THAT(out, Catch::Contains(a2) && Catch::Contains("terrain copies"));
  CHECK(absent(m2));
}

TEST_CASE("integrity: case 18, replay and merge of a batch whose terrain file moved use its copy",
          "[hardening][integrity][merge]") {
  FileShards& s = file_shards();
  TempDir d;
  const std::string m = d.file("m");
  REQUIRE(std::rename(s.terrain.c_str(), (s.terrain + ".moved").c_str()) == 0);
  std::string out, replay;
  const int merged = hopbench("merge " + s.s1 + " " + s.s2 + " --out " + m, &out);
  const int replayed = hopbench("replay " + s.all + " --terrain 0 --foot B", &replay);
  REQUIRE(std::rename((s.terrain + ".moved").c_str(), s.terrain.c_str()) == 0);
  INFO(out << replay);
  CHECK(merged == 0);
  CHECK(read_text(m + "/runs.csv") == read_text(s.all + "/runs.csv"));
  CHECK(replayed == 0);
}

TEST_CASE("integrity: case 2, report and merge never bless an edited runs.csv", "[hardening][integrity]") {
  FileShards& s = file_shards();
  TempDir d;
  const std::string a1 = d.file("a1"), m = d.file("m");
  copy_dir(s.s1, a1);
  // a completed run made a fall: a row a batch could have written
  std::string runs = read_text(a1 + "/runs.csv");
  const std::size_t p = runs.find(",completed,,,,");
  REQUIRE(p != std::string::npos);
  std::size_t q = p + std::string(",completed,,,,").size();
  const std::string sim_time = runs.substr(q, runs.find(',', q) - q);
  runs.replace(p, q - p, ",fell,tilt," + sim_time + ",0.0000,");
  write_text(a1 + "/runs.csv", runs);
  const std::string manifest = read_text(a1 + "/manifest.json");
  std::string out;
  CHECK(hopbench("report " + a1 + " --strobes 0", &out) == 2);
  CHECK_THAT(out, Catch::Contains(a1 + "/runs.csv has changed since the batch finished"));
  CHECK(read_text(a1 + "/runs.csv") == runs);          // nothing rewritten
  CHECK(read_text(a1 + "/manifest.json") == manifest);  // nor re-blessed
  CHECK(hopbench("merge " + a1 + " " + s.s2 + " --out " + m, &out) == 2);
  CHECK_THAT(out, Catch::Contains(a1 + "/runs.csv"));
  CHECK(absent(m));
}

TEST_CASE("integrity: case 3, merge of shards made by different builds needs --allow-mixed and names them all",
          "[hardening][integrity][merge]") {
  FileShards& s = file_shards();
  TempDir d;
  const std::string a2 = d.file("a2"), m = d.file("m");
  copy_dir(s.s2, a2);
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_text(a2 + "/manifest.json"));
  j["git_commit"] = "0000000";
  write_text(a2 + "/manifest.json", j.dump(2) + "\n");
  std::string out;
  CHECK(hopbench("merge " + s.s1 + " " + a2 + " --out " + m, &out) == 2);
  CHECK_THAT(out, Catch::Contains("different hopbench builds") && Catch::Contains("0000000") &&
                      Catch::Contains("--allow-mixed"));
  CHECK(absent(m));
  REQUIRE(hopbench("merge " + s.s1 + " " + a2 + " --out " + m + " --allow-mixed", &out) == 0);
  const nlohmann::json made_by = manifest_of(m)["made_by"];
  CHECK(made_by.size() == 2);
  CHECK(made_by.dump().find("0000000") != std::string::npos);
}

TEST_CASE("integrity: case 4, compare needs both manifests and one terrain set", "[hardening][integrity]") {
  FileShards& s = file_shards();
  TempDir d;
  const std::string nm = d.file("nm"), other = d.file("other");
  copy_dir(s.all, nm);
  REQUIRE(std::remove((nm + "/manifest.json").c_str()) == 0);
  std::string out;
  CHECK(hopbench("compare " + nm + " " + s.all, &out) == 2);
  CHECK_THAT(out, Catch::Contains(nm) && Catch::Contains("not a hopbench batch"));
  CHECK(hopbench("compare " + s.all + " " + nm, &out) == 2);
  // another terrain file, same everything else
  REQUIRE(hopbench("run --terrain-file " + std::string(HOPBENCH_SOURCE_DIR) +
                       "/data/terrains/slippery-flat.csv --feet A,B --duration 3 --threads 1 --progress never --out " +
                       other) == 0);
  CHECK(hopbench("compare " + s.all + " " + other, &out) == 2);
  CHECK_THAT(out, Catch::Contains("not comparable"));
}

TEST_CASE("integrity: case 5, --resume of a complete batch with files deleted names them", "[hardening][integrity]") {
  TempDir d;
  const std::string b = d.file("b");
  const std::string args = "run --terrains 2 " + kSmall + " --out " + b;
  REQUIRE(hopbench(args) == 0);
  REQUIRE(std::remove((b + "/runs.csv").c_str()) == 0);
  REQUIRE(std::remove((b + "/strides.csv").c_str()) == 0);
  std::string out;
  CHECK(hopbench(args + " --resume", &out) == 2);
  CHECK_THAT(out, Catch::Contains(b + "/runs.csv: missing") && Catch::Contains(b + "/strides.csv: missing") &&
                      Catch::Contains("--force"));
  CHECK_THAT(out, !Catch::Contains("nothing to resume"));
}

TEST_CASE("integrity: case 6, --resume rewrites an edited terrain copy of an unfinished batch",
          "[hardening][integrity][kill]") {
  TempDir d;
  const std::string ref = d.file("ref"), b = d.file("b");
  const std::vector<std::string> args = {"run", "--terrains", "3", "--feet", "A,B", "--duration", "6", "--threads",
                                         "1", "--progress", "never", "--out"};
  auto with = [&](const std::string& dir) {
    std::vector<std::string> a = args;
    a.push_back(dir);
    return a;
  };
  REQUIRE(wait_for(spawn_logged(hopbench_exe(), with(ref), d.file("ref.log"))) == 0);
  REQUIRE(run_and_stop(with(b), b, 1, d.file("b.log")) == 128 + SIGTERM);
  edit_second_line(b + "/terrains/T0000.csv");
  std::string out;
  CHECK(hopbench("verify " + b, &out) == 2);
  CHECK_THAT(out, Catch::Contains("terrain copies"));
  std::vector<std::string> resume = with(b);
  resume.push_back("--resume");
  REQUIRE(wait_for(spawn_logged(hopbench_exe(), resume, d.file("resume.log"))) == 0);
  CHECK_THAT(read_text(d.file("resume.log")), Catch::Contains("rewriting them"));
  for (const char* f : {"terrains/T0000.csv", "runs.csv", "strides.csv", "events.csv"}) {
    INFO(f);
    CHECK(read_text(b + "/" + f) == read_text(ref + "/" + f));
  }
}

TEST_CASE("integrity: case 7, report of a truncated manifest or an empty, garbage or missing events.csv is exit 2",
          "[hardening][integrity]") {
  TempDir d;
  const std::string ref = d.file("ref"), b = d.file("b");
  REQUIRE(hopbench("run --terrains 1 " + kSmall + " --out " + ref) == 0);
  copy_dir(ref, b);
  std::string out;
  SECTION("truncated manifest.json") {
    const std::string m = read_text(b + "/manifest.json");
    write_text(b + "/manifest.json", m.substr(0, m.size() / 2));
    CHECK(hopbench("report " + b + " --strobes 0", &out) == 2);
    CHECK_THAT(out, Catch::Contains("manifest.json: not valid JSON"));
  }
  SECTION("empty events.csv") {
    write_text(b + "/events.csv", "");
    CHECK(hopbench("report " + b + " --strobes 0", &out) == 2);
    CHECK_THAT(out, Catch::Contains("events.csv has changed"));
  }
  SECTION("garbage events.csv") {
    write_text(b + "/events.csv", "\x01\x02garbage\n");
    CHECK(hopbench("report " + b + " --strobes 0", &out) == 2);
    CHECK_THAT(out, Catch::Contains("events.csv has changed"));
  }
  SECTION("missing events.csv") {
    REQUIRE(std::remove((b + "/events.csv").c_str()) == 0);
    CHECK(hopbench("report " + b + " --strobes 0", &out) == 2);
    CHECK_THAT(out, Catch::Contains("events.csv: missing"));
  }
  CHECK(read_text(b + "/runs.csv") == read_text(ref + "/runs.csv"));
}

TEST_CASE("integrity: case 9, SIGTERM and SIGHUP while the terrain files are written stop the batch there",
          "[hardening][integrity][kill]") {
  for (int sig : {SIGTERM, SIGHUP}) {
    TempDir d;
    const std::string b = d.file("b");
    // far more terrain files than are written before the signal: the batch stops among them
    const int code = run_and_signal({"run", "--terrains", "4000", "--feet", "A", "--duration", "3", "--progress",
                                     "never", "--out", b},
                                    d.file("log"), [&] { return files_with_suffix(b + "/terrains", ".csv").size() >= 20; },
                                    sig);
    INFO("signal " << sig << ": " << read_text(d.file("log")));
    CHECK(code == 128 + sig);
    CHECK_THAT(read_text(d.file("log")), Catch::Contains("stopped while the terrain files were written") &&
                                             Catch::Contains("--resume"));
    CHECK(files_with_suffix(b + "/terrains", ".csv").size() < 4000);
    CHECK(count_records(b + "/journal.log") == 0);
  }
}

TEST_CASE("integrity: case 22, a resume refused for another config names the key and a command that works",
          "[hardening][integrity]") {
  TempDir d;
  const std::string b = d.file("b");
  REQUIRE(hopbench("run --terrains 2 " + kSmall + " --out " + b) == 0);
  std::string out;
  CHECK(hopbench("run --terrains 2 --feet A --duration 4 --threads 1 --progress never --out " + b + " --resume", &out) == 2);
  CHECK_THAT(out, Catch::Contains("batch.duration_s is 3.0 there, 4.0 here"));
  const std::string advised = "run " + b + "/config.toml --out " + b + " --resume";
  CHECK_THAT(out, Catch::Contains("'hopbench " + advised + "'"));
  CHECK(hopbench(advised + " --progress never", &out) == 0);  // the advice works
  // the batch's own config.toml edited: the advice is to restore it or start over, not that command
  std::string c = read_text(b + "/config.toml");
  c.replace(c.find("duration_s = "), 13, "duration_s = 5.0 #");
  write_text(b + "/config.toml", c);
  CHECK(hopbench(advised + " --progress never", &out) == 2);
  CHECK_THAT(out, Catch::Contains("config.toml was edited after the batch started") && Catch::Contains("--force") &&
                      !Catch::Contains("Resume with"));
}

TEST_CASE("sizes: case 10, a batch beyond the size check is refused up front unless --allow-large",
          "[hardening][sizes]") {
  TempDir d;
  // 1 000 000 terrains x 3 feet x 4 variants: 12 million runs, well over 100 GB by estimate
  write_text(d.file("big.toml"), "[batch]\nterrains = 1000000\nfeet = [\"A\", \"B\", \"C\"]\n" +
                                     std::string("\n[[variants]]\nname = \"v1\"\n\n[[variants]]\nname = \"v2\"\n") +
                                     "\n[[variants]]\nname = \"v3\"\n\n[[variants]]\nname = \"v4\"\n");
  std::string out;
  CHECK(hopbench("run " + d.file("big.toml") + " --out " + d.file("o") + " --progress never", &out) == 2);
  CHECK_THAT(out, Catch::Contains("12000000 runs (1000000 terrains x 3 feet x 4 variants)") &&
                      Catch::Contains("more than 10000000 runs") && Catch::Contains("--allow-large"));
  CHECK(absent(d.file("o")));
  // a shard of it is small enough
  const hop::BatchPlan plan = hop::make_plan(hop::load_config(d.file("big.toml")));
  CHECK(hop::estimate_batch_size(plan, hop::parse_shard("3/4")).runs == 3000000);
  // --allow-large passes the check: the next one (no batch to resume in a user's folder) speaks
  REQUIRE(run_command("mkdir '" + d.file("user") + "' && touch '" + d.file("user/x") + "'") == 0);
  CHECK(hopbench("run " + d.file("big.toml") + " --out " + d.file("user") + " --resume --allow-large", &out) == 2);
  CHECK_THAT(out, Catch::Contains("no batch here") && !Catch::Contains("--allow-large"));
}

TEST_CASE("sizes: case 11, a profile whose batch copy would exceed the import limit is refused before the run",
          "[hardening][sizes]") {
  const std::string path = std::string(HOPBENCH_SOURCE_DIR) + "/data/terrains/crest-10deg.csv";
  const hop::Terrain t = hop::read_terrain_file(path, 0);
  CHECK_NOTHROW(hop::check_terrain_copy_size(t, path, hop::kMaxTerrainFileBytes));
  // the same rule at a small limit: the copy would not read back, so the profile is refused
  CHECK_THROWS_WITH(hop::check_terrain_copy_size(t, path, 100),
                    Catch::Contains(path) && Catch::Contains("more than the 100"));
}

TEST_CASE("paths: case 19, an interrupted hopbench terrain folder is replaced with terrain --force, nothing else",
          "[hardening][paths][kill]") {
  TempDir d;
  const std::string t = d.file("t");
  // SIGKILLed among its terrain files
  const int code = run_and_signal({"terrain", "--count", "4000", "--out", t}, d.file("log"),
                                  [&] { return files_with_suffix(t + "/terrains", ".csv").size() >= 20; }, SIGKILL);
  REQUIRE(code == 128 + SIGKILL);
  std::string out;
  CHECK(hopbench("terrain --count 2 --out " + t, &out) == 2);
  CHECK_THAT(out, Catch::Contains("terrain set") && Catch::Contains("--force"));
  REQUIRE(hopbench("terrain --count 2 --out " + t + " --force", &out) == 0);
  for (const std::string& f : files_with_suffix(t + "/terrains", ".csv")) {
    INFO(f);
    CHECK((f.rfind("T0000.", 0) == 0 || f.rfind("T0001.", 0) == 0));
  }
  // a user's file among them: not a terrain set, never replaced; nor is a batch
  write_text(t + "/terrains/notes.txt", "mine\n");
  CHECK(hopbench("terrain --count 2 --out " + t + " --force", &out) == 2);
  CHECK(read_text(t + "/terrains/notes.txt") == "mine\n");
  const std::string b = d.file("b");
  REQUIRE(hopbench("run --terrains 1 " + kSmall + " --out " + b) == 0);
  CHECK(hopbench("terrain --count 2 --out " + b + " --force", &out) == 2);
  CHECK_THAT(out, Catch::Contains("not a terrain set"));
  CHECK_FALSE(absent(b + "/runs.csv"));
}

TEST_CASE("integrity: a journal record moved under another run's index is refused at --resume, before any run",
          "[hardening][integrity][kill]") {
  TempDir d;
  const std::string b = d.file("b");
  const std::vector<std::string> args = {"run", "--terrains", "3", "--feet", "A,B", "--duration", "6", "--threads",
                                         "1", "--progress", "never", "--out", b};
  REQUIRE(run_and_stop(args, b, 1, d.file("b.log")) == 128 + SIGTERM);
  // the journal's records: move the first one under the index of a run not done, its hash recomputed
  const std::string path = b + "/journal.log";
  std::string text = read_text(path);
  std::vector<long> done;
  for (std::size_t p = text.find("\n@run "); p != std::string::npos; p = text.find("\n@run ", p + 1))
    done.push_back(std::atol(text.c_str() + p + 6));
  REQUIRE_FALSE(done.empty());
  long other = 0;
  while (std::find(done.begin(), done.end(), other) != done.end()) ++other;
  REQUIRE(other < 6);
  const std::size_t at = text.find("\n@run ") + 1, eol = text.find('\n', at);
  std::vector<std::string> w;
  {
    std::istringstream in(text.substr(at, eol - at));
    for (std::string s; in >> s;) w.push_back(s);
  }
  REQUIRE(w.size() == 6);  // @run index strides events bytes hash
  const std::size_t bytes = std::stoul(w[4]);
  const std::string head = "@run " + std::to_string(other) + " " + w[2] + " " + w[3] + " " + w[4];
  const std::string lines = text.substr(eol + 1, bytes);
  text.replace(at, eol - at, head + " " + hop::fnv1a_hex(head + "\n" + lines));
  write_text(path, text);
  const std::string before = read_text(path);
  std::vector<std::string> resume = args;
  resume.push_back("--resume");
  std::string out;
  std::string cmd = "'" + hopbench_exe() + "'";
  for (const std::string& a : resume) cmd += " '" + a + "'";
  CHECK(run_command(cmd, &out) == 2);
  CHECK_THAT(out, Catch::Contains("the record of run " + std::to_string(other) + " holds another run's row") &&
                      Catch::Contains("--force"));
  CHECK(read_text(path) == before);  // no run was added
  CHECK(absent(b + "/runs.csv"));
}
