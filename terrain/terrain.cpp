// terrain.cpp: queries on the bare profile (binary search on x; no CGAL needed for these).
#include "terrain.h"

#include <algorithm>
#include <cmath>

namespace hop {

int segment_index_at(const Terrain& t, double x) {
  if (t.segments.empty()) return -1;
  // first segment whose x1 is beyond x
  auto it = std::upper_bound(t.segments.begin(), t.segments.end(), x,
                             [](double v, const Segment& s) { return v < s.x1; });
  if (it == t.segments.end()) return static_cast<int>(t.segments.size()) - 1;
  return static_cast<int>(it - t.segments.begin());
}

int segment_index_after(const Terrain& t, int from, double x) {
  if (t.segments.empty()) return -1;
  // the first segment whose x1 is beyond x, as the search's (a NaN walks to the last, as there)
  const int last = static_cast<int>(t.segments.size()) - 1;
  int i = std::max(from, 0);
  while (i < last && !(x < t.segments[static_cast<std::size_t>(i)].x1)) ++i;
  return i;
}

int segment_index_near(const Terrain& t, double x, int* hint) {
  if (!hint) return segment_index_at(t, x);
  if (t.segments.empty()) return -1;
  // back while the segment before also ends beyond x, then on while this one does not: the first
  // segment whose x1 is beyond x, or the last, as the search's (a NaN walks to the last, as there)
  const int last = static_cast<int>(t.segments.size()) - 1;
  int i = std::clamp(*hint, 0, last);
  while (i > 0 && x < t.segments[static_cast<std::size_t>(i - 1)].x1) --i;
  *hint = segment_index_after(t, i, x);
  return *hint;
}

namespace {

// height of segment s's line at x, clamped to its ends
double height_on(const Segment& s, double x) {
  double u = (x - s.x0) / (s.x1 - s.x0);
  u = std::clamp(u, 0.0, 1.0);
  return s.y0 + u * (s.y1 - s.y0);
}

}  // namespace

double ground_height_at(const Terrain& t, double x) { return ground_height_near(t, x, nullptr); }

double ground_height_near(const Terrain& t, double x, int* hint) {
  const int i = segment_index_near(t, x, hint);
  return i < 0 ? 0.0 : height_on(t.segments[static_cast<std::size_t>(i)], x);
}

double ground_slope_at(const Terrain& t, double x) {
  int i = segment_index_at(t, x);
  if (i < 0) return 0.0;
  const Segment& s = t.segments[static_cast<std::size_t>(i)];
  return std::atan2(s.y1 - s.y0, s.x1 - s.x0);
}

double ground_max_height(const Terrain& t, double xa, double xb) { return ground_max_height(t, xa, xb, nullptr); }

double ground_max_height(const Terrain& t, double xa, double xb, int* hint) {
  // xa's segment, then a walk to the segment under xb over the vertices strictly inside (xa, xb):
  // the broad phase and the flight step call this for every part at every step
  int i = segment_index_near(t, xa, hint);
  if (i < 0) return 0.0;
  double top = height_on(t.segments[static_cast<std::size_t>(i)], xa);
  const int last = static_cast<int>(t.segments.size()) - 1;
  while (i < last && t.segments[static_cast<std::size_t>(i)].x1 <= xb) {
    const Segment& s = t.segments[static_cast<std::size_t>(++i)];
    if (s.x0 < xb) top = std::max(top, s.y0);
  }
  return std::max(top, height_on(t.segments[static_cast<std::size_t>(i)], xb));
}

ObstaclePose obstacle_pose_at(const Terrain& terrain, const Obstacle& o, double t) {
  double x = o.x;
  if (o.vx != 0.0 && o.travel > 0.0) {
    // triangle wave: x, x+travel, x, x-travel, x, ... starting towards sign(vx)
    double period = 4.0 * o.travel / std::fabs(o.vx);
    double phase = std::fmod(t, period) / period;  // [0, 1)
    double w = phase < 0.25 ? phase * 4.0 : phase < 0.75 ? 2.0 - phase * 4.0 : phase * 4.0 - 4.0;
    x = o.x + (o.vx > 0 ? 1.0 : -1.0) * o.travel * w;
  }
  // rest on the highest ground under the box footprint
  const double half = 0.5 * o.width;
  return {x, ground_max_height(terrain, x - half, x + half)};
}

}  // namespace hop
