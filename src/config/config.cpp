// config.cpp: the TOML reader (toml++), --set, variants and the relations between keys (the key
// table and its builders: key_table.cpp).
#include "config/config.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "config/format.h"
#include "config/set_number.h"

namespace hop {

// --- errors -----------------------------------------------------------------------------------

ConfigError::ConfigError(const std::string& listed, std::size_t unlisted)
    : std::runtime_error(unlisted == 0 ? listed : listed + "\n... and " + std::to_string(unlisted) + " more errors"),
      listed_(listed),
      unlisted_(unlisted) {}

void ConfigErrors::add(const std::string& message) {
  std::istringstream in(message);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) messages_.push_back(line);
}

void ConfigErrors::throw_if_any() const {
  if (messages_.empty()) return;
  std::string all;
  const std::size_t shown = std::min(messages_.size(), kMaxConfigErrors);
  for (std::size_t i = 0; i < shown; ++i) all += (i ? "\n" : "") + messages_[i];
  throw ConfigError(all, messages_.size() - shown + unlisted_);
}

// --- helpers ----------------------------------------------------------------------------------

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// The suggestion is the key at edit distance <= 3. The distance is at least the difference in
// length, so keys whose length differs by more than 3 are skipped unscored: a mistyped key of
// thousands of characters then costs one pass over the table, not seconds of quadratic work.
constexpr std::size_t kMaxSuggestDistance = 3;

std::string unknown_key_message(const std::string& key) {
  std::string best;
  std::size_t best_d = kMaxSuggestDistance + 1;
  for (const KeyDef& k : key_table()) {
    std::size_t la = key.size(), lb = k.name.size();
    if ((la > lb ? la - lb : lb - la) > kMaxSuggestDistance) continue;
    std::size_t d = edit_distance(key, k.name);
    if (d < best_d) best_d = d, best = k.name;
  }
  std::string msg = "unknown key '" + key + "'";
  if (best_d <= kMaxSuggestDistance) msg += " (did you mean '" + best + "'?)";
  return msg;
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, ',')) {
    auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    out.push_back(b == std::string::npos ? std::string() : item.substr(b, e - b + 1));
  }
  return out;
}

// well-formed UTF-8 (what TOML strings hold): a --set value must be, so config.toml can hold it
bool valid_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    // n = continuation bytes after the lead byte
    std::size_t n = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xe ? 2 : (c >> 3) == 0x1e ? 3 : 4;
    if (n == 4 || i + n >= s.size()) return false;
    std::uint32_t cp = n == 0 ? c : n == 1 ? (c & 0x1fu) : n == 2 ? (c & 0x0fu) : (c & 0x07u);
    for (std::size_t k = 1; k <= n; ++k) {
      unsigned char d = static_cast<unsigned char>(s[i + k]);
      if ((d >> 6) != 0x2) return false;
      cp = (cp << 6) | (d & 0x3fu);
    }
    static const std::uint32_t kMin[] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[n] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return false;
    i += n + 1;
  }
  return true;
}

// a value of a Choice or StringList key, matched without regard to case (`--feet a,c` is A, C):
// the table's spelling, or nullptr when it is none of the choices
const std::string* find_choice(const KeyDef& k, const std::string& s) {
  auto lower = [](std::string x) {
    for (char& ch : x) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return x;
  };
  for (const std::string& ch : k.choices)
    if (lower(ch) == lower(s)) return &ch;
  return nullptr;
}

// "A, B, C"
std::string choice_list(const KeyDef& k) {
  std::string list;
  for (const std::string& ch : k.choices) list += (list.empty() ? "" : ", ") + ch;
  return list;
}

// a --set value, typed by the key it is for
Value value_from_string(const KeyDef& k, const std::string& s, const std::string& where) {
  auto bad = [&] {
    return ConfigError(where + ": key '" + k.name + "': '" + s + "' is not " + a_type_name(k.type));
  };
  // numbers by TOML's rules (config/set_number.h); too many digits is out of range, not a wrong type
  auto number = [&](NumberRead r) {
    if (r == NumberRead::out_of_range)
      throw ConfigError(where + ": key '" + k.name + "': '" + s + "' is out of range (at most 9223372036854775807)");
    if (r != NumberRead::ok) throw bad();
  };
  switch (k.type) {
    case KeyType::Bool:
      if (s == "true") return true;
      if (s == "false") return false;
      throw bad();
    case KeyType::Int:
    case KeyType::Seed: {
      std::int64_t v = 0;
      number(toml_integer(s, v));
      return v;
    }
    case KeyType::Real: {
      double v = 0;
      number(toml_float(s, v));
      return v;
    }
    case KeyType::RealOrAdaptive: {
      if (s == "adaptive" || s == "\"adaptive\"") return std::string("adaptive");
      double v = 0;
      number(toml_float(s, v));
      return v;
    }
    case KeyType::Choice: {
      std::string v = s;
      if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
      return v;
    }
    case KeyType::StringList: return split_list(s);
  }
  throw bad();
}

// a TOML node as a Value; nullopt-like error message when it is of no supported type
bool value_from_node(const toml::node& n, Value& out) {
  if (auto b = n.as_boolean()) return out = b->get(), true;
  if (auto i = n.as_integer()) return out = i->get(), true;
  if (auto f = n.as_floating_point()) return out = f->get(), true;
  if (auto s = n.as_string()) return out = s->get(), true;
  if (auto a = n.as_array()) {
    std::vector<std::string> list;
    for (const toml::node& e : *a) {
      auto s = e.as_string();
      if (!s) return false;
      list.push_back(s->get());
    }
    out = std::move(list);
    return true;
  }
  return false;
}

std::string where_line(const std::string& file, const toml::node& n) {
  return file + ":" + std::to_string(n.source().begin.line);
}

// every leaf under `t` as (dotted key, node), a renamed key under its current name
void flatten(const toml::table& t, const std::string& prefix, const std::string& file,
             std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (auto&& [k, v] : t) {
    std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (auto sub = v.as_table())
      flatten(*sub, key, file, out);
    else if (std::string name = current_key_name(key, where_line(file, v)); !name.empty())
      out.emplace_back(name, &v);
  }
}

// one config key written twice under different TOML spellings ("a.b" quoted and a.b dotted)
void reject_duplicates(const std::vector<std::pair<std::string, const toml::node*>>& leaves,
                       const std::string& file, ConfigErrors& errors) {
  std::set<std::string> seen;
  for (const auto& [key, node] : leaves)
    if (!seen.insert(key).second) errors.add(where_line(file, *node) + ": key '" + key + "' is given twice");
}

// A string-list value (a TOML array, or "a,b" from --set) checked against the key's choices (spelled
// as the table spells them), for repeats, and by the key's own list check.
template <class Fail, class WrongType>
std::vector<std::string> checked_list(const KeyDef& k, const Value& v, const Fail& fail, const WrongType& wrong_type) {
  std::vector<std::string> list;
  if (std::holds_alternative<std::vector<std::string>>(v))
    list = std::get<std::vector<std::string>>(v);
  else if (std::holds_alternative<std::string>(v))
    list = split_list(std::get<std::string>(v));
  else
    throw wrong_type();
  if (list.empty() && !k.choices.empty()) throw fail("list is empty (allowed: " + choice_list(k) + ")");
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!k.choices.empty()) {
      const std::string* ch = find_choice(k, list[i]);
      if (!ch) throw fail("'" + list[i] + "' is not allowed (allowed: " + choice_list(k) + ")");
      list[i] = *ch;  // the table's spelling: "a" is "A"
    }
    for (std::size_t j = 0; j < i; ++j)
      if (list[j] == list[i]) throw fail("'" + list[i] + "' is listed twice");
  }
  if (k.list_check)
    if (const std::string why = k.list_check(list); !why.empty()) throw fail(why);
  return list;
}

}  // namespace

// --- setting keys -----------------------------------------------------------------------------

void set_key(Config& c, const std::string& key, const Value& v, const std::string& where) {
  const KeyDef* k = find_key(key);
  if (!k) throw ConfigError(where + ": " + unknown_key_message(key));
  auto fail = [&](const std::string& why) { return ConfigError(where + ": key '" + key + "': " + why); };
  auto wrong_type = [&] { return fail("expected " + a_type_name(k->type)); };
  auto check_range = [&](double x) {
    if (!std::isfinite(x)) throw fail("value is not a finite number");
    if (x < k->min || x > k->max)
      throw fail("value " + (k->type == KeyType::Int ? std::to_string(static_cast<long long>(x)) : format_real(x)) +
                 " is out of range " + format_range(*k) +
                 (k->unit.empty() || k->unit == "1" ? "" : " " + k->unit));
  };
  switch (k->type) {
    case KeyType::Bool:
      if (!std::holds_alternative<bool>(v)) throw wrong_type();
      k->bool_field(c) = std::get<bool>(v);
      return;
    case KeyType::Int: {
      if (!std::holds_alternative<std::int64_t>(v)) throw wrong_type();
      auto x = std::get<std::int64_t>(v);
      check_range(static_cast<double>(x));
      k->int_field(c) = static_cast<int>(x);
      return;
    }
    case KeyType::Seed: {
      if (!std::holds_alternative<std::int64_t>(v)) throw wrong_type();
      auto x = std::get<std::int64_t>(v);
      if (x < 0) throw fail("seed must be >= 0");
      k->seed_field(c) = static_cast<std::uint64_t>(x);
      return;
    }
    case KeyType::Real:
    case KeyType::RealOrAdaptive: {
      double x;
      if (std::holds_alternative<double>(v))
        x = std::get<double>(v);
      else if (std::holds_alternative<std::int64_t>(v))
        x = static_cast<double>(std::get<std::int64_t>(v));
      else if (k->type == KeyType::RealOrAdaptive && std::holds_alternative<std::string>(v)) {
        if (std::get<std::string>(v) != "adaptive") throw wrong_type();
        k->adaptive_flag(c) = true;
        return;
      } else
        throw wrong_type();
      check_range(x);
      k->real_field(c) = x;
      if (k->type == KeyType::RealOrAdaptive) k->adaptive_flag(c) = false;
      return;
    }
    case KeyType::Choice: {
      if (!std::holds_alternative<std::string>(v)) throw wrong_type();
      if (k->choices.empty()) {  // a free string (a path): taken as written
        k->string_field(c) = std::get<std::string>(v);
        return;
      }
      const std::string* ch = find_choice(*k, std::get<std::string>(v));
      if (!ch) throw fail("'" + std::get<std::string>(v) + "' is not one of " + choice_list(*k));
      k->string_field(c) = *ch;
      return;
    }
    case KeyType::StringList:
      k->list_field(c) = checked_list(*k, v, fail, wrong_type);
      return;
  }
}

void apply_setting(Config& c, const std::string& kv, const std::string& where) {
  auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(where + ": '" + kv + "' is not KEY=VALUE");
  std::string key = current_key_name(kv.substr(0, eq), where), val = kv.substr(eq + 1);
  if (key.empty()) return;  // a retired key: ignored
  const KeyDef* k = find_key(key);
  if (!k) throw ConfigError(where + ": " + unknown_key_message(key));
  if (!valid_utf8(val)) throw ConfigError(where + ": key '" + key + "': value is not valid UTF-8");
  set_key(c, key, value_from_string(*k, val, where), where);
  // a --set on a variant key applies to every variant: it overrides the variants' own value
  for (Variant& var : c.variants)
    var.overrides.erase(std::remove_if(var.overrides.begin(), var.overrides.end(),
                                       [&](auto& o) { return o.first == key; }),
                        var.overrides.end());
}

Config resolve_variant(const Config& base, const Variant& v) {
  Config c;
  static_cast<ConfigSections&>(c) = base;  // the sections only, not every other variant
  c.variants = {v};
  for (const auto& [key, val] : v.overrides) set_key(c, key, val, "variant '" + v.name + "'");
  return c;
}

namespace {

// batch.difficulties_from: a path, for a grid batch of generated terrains with levels
void check_difficulties_from(const BatchParams& b, const std::string& where, ConfigErrors& errors) {
  const std::string& f = b.difficulties_from;
  if (f.empty()) return;
  const std::string key = where + ": key 'batch.difficulties_from': ";
  if (f.find('\0') != std::string::npos) errors.add(key + "a path with a NUL byte (no file name can hold one)");
  if (b.sampler != "grid")
    errors.add(key + "takes the difficulties of another batch; batch.sampler = \"" + b.sampler +
               "\" chooses its own (use batch.sampler = \"grid\")");
  if (!b.terrain_files.empty()) errors.add(key + "sets generated terrains' difficulties; it cannot run on terrain files");
  if (b.levels == 0) errors.add(key + "needs terrains with a difficulty: batch.levels = 0 turns them off");
}

// relations between keys that their ranges alone cannot express
void check_relations(const Config& c, const std::string& where, ConfigErrors& errors) {
  if (c.eval.lyapunov_fit_end <= c.eval.lyapunov_fit_start)
    errors.add(where + ": eval.lyapunov_fit_end (" + std::to_string(c.eval.lyapunov_fit_end) +
               ") must be greater than eval.lyapunov_fit_start (" +
               std::to_string(c.eval.lyapunov_fit_start) + ")");
  // a flight step longer than sim.dt is made of whole physics steps (one not longer is no flight step)
  if (c.sim.flight_dt > c.sim.dt) {
    const double n = c.sim.flight_dt / c.sim.dt;
    if (std::fabs(n - std::round(n)) > 1e-6)
      errors.add(where + ": sim.flight_dt (" + format_real(c.sim.flight_dt) +
                 " s) must be a whole multiple of sim.dt (" + format_real(c.sim.dt) +
                 " s), or at most sim.dt for no flight step");
  }
  // inertias a real body of that mass and size can have
  auto g3 = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return std::string(b);
  };
  const HopperParams& h = c.hopper;
  double body_max = h.body_mass * 0.25 * h.arm_length * h.arm_length;
  if (h.body_inertia > body_max)
    errors.add(where + ": hopper.body_inertia (" + format_real(h.body_inertia) + " kg*m^2) is more than a " +
               format_real(h.body_mass) + " kg arm of " + format_real(h.arm_length) +
               " m can have (all its mass at the tips: " + g3(body_max) + " kg*m^2)");
  double leg_max = h.leg_mass * 0.25 * h.leg_rest_length * h.leg_rest_length;
  if (h.leg_inertia > leg_max)
    errors.add(where + ": hopper.leg_inertia (" + format_real(h.leg_inertia) + " kg*m^2) is more than a " +
               format_real(h.leg_mass) + " kg leg of " + format_real(h.leg_rest_length) +
               " m can have (all its mass at the ends: " + g3(leg_max) + " kg*m^2)");
  if (h.leg_bumper_travel > h.leg_travel)
    errors.add(where + ": hopper.leg_bumper_travel (" + format_real(h.leg_bumper_travel) +
               ") must not exceed hopper.leg_travel (" + format_real(h.leg_travel) + ")");
  const ControllerParams& k = c.controller;
  if (k.adaptive_floor > k.adaptive_ceiling)
    errors.add(where + ": controller.adaptive_floor (" + format_real(k.adaptive_floor) +
               ") must not exceed controller.adaptive_ceiling (" + format_real(k.adaptive_ceiling) + ")");
}

}  // namespace

void validate(const Config& c, const std::string& where) {
  if (c.variants.empty()) throw ConfigError(where + ": at least one variant is needed");
  ConfigErrors errors;  // every relation that does not hold, not just the first
  std::set<std::string> names;  // linear in the variants (20 000 of them took 16 s pairwise)
  for (std::size_t i = 0; i < c.variants.size(); ++i) {
    const std::string& n = c.variants[i].name;
    if (n.empty()) {
      errors.add(where + ": variant " + std::to_string(i + 1) + " has no name");
      continue;
    }
    if (std::any_of(n.begin(), n.end(), [](char ch) {
          return !(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-');
        }))
      errors.add(where + ": variant name '" + n + "' may hold only letters, digits, '_' and '-'");
    if (!names.insert(n).second) errors.add(where + ": variant name '" + n + "' is used twice");
  }
  for (const std::string& f : c.batch.terrain_files) {
    if (f.empty()) errors.add(where + ": key 'batch.terrain_files': an empty path");
    // the system's calls would read the path up to its first NUL: another file than the one named
    if (f.find('\0') != std::string::npos)
      errors.add(where + ": key 'batch.terrain_files': a path with a NUL byte (no file name can hold one)");
  }
  check_difficulties_from(c.batch, where, errors);
  const std::size_t before = errors.count();
  check_relations(c, where, errors);
  // each override must be valid, and each variant's resolved config consistent (a relation the
  // base config breaks already is named once, not again for every variant)
  if (errors.count() == before)
    for (const Variant& v : c.variants) {
      if (errors.count() > kMaxConfigErrors) break;  // enough to report (20 000 variants)
      errors.attempt([&] { check_relations(resolve_variant(c, v), where + ": variant '" + v.name + "'", errors); });
    }
  errors.throw_if_any();
}

// --- reading ----------------------------------------------------------------------------------

namespace {

// `f` made absolute against `base_dir` (a relative path) and normalised; kept as given when empty,
// holding a NUL (refused by validate) or when the system cannot resolve it (the reader names it)
void resolve_path(std::string& f, const std::string& base_dir) {
  namespace fs = std::filesystem;
  if (f.empty() || f.find('\0') != std::string::npos) return;
  fs::path p(f);
  if (p.is_relative()) p = fs::path(base_dir.empty() ? "." : base_dir) / p;
  std::error_code ec;
  fs::path abs = fs::absolute(p, ec);
  if (ec) return;
  fs::path canon = fs::weakly_canonical(abs, ec);
  f = (ec ? abs.lexically_normal() : canon).string();
}

}  // namespace

void resolve_terrain_paths(Config& c, const std::string& base_dir) {
  for (std::string& f : c.batch.terrain_files) resolve_path(f, base_dir);
  resolve_path(c.batch.difficulties_from, base_dir);
}

Config default_config() { return Config{}; }

namespace {

// the file as a TOML document; a syntax error names the file, line and column
toml::table parse_config_file(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::string what(e.description());
    if (e.source().begin.line == 0 && e.source().begin.column == 0)
      throw ConfigError(path + ": " + what);
    throw ConfigError(path + ":" + std::to_string(e.source().begin.line) + ":" +
                      std::to_string(e.source().begin.column) + ": " + what);
  }
}

// every key of the document but [[variants]] set in c, in file order; returns the [[variants]] array
const toml::array* read_keys(const toml::table& doc, const std::string& path, Config& c, ConfigErrors& errors) {
  std::vector<std::pair<std::string, const toml::node*>> leaves;
  const toml::array* variants = nullptr;
  for (auto&& [k, v] : doc) {
    if (k.str() == "variants") {
      variants = v.as_array();
      if (!variants || !variants->is_array_of_tables()) {
        errors.add(where_line(path, v) + ": 'variants' must be written as [[variants]] tables");
        variants = nullptr;
      }
      continue;
    }
    if (auto t = v.as_table())
      flatten(*t, std::string(k.str()), path, leaves);
    else if (std::string name = current_key_name(std::string(k.str()), where_line(path, v)); !name.empty())
      leaves.emplace_back(name, &v);
  }
  // in file order (toml++ keeps a table's keys sorted by name), so the errors come line by line
  std::stable_sort(leaves.begin(), leaves.end(), [](const auto& a, const auto& b) {
    return a.second->source().begin.line < b.second->source().begin.line;
  });
  reject_duplicates(leaves, path, errors);
  for (const auto& leaf : leaves) {
    // (named members, not a structured binding: a lambda may not capture those before C++20)
    const std::string& key = leaf.first;
    const toml::node* node = leaf.second;
    Value val;
    if (!value_from_node(*node, val)) {
      errors.add(where_line(path, *node) + ": key '" + key + "': unsupported value type");
      continue;
    }
    errors.attempt([&] { set_key(c, key, val, where_line(path, *node)); });
  }
  return variants;
}

// one [[variants]] table: its name and overrides, each checked for type and range on probe
Variant read_variant(const toml::table& vt, const toml::node& vn, const std::string& path, Config& probe,
                     ConfigErrors& errors) {
  Variant var;
  var.name.clear();
  std::vector<std::pair<std::string, const toml::node*>> ov;
  flatten(vt, "", path, ov);
  reject_duplicates(ov, path, errors);
  bool named = false, bad_name = false;
  for (const auto& entry : ov) {
    const std::string& key = entry.first;
    const toml::node* node = entry.second;
    std::string w = where_line(path, *node);
    if (key == "name") {
      auto s = node->as_string();
      if (!s) {
        errors.add(w + ": variant 'name' must be a string");
        bad_name = true;  // named, badly: not "needs a name" as well
        continue;
      }
      var.name = s->get();
      named = true;
      continue;
    }
    const KeyDef* kd = find_key(key);
    if (!kd) {
      errors.add(w + ": variant: " + unknown_key_message(key));
      continue;
    }
    if (!kd->in_variants) {
      errors.add(w + ": variant: key '" + key + "' cannot be varied within a batch");
      continue;
    }
    Value val;
    if (!value_from_node(*node, val)) {
      errors.add(w + ": key '" + key + "': unsupported value type");
      continue;
    }
    bool ok = false;
    errors.attempt([&] {
      set_key(probe, key, val, w);  // validates type and range with the line number
      ok = true;
    });
    if (ok) var.overrides.emplace_back(key, val);
  }
  if (!bad_name && (!named || var.name.empty())) errors.add(where_line(path, vn) + ": every [[variants]] table needs a name");
  return var;
}

}  // namespace

Config load_config(const std::string& path) {
  const toml::table doc = parse_config_file(path);
  Config c = default_config();
  ConfigErrors errors;  // every bad key of the file is named, up to kMaxConfigErrors
  const toml::array* variants = read_keys(doc, path, c, errors);
  // a terrain file named in a config file is found next to it, wherever the command runs
  resolve_terrain_paths(c, std::filesystem::path(path).parent_path().string());
  if (variants) {
    c.variants.clear();
    Config probe = c;  // validates each override's type and range (one copy, not one per key)
    for (const toml::node& vn : *variants) c.variants.push_back(read_variant(*vn.as_table(), vn, path, probe, errors));
  }
  errors.throw_if_any();  // the relations between keys are checked once every key is valid
  validate(c, path);
  return c;
}

}  // namespace hop
