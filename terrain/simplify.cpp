// simplify.cpp: profile simplification with a true vertical error bound, done together with the
// obstacles in one constrained triangulation (CGAL Polyline_simplification_2). CGAL stays in here.
#include <algorithm>
#include <cmath>
#include <vector>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyline_simplification_2/Stop_above_cost_threshold.h>
#include <CGAL/Polyline_simplification_2/simplify.h>

#include "geometry.h"

namespace hop {

namespace {

namespace PS = CGAL::Polyline_simplification_2;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using Vb = PS::Vertex_base_2<K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Ct = CGAL::Constrained_triangulation_plus_2<Cdt>;

/// Cost of removing a vertex: the largest squared *vertical* distance from any original point
/// between its neighbours to the chord joining them (the library's costs are perpendicular).
struct VerticalSquaredCost {
  template <class CDT>
  boost::optional<typename CDT::Geom_traits::FT> operator()(
      const CGAL::Constrained_triangulation_plus_2<CDT>& ct,
      typename CGAL::Constrained_triangulation_plus_2<CDT>::Vertices_in_constraint_iterator q) const {
    using Pct = CGAL::Constrained_triangulation_plus_2<CDT>;
    typename Pct::Vertices_in_constraint_iterator p = q, r = q;
    --p;  // (std::prev loops forever on this iterator)
    ++r;
    const Point& a = (*p)->point();
    const Point& b = (*r)->point();
    double dx = b.x() - a.x();
    if (!(dx > 0)) return boost::none;  // never make a non-monotone chord
    double slope = (b.y() - a.y()) / dx;
    double worst = 0;
    typename Pct::Points_in_constraint_iterator pp(p), rr(r);
    for (++pp; pp != rr; ++pp) {
      double d = pp->y() - (a.y() + (pp->x() - a.x()) * slope);
      worst = std::max(worst, d * d);
    }
    return worst;
  }
};

bool same_material(const Material& a, const Material& b) {
  return a.mu_s == b.mu_s && a.mu_k == b.mu_k && a.restitution == b.restitution && a.stiffness == b.stiffness &&
         a.damping == b.damping;
}

/// A run of ground segments [first, last] simplified as one constraint (or kept as is).
struct GroundRun {
  std::size_t first = 0, last = 0;
  bool keep = false;  ///< under an obstacle's swept footprint: never simplified
};

}  // namespace

std::vector<Segment> simplify_profile(const Terrain& t, double tolerance, const std::vector<double>& keep_x) {
  const std::vector<Segment>& seg = t.segments;
  if (seg.size() < 2 || !(tolerance > 0)) return seg;

  // segments under some obstacle's swept footprint are kept exactly
  std::vector<char> protect(seg.size(), 0);
  for (const Obstacle& o : t.obstacles) {
    double lo = o.x - 0.5 * o.width - o.travel, hi = o.x + 0.5 * o.width + o.travel;
    for (std::size_t i = 0; i < seg.size(); ++i)
      if (seg[i].x1 > lo && seg[i].x0 < hi) protect[i] = 1;
  }

  // vertices to keep: a run ends there
  std::vector<char> cut(seg.size(), 0);  // cut[i]: a run ends at seg[i].x0
  for (double x : keep_x)
    for (std::size_t i = 1; i < seg.size(); ++i)
      if (seg[i].x0 == x) cut[i] = 1;

  // runs of equal material and equal protection: each becomes one polyline constraint
  std::vector<GroundRun> runs;
  for (std::size_t i = 0; i < seg.size(); ++i) {
    if (!runs.empty() && !cut[i] && !protect[i] && !protect[runs.back().last] &&
        same_material(seg[i].material, seg[runs.back().last].material))
      runs.back().last = i;
    else
      runs.push_back({i, i, protect[i] != 0});
  }

  // one triangulation: ground runs and obstacle boxes (conservatively widened to ground vertices)
  Ct ct;
  std::vector<Ct::Constraint_id> ids;
  ids.reserve(runs.size());
  std::vector<Point> pts;
  for (const GroundRun& r : runs) {
    pts.clear();
    pts.emplace_back(seg[r.first].x0, seg[r.first].y0);
    for (std::size_t i = r.first; i <= r.last; ++i) pts.emplace_back(seg[i].x1, seg[i].y1);
    ids.push_back(ct.insert_constraint(pts.begin(), pts.end()));
  }
  for (const Obstacle& o : t.obstacles) {
    double lo = o.x - 0.5 * o.width - o.travel, hi = o.x + 0.5 * o.width + o.travel;
    std::size_t a = seg.size(), b = 0;
    for (std::size_t i = 0; i < seg.size(); ++i)
      if (seg[i].x1 > lo && seg[i].x0 < hi) a = std::min(a, i), b = std::max(b, i);
    if (a == seg.size()) continue;
    double bottom = seg[a].y0;
    for (std::size_t i = a; i <= b; ++i) bottom = std::max(bottom, seg[i].y1);
    double xl = seg[a].x0, xr = seg[b].x1, top = bottom + o.height;
    Point box[] = {Point(xl, bottom), Point(xr, bottom), Point(xr, top), Point(xl, top)};
    ct.insert_constraint(std::begin(box), std::end(box), true);
  }

  // simplify the free runs only
  PS::Stop_above_cost_threshold stop(tolerance * tolerance);
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (!runs[k].keep && runs[k].last > runs[k].first) PS::simplify(ct, ids[k], VerticalSquaredCost(), stop, false);

  // read the runs back in order
  std::vector<Segment> out;
  out.reserve(seg.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Material& m = seg[runs[k].first].material;
    pts.clear();
    for (auto it = ct.vertices_in_constraint_begin(ids[k]); it != ct.vertices_in_constraint_end(ids[k]); ++it)
      pts.push_back((*it)->point());
    if (pts.size() >= 2 && pts.front().x() > pts.back().x()) std::reverse(pts.begin(), pts.end());
    for (std::size_t i = 1; i < pts.size(); ++i) {
      Segment s;
      s.x0 = pts[i - 1].x();
      s.y0 = pts[i - 1].y();
      s.x1 = pts[i].x();
      s.y1 = pts[i].y();
      s.material = m;
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace hop
