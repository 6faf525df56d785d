// set_number.cpp: --set numbers by TOML's rules (toml++), so `--set K=V` and `K = V` in a config
// file accept exactly the same numbers.
#include "config/set_number.h"

#include <toml++/toml.h>

namespace hop {

namespace {

// the node `v` of the one-line document "v = VALUE", or null when that is not one TOML key-value
// line (a newline, a comment or a second key in VALUE makes it something else)
template <class F>
NumberRead read_value(const std::string& value, F take) {
  if (value.find_first_of("\n\r#") != std::string::npos) return NumberRead::not_a_number;
  try {
    const toml::table t = toml::parse("v = " + value);
    if (t.size() != 1 || !t.contains("v")) return NumberRead::not_a_number;
    return take(*t.get("v")) ? NumberRead::ok : NumberRead::not_a_number;
  } catch (const toml::parse_error&) {
    // digits TOML would read as an integer, were it not so large
    std::string digits;
    for (char c : value)
      if (c != '_' && c != ' ' && c != '\t' && !(digits.empty() && (c == '+' || c == '-'))) digits += c;
    const bool integer = !digits.empty() && digits.find_first_not_of("0123456789") == std::string::npos;
    return integer && digits.size() >= 19 ? NumberRead::out_of_range : NumberRead::not_a_number;
  }
}

}  // namespace

NumberRead toml_integer(const std::string& value, std::int64_t& out) {
  return read_value(value, [&out](const toml::node& n) {
    if (auto i = n.as_integer()) return out = i->get(), true;
    return false;
  });
}

NumberRead toml_float(const std::string& value, double& out) {
  return read_value(value, [&out](const toml::node& n) {
    if (auto f = n.as_floating_point()) return out = f->get(), true;
    if (auto i = n.as_integer()) return out = static_cast<double>(i->get()), true;
    return false;
  });
}

}  // namespace hop
