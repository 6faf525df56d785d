// writer.cpp: the resolved config as TOML (DIR/config.toml), its hash, and docs/config.md.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <map>
#include <variant>

#include "config/format.h"
#include "util/hash.h"

namespace hop {

const char* type_name(KeyType t) {
  switch (t) {
    case KeyType::Bool: return "boolean";
    case KeyType::Int: return "integer";
    case KeyType::Real: return "number";
    case KeyType::Choice: return "string";
    case KeyType::StringList: return "list of strings";
    case KeyType::RealOrAdaptive: return "number or \"adaptive\"";
    case KeyType::Seed: return "non-negative integer";
  }
  return "?";
}

std::string a_type_name(KeyType t) {
  const std::string n = type_name(t);
  return (n.find_first_of("aeiou") == 0 ? "an " : "a ") + n;
}

std::string format_real(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep it a TOML float
  return s;
}

std::string format_range(const KeyDef& k) {
  if (k.type == KeyType::Int) return "[" + std::to_string(static_cast<long long>(k.min)) + ", " +
                                     std::to_string(static_cast<long long>(k.max)) + "]";
  return "[" + format_real(k.min) + ", " + format_real(k.max) + "]";
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    unsigned char u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (u < 0x20 || u == 0x7f) {
      // TOML forbids raw control characters in strings: write them as \uXXXX
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04X", u);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

namespace {

std::string format_value(const Value& v) {
  struct {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return format_real(d); }
    std::string operator()(const std::string& s) const { return quote(s); }
    std::string operator()(const std::vector<std::string>& l) const {
      std::string out = "[";
      for (std::size_t i = 0; i < l.size(); ++i) out += (i ? ", " : "") + quote(l[i]);
      return out + "]";
    }
  } f;
  return std::visit(f, v);
}

Value get_value(const KeyDef& k, const Config& cc) {
  Config& c = const_cast<Config&>(cc);  // accessors are shared by get and set; nothing is written
  switch (k.type) {
    case KeyType::Bool: return k.bool_field(c);
    case KeyType::Int: return static_cast<std::int64_t>(k.int_field(c));
    case KeyType::Seed: return static_cast<std::int64_t>(k.seed_field(c));
    case KeyType::Real: return k.real_field(c);
    case KeyType::RealOrAdaptive:
      if (k.adaptive_flag(c)) return std::string("adaptive");
      return k.real_field(c);
    case KeyType::Choice: return k.string_field(c);
    case KeyType::StringList: return k.list_field(c);
  }
  return false;
}

}  // namespace

namespace {

const Config& defaults() {
  static const Config d = default_config();
  return d;
}

// to_toml; `for_hash` leaves out each key of hashed_at_default = false that is at its default
std::string toml_text(const Config& c, bool with_docs, bool for_hash) {
  // group keys by section (all but the last dotted component), in order of first appearance
  std::vector<std::string> sections;
  std::map<std::string, std::vector<const KeyDef*>> by_section;
  for (const KeyDef& k : key_table()) {
    std::string sec = k.name.substr(0, k.name.rfind('.'));
    if (!by_section.count(sec)) sections.push_back(sec);
    by_section[sec].push_back(&k);
  }
  std::string out;
  for (const std::string& sec : sections) {
    out += "[" + sec + "]\n";
    for (const KeyDef* k : by_section[sec]) {
      if (for_hash && !k->hashed_at_default && get_value(*k, c) == get_value(*k, defaults())) continue;
      if (with_docs) {
        out += "# " + k->doc;
        if (!k->unit.empty() && k->unit != "1") out += " [" + k->unit + "]";
        if (k->type == KeyType::Int || k->type == KeyType::Real || k->type == KeyType::RealOrAdaptive)
          out += ", range " + format_range(*k);
        out += "\n";
      }
      out += k->name.substr(sec.size() + 1) + " = " + format_value(get_value(*k, c)) + "\n";
    }
    out += "\n";
  }
  for (const Variant& v : c.variants) {
    out += "[[variants]]\nname = " + quote(v.name) + "\n";
    for (const auto& [key, val] : v.overrides) out += key + " = " + format_value(val) + "\n";
    out += "\n";
  }
  return out;
}

}  // namespace

std::string to_toml(const Config& c, bool with_docs) { return toml_text(c, with_docs, false); }

std::string config_hash(const Config& c, std::uint64_t basis) {
  Config copy = c;
  copy.batch.threads = 0;
  return fnv1a_hex(toml_text(copy, false, true), basis);
}

std::vector<std::string> changed_keys(const Config& a, const Config& b) {
  std::vector<std::string> out;
  for (const KeyDef& k : key_table())
    if (!(get_value(k, a) == get_value(k, b))) out.push_back(k.name);
  return out;
}

std::string key_value_text(const Config& c, const std::string& key) {
  return format_value(get_value(*find_key(key), c));
}

std::string reading_key_list(const std::string& quote) {
  std::vector<std::string> names;
  for (const KeyDef& k : key_table())
    if (k.rereads) names.push_back(quote + k.name + quote);
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

std::string config_markdown() {
  Config d = default_config();
  std::string out =
      "# Configuration keys\n\n"
      "Generated by `hopbench config --markdown` from the key table in `src/config/keys_*.cpp`; "
      "do not edit by hand.\n\n"
      "Every key can be set in a TOML file (`[section]` then `key = value`), on the command line "
      "with `--set section.key=value`, and — where marked — per variant in `[[variants]]`. "
      "Unknown keys, wrong types and values out of range are errors (exit 2) naming file, line "
      "and key; every bad key of a file is named (up to 20), not only the first (docs/cli.md). "
      "Foot letters (`batch.feet`) may be given in either case.\n";
  out += "\nA finished batch can be re-read with other values of the keys that only read its runs, "
         "without simulating again: `hopbench report DIR --set KEY=VALUE` (docs/report.md, \"Re-reading a batch\"). "
         "They are " + reading_key_list("`") + "; every other key changes what is simulated and needs a new batch.\n";
  std::string section;
  for (const KeyDef& k : key_table()) {
    std::string sec = k.name.substr(0, k.name.rfind('.'));
    std::string top = sec.substr(0, sec.find('.'));
    if (top != section) {
      section = top;
      out += "\n## [" + top + "]\n\n| key | type | unit | range | default | variants | description |\n"
             "|---|---|---|---|---|---|---|\n";
    }
    std::string range;
    if (k.type == KeyType::Int || k.type == KeyType::Real || k.type == KeyType::RealOrAdaptive)
      range = format_range(k);
    else if (!k.choices.empty()) {
      for (auto& ch : k.choices) range += (range.empty() ? "" : ", ") + ch;
    }
    std::string def = format_value(get_value(k, d));
    std::string doc = k.doc;
    std::replace(doc.begin(), doc.end(), '|', '/');
    out += "| `" + k.name + "` | " + type_name(k.type) + " | " + k.unit + " | " + range + " | `" + def +
           "` | " + (k.in_variants ? "yes" : "") + " | " + doc + " |\n";
  }
  out += "\n## Renamed keys\n\nEach key is named after the parameter struct that holds it. These old names are still "
         "read, with a deprecation message on stderr; the resolved `config.toml` writes the new ones.\n\n"
         "| old name | new name |\n|---|---|\n";
  for (const KeyRename& r : renamed_keys())
    out += "| `" + std::string(r.old_name) + "` | " + (*r.new_name ? "`" + std::string(r.new_name) + "`" : "retired: read and ignored") + " |\n";
  return out;
}

}  // namespace hop
