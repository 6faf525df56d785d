// geometry.cpp: the ground silhouette (CGAL Envelope_2 on the exact kernel) and exact validation.
// CGAL stays in here; geometry.h is plain C++.
#include "geometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Envelope_diagram_1.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/envelope_2.h>

namespace hop {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using EPoint = Kernel::Point_2;
using SegTraits = CGAL::Arr_segment_traits_2<Kernel>;
using Traits = CGAL::Arr_curve_data_traits_2<SegTraits, int>;  // data: segment i >= 0, obstacle -1-j
using Curve = Traits::X_monotone_curve_2;
using Diagram = CGAL::Envelope_diagram_1<Traits>;

std::string describe(const char* what, std::size_t i) {
  std::ostringstream s;
  s << what << ' ' << i;
  return s.str();
}

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument(msg); }

/// y of the supporting line of c at exact x.
Kernel::FT y_on(const Curve& c, const Kernel::FT& x) {
  const EPoint &a = c.source(), &b = c.target();
  return a.y() + (x - a.x()) * (b.y() - a.y()) / (b.x() - a.x());
}

}  // namespace

// --- GroundGeometry -----------------------------------------------------------------------------

GroundGeometry::GroundGeometry(const Terrain& t, double time) {
  std::vector<Curve> curves;
  curves.reserve(t.segments.size() + t.obstacles.size());
  for (std::size_t i = 0; i < t.segments.size(); ++i) {
    const Segment& s = t.segments[i];
    curves.emplace_back(SegTraits::X_monotone_curve_2(EPoint(s.x0, s.y0), EPoint(s.x1, s.y1)), static_cast<int>(i));
  }
  for (std::size_t j = 0; j < t.obstacles.size(); ++j) {
    const Obstacle& o = t.obstacles[j];
    ObstaclePose pose = obstacle_pose_at(t, o, time);
    double top = pose.y_bottom + o.height;
    curves.emplace_back(SegTraits::X_monotone_curve_2(EPoint(pose.x - 0.5 * o.width, top),
                                                      EPoint(pose.x + 0.5 * o.width, top)),
                        -1 - static_cast<int>(j));
  }
  if (curves.empty()) return;

  // upper envelope, exact
  Diagram diag;
  CGAL::upper_envelope_x_monotone_2(curves.begin(), curves.end(), diag);

  // walk its bounded edges left to right
  for (Diagram::Edge_const_handle e = diag.leftmost(); e != diag.rightmost();) {
    Diagram::Vertex_const_handle left = e->right();
    e = left->right();
    if (e == diag.rightmost() || e->is_empty()) continue;
    const Curve& c = e->curve();
    const Kernel::FT& xl = left->point().x();
    const Kernel::FT& xr = e->right()->point().x();
    SilhouettePiece p;
    p.x0 = CGAL::to_double(xl);
    p.x1 = CGAL::to_double(xr);
    p.y0 = CGAL::to_double(y_on(c, xl));
    p.y1 = CGAL::to_double(y_on(c, xr));
    int id = c.data();
    if (id >= 0) p.segment = id;
    else p.obstacle = -1 - id;
    if (p.x1 > p.x0) pieces_.push_back(p);
  }
}

int GroundGeometry::piece_index(double x) const {
  if (pieces_.empty()) return -1;
  // last piece starting at or before x
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), x,
                             [](double v, const SilhouettePiece& p) { return v < p.x0; });
  if (it == pieces_.begin()) return 0;
  return static_cast<int>(it - pieces_.begin()) - 1;
}

double GroundGeometry::height_at(double x) const {
  int i = piece_index(x);
  if (i < 0) return 0.0;
  const SilhouettePiece& p = pieces_[static_cast<std::size_t>(i)];
  double u = std::clamp((x - p.x0) / (p.x1 - p.x0), 0.0, 1.0);
  double y = p.y0 + u * (p.y1 - p.y0);
  // at a jump (an obstacle's side) the higher side
  if (x == p.x0 && i > 0) y = std::max(y, pieces_[static_cast<std::size_t>(i) - 1].y1);
  return y;
}

double GroundGeometry::slope_at(double x) const {
  int i = piece_index(x);
  if (i < 0) return 0.0;
  const SilhouettePiece& p = pieces_[static_cast<std::size_t>(i)];
  return std::atan2(p.y1 - p.y0, p.x1 - p.x0);
}

int GroundGeometry::segment_at(double x) const {
  int i = piece_index(x);
  return i < 0 ? -1 : pieces_[static_cast<std::size_t>(i)].segment;
}

int GroundGeometry::obstacle_at(double x) const {
  int i = piece_index(x);
  return i < 0 ? -1 : pieces_[static_cast<std::size_t>(i)].obstacle;
}

// --- exact validation ---------------------------------------------------------------------------

void validate_profile_exact(const Terrain& t) {
  const std::vector<Segment>& seg = t.segments;
  if (seg.empty()) fail("the profile has no segments");
  for (std::size_t i = 0; i < seg.size(); ++i) {
    const Segment& s = seg[i];
    if (!std::isfinite(s.x0) || !std::isfinite(s.y0) || !std::isfinite(s.x1) || !std::isfinite(s.y1))
      fail(describe("non-finite coordinate in segment", i));
  }

  // x-monotone and contiguous, decided on exact points
  std::vector<EPoint> profile;
  profile.reserve(seg.size() + 3);
  profile.emplace_back(seg[0].x0, seg[0].y0);
  Kernel::FT y_low = seg[0].y0;
  for (std::size_t i = 0; i < seg.size(); ++i) {
    EPoint a(seg[i].x0, seg[i].y0), b(seg[i].x1, seg[i].y1);
    if (CGAL::compare_x(a, b) != CGAL::SMALLER) fail(describe("x does not increase in segment", i));
    if (a != profile.back()) fail(describe("gap between segments before segment", i));
    profile.push_back(b);
    y_low = CGAL::min(y_low, b.y());
  }

  // the polygon under the profile (closed 1 m below its lowest point) must be simple
  Kernel::FT floor = y_low - 1;
  CGAL::Polygon_2<Kernel> under(profile.begin(), profile.end());
  under.push_back(EPoint(profile.back().x(), floor));
  under.push_back(EPoint(profile.front().x(), floor));
  if (!under.is_simple()) fail("the polygon under the profile is not simple");

  // obstacles: finite, positive size, swept footprint inside the profile, disjoint, sorted
  Kernel::FT prev_hi = profile.front().x();
  for (std::size_t j = 0; j < t.obstacles.size(); ++j) {
    const Obstacle& o = t.obstacles[j];
    if (!std::isfinite(o.x) || !std::isfinite(o.width) || !std::isfinite(o.height) || !std::isfinite(o.vx) ||
        !std::isfinite(o.travel))
      fail(describe("non-finite value in obstacle", j));
    if (!(o.width > 0) || !(o.height > 0) || o.travel < 0) fail(describe("non-positive size of obstacle", j));
    Kernel::FT half = Kernel::FT(o.width) / 2 + Kernel::FT(o.travel);
    Kernel::FT lo = Kernel::FT(o.x) - half, hi = Kernel::FT(o.x) + half;
    if (lo < profile.front().x() || hi > profile.back().x())
      fail(describe("swept footprint outside the profile for obstacle", j));
    if (j > 0 && lo < prev_hi) fail(describe("swept footprint overlaps the previous one for obstacle", j));
    prev_hi = hi;
  }
}

}  // namespace hop
