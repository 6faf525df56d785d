// strobe_svg.cpp: the strobe picture of a run — the outline every strobe period over the ground,
// as in Figure 2 of Nagle (1995).
#include "report/strobe_svg.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "terrain/svg.h"

namespace hop {

std::string strobe_svg(const Terrain& terrain, const std::vector<TraceSample>& trace, double strobe_period_s,
                       const std::string& title) {
  // extent: what the hopper visited, plus a margin
  double x0 = terrain.x_min(), x1 = terrain.x_max(), y0 = 1e300, y1 = -1e300;
  if (!trace.empty()) {
    x0 = 1e300; x1 = -1e300;
    for (const TraceSample& s : trace) {
      x0 = std::min({x0, s.arm[0][0], s.arm[1][0], s.ankle[0]});
      x1 = std::max({x1, s.arm[0][0], s.arm[1][0], s.ankle[0]});
      y1 = std::max({y1, s.arm[0][1], s.arm[1][1], s.pose[0][1]});
    }
    x0 -= 0.5; x1 += 0.5;
  }
  for (const Segment& g : terrain.segments)
    if (g.x1 >= x0 && g.x0 <= x1) { y0 = std::min({y0, g.y0, g.y1}); y1 = std::max({y1, g.y0, g.y1}); }
  if (y0 > y1) { y0 = 0; y1 = 2; }
  y0 -= 0.3; y1 += 0.3;
  const double scale = 120.0;  // px per m
  double W = (x1 - x0) * scale, H = (y1 - y0) * scale + 30;
  // one world-to-picture mapping, equal scales, the title above
  SvgView v;
  v.x_min = x0;
  v.x_max = x1;
  v.y_min = y0;
  v.y_max = y1;
  v.width_px = W;
  v.height_px = (y1 - y0) * scale;
  v.left_px = 0;
  v.top_px = 30;
  auto X = [&](double x) { return v.px(x); };
  auto Y = [&](double y) { return v.py(y); };
  std::ostringstream o;
  char b[256];
  std::snprintf(b, sizeof b,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.1f %.1f\">\n",
                W, H, W, H);
  o << b << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  std::string t = title;
  for (char& c : t) if (c == '<' || c == '>' || c == '&') c = ' ';
  o << "<text x=\"10\" y=\"20\" font-family=\"sans-serif\" font-size=\"14\">" << t << "</text>\n";
  // the ground and obstacles, drawn as in the terrain pictures
  o << terrain_svg_body(terrain, v);
  // the hopper every strobe period
  o << "<g fill=\"none\" stroke-linecap=\"round\">\n";
  double next = trace.empty() ? 0 : trace.front().t;
  for (const TraceSample& s : trace) {
    if (s.t + 1e-9 < next) continue;
    next += strobe_period_s;
    const char* col = s.stance_law ? "#c03020" : "#2050c0";
    std::snprintf(b, sizeof b, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2\"/>\n",
                  X(s.arm[0][0]), Y(s.arm[0][1]), X(s.arm[1][0]), Y(s.arm[1][1]), col);
    o << b;
    std::snprintf(b, sizeof b, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"1.2\"/>\n",
                  X(s.hip[0]), Y(s.hip[1]), X(s.ankle[0]), Y(s.ankle[1]), col);
    o << b;
    o << "<polyline stroke=\"#333\" stroke-width=\"1\" points=\"";
    for (int k = 0; k < s.n_foot_pts; ++k) {
      std::snprintf(b, sizeof b, "%.1f,%.1f ", X(s.foot_pts[k][0]), Y(s.foot_pts[k][1]));
      o << b;
    }
    if (s.n_foot_pts == 4 && s.foot_pts[0][0] != s.foot_pts[3][0]) {
      std::snprintf(b, sizeof b, "%.1f,%.1f", X(s.foot_pts[0][0]), Y(s.foot_pts[0][1]));
      o << b;
    }
    o << "\"/>\n";
  }
  o << "</g>\n</svg>\n";
  return o.str();
}

}  // namespace hop
