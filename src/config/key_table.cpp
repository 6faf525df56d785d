// key_table.cpp: the key builders behind config/key_decl.h and the key table they fill.
#include "config/config.h"

#include <utility>

namespace hop {

// --- builders ---------------------------------------------------------------------------------

KeyDef real_key(const char* name, const char* unit, double lo, double hi, const char* doc,
                double& (*field)(Config&)) {
  KeyDef k;
  k.name = name;
  k.type = KeyType::Real;
  k.unit = unit;
  k.min = lo;
  k.max = hi;
  k.doc = doc;
  k.real_field = field;
  return k;
}

KeyDef int_key(const char* name, const char* unit, int lo, int hi, const char* doc,
               int& (*field)(Config&)) {
  KeyDef k;
  k.name = name;
  k.type = KeyType::Int;
  k.unit = unit;
  k.min = lo;
  k.max = hi;
  k.doc = doc;
  k.int_field = field;
  return k;
}

KeyDef seed_key(const char* name, const char* doc, std::uint64_t& (*field)(Config&)) {
  KeyDef k;
  k.name = name;
  k.type = KeyType::Seed;
  k.doc = doc;
  k.seed_field = field;
  return k;
}

KeyDef bool_key(const char* name, const char* doc, bool& (*field)(Config&)) {
  KeyDef k;
  k.name = name;
  k.type = KeyType::Bool;
  k.doc = doc;
  k.bool_field = field;
  return k;
}

KeyDef choice_key(const char* name, std::vector<std::string> choices, const char* doc,
                  std::string& (*field)(Config&)) {
  KeyDef k;
  k.name = name;
  k.type = KeyType::Choice;
  k.doc = doc;
  k.choices = std::move(choices);
  k.string_field = field;
  return k;
}

KeyDef list_key(const char* name, std::vector<std::string> choices, const char* doc,
                std::vector<std::string>& (*field)(Config&)) {
  KeyDef k;
  k.name = name;
  k.type = KeyType::StringList;
  k.doc = doc;
  k.choices = std::move(choices);
  k.list_field = field;
  return k;
}

KeyDef real_or_adaptive_key(const char* name, const char* unit, double lo, double hi, const char* doc,
                            double& (*field)(Config&), bool& (*adaptive)(Config&)) {
  KeyDef k = real_key(name, unit, lo, hi, doc, field);
  k.type = KeyType::RealOrAdaptive;
  k.adaptive_flag = adaptive;
  return k;
}

KeyDef variant_ok(KeyDef k) {
  k.in_variants = true;
  return k;
}

KeyDef late_key(KeyDef k) {
  k.hashed_at_default = false;
  return k;
}

KeyDef reading_key(KeyDef k) {
  k.rereads = true;
  return k;
}

const std::vector<KeyDef>& key_table() {
  static const std::vector<KeyDef> table = [] {
    std::vector<KeyDef> keys;
    add_batch_keys(keys);
    add_terrain_keys(keys);
    add_hopper_keys(keys);
    add_eval_keys(keys);
    add_tune_keys(keys);
    return keys;
  }();
  return table;
}

const KeyDef* find_key(const std::string& name) {
  for (const KeyDef& k : key_table())
    if (k.name == name) return &k;
  return nullptr;
}

}  // namespace hop
