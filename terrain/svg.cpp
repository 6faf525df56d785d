// svg.cpp: terrain pictures (plain text SVG, fixed precision, no external resources).
#include "svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace hop {

namespace {

std::string f2(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

/// A tick label with as many decimals as the tick step needs; never "-0".
std::string tick_label(double v, double step) {
  int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::fabs(v) < 0.5 * step) v = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// Friction colour: mu_s 0 (icy blue) .. 1 and above (clay brown).
std::string friction_colour(double mu_s) {
  double u = std::clamp(mu_s, 0.0, 1.0);
  int r = static_cast<int>(std::lround(70 + u * (150 - 70)));
  int g = static_cast<int>(std::lround(150 + u * (95 - 150)));
  int b = static_cast<int>(std::lround(230 + u * (40 - 230)));
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r, g, b);
  return buf;
}

/// A "nice" tick step (1, 2 or 5 times a power of ten) for a range, about n ticks.
double tick_step(double range, int n) {
  double raw = range / n;
  double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

/// A <line> from (x1, y1) to (x2, y2), pixels; `style` holds its other attributes.
std::string svg_line(double x1, double y1, double x2, double y2, const std::string& style) {
  return "<line x1=\"" + f2(x1) + "\" y1=\"" + f2(y1) + "\" x2=\"" + f2(x2) + "\" y2=\"" + f2(y2) + "\" " +
         style + "/>";
}

/// A <text> at (x, y), pixels; `attrs` (may be empty) holds its other attributes.
std::string svg_text(double x, double y, const std::string& attrs, const std::string& content) {
  return "<text x=\"" + f2(x) + "\" y=\"" + f2(y) + "\"" + (attrs.empty() ? "" : " " + attrs) + ">" + content +
         "</text>";
}

}  // namespace

std::string svg_axes_metres(const SvgView& v) {
  const double xb = v.py(v.y_min), xl = v.px(v.x_min);
  std::string s = "<g class=\"axes\">\n" + svg_line(xl, xb, v.px(v.x_max), xb, "stroke=\"black\"") + "\n";
  s += svg_line(xl, xb, xl, v.py(v.y_max), "stroke=\"black\"") + "\n";
  // x ticks
  const double dx = tick_step(v.x_max - v.x_min, 10);
  for (double x = std::ceil(v.x_min / dx) * dx; x <= v.x_max + 1e-9; x += dx)
    s += svg_line(v.px(x), xb, v.px(x), xb + 4, "stroke=\"black\"") +
         svg_text(v.px(x), xb + 16, "text-anchor=\"middle\"", tick_label(x, dx)) + "\n";
  // y ticks
  const double dy = tick_step(v.y_max - v.y_min, 5);
  for (double y = std::ceil(v.y_min / dy) * dy; y <= v.y_max + 1e-9; y += dy)
    s += svg_line(xl - 4, v.py(y), xl, v.py(y), "stroke=\"black\"") +
         svg_text(xl - 6, v.py(y) + 4, "text-anchor=\"end\"", tick_label(y, dy)) + "\n";
  // axis names
  s += svg_text(v.px(0.5 * (v.x_min + v.x_max)), xb + 32, "text-anchor=\"middle\"", "x (m)") + "\n";
  s += "<text x=\"12\" y=\"" + f2(v.py(0.5 * (v.y_min + v.y_max))) + "\" transform=\"rotate(-90 12 " +
       f2(v.py(0.5 * (v.y_min + v.y_max))) + ")\" text-anchor=\"middle\">y (m)</text>\n";
  return s + "</g>\n";
}

double vertical_exaggeration(const SvgView& v) {
  return (v.height_px / (v.y_max - v.y_min)) / (v.width_px / (v.x_max - v.x_min));
}

namespace {

/// The obstacle symbols, under the left end of the x axis: a box, and (when the terrain has one)
/// a moving box with the bar of its range of motion; "" without obstacles.
std::string obstacle_legend(const Terrain& t, const SvgView& v) {
  if (t.obstacles.empty()) return "";
  bool any_moving = false;
  for (const Obstacle& o : t.obstacles) any_moving = any_moving || (o.vx != 0 && o.travel > 0);
  const double lx = v.px(v.x_min), ly = v.py(v.y_min) + 44;
  std::string s = "<g class=\"obstacle-legend\">\n";
  s += "<rect x=\"" + f2(lx) + "\" y=\"" + f2(ly - 5) + "\" width=\"14\" height=\"10\" fill=\"#7a5230\" "
       "stroke=\"#3b2410\"/>" + svg_text(lx + 18, ly + 4, "", "obstacle") + "\n";
  if (any_moving) {
    const double mx = lx + 90;
    s += "<rect x=\"" + f2(mx + 10) + "\" y=\"" + f2(ly - 5) + "\" width=\"14\" height=\"10\" fill=\"#7a5230\" "
         "stroke=\"#3b2410\" stroke-dasharray=\"3,2\" fill-opacity=\"0.6\"/>" +
         svg_line(mx, ly - 9, mx + 34, ly - 9, "stroke=\"#3b2410\" stroke-width=\"1\"") +
         svg_text(mx + 40, ly + 4, "",
                  "moving obstacle, drawn where it is at t = 0 s; the bar above it spans its range of motion "
                  "(x \xC2\xB1 travel)") +
         "\n";
  }
  return s + "</g>\n";
}

/// The friction colour legend, mu_s 0 .. 1+, under the right end of the x axis.
std::string friction_legend(const SvgView& v) {
  const double lx = v.px(v.x_max) - 330, ly = v.py(v.y_min) + 44;
  std::string s = svg_text(lx - 6, ly + 4, "text-anchor=\"end\"", "mu_s") + "\n";
  for (int i = 0; i <= 5; ++i) {
    double mu = 0.2 * i;
    s += "<rect x=\"" + f2(lx + 55 * i) + "\" y=\"" + f2(ly - 4) + "\" width=\"18\" height=\"8\" fill=\"" +
         friction_colour(mu) + "\"/>" + svg_text(lx + 55 * i + 22, ly + 4, "", tick_label(mu, 0.1) + (i == 5 ? "+" : "")) +
         "\n";
  }
  return s;
}

}  // namespace

SvgView terrain_view(const Terrain& t, double width_px, double height_px) {
  SvgView v;
  v.width_px = width_px;
  v.height_px = height_px;
  v.x_min = t.x_min();
  v.x_max = t.x_max() > t.x_min() ? t.x_max() : t.x_min() + 1;
  double lo = 0, hi = 0;
  if (!t.segments.empty()) lo = hi = t.segments.front().y0;
  for (const Segment& s : t.segments) lo = std::min({lo, s.y0, s.y1}), hi = std::max({hi, s.y0, s.y1});
  for (const Obstacle& o : t.obstacles) hi = std::max(hi, ground_height_at(t, o.x) + o.height);
  double pad = std::max(0.1, 0.15 * (hi - lo));
  v.y_min = lo - pad;
  v.y_max = hi + pad;
  return v;
}

std::string terrain_svg_body(const Terrain& t, const SvgView& v) {
  std::string s;
  // ground fill under the profile
  if (!t.segments.empty()) {
    s += "<path fill=\"#eee6d8\" stroke=\"none\" d=\"M" + f2(v.px(t.x_min())) + "," + f2(v.py(v.y_min));
    for (const Segment& g : t.segments) s += " L" + f2(v.px(g.x0)) + "," + f2(v.py(g.y0));
    s += " L" + f2(v.px(t.x_max())) + "," + f2(v.py(t.segments.back().y1));
    s += " L" + f2(v.px(t.x_max())) + "," + f2(v.py(v.y_min)) + " Z\"/>\n";
  }
  // segments coloured by static friction
  for (const Segment& g : t.segments)
    s += svg_line(v.px(g.x0), v.py(g.y0), v.px(g.x1), v.py(g.y1),
                  "stroke=\"" + friction_colour(g.material.mu_s) + "\" stroke-width=\"3\"") + "\n";
  // obstacles at t = 0; moving ones dashed with their range of motion
  for (const Obstacle& o : t.obstacles) {
    ObstaclePose pose = obstacle_pose_at(t, o, 0.0);
    double x0 = pose.x - 0.5 * o.width, y1 = pose.y_bottom + o.height;
    bool moving = o.vx != 0 && o.travel > 0;
    s += "<rect x=\"" + f2(v.px(x0)) + "\" y=\"" + f2(v.py(y1)) + "\" width=\"" +
         f2(std::max(1.0, v.px(x0 + o.width) - v.px(x0))) + "\" height=\"" +
         f2(std::max(1.0, v.py(pose.y_bottom) - v.py(y1))) + "\" fill=\"#7a5230\" stroke=\"#3b2410\"" +
         (moving ? " stroke-dasharray=\"3,2\" fill-opacity=\"0.6\"" : "") + "/>\n";
    if (moving)
      s += svg_line(v.px(o.x - o.travel), v.py(y1) - 4, v.px(o.x + o.travel), v.py(y1) - 4,
                    "stroke=\"#3b2410\" stroke-width=\"1\"") + "\n";
  }
  return s;
}

std::string terrain_svg(const Terrain& t) {
  SvgView v = terrain_view(t);
  double W = v.left_px + v.width_px + 20, H = v.top_px + v.height_px + 60;
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + f2(W) + "\" height=\"" + f2(H) +
                  "\" viewBox=\"0 0 " + f2(W) + " " + f2(H) + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  // the factor: two decimals below 1, one below 10, a whole number from 10 on
  const double ex = vertical_exaggeration(v);
  char factor[64];
  std::snprintf(factor, sizeof factor, ex < 1 ? "%.2f" : ex < 10 ? "%.1f" : "%.0f", ex);
  const std::string scale = ex > 1.05 ? std::string("vertical scale exaggerated ") + factor + "\xC3\x97"
                            : ex < 0.95 ? std::string("vertical scale compressed ") + factor + "\xC3\x97"
                                        : std::string("true scale");
  s += "<text x=\"" + f2(v.left_px) + "\" y=\"14\">terrain " + std::to_string(t.index) + " (" + t.terrain_class +
       "), " + scale + " (1 m up is drawn " + factor + " times as long as 1 m across)</text>\n";
  s += terrain_svg_body(t, v);
  s += svg_axes_metres(v);
  s += obstacle_legend(t, v);
  s += friction_legend(v);
  s += "</svg>\n";
  return s;
}

}  // namespace hop
