// record.h: what one simulated run records for the evaluator.
//
// The simulator (src/) fills a RunRecord; everything in eval/ is a pure function of it (and of the
// terrain and the [eval] thresholds). One ServoSample per physics step.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "util/foot.h"

namespace hop {

enum class Outcome : std::uint8_t { completed, fell, stalled, sim_error };
enum class FallCause : std::uint8_t { none, body_contact, tilt, collapse, stall, sim_error };

const char* to_string(Outcome o);    ///< "completed", "fell", "stalled", "sim_error"
const char* to_string(FallCause c);  ///< "", "body_contact", "tilt", "collapse", "stall", "sim_error"
/// The value whose name is s (as to_string writes it); false when there is none.
bool parse_outcome(const std::string& s, Outcome* out);
bool parse_fall_cause(const std::string& s, FallCause* out);
/// The fall rule of the reports: a run that fell or stalled is a fall; completed is not, and a
/// sim_error is neither (it is counted apart).
inline bool is_fall(Outcome o) { return o == Outcome::fell || o == Outcome::stalled; }

/// Bits of ServoSample::flags.
enum SampleFlag : std::uint8_t {
  kFootContact = 1u << 0,  ///< the foot carries load (normal force above the touchdown threshold)
  kTbClipped = 1u << 1,    ///< the anti-slip constraint clipped the balance torque this step
  kArmTouch = 1u << 2,     ///< the balance arm (body) touches the ground or an obstacle
  kStanceLaw = 1u << 3,    ///< the controller's stance PD law is the one in force
  kObstacle = 1u << 4,     ///< the foot's main contact is on an obstacle, not the ground
  kLegEndOfTravel = 1u << 5,  ///< the leg is at the end of its travel (on the bumper, or the stop without one)
  kConeInfeasible = 1u << 6,  ///< no hip torque within the actuator's limit can hold the ground force in the
                              ///< friction cone (control/anti_slip.h, cone_infeasible; docs/evaluation.md)
};

/// One physics step (the servo rate). Positions in metres, angles in radians, forces in newtons.
struct ServoSample {
  double t = 0;             ///< simulated time, s
  float hip_x = 0;          ///< hip position
  float hip_y = 0;
  float body_pitch = 0;     ///< balance-arm angle from level, rad (counter-clockwise positive)
  float leg_angle = 0;      ///< leg angle from vertical, rad (counter-clockwise positive)
  float foot_x = 0;         ///< foot's main contact point (the one with the largest normal force);
  float foot_y = 0;         ///< foot reference point when not in contact
  float fn = 0;             ///< total ground reaction on the foot, normal to the ground under it, >= 0
  float ft = 0;             ///< total ground reaction on the foot, tangential (signed, +x along ground)
  float slip_speed = 0;     ///< tangential speed of the foot at its loaded contact relative to the ground, signed (0: it holds somewhere)
  float tb_cmd = 0;         ///< balance torque the locomotion controller asked for, N·m
  float tb_applied = 0;     ///< balance torque applied after the anti-slip constraint, N·m
  float fh = 0;             ///< leg axial force as a load cell in the leg reads it (compression positive), N
  float ground_angle_est = 0;  ///< the foot's own estimate of the ground slope, rad
  float penetration = 0;    ///< deepest penetration of a foot part into the ground, m
  std::int32_t segment = -1;   ///< terrain segment under the main contact (or under the hip), -1 none
  std::uint8_t flags = 0;      ///< SampleFlag bits
  std::uint16_t steps = 1;     ///< record periods (RunRecord::dt) this sample stands for: more than 1
                               ///< after a longer step of free flight (sim.flight_dt; up to 0.01 / 1e-5)
  float k_used = 0;            ///< the anti-slip layer's friction estimate K in use this step
};

/// How a run ended.
struct RunEnd {
  Outcome outcome = Outcome::completed;
  FallCause cause = FallCause::none;
  double fall_time_s = 0;  ///< time of the fall (or sim_error), s; 0 when none
  double fall_x_m = 0;     ///< hip x at the fall, m
  double sim_time_s = 0;   ///< simulated time when the run ended, s
  long physics_steps = 0;  ///< dWorldStep calls of the run (flight steps count one, substeps each)
  std::string message;     ///< for sim_error: what went wrong (ODE message, NaN, energy)
};

/// Everything the evaluator needs from one (terrain, foot, variant) run.
struct RunRecord {
  int terrain = 0;
  std::string terrain_class;
  Foot foot = Foot::A;
  std::string variant = "base";
  double dt = 0.001;                 ///< physics step, s
  double start_x = 0;                ///< hip x at t = 0, m
  double weight_n = 0;               ///< N, the hopper's total weight (for forces in body weights)
  std::vector<ServoSample> samples;  ///< one per physics step, in time order
  RunEnd end;
};

/// The record of a run that failed outside its physics (set-up, an exception): outcome sim_error,
/// no samples, `message` saying what went wrong.
RunRecord sim_error_record(int terrain, const std::string& terrain_class, Foot foot, const std::string& variant,
                           double dt, const std::string& message);

}  // namespace hop
