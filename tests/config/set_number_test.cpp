// set_number_test.cpp: --set numbers are read by TOML's rules, the same as a config file reads them.
#include <catch2/catch.hpp>

#include <cstdio>

#include "config/config.h"
#include "config/set_number.h"
#include "tests/test_util.h"

using namespace hop;

namespace {

// the config a one-line TOML file `[batch]\nKEY = VALUE` gives, or the message it is refused with
std::string from_file(const std::string& key, const std::string& value, Config& c) {
  hoptest::TempDir d;
  hoptest::write_text(d.file("c.toml"), "[batch]\n" + key + " = " + value + "\n");
  try {
    c = load_config(d.file("c.toml"));
    return "";
  } catch (const ConfigError& e) {
    return e.what();
  }
}

std::string from_set(const std::string& key, const std::string& value, Config& c) {
  c = default_config();
  try {
    apply_setting(c, "batch." + key + "=" + value, "--set");
    return "";
  } catch (const ConfigError& e) {
    return e.what();
  }
}

}  // namespace

TEST_CASE("config: case 20, --set numbers follow TOML's rules, as a config file does", "[config][set]") {
  std::int64_t i = 0;
  double x = 0;
  CHECK(toml_integer("0x10", i) == NumberRead::ok);
  CHECK(i == 16);
  CHECK(toml_integer("1_000", i) == NumberRead::ok);
  CHECK(i == 1000);
  CHECK(toml_integer("4.0", i) == NumberRead::not_a_number);
  CHECK(toml_float("0x1p-3", x) == NumberRead::not_a_number);  // C's hex float is not TOML
  CHECK(toml_float("1e-3", x) == NumberRead::ok);
  CHECK(x == 1e-3);
  CHECK(toml_float("1\nterrains = 3", x) == NumberRead::not_a_number);
  CHECK(toml_float("", x) == NumberRead::not_a_number);
  // every value: accepted by --set exactly when a config file accepts it, with the same result
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"duration_s", "0x10"}, {"duration_s", "0x1p-3"}, {"duration_s", " 10"}, {"terrains", " 4"},
           {"terrains", "4"}, {"terrains", "0b101"}, {"terrains", "4.0"}, {"duration_s", "1_0.5"},
           {"duration_s", "+7"}, {"terrains", "07"}, {"duration_s", "10."}}) {
    INFO(key << " = '" << value << "'");
    Config a, b;
    const std::string file_error = from_file(key, value, a), set_error = from_set(key, value, b);
    CHECK(file_error.empty() == set_error.empty());
    if (file_error.empty() && set_error.empty()) CHECK(config_hash(a) == config_hash(b));
  }
}

TEST_CASE("config: case 21, a seed beyond 64 bits is out of range, not 'not an integer'", "[config][set]") {
  Config c;
  const std::string e = from_set("seed", "18446744073709551615", c);
  CHECK_THAT(e, Catch::Contains("out of range") && !Catch::Contains("not a non-negative integer"));
  CHECK(from_set("seed", "9223372036854775807", c).empty());
  CHECK(c.batch.seed == 9223372036854775807ull);
  std::int64_t i = 0;
  CHECK(toml_integer("99999999999999999999", i) == NumberRead::out_of_range);
}
