// renamed_keys.cpp: keys that were renamed to the struct that holds their field. The old names are
// still read, with a deprecation message on stderr; the resolved config.toml writes the new ones.
#include <cstdio>

#include "config/config.h"

namespace hop {

const std::vector<KeyRename>& renamed_keys() {
  static const std::vector<KeyRename> table = {
      // the fall rules are SimParams fields
      {"eval.max_tilt_deg", "sim.max_tilt_deg"},
      {"eval.collapse_fraction", "sim.collapse_fraction"},
      {"eval.stall_s", "sim.stall_s"},
      // the joint stops and the bounce threshold are SolverParams fields
      {"sim.joint_stop_erp", "solver.joint_stop_erp"},
      {"sim.leg_stop_cfm", "solver.leg_stop_cfm"},
      {"sim.foot_stop_cfm", "solver.foot_stop_cfm"},
      {"sim.bounce_min_speed", "solver.bounce_min_speed"},
      // retired (no new name): read and ignored, so that an older batch's config.toml still loads
      {"eval.surrogate_sigma", ""},  // the chaos test ranks against its surrogates (eval.chaos_alpha)
  };
  return table;
}

std::string current_key_name(const std::string& name, const std::string& where) {
  for (const KeyRename& r : renamed_keys())
    if (name == r.old_name && !*r.new_name) {
      std::fprintf(stderr, "%s: key '%s' is retired and ignored (docs/config.md, \"Renamed keys\")\n", where.c_str(),
                   r.old_name);
      return "";
    } else if (name == r.old_name) {
      std::fprintf(stderr, "%s: key '%s' is deprecated: it is now '%s'\n", where.c_str(), r.old_name, r.new_name);
      return r.new_name;
    }
  return name;
}

}  // namespace hop
