// profile_features.h: the features of a terrain profile that the subset statistics select by —
// the slope under a point in degrees, the ascents and the crests.
#pragma once

#include <utility>
#include <vector>

#include "terrain/terrain.h"

namespace hop {

/// True slope (deg) of one segment, atan2(dy, dx); > 0 ascending towards +x.
double segment_slope_deg(const Segment& s);
/// True slope (deg) of the bare profile under x (the segment that holds x, the right one at a vertex).
double slope_deg_at(const Terrain& t, double x);
/// The steepest ascending slope (deg) of a profile (terrains.csv max_slope_deg counts descents too).
double max_ascent_deg(const Terrain& t);
/// x of every crest: a vertex where the slope of an ascending segment (> 1 deg) drops by `drop_deg`
/// or more into the next one (a lesser ascent, the flat or a descent).
std::vector<double> crests(const Terrain& t, double drop_deg);
/// Signed horizontal distance (m) of x from the nearest crest (< 0 before it, on the ascent; the
/// earlier crest on a tie); +inf when there is none.
double crest_offset(const std::vector<double>& crest_x, double x);
/// The ascents of a profile: (x start, x end) of each maximal run of contiguous segments steeper
/// than `min_deg`, in x order.
std::vector<std::pair<double, double>> ascents(const Terrain& t, double min_deg);

}  // namespace hop
