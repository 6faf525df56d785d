// strobe_svg.cpp: the strobe picture of a run — the outline every strobe period over the ground,
// as in Figure 2 of Nagle (1995), with axes, legend, time span and the fall.
#include "report/strobe_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "terrain/svg.h"

namespace hop {

namespace {

constexpr const char* kStanceColour = "#c03020";
constexpr const char* kFlightColour = "#2050c0";
constexpr double kScale = 120.0;     // px per m, both directions
constexpr double kMinWidthPx = 640;  // room for the legend line
constexpr double kLeftPx = 56, kTopPx = 62, kBottomPx = 46, kRightPx = 12;

// text made safe for SVG character data
std::string xml_text(std::string t) {
  std::string o;
  for (char c : t) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

std::string fixed(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

// the legend line: stance and flight colours, and the fall marker when there is one
std::string legend(double x, double y, bool fall) {
  std::string s = "<g class=\"legend\">\n";
  auto item = [&](const char* colour, const char* text) {
    s += "<line x1=\"" + fixed(x, 1) + "\" y1=\"" + fixed(y - 4, 1) + "\" x2=\"" + fixed(x + 18, 1) + "\" y2=\"" +
         fixed(y - 4, 1) + "\" stroke=\"" + colour + "\" stroke-width=\"3\"/>";
    s += "<text x=\"" + fixed(x + 22, 1) + "\" y=\"" + fixed(y, 1) + "\">" + text + "</text>\n";
    x += 34 + 6.5 * static_cast<double>(std::string(text).size());
  };
  item(kStanceColour, "stance (stance law in force)");
  item(kFlightColour, "flight");
  if (fall) {
    s += "<path d=\"M" + fixed(x + 4, 1) + "," + fixed(y - 9, 1) + " l10,10 m0,-10 l-10,10\" stroke=\"black\" "
         "stroke-width=\"2\"/><text x=\"" + fixed(x + 20, 1) + "\" y=\"" + fixed(y, 1) + "\">fall</text>\n";
  }
  return s + "</g>\n";
}

// the picture's world-to-pixel mapping: what the hopper visited plus a margin, at least the legend's
// width, equal scales
SvgView strobe_view(const Terrain& terrain, const std::vector<TraceSample>& trace) {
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
  if ((x1 - x0) * kScale < kMinWidthPx) x1 = x0 + kMinWidthPx / kScale;
  for (const Segment& g : terrain.segments)
    if (g.x1 >= x0 && g.x0 <= x1) { y0 = std::min({y0, g.y0, g.y1}); y1 = std::max({y1, g.y0, g.y1}); }
  if (y0 > y1) { y0 = 0; y1 = 2; }
  y0 -= 0.3; y1 += 0.3;
  SvgView v;
  v.x_min = x0;
  v.x_max = x1;
  v.y_min = y0;
  v.y_max = y1;
  v.width_px = (x1 - x0) * kScale;
  v.height_px = (y1 - y0) * kScale;
  v.left_px = kLeftPx;
  v.top_px = kTopPx;
  return v;
}

// the hopper every strobe period: balance arm, leg, and the foot's outline
std::string strobe_outlines(const std::vector<TraceSample>& trace, double strobe_period_s, const SvgView& v) {
  auto X = [&](double x) { return v.px(x); };
  auto Y = [&](double y) { return v.py(y); };
  std::ostringstream o;
  char b[256];
  o << "<g fill=\"none\" stroke-linecap=\"round\">\n";
  double next = trace.empty() ? 0 : trace.front().t;
  for (const TraceSample& s : trace) {
    if (s.t + 1e-9 < next) continue;
    next += strobe_period_s;
    const char* col = s.stance_law ? kStanceColour : kFlightColour;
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
  o << "</g>\n";
  return o.str();
}

// the fall: a cross on the ground under the hip's x at the fall, a dashed line up, cause and time
// (a fall outside the drawn x range: the label alone, at that edge)
std::string fall_mark(const Terrain& terrain, const StrobeEnd& end, const SvgView& v) {
  char b[256];
  std::ostringstream o;
  const double fx = std::clamp(end.x_m, v.x_min, v.x_max), gy = v.py(ground_height_at(terrain, fx));
  const bool inside = fx == end.x_m;
  const std::string what = (end.outcome == "sim_error" ? std::string("sim_error")
                                                       : "fall (" + (end.cause.empty() ? end.outcome : end.cause) + ")") +
                           (std::isfinite(end.t_s) ? " at t = " + fixed(end.t_s, 2) + " s" : "") +
                           ", x = " + fixed(end.x_m, 2) + " m" + (inside ? "" : " (outside the picture)");
  const bool right = v.px(fx) > kLeftPx + 0.6 * v.width_px;  // the label on the side with room
  o << "<g class=\"fall\">\n";
  if (inside) {
    std::snprintf(b, sizeof b,
                  "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\" stroke-dasharray=\"4,3\"/>\n",
                  v.px(fx), gy, v.px(fx), kTopPx);
    o << b;
    std::snprintf(b, sizeof b, "<path d=\"M%.1f,%.1f l12,12 m0,-12 l-12,12\" stroke=\"black\" stroke-width=\"2.5\"/>\n",
                  v.px(fx) - 6, gy - 6);
    o << b;
  }
  std::snprintf(b, sizeof b, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\" font-weight=\"bold\">",
                v.px(fx) + (right ? -6 : 6), kTopPx + 12, right ? "end" : "start");
  o << b << xml_text(what) << "</text>\n</g>\n";
  return o.str();
}

}  // namespace

StrobeEnd strobe_end_of(const RunRow& r) {
  StrobeEnd e;
  e.outcome = to_string(r.outcome);
  e.cause = to_string(r.fall_cause);
  e.t_s = r.fall_time_s;
  e.x_m = r.fall_x_m;
  return e;
}

std::string strobe_svg(const Terrain& terrain, const std::vector<TraceSample>& trace, double strobe_period_s,
                       const std::string& title, const StrobeEnd& end) {
  // one world-to-picture mapping, equal scales; title, time span and legend above, axes below
  const SvgView v = strobe_view(terrain, trace);
  const double W = kLeftPx + v.width_px + kRightPx, H = kTopPx + v.height_px + kBottomPx;
  std::ostringstream o;
  char b[256];
  std::snprintf(b, sizeof b,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.1f %.1f\" "
                "font-family=\"sans-serif\" font-size=\"11\">\n",
                W, H, W, H);
  o << b << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"10\" y=\"18\" font-size=\"14\">" << xml_text(title) << "</text>\n";
  // the time span drawn and the strobe period
  std::string span = "no trace samples";
  if (!trace.empty())
    span = "t = " + fixed(trace.front().t, 2) + " s to " + fixed(trace.back().t, 2) + " s, the outline every " +
           fixed(strobe_period_s * 1000.0, 0) + " ms; equal scales, x and y in m";
  o << "<text class=\"time-span\" x=\"10\" y=\"36\">" << xml_text(span) << "</text>\n";
  const bool fall_known = end.outcome != "" && end.outcome != "completed" && std::isfinite(end.x_m);
  o << legend(10, 54, fall_known);
  // the drawing area: a nested <svg> with the same coordinates clips what lies beyond it (the
  // ground before x0 and after x1); the ground and obstacles as in the terrain pictures
  std::snprintf(b, sizeof b,
                "<svg x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" viewBox=\"%.1f %.1f %.1f %.1f\">\n", kLeftPx,
                kTopPx, v.width_px, v.height_px, kLeftPx, kTopPx, v.width_px, v.height_px);
  o << b << terrain_svg_body(terrain, v);
  o << strobe_outlines(trace, strobe_period_s, v) << "</svg>\n";
  o << svg_axes_metres(v);
  if (fall_known) o << fall_mark(terrain, end, v);
  o << "</svg>\n";
  return o.str();
}

}  // namespace hop
