// profile_features.cpp: slope in degrees, ascents and crests of a terrain profile.
#include "profile_features.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "util/units.h"

namespace hop {

double segment_slope_deg(const Segment& s) { return deg_from_rad(std::atan2(s.y1 - s.y0, s.x1 - s.x0)); }

double slope_deg_at(const Terrain& t, double x) {
  // the half-open segment [x0, x1) under x; outside the profile the ground is taken as flat
  for (const Segment& s : t.segments)
    if (s.x0 <= x && x < s.x1) return segment_slope_deg(s);
  return 0.0;
}

double max_ascent_deg(const Terrain& t) {
  double m = -std::numeric_limits<double>::infinity();
  for (const Segment& s : t.segments) m = std::max(m, segment_slope_deg(s));
  return m;
}

std::vector<double> crests(const Terrain& t, double drop_deg) {
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < t.segments.size(); ++i) {
    const double ga = segment_slope_deg(t.segments[i]), gb = segment_slope_deg(t.segments[i + 1]);
    if (ga > 1.0 && ga - gb >= drop_deg) out.push_back(t.segments[i].x1);
  }
  return out;
}

double crest_offset(const std::vector<double>& crest_x, double x) {
  double best = std::numeric_limits<double>::infinity();
  for (double c : crest_x)
    if (std::fabs(x - c) < std::fabs(best)) best = x - c;
  return best;
}

std::vector<std::pair<double, double>> ascents(const Terrain& t, double min_deg) {
  std::vector<std::pair<double, double>> out;
  for (const Segment& s : t.segments) {
    if (segment_slope_deg(s) <= min_deg) continue;
    if (!out.empty() && std::fabs(out.back().second - s.x0) < 1e-9)
      out.back().second = s.x1;
    else
      out.emplace_back(s.x0, s.x1);
  }
  return out;
}

}  // namespace hop
