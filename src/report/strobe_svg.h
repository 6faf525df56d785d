// strobe_svg.h: the strobe picture of a run from its trace (drawn for report.html and `replay --svg`).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "eval/rows.h"
#include "eval/trace.h"
#include "terrain/terrain.h"

namespace hop {

/// How the drawn run ended, for the fall marker: nothing is marked for a completed run.
struct StrobeEnd {
  std::string outcome;  ///< runs.csv outcome: completed, fell, stalled, sim_error ("" = unknown)
  std::string cause;    ///< runs.csv fall_cause
  double t_s = NAN;     ///< fall_time_s
  double x_m = NAN;     ///< fall_x_m (hip x at the fall)
};

/// The end of the run of a runs.csv row.
StrobeEnd strobe_end_of(const RunRow& r);

/// Whole SVG document: the ground and the hopper outline every strobe_period_s (the paper's
/// Figure 2) at equal scales — balance arm and leg red while the stance law is in force, blue in
/// flight — with axes in metres, a legend, the time span drawn, and, when the run fell, stalled or
/// failed, a marker at the fall's x naming the cause and time.
std::string strobe_svg(const Terrain& terrain, const std::vector<TraceSample>& trace, double strobe_period_s,
                       const std::string& title, const StrobeEnd& end = {});

}  // namespace hop
