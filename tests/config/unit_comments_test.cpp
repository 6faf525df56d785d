// unit_comments_test.cpp: each key's unit in the key table agrees with the unit that the `///`
// comment of its field names in the parameter struct (params.h files, config.h), and every key
// reaches its field through the struct members its name spells.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "config/config.h"

using namespace hop;

namespace {

struct Field {
  std::string type, comment;
};
using Structs = std::map<std::string, std::map<std::string, Field>>;  // struct -> member -> field

// every struct of the file with its members' types and `///` comments (same line or the lines above)
void parse_structs(const std::string& path, Structs& out) {
  std::ifstream in(std::string(HOPBENCH_SOURCE_DIR) + "/" + path);
  REQUIRE(in);
  static const std::regex open(R"(^\s*struct (\w+)\s*(:\s*[\w\s,]+)?\{)");
  static const std::regex member(R"(^\s*([\w:<>, ]*?[\w>])\s+(\w+)(\s*=\s*[^;]*)?;\s*(///<\s*(.*))?$)");
  static const std::regex doc(R"(^\s*///\s?(.*)$)");
  std::string current, above;
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, open)) {
      current = m[1];
      above.clear();
    } else if (line.rfind("};", 0) == 0) {
      current.clear();
    } else if (!current.empty() && std::regex_match(line, m, doc)) {
      above += std::string(m[1]) + " ";
    } else if (!current.empty() && std::regex_match(line, m, member)) {
      out[current][m[2]] = {m[1], m[4].matched ? std::string(m[5]) : above};
      above.clear();
    } else {
      above.clear();
    }
  }
}

// the comment's notation in the key table's: kg·m² -> kg*m^2
std::string normalised(std::string s) {
  for (auto [from, to] : {std::pair<const char*, const char*>{"\xC2\xB7", "*"}, {"\xC2\xB2", "^2"}}) {
    for (std::size_t p; (p = s.find(from)) != std::string::npos;) s.replace(p, std::string(from).size(), to);
  }
  return s;
}

// the unit as a word of the comment: "..., m" or "m/s, ..." or "(N/m)"
bool names_unit(const std::string& comment, const std::string& unit) {
  const std::string c = " " + normalised(comment) + " ";
  const std::string sep = " ,;()[]";
  for (std::size_t p = c.find(unit); p != std::string::npos; p = c.find(unit, p + 1))
    if (sep.find(c[p - 1]) != std::string::npos && sep.find(c[p + unit.size()]) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("config: each key's unit is the unit its field's comment names", "[config]") {
  Structs s;
  for (const char* f : {"src/model/params.h", "src/control/params.h", "src/sim/params.h", "eval/params.h",
                        "terrain/params.h", "src/config/config.h"})
    parse_structs(f, s);
  REQUIRE(s.count("ConfigSections"));
  int checked = 0;
  for (const KeyDef& k : key_table()) {
    INFO("key " << k.name << " [" << k.unit << "]");
    // walk the struct members the name spells: terrain.hills.grade_max_deg -> TerrainParams::hills -> ...
    std::string type = "ConfigSections";
    std::stringstream parts(k.name);
    std::vector<std::string> path;
    for (std::string p; std::getline(parts, p, '.');) path.push_back(p);
    const Field* field = nullptr;
    for (std::size_t i = 0; i < path.size(); ++i) {
      auto st = s.find(type);
      REQUIRE(st != s.end());
      // a section kept in another struct of the same section (sim.* fields of SimParams)
      auto it = st->second.find(path[i]);
      REQUIRE(it != st->second.end());
      field = &it->second;
      type = it->second.type;
    }
    REQUIRE(field);
    if (k.unit.empty() || k.unit == "1") continue;  // a count, a share, a flag, a choice
    INFO("comment: " << field->comment);
    CHECK(names_unit(field->comment, k.unit));
    ++checked;
  }
  CHECK(checked > 80);
}

TEST_CASE("config: the unit check refuses a comment with another unit", "[config]") {
  CHECK(names_unit("profile length, m", "m"));
  CHECK(names_unit("kg\xC2\xB7m\xC2\xB2, body about z", "kg*m^2"));
  CHECK_FALSE(names_unit("profile length, mm", "m"));
  CHECK_FALSE(names_unit("leg spring, N/m", "N*s/m"));
  CHECK_FALSE(names_unit("a time in s", "m/s"));
}
