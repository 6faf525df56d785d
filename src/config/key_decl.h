// key_decl.h: the one way the src/config/keys_*.cpp files declare a key. Each macro gives a KeyDef
// bound to the Config field `member` (a path below Config, e.g. sim.max_tilt_deg): the key's name
// says which struct holds the field, and the field comes from that struct's params.h.
#pragma once

#include "config/config.h"

#define HOP_REAL_KEY(name, unit, lo, hi, doc, member) \
  ::hop::real_key(name, unit, lo, hi, doc, [](::hop::Config& c) -> double& { return c.member; })
#define HOP_INT_KEY(name, unit, lo, hi, doc, member) \
  ::hop::int_key(name, unit, lo, hi, doc, [](::hop::Config& c) -> int& { return c.member; })
#define HOP_BOOL_KEY(name, doc, member) ::hop::bool_key(name, doc, [](::hop::Config& c) -> bool& { return c.member; })
#define HOP_SEED_KEY(name, doc, member) \
  ::hop::seed_key(name, doc, [](::hop::Config& c) -> std::uint64_t& { return c.member; })
/// a list of strings, each one of the choices that follow the member (any string when none do)
#define HOP_LIST_KEY(name, doc, member, ...) \
  ::hop::list_key(name, {__VA_ARGS__}, doc, [](::hop::Config& c) -> std::vector<std::string>& { return c.member; })
/// a number or "adaptive": `flag` is set for "adaptive"
#define HOP_REAL_OR_ADAPTIVE_KEY(name, unit, lo, hi, doc, member, flag)              \
  ::hop::real_or_adaptive_key(                                                       \
      name, unit, lo, hi, doc, [](::hop::Config& c) -> double& { return c.member; }, \
      [](::hop::Config& c) -> bool& { return c.flag; })
