// strobe_svg.h: the strobe picture of a run from its trace (drawn for report.html and `replay --svg`).
#pragma once

#include <string>
#include <vector>

#include "eval/trace.h"
#include "terrain/terrain.h"

namespace hop {

/// Whole SVG document: the ground and the hopper outline every strobe_period_s (the paper's
/// Figure 2): balance arm and leg red in stance, blue in flight.
std::string strobe_svg(const Terrain& terrain, const std::vector<TraceSample>& trace, double strobe_period_s,
                       const std::string& title);

}  // namespace hop
