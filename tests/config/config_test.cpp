// config_test.cpp: the key table, TOML reader, --set, variants and the resolved writer.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "config/config.h"
#include "util/hash.h"
#include "tests/test_util.h"

using namespace hop;
using hoptest::TempDir;
using hoptest::write_text;

namespace {

std::string load_error(const std::string& toml) {
  TempDir d;
  std::string path = d.file("c.toml");
  write_text(path, toml);
  try {
    load_config(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("config: defaults round-trip through the resolved TOML", "[config]") {
  Config d = default_config();
  TempDir t;
  write_text(t.file("r.toml"), to_toml(d, true));
  Config back = load_config(t.file("r.toml"));
  CHECK(to_toml(back) == to_toml(d));
  CHECK(config_hash(back) == config_hash(d));
}

TEST_CASE("config: data/configs/default.toml holds the built-in defaults", "[config]") {
  Config file = load_config(std::string(HOPBENCH_SOURCE_DIR) + "/data/configs/default.toml");
  CHECK(to_toml(file) == to_toml(default_config()));
}

TEST_CASE("config: every scenario of data/scenarios loads", "[config]") {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(HOPBENCH_SOURCE_DIR) + "/data/scenarios")) {
    if (e.path().extension() != ".toml") continue;
    INFO(e.path().string());
    CHECK_NOTHROW(load_config(e.path().string()));
    ++n;
  }
  CHECK(n >= 8);
}

namespace {

// the keys that came after batches existed: their line in config.toml at the default, and a value
// away from it. Those batches' config.toml lack the keys, and their hash is that of the table
// without them
struct LateKey {
  const char* name;
  const char* default_line;
  const char* other;
};
const LateKey kLateKeys[] = {{"batch.boundary_fit", "boundary_fit = \"auto\"\n", "posterior"},
                             {"controller.cone_placement", "cone_placement = false\n", "true"},
                             {"controller.anti_slip_foot_moment", "anti_slip_foot_moment = true\n", "false"},
                             {"controller.anti_slip_moment_margin", "anti_slip_moment_margin = 0.6\n", "0"},
                             {"batch.difficulties_from", "difficulties_from = \"\"\n", "/tmp/a-design"},
                             {"controller.flight_shortening_m", "flight_shortening_m = 0.0\n", "0.05"},
                             {"controller.flight_extend_time_s", "flight_extend_time_s = 0.1\n", "0.2"},
                             {"controller.retraction_k_max", "retraction_k_max = 0.0\n", "0.5"},
                             {"tune.tiebreak_terrains", "tiebreak_terrains = 0\n", "100"},
                             {"tune.tiebreak_seed", "tiebreak_seed = 3003\n", "4004"}};

// `toml` without the default lines of the late keys still at their default in it
std::string without_default_late_keys(std::string toml) {
  for (const LateKey& k : kLateKeys) {
    const std::size_t at = toml.find(k.default_line);
    if (at != std::string::npos) toml.erase(at, std::string(k.default_line).size());
  }
  return toml;
}

}  // namespace

TEST_CASE("config: a key added after batches were made leaves their hash alone at its default", "[config]") {
  const Config d = default_config();
  for (const LateKey& k : kLateKeys) REQUIRE(to_toml(d).find(k.default_line) != std::string::npos);
  CHECK(config_hash(d) == fnv1a_hex(without_default_late_keys(to_toml(d))));
  // set away from its default each is hashed like any key
  for (const LateKey& k : kLateKeys) {
    INFO(k.name);
    Config p = d;
    apply_setting(p, std::string(k.name) + "=" + k.other, "--set");
    REQUIRE(to_toml(p).find(k.default_line) == std::string::npos);
    CHECK(config_hash(p) == fnv1a_hex(without_default_late_keys(to_toml(p))));
    CHECK(config_hash(p) != config_hash(d));
  }
  // every other key is hashed at its default too
  for (const KeyDef& k : key_table()) {
    bool late = false;
    for (const LateKey& l : kLateKeys) late = late || k.name == l.name;
    CHECK(k.hashed_at_default != late);
  }
}

TEST_CASE("config: a changed value round-trips and changes the hash", "[config]") {
  Config c = default_config();
  apply_setting(c, "controller.friction_estimate=0.08", "--set");
  CHECK(c.controller.friction_estimate == Approx(0.08));
  CHECK_FALSE(c.controller.friction_adaptive);
  CHECK(config_hash(c) != config_hash(default_config()));
  apply_setting(c, "controller.friction_estimate=adaptive", "--set");
  CHECK(c.controller.friction_adaptive);
  TempDir t;
  write_text(t.file("r.toml"), to_toml(c));
  CHECK(load_config(t.file("r.toml")).controller.friction_adaptive);
}

TEST_CASE("config: batch.threads does not change the config hash", "[config]") {
  Config a = default_config(), b = a;
  b.batch.threads = 7;
  CHECK(config_hash(a) == config_hash(b));
}

TEST_CASE("config: errors name file, line and key", "[config]") {
  SECTION("unknown key, with a suggestion") {
    std::string e = load_error("[controller]\nanti_slip = true\nfriction_estimat = 0.5\n");
    CHECK_THAT(e, Catch::Contains("c.toml:3") && Catch::Contains("unknown key 'controller.friction_estimat'") &&
                      Catch::Contains("did you mean 'controller.friction_estimate'"));
  }
  SECTION("a suggestion up to 3 edits away, also when the length differs by 3") {
    std::string e = load_error("[controller]\nfriction_estim = 0.5\n");
    CHECK_THAT(e, Catch::Contains("did you mean 'controller.friction_estimate'"));
    e = load_error("[controller]\nfriction_est = 0.5\n");  // 5 edits: no suggestion
    CHECK_THAT(e, Catch::Contains("unknown key 'controller.friction_est'") && !Catch::Contains("did you mean"));
  }
  SECTION("a key of thousands of characters: named, no suggestion (fuzz: long_unknown_key.toml)") {
    std::string key(6000, 'x');
    std::string e = load_error("[controller]\n" + key + " = 1\n");
    CHECK_THAT(e, Catch::Contains("c.toml:2") && Catch::Contains("unknown key 'controller.xxxx") &&
                      !Catch::Contains("did you mean"));
  }
  SECTION("wrong type") {
    std::string e = load_error("[controller]\nanti_slip = 3\n");
    CHECK_THAT(e, Catch::Contains("c.toml:2") && Catch::Contains("controller.anti_slip") &&
                      Catch::Contains("expected a boolean"));
  }
  SECTION("out of range") {
    std::string e = load_error("[batch]\n\nterrains = 0\n");
    CHECK_THAT(e, Catch::Contains("c.toml:3") && Catch::Contains("batch.terrains") &&
                      Catch::Contains("out of range"));
  }
  SECTION("not a finite number") {
    std::string e = load_error("[controller]\nfriction_estimate = nan\n");
    CHECK_THAT(e, Catch::Contains("c.toml:2") && Catch::Contains("finite"));
  }
  SECTION("malformed TOML") {
    std::string e = load_error("[batch]\nseed = = 3\n");
    CHECK_THAT(e, Catch::Contains("c.toml:2"));
  }
  SECTION("bad choice in a list") {
    std::string e = load_error("[batch]\nfeet = [\"A\", \"D\"]\n");
    CHECK_THAT(e, Catch::Contains("batch.feet") && Catch::Contains("'D'"));
  }
  SECTION("keys that contradict each other") {
    std::string e = load_error("[eval]\nlyapunov_fit_start = 5\nlyapunov_fit_end = 3\n");
    CHECK_THAT(e, Catch::Contains("eval.lyapunov_fit_end") && Catch::Contains("greater"));
  }
  SECTION("an adaptive floor above the ceiling (std::clamp would be undefined)") {
    std::string e = load_error("[controller]\nadaptive_floor = 0.8\nadaptive_ceiling = 0.5\n");
    CHECK_THAT(e, Catch::Contains("controller.adaptive_floor") && Catch::Contains("adaptive_ceiling"));
  }
  SECTION("an inertia no body of that mass and size can have") {
    std::string e = load_error("[hopper]\nleg_inertia = 1.0\n");  // Raibert's simulation: 1 kg, 1 m
    CHECK_THAT(e, Catch::Contains("hopper.leg_inertia") && Catch::Contains("0.25"));
    e = load_error("[hopper]\nbody_inertia = 10.0\n");  // 10 kg, 1.6 m arm: at most 6.4
    CHECK_THAT(e, Catch::Contains("hopper.body_inertia") && Catch::Contains("6.4"));
    // the flight step is whole physics steps
    e = load_error("[sim]\ndt = 0.001\nflight_dt = 0.0025\n");
    CHECK_THAT(e, Catch::Contains("sim.flight_dt") && Catch::Contains("whole multiple of sim.dt"));
    CHECK(load_error("[sim]\ndt = 0.0005\nflight_dt = 0.005\n").empty());
    // one not longer than the step is no flight step, and no error (a coarse sim.dt alone is fine)
    CHECK(load_error("[sim]\ndt = 0.01\n").empty());
  }
  SECTION("a variant whose overrides contradict each other") {
    std::string e = load_error("[[variants]]\nname = \"low\"\ncontroller.adaptive_ceiling = 0.01\n");
    CHECK_THAT(e, Catch::Contains("variant 'low'") && Catch::Contains("controller.adaptive_floor"));
  }
  SECTION("negative seed") {
    std::string e = load_error("[batch]\nseed = -4\n");
    CHECK_THAT(e, Catch::Contains("batch.seed"));
  }
}

TEST_CASE("config: variants", "[config]") {
  TempDir t;
  write_text(t.file("v.toml"),
             "[[variants]]\nname = \"k008\"\ncontroller.friction_estimate = 0.08\n\n"
             "[[variants]]\nname = \"off\"\n[variants.controller]\nanti_slip = false\n");
  Config c = load_config(t.file("v.toml"));
  REQUIRE(c.variants.size() == 2);
  CHECK(c.variants[0].name == "k008");
  Config k = resolve_variant(c, c.variants[0]);
  CHECK(k.controller.friction_estimate == Approx(0.08));
  CHECK(resolve_variant(c, c.variants[1]).controller.anti_slip == false);
  // the resolved TOML keeps the variants
  write_text(t.file("r.toml"), to_toml(c));
  CHECK(to_toml(load_config(t.file("r.toml"))) == to_toml(c));

  CHECK_THAT(load_error("[[variants]]\nname = \"a\"\nbatch.terrains = 3\n"),
             Catch::Contains(":3") && Catch::Contains("cannot be varied"));
  CHECK_THAT(load_error("[[variants]]\nname = \"a\"\n[[variants]]\nname = \"a\"\n"),
             Catch::Contains("used twice"));
  CHECK_THAT(load_error("[[variants]]\ncontroller.anti_slip = true\n"), Catch::Contains("needs a name"));
  CHECK_THAT(load_error("[[variants]]\nname = \"a b\"\n"), Catch::Contains("letters, digits"));
  CHECK_THAT(load_error("[[variants]]\nname = \"a\"\ncontroller.nope = 1\n"), Catch::Contains("unknown key"));
}

TEST_CASE("config: --set values are typed by their key", "[config]") {
  Config c = default_config();
  apply_setting(c, "batch.terrains=7", "--set");
  CHECK(c.batch.terrains == 7);
  apply_setting(c, "batch.feet=C,A", "--set");
  CHECK(c.batch.feet == std::vector<std::string>{"C", "A"});
  apply_setting(c, "controller.anti_slip=false", "--set");
  CHECK_FALSE(c.controller.anti_slip);
  CHECK_THROWS_WITH(apply_setting(c, "batch.terrains=seven", "--set"), Catch::Contains("'seven' is not an integer"));
  CHECK_THROWS_WITH(apply_setting(c, "batch.terrains", "--set"), Catch::Contains("KEY=VALUE"));
  CHECK_THROWS_WITH(apply_setting(c, "nope.x=1", "--set"), Catch::Contains("unknown key 'nope.x'"));
  CHECK_THROWS_WITH(apply_setting(c, "controller.anti_slip=yes", "--set"), Catch::Contains("boolean"));
  CHECK_THROWS_WITH(apply_setting(c, "batch.duration_s=1e9", "--set"), Catch::Contains("out of range"));
}

TEST_CASE("config: every key is documented with a unit or type", "[config]") {
  for (const KeyDef& k : key_table()) {
    INFO(k.name);
    CHECK_FALSE(k.doc.empty());
    if (k.type == KeyType::Real || k.type == KeyType::Int) CHECK(k.min <= k.max);
  }
  std::string md = config_markdown();
  for (const KeyDef& k : key_table()) CHECK_THAT(md, Catch::Contains("`" + k.name + "`"));
}

// messages (docs/cli.md): in English, values listed, every error of a file named

TEST_CASE("config: messages say 'an integer', and every type has its article", "[config][messages]") {
  CHECK(load_error("[batch]\nterrains = 1.5\n").find("expected an integer") != std::string::npos);
  Config c = default_config();
  CHECK_THROWS_WITH(apply_setting(c, "batch.seed=x", "--set"), Catch::Contains("is not a non-negative integer"));
  CHECK_THROWS_WITH(apply_setting(c, "controller.anti_slip=1", "--set"), Catch::Contains("is not a boolean"));
  CHECK_THROWS_WITH(apply_setting(c, "batch.duration_s=long", "--set"), Catch::Contains("is not a number"));
  for (const KeyDef& k : key_table()) {
    // no "a integer": every key's wrong-type message reads as English
    std::string msg;
    try {
      set_key(c, k.name, Value(std::vector<std::string>{"x", "y"}), "probe");
    } catch (const ConfigError& e) {
      msg = e.what();
    }
    if (k.type == KeyType::StringList) continue;
    INFO(k.name << ": " << msg);
    CHECK(msg.find("expected a") != std::string::npos);
    CHECK(msg.find(" a integer") == std::string::npos);
    CHECK(msg.find(" a adaptive") == std::string::npos);
  }
}

TEST_CASE("config: batch.feet runs every foot of the foot table by default, each parsed back in either case", "[config]") {
  CHECK(default_config().batch.feet == std::vector<std::string>{"A", "B", "C"});
  for (const FootInfo& f : kFeet) {
    INFO("foot " << f.letter);
    Foot parsed = f.foot == Foot::A ? Foot::B : Foot::A;
    REQUIRE(parse_foot(std::string(1, f.letter), &parsed));
    CHECK(parsed == f.foot);
    parsed = f.foot == Foot::A ? Foot::B : Foot::A;
    REQUIRE(parse_foot(std::string(1, static_cast<char>(std::tolower(f.letter))), &parsed));
    CHECK(parsed == f.foot);
    CHECK(foot_name(f.foot) == std::string(1, f.letter));
    CHECK(&foot_info(f.foot) == &f);  // the table is in the enum's order
  }
  Foot unchanged = Foot::C;
  for (const char* bad : {"", "D", "AB", "a ", "1"}) {
    INFO("name '" << bad << "'");
    CHECK_FALSE(parse_foot(bad, &unchanged));
    CHECK(unchanged == Foot::C);
  }
}

TEST_CASE("config: foot letters in either case, and a bad one lists the allowed values", "[config][messages]") {
  Config c = default_config();
  apply_setting(c, "batch.feet=a,C", "--set");
  CHECK(c.batch.feet == std::vector<std::string>{"A", "C"});  // stored as the table spells them
  CHECK_THROWS_WITH(apply_setting(c, "batch.feet=a,x", "--set"),
                    Catch::Contains("'x' is not allowed (allowed: A, B, C)"));
  CHECK_THROWS_WITH(apply_setting(c, "batch.feet=a,A", "--set"), Catch::Contains("'A' is listed twice"));
  TempDir d;
  write_text(d.file("lower.toml"), "[batch]\nfeet = [\"b\", \"c\"]\n");
  CHECK(load_config(d.file("lower.toml")).batch.feet == std::vector<std::string>{"B", "C"});
  // the resolved config spells them as the table does, so its hash is the same either way
  write_text(d.file("upper.toml"), "[batch]\nfeet = [\"B\", \"C\"]\n");
  CHECK(config_hash(load_config(d.file("lower.toml"))) == config_hash(load_config(d.file("upper.toml"))));
}

TEST_CASE("config: a file with several errors names each with its line, in file order", "[config][messages]") {
  const std::string msg = load_error(
      "[batch]\n"
      "terrains = 1.5\n"                 // line 2: wrong type
      "feet = [\"A\", \"X\"]\n"           // line 3: not allowed
      "[controller]\n"
      "friction_estmate = 0.3\n"         // line 5: unknown key
      "[hopper]\n"
      "body_mass = -1\n"                 // line 7: out of range
      "[[variants]]\n"
      "name = \"v\"\n"
      "controller.anti_slip = 3\n");      // line 10: wrong type in a variant
  INFO(msg);
  const char* want[] = {"c.toml:2: key 'batch.terrains': expected an integer",
                        "c.toml:3: key 'batch.feet': 'X' is not allowed",
                        "c.toml:5: unknown key 'controller.friction_estmate'",
                        "c.toml:7: key 'hopper.body_mass': value -1.0 is out of range",
                        "c.toml:10: key 'controller.anti_slip': expected a boolean"};
  std::size_t at = 0;
  for (const char* w : want) {
    std::size_t p = msg.find(w);
    CHECK(p != std::string::npos);
    if (p != std::string::npos) {
      CHECK(p >= at);  // line by line
      at = p;
    }
  }
  CHECK(std::count(msg.begin(), msg.end(), '\n') == 4);  // five errors, one a line
}

TEST_CASE("config: at most kMaxConfigErrors errors are listed, the rest counted", "[config][messages]") {
  std::string toml = "[batch]\n";
  for (int i = 0; i < 25; ++i) toml += "unknown_" + std::to_string(100 + i) + " = 1\n";
  const std::string msg = load_error(toml);
  CHECK(std::count(msg.begin(), msg.end(), '\n') == static_cast<long>(kMaxConfigErrors));
  CHECK_THAT(msg, Catch::Contains("c.toml:2: unknown key 'batch.unknown_100'") &&
                      Catch::Contains("c.toml:21: unknown key 'batch.unknown_119'") &&
                      Catch::EndsWith("... and 5 more errors"));
  CHECK(msg.find("unknown_120") == std::string::npos);
  // a list thrown before and collected again (a config file's errors among the command line's):
  // its unlisted errors still count
  TempDir d;
  write_text(d.file("c.toml"), toml);
  ConfigErrors outer;
  outer.attempt([&] { load_config(d.file("c.toml")); });
  outer.add("--set batch.feet=D: key 'batch.feet': 'D' is not allowed");
  CHECK(outer.count() == 26);
  try {
    outer.throw_if_any();
    FAIL("no error thrown");
  } catch (const ConfigError& e) {
    CHECK_THAT(std::string(e.what()), Catch::EndsWith("... and 6 more errors"));
  }
}

TEST_CASE("config: relations that do not hold are all named", "[config][messages]") {
  const std::string msg = load_error(
      "[hopper]\nleg_bumper_travel = 0.2\nleg_travel = 0.1\n"
      "[controller]\nadaptive_floor = 0.9\nadaptive_ceiling = 0.5\n");
  CHECK_THAT(msg, Catch::Contains("hopper.leg_bumper_travel") && Catch::Contains("controller.adaptive_floor"));
}
