// record.cpp: names of outcomes and fall causes as they appear in the CSVs.
#include "record.h"

namespace hop {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::completed: return "completed";
    case Outcome::fell: return "fell";
    case Outcome::stalled: return "stalled";
    case Outcome::sim_error: return "sim_error";
  }
  return "?";
}

const char* to_string(FallCause c) {
  switch (c) {
    case FallCause::none: return "";
    case FallCause::body_contact: return "body_contact";
    case FallCause::tilt: return "tilt";
    case FallCause::collapse: return "collapse";
    case FallCause::stall: return "stall";
    case FallCause::sim_error: return "sim_error";
  }
  return "?";
}

bool parse_outcome(const std::string& s, Outcome* out) {
  for (Outcome o : {Outcome::completed, Outcome::fell, Outcome::stalled, Outcome::sim_error})
    if (s == to_string(o)) return *out = o, true;
  return false;
}

bool parse_fall_cause(const std::string& s, FallCause* out) {
  for (FallCause c : {FallCause::none, FallCause::body_contact, FallCause::tilt, FallCause::collapse,
                      FallCause::stall, FallCause::sim_error})
    if (s == to_string(c)) return *out = c, true;
  return false;
}

RunRecord sim_error_record(int terrain, const std::string& terrain_class, Foot foot, const std::string& variant,
                           double dt, const std::string& message) {
  RunRecord r;
  r.terrain = terrain;
  r.terrain_class = terrain_class;
  r.foot = foot;
  r.variant = variant;
  r.dt = dt;
  r.end.outcome = Outcome::sim_error;
  r.end.cause = FallCause::sim_error;
  r.end.message = message;
  return r;
}

}  // namespace hop
