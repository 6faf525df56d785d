// config_test.cpp: the key table, TOML reader, --set, variants and the resolved writer.
#include <catch2/catch.hpp>

#include "config/config.h"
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
  CHECK_THROWS_WITH(apply_setting(c, "batch.terrains=seven", "--set"), Catch::Contains("not a integer") ||
                                                                           Catch::Contains("integer"));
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
