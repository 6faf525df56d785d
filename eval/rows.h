// rows.h: one struct per CSV row of the output directory (docs/schema.md), fields in column order.
//
// Undefined values are NaN (reals) and -1 (the integers stride_period and chaotic); they are
// written as empty cells. Extra columns beyond the pinned key columns come last and are marked.
#pragma once

#include <cmath>
#include <string>

#include "eval/record.h"

namespace hop {

/// runs.csv: one (terrain, foot, variant) run.
struct RunRow {
  int terrain = 0;
  std::string terrain_class;
  std::string foot;
  std::string variant;
  Outcome outcome = Outcome::completed;  ///< written as completed, fell, stalled, sim_error
  FallCause fall_cause = FallCause::none; ///< written as "", body_contact, tilt, collapse, stall, sim_error
  double fall_time_s = 0;          ///< s; NaN when the run did not end by a fall or sim_error
  double fall_x_m = 0;             ///< hip x at the fall, m; NaN when none
  double sim_time_s = 0;           ///< s
  double distance_m = 0;           ///< hip x at end minus at start, m; NaN without samples
  int hops = 0;                    ///< touchdowns
  int slip_events = 0;             ///< stance slips (episodes that start once the leg is loaded)
  double slip_distance_m = 0;      ///< total slip distance over the stance slips, m
  int torque_limited_stances = 0;  ///< stances with Tb clipped for eval.torque_limited_min_s or more in all
  int arm_touches = 0;             ///< episodes of the arm-touch flag
  double max_friction_use = 0;     ///< max over stances of peak |Ft|/Fn; NaN without a loaded stance
  double stride_mean_m = 0;        ///< NaN without strides
  double stride_cv = 0;            ///< NaN when too few strides (eval.stride_min_n)
  double stride_return_slope = 0;  ///< NaN when too few strides
  int stride_period = -1;          ///< smallest period of the second half, up to N/4; 0 none, -1 undefined
  double stride_lyapunov = 0;      ///< per stride; NaN when too few strides (eval.lyapunov_min_n)
  double stride_sampen = 0;        ///< NaN when too few strides (eval.sampen_min_n) or undefined
  int chaotic = -1;                ///< the chaos test: 1 no period, exponent > 0, chaos_p <= eval.chaos_alpha; 0 not; -1 undefined
  // --- columns after the pinned key columns: model health, skids ---
  int skid_events = 0;             ///< touchdown skids (slip episodes that start before the leg is loaded)
  int stop_stances = 0;            ///< stances in which the leg reached the end of its travel
  double peak_force_bw = 0;        ///< peak ground normal force on the foot / the hopper's weight; NaN without a weight
  // --- difficulty and chaos coverage ---
  double difficulty = NAN;         ///< the terrain's difficulty in [0, 1] (terrains.csv); NaN when unknown
  std::string chaos_note;          ///< why the chaos columns are empty ("" when they are computed)
  // --- backward hops ---
  int backward_hops = -1;          ///< strides with a negative length_m (landed behind the last touchdown); -1 unknown
  // --- the chaos test (schema 5) ---
  double chaos_p = NAN;            ///< the chaos test's p-value; NaN when periodic, undefined or unknown
  // --- the friction cone at the ground (schema 6) ---
  double cone_excess_share = NAN;      ///< loaded time with |Ft| > K·Fn / loaded time; NaN when none or unknown
  double cone_infeasible_share = NAN;  ///< loaded time no hip torque could hold the cone / loaded time; NaN likewise
  double loaded_s = NAN;               ///< s, time with the foot loaded (Fn above the touchdown load); NaN unknown
};

/// strides.csv: one stride, from one touchdown to the next.
struct StrideRow {
  int terrain = 0;
  std::string foot;
  std::string variant;
  int stride = 0;                      ///< 0-based within the run
  double t_touchdown_s = 0;            ///< s
  double x_touchdown_m = 0;            ///< foot contact point x at touchdown, m
  double slope_deg = 0;                ///< true ground slope at the touchdown point, deg
  double ground_angle_error_deg = 0;   ///< foot's estimate (early-stance mean) minus true slope, deg; NaN if none
  double length_m = 0;                 ///< x of the next touchdown minus this one, m (signed)
  double period_s = 0;                 ///< time to the next touchdown, s
  double apex_m = 0;                   ///< max hip height above the ground in the stride's flight, m; NaN if no flight sample
  int slipped = 0;                     ///< 1 when the stride's stance had a stance slip (skids do not count)
  int torque_limited = 0;              ///< 1 when the stride's stance was torque-limited (eval.torque_limited_min_s)
  // --- extra columns ---
  double friction_use = 0;             ///< peak |Ft|/Fn in the stance (Fn above eval.friction_fn_floor); NaN if none
};

/// events.csv: one event.
struct EventRow {
  int terrain = 0;
  std::string foot;
  std::string variant;
  double t_s = 0;      ///< s, start of the episode
  double x_m = 0;      ///< m, foot x (slip, torque_limit) or hip x (arm_touch, fall, sim_error); NaN if unknown
  int segment = -1;    ///< terrain segment, -1 none
  std::string type;    ///< slip, skid, arm_touch, torque_limit, fall, sim_error
  double value = 0;    ///< slip, skid: distance m; arm_touch, torque_limit: duration s; fall, sim_error: cause code
  // --- extra columns ---
  std::string detail;  ///< fall: the cause; sim_error: what went wrong (commas and quotes replaced); slip, skid,
                       ///< torque_limit: what the foot is on, ground or obstacle; arm_touch: empty
  std::string unit;    ///< the unit of value, event_value_unit(type): m, s or cause_code
};

/// summary.csv: one (foot, variant, terrain_class) group; terrain_class "all" = every class.
struct SummaryRow {
  std::string foot;
  std::string variant;
  std::string terrain_class;
  int runs = 0;                       ///< every run of the group, sim_error included
  int falls = 0;                      ///< outcome fell or stalled
  double fall_rate = 0;               ///< falls / (runs - sim_errors); NaN when no such run
  double fall_ci_low = 0;             ///< Wilson 95 %
  double fall_ci_high = 0;
  double slips_per_100_hops = 0;      ///< stance slips, over runs that are not sim_error; NaN without hops
  double torque_limited_share = 0;    ///< torque-limited stances / hops
  double arm_touches_per_100_hops = 0;
  double mean_distance_m = 0;
  double median_stride_cv = 0;        ///< over runs with a defined CV; NaN when none
  double chaotic_share = 0;           ///< chaotic / runs with a defined flag; NaN when none
  // --- extra columns ---
  int sim_errors = 0;                 ///< runs with outcome sim_error (left out of every rate)
  int hops = 0;                       ///< total hops of the non-sim_error runs
  double skids_per_100_hops = 0;      ///< touchdown skids; NaN without hops
  double stop_stance_share = 0;       ///< stances that reached the end of leg travel / hops; NaN without hops
  double peak_force_bw = 0;           ///< median over the runs of their peak_force_bw; NaN when no run has one
  // --- backward hops ---
  int backward_hops = -1;             ///< Σ backward_hops of the non-sim_error runs; -1 when a run's is unknown
  double backward_hops_per_100_hops = 0;  ///< 100 · backward_hops / hops; NaN without hops or when unknown
  // --- the friction cone at the ground, pooled over the runs' loaded time ---
  double cone_excess_share = 0;       ///< Σ excess time / Σ loaded time; NaN without loaded time or when unknown
  double cone_infeasible_share = 0;   ///< Σ infeasible time / Σ loaded time; NaN likewise
};

/// comparisons.csv: one pair of (foot, variant) labels on one terrain class, paired by terrain.
struct ComparisonRow {
  std::string a;              ///< label FOOT/VARIANT, a < b
  std::string b;
  std::string terrain_class;
  int pairs = 0;              ///< terrains where both ran and neither ended in sim_error
  int a_only_falls = 0;
  int b_only_falls = 0;
  int both_fall = 0;
  int neither = 0;
  double p_exact = 0;         ///< McNemar exact, two-sided
  double p_holm = 0;          ///< Holm-adjusted across the pairs of this terrain class
  std::string verdict;        ///< a_better, b_better, no_difference
  // --- extra columns: the labels' parts, named as in runs.csv ---
  std::string a_foot;
  std::string a_variant;
  std::string b_foot;
  std::string b_variant;
};

}  // namespace hop
