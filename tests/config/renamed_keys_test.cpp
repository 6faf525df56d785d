// renamed_keys_test.cpp: a key renamed to the struct that holds it is still read under its old name,
// with a deprecation message on stderr, and written under its new one.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>

#include "config/config.h"
#include "tests/test_util.h"

using namespace hop;
using hoptest::TempDir;

namespace {

// what f() writes to stderr
template <class F>
std::string stderr_of(F&& f) {
  TempDir d;
  const std::string path = d.file("stderr.txt");
  std::fflush(stderr);
  const int saved = dup(2);
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  dup2(fd, 2);
  close(fd);
  f();
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  return hoptest::read_text(path);
}

}  // namespace

TEST_CASE("config: an old key name in a file sets the new key, with a deprecation message", "[config]") {
  TempDir d;
  const std::string path = d.file("c.toml");
  hoptest::write_text(path, "[eval]\nmax_tilt_deg = 45.0\nalpha = 0.01\n\n[sim]\nbounce_min_speed = 0.2\n");
  Config c;
  const std::string err = stderr_of([&] { c = load_config(path); });
  CHECK(c.sim.max_tilt_deg == 45.0);
  CHECK(c.solver.bounce_min_speed == 0.2);
  CHECK(c.eval.alpha == 0.01);
  CHECK(err == path + ":2: key 'eval.max_tilt_deg' is deprecated: it is now 'sim.max_tilt_deg'\n" + path +
                   ":6: key 'sim.bounce_min_speed' is deprecated: it is now 'solver.bounce_min_speed'\n");
  // the resolved config names the new keys only
  const std::string toml = to_toml(c);
  CHECK(toml.find("[solver]\njoint_stop_erp = ") != std::string::npos);
  CHECK(toml.find("max_tilt_deg = 45.0") != std::string::npos);
  CHECK(toml.find("bounce_min_speed = 0.2") != std::string::npos);
  const Config again = load_config(path);
  CHECK(to_toml(again) == toml);
}

TEST_CASE("config: an old key name in --set and in a variant is read too", "[config]") {
  Config c = default_config();
  const std::string err = stderr_of([&] { apply_setting(c, "eval.stall_s=7", "--set"); });
  CHECK(c.sim.stall_s == 7.0);
  CHECK(err == "--set: key 'eval.stall_s' is deprecated: it is now 'sim.stall_s'\n");

  TempDir d;
  const std::string path = d.file("v.toml");
  hoptest::write_text(path, "[[variants]]\nname = \"soft\"\nsim.leg_stop_cfm = 1e-5\n");
  Config v;
  const std::string verr = stderr_of([&] { v = load_config(path); });
  REQUIRE(v.variants.size() == 1);
  REQUIRE(v.variants[0].overrides.size() == 1);
  CHECK(v.variants[0].overrides[0].first == "solver.leg_stop_cfm");
  CHECK(resolve_variant(v, v.variants[0]).solver.leg_stop_cfm == 1e-5);
  CHECK(verr.find("key 'sim.leg_stop_cfm' is deprecated: it is now 'solver.leg_stop_cfm'") != std::string::npos);
}

TEST_CASE("config: every renamed key's new name is in the key table and its old name is not", "[config]") {
  for (const KeyRename& r : renamed_keys()) {
    INFO(r.old_name << " -> " << r.new_name);
    if (*r.new_name) CHECK(find_key(r.new_name) != nullptr);  // a retired key has no new name
    CHECK(find_key(r.old_name) == nullptr);
  }
  // the current names are read without a message
  Config c = default_config();
  CHECK(stderr_of([&] { apply_setting(c, "sim.max_tilt_deg=50", "--set"); }).empty());
}

TEST_CASE("config: giving a key under its old and its new name is given twice", "[config]") {
  TempDir d;
  const std::string path = d.file("c.toml");
  hoptest::write_text(path, "[eval]\nstall_s = 4.0\n\n[sim]\nstall_s = 5.0\n");
  std::string what;
  stderr_of([&] {
    try {
      load_config(path);
    } catch (const ConfigError& e) {
      what = e.what();
    }
  });
  CHECK(what.find(path + ":5: key 'sim.stall_s' is given twice") != std::string::npos);
}

TEST_CASE("config: a retired key is read and ignored with a message, so an older config.toml loads", "[config]") {
  TempDir d;
  const std::string path = d.file("c.toml");
  hoptest::write_text(path, "[eval]\nsurrogate_sigma = 2.0\nalpha = 0.01\n");
  Config c;
  const std::string err = stderr_of([&] { c = load_config(path); });
  CHECK_THAT(err, Catch::Contains("key 'eval.surrogate_sigma' is retired and ignored"));
  CHECK(c.eval.alpha == 0.01);
  Config s = default_config();
  CHECK_THAT(stderr_of([&] { apply_setting(s, "eval.surrogate_sigma=3", "--set"); }), Catch::Contains("retired"));
  CHECK(to_toml(s, true).find("surrogate_sigma") == std::string::npos);  // never written again
}
