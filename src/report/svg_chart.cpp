// svg_chart.cpp: the SVG chart builder of report.html.
#include "report/svg_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "util/foot.h"

namespace hop {

std::string html_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string fmt_fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "\xE2\x80\x93";  // en dash
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::max(0, decimals), v);
  std::string s = buf;
  // "-0", "-0.00" -> "0", "0.00"
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string fmt_sig(double v, int digits) {
  if (!std::isfinite(v)) return "\xE2\x80\x93";
  if (v == 0) return "0";
  double a = std::fabs(v);
  if (a < 1e-4 || a >= 1e6) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
  }
  int mag = static_cast<int>(std::floor(std::log10(a)));
  return fmt_fixed(v, std::max(0, digits - 1 - mag));
}

namespace {

std::vector<double> ticks_at_target(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo < 1e-12) {
    ticks.push_back(lo);
    return ticks;
  }
  // step of 1, 2 or 5 times a power of ten, closest to range / target
  double raw = (hi - lo) / std::max(1, target);
  double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * p;
    if (step >= raw) break;
  }
  double first = std::ceil(lo / step - 1e-9) * step;
  for (double t = first; t <= hi + step * 1e-9; t += step) {
    double r = std::round(t / step) * step;  // no accumulated drift
    ticks.push_back(std::fabs(r) < step * 1e-9 ? 0.0 : r);
    if (ticks.size() > 100) break;
  }
  return ticks;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  // a step of 5 can leave a single tick inside a narrow range: ask for more until there are 3
  std::vector<double> ticks = ticks_at_target(lo, hi, target);
  for (int t = target * 2; ticks.size() < 3 && hi - lo > 1e-12 && t <= 64; t *= 2) ticks = ticks_at_target(lo, hi, t);
  return ticks;
}

std::vector<double> covering_ticks(double lo, double hi, int target) {
  std::vector<double> t = nice_ticks(lo, hi, target);
  if (t.size() < 2) return t;
  double step = t[1] - t[0];
  if (t.front() > lo + step * 1e-9) t.insert(t.begin(), t.front() - step);
  if (t.back() < hi - step * 1e-9) t.push_back(t.back() + step);
  return t;
}

int tick_decimals(const std::vector<double>& ticks) {
  if (ticks.size() < 2) return 2;
  double step = std::fabs(ticks[1] - ticks[0]);
  if (step <= 0) return 2;
  int d = static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return std::clamp(d, 0, 6);
}

std::string foot_colour(const std::string& foot) {
  Foot f;
  return parse_foot(foot, &f) ? foot_info(f).colour : "#777777";
}

std::string foot_tint(const std::string& foot) {
  Foot f;
  return parse_foot(foot, &f) ? foot_info(f).tint : "#E4E4E4";
}

namespace {

std::string num(double v) { return fmt_fixed(v, 1); }

std::string pattern_id(const BarStyle& s) {
  return "pat-" + s.foot + "-" + std::to_string(s.variant % 4);
}

}  // namespace

SvgChart::SvgChart(std::string id, double width, double height, double left, double right, double top,
                   double bottom)
    : id_(std::move(id)), width_(width), height_(height), left_(left), right_(right), top_(top),
      bottom_(bottom) {}

void SvgChart::set_x(double lo, double hi) {
  if (!(hi > lo)) {
    lo -= 0.5;
    hi = lo + 1.0;
  }
  x_lo_ = lo;
  x_hi_ = hi;
}

void SvgChart::set_y(double lo, double hi) {
  if (!(hi > lo)) {
    lo -= 0.5;
    hi = lo + 1.0;
  }
  y_lo_ = lo;
  y_hi_ = hi;
}

double SvgChart::px(double x) const {
  return left_ + (x - x_lo_) / (x_hi_ - x_lo_) * (plot_right() - left_);
}

double SvgChart::py(double y) const {
  return plot_bottom() - (y - y_lo_) / (y_hi_ - y_lo_) * (plot_bottom() - top_);
}

void SvgChart::title(const std::string& s) {
  text((left_ + plot_right()) / 2, 20, s, "middle", 15, "font-weight=\"600\"");
}

void SvgChart::x_axis(const std::string& label, const std::vector<double>& ticks, bool grid,
                      const std::string& suffix) {
  int dec = tick_decimals(ticks);
  double yb = plot_bottom();
  body_ += "<g class=\"axis x\">";
  body_ += "<line x1=\"" + num(left_) + "\" y1=\"" + num(yb) + "\" x2=\"" + num(plot_right()) + "\" y2=\"" +
           num(yb) + "\" stroke=\"#333\"/>";
  for (double t : ticks) {
    double x = px(t);
    if (x < left_ - 0.5 || x > plot_right() + 0.5) continue;
    if (grid)
      body_ += "<line x1=\"" + num(x) + "\" y1=\"" + num(top_) + "\" x2=\"" + num(x) + "\" y2=\"" + num(yb) +
               "\" stroke=\"#e3e3e3\"/>";
    body_ += "<line x1=\"" + num(x) + "\" y1=\"" + num(yb) + "\" x2=\"" + num(x) + "\" y2=\"" + num(yb + 5) +
             "\" stroke=\"#333\"/>";
    text(x, yb + 18, fmt_fixed(t, dec) + suffix, "middle", 11);
  }
  body_ += "</g>";
  x_label(label);
}

void SvgChart::x_label(const std::string& label) {
  text((left_ + plot_right()) / 2, height_ - 10, label, "middle", 12);
}

void SvgChart::y_axis(const std::string& label, const std::vector<double>& ticks, bool grid, double scale,
                      const std::string& suffix) {
  std::vector<double> shown;
  for (double t : ticks) shown.push_back(t * scale);
  int dec = tick_decimals(shown);
  body_ += "<g class=\"axis y\">";
  body_ += "<line x1=\"" + num(left_) + "\" y1=\"" + num(top_) + "\" x2=\"" + num(left_) + "\" y2=\"" +
           num(plot_bottom()) + "\" stroke=\"#333\"/>";
  for (double t : ticks) {
    double y = py(t);
    if (y < top_ - 0.5 || y > plot_bottom() + 0.5) continue;
    if (grid)
      body_ += "<line x1=\"" + num(left_) + "\" y1=\"" + num(y) + "\" x2=\"" + num(plot_right()) + "\" y2=\"" +
               num(y) + "\" stroke=\"#e3e3e3\"/>";
    body_ += "<line x1=\"" + num(left_ - 5) + "\" y1=\"" + num(y) + "\" x2=\"" + num(left_) + "\" y2=\"" +
             num(y) + "\" stroke=\"#333\"/>";
    text(left_ - 8, y + 4, fmt_fixed(t * scale, dec) + suffix, "end", 11);
  }
  body_ += "</g>";
  // rotated label at the left edge
  double cy = (top_ + plot_bottom()) / 2;
  text(14, cy, label, "middle", 12, "transform=\"rotate(-90 14 " + num(cy) + ")\"");
}

void SvgChart::x_categories(const std::vector<std::pair<double, std::string>>& labels, bool rotate) {
  double yb = plot_bottom();
  for (const auto& [x, s] : labels) {
    double vx = px(x);
    if (rotate)
      text(vx, yb + 14, s, "end", 11, "transform=\"rotate(-35 " + num(vx) + " " + num(yb + 14) + ")\"");
    else
      text(vx, yb + 18, s, "middle", 12);
  }
}

void SvgChart::use_pattern(const BarStyle& s) {
  std::string id = pattern_id(s);
  if (std::find(patterns_.begin(), patterns_.end(), id) != patterns_.end()) return;
  patterns_.push_back(id);
  std::string c = foot_colour(s.foot);
  std::string full = id_ + "-" + id;
  std::string head = "<pattern id=\"" + full + "\" patternUnits=\"userSpaceOnUse\" width=\"6\" height=\"6\"";
  switch (s.variant % 4) {
    case 1:  // hatched
      defs_ += head + " patternTransform=\"rotate(45)\"><rect width=\"6\" height=\"6\" fill=\"#fff\"/>"
               "<rect width=\"3\" height=\"6\" fill=\"" + c + "\"/></pattern>";
      break;
    case 2:  // dotted
      defs_ += head + "><rect width=\"6\" height=\"6\" fill=\"#fff\"/><circle cx=\"3\" cy=\"3\" r=\"1.8\" fill=\"" +
               c + "\"/></pattern>";
      break;
    case 3:  // cross-hatched
      defs_ += head + "><rect width=\"6\" height=\"6\" fill=\"#fff\"/><path d=\"M0 0L6 6M6 0L0 6\" stroke=\"" + c +
               "\" stroke-width=\"1.4\"/></pattern>";
      break;
    default: break;
  }
}

std::string SvgChart::fill_of(const BarStyle& s) {
  if (s.variant % 4 == 0) return foot_colour(s.foot);
  use_pattern(s);
  return "url(#" + id_ + "-" + pattern_id(s) + ")";
}

void SvgChart::bar(double x_centre, double width_px, double base, double value, const BarStyle& style,
                   const std::string& tooltip) {
  if (!std::isfinite(value)) return;
  double x = px(x_centre) - width_px / 2;
  double y0 = py(base), y1 = py(value);
  double top = std::min(y0, y1), h = std::max(std::fabs(y0 - y1), 0.0);
  body_ += "<rect x=\"" + num(x) + "\" y=\"" + num(top) + "\" width=\"" + num(width_px) + "\" height=\"" +
           num(h) + "\" fill=\"" + fill_of(style) + "\" stroke=\"" + foot_colour(style.foot) +
           "\" stroke-width=\"1\"><title>" + html_escape(tooltip) + "</title></rect>";
  // a zero-height bar still shows where it is: a short line in the foot's colour
  if (h < 2)
    body_ += "<line x1=\"" + num(x) + "\" y1=\"" + num(y0 - 1) + "\" x2=\"" + num(x + width_px) + "\" y2=\"" +
             num(y0 - 1) + "\" stroke=\"" + foot_colour(style.foot) + "\" stroke-width=\"3\"/>";
}

void SvgChart::whisker(double x, double lo, double hi, double cap_px, const std::string& colour) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return;
  double vx = px(x), a = py(lo), b = py(hi);
  std::string c = "stroke=\"" + colour + "\" stroke-width=\"1.5\"";
  body_ += "<g class=\"whisker\"><line x1=\"" + num(vx) + "\" y1=\"" + num(a) + "\" x2=\"" + num(vx) +
           "\" y2=\"" + num(b) + "\" " + c + "/>";
  for (double y : {a, b})
    body_ += "<line x1=\"" + num(vx - cap_px / 2) + "\" y1=\"" + num(y) + "\" x2=\"" + num(vx + cap_px / 2) +
             "\" y2=\"" + num(y) + "\" " + c + "/>";
  body_ += "</g>";
}

std::string SvgChart::marker_svg(double cx, double cy, Marker m, const std::string& colour, double s,
                                 double opacity) const {
  std::string style = " fill=\"" + colour + "\" fill-opacity=\"" + fmt_fixed(opacity, 2) +
                      "\" stroke=\"#222\" stroke-width=\"0.6\"";
  double h = s / 2;
  switch (m) {
    case Marker::square:
      return "<rect x=\"" + num(cx - h) + "\" y=\"" + num(cy - h) + "\" width=\"" + num(s) + "\" height=\"" +
             num(s) + "\"" + style;
    case Marker::triangle:
      return "<path d=\"M" + num(cx) + " " + num(cy - h * 1.15) + "L" + num(cx + h * 1.1) + " " +
             num(cy + h * 0.85) + "L" + num(cx - h * 1.1) + " " + num(cy + h * 0.85) + "Z\"" + style;
    case Marker::diamond:
      return "<path d=\"M" + num(cx) + " " + num(cy - h * 1.3) + "L" + num(cx + h * 1.1) + " " + num(cy) + "L" +
             num(cx) + " " + num(cy + h * 1.3) + "L" + num(cx - h * 1.1) + " " + num(cy) + "Z\"" + style;
    case Marker::cross:
      return "<path d=\"M" + num(cx - h) + " " + num(cy - h) + "L" + num(cx + h) + " " + num(cy + h) + "M" +
             num(cx + h) + " " + num(cy - h) + "L" + num(cx - h) + " " + num(cy + h) + "\" fill=\"none\" stroke=\"" +
             colour + "\" stroke-width=\"2\"";
    default:
      return "<circle cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\" r=\"" + num(h) + "\"" + style;
  }
}

void SvgChart::point(double x, double y, Marker m, const std::string& colour, double size_px,
                     const std::string& tooltip, double opacity) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  body_ += marker_svg(px(x), py(y), m, colour, size_px, opacity);
  body_ += tooltip.empty() ? "/>" : "><title>" + html_escape(tooltip) + "</title>" +
                                        (m == Marker::square ? "</rect>"
                                         : m == Marker::circle ? "</circle>"
                                                               : "</path>");
}

void SvgChart::polyline(const std::vector<std::pair<double, double>>& pts, const std::string& colour,
                        double width_px, bool dashed, double opacity) {
  std::string d;
  for (const auto& [x, y] : pts) {
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    d += (d.empty() ? "M" : "L") + num(px(x)) + " " + num(py(y));
  }
  if (d.empty()) return;
  body_ += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"" + fmt_fixed(width_px, 1) +
           "\" stroke-opacity=\"" + fmt_fixed(opacity, 2) + "\"" +
           (dashed ? " stroke-dasharray=\"5 4\"" : "") + "/>";
}

void SvgChart::text(double x, double y, const std::string& s, const std::string& anchor, double size,
                    const std::string& extra) {
  body_ += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"" + anchor + "\" font-size=\"" +
           fmt_fixed(size, 0) + "\"" + (extra.empty() ? "" : " " + extra) + ">" + html_escape(s) + "</text>";
}

namespace {
// rough width of a legend entry: swatch + text at ~6.5 px per character
double legend_entry_width(const LegendItem& it) { return 22 + 6.5 * static_cast<double>(it.label.size()) + 14; }
}  // namespace

int SvgChart::legend_rows(double width, double x0, const std::vector<LegendItem>& items) {
  int rows = items.empty() ? 0 : 1;
  double x = x0;
  for (const LegendItem& it : items) {
    double w = legend_entry_width(it);
    if (x + w > width - 4 && x > x0) {
      x = x0;
      ++rows;
    }
    x += w;
  }
  return rows;
}

void SvgChart::legend(double x0, double y0, const std::vector<LegendItem>& items) {
  double x = x0, y = y0;
  body_ += "<g class=\"legend\">";
  for (const LegendItem& it : items) {
    double w = legend_entry_width(it);
    if (x + w > width_ - 4 && x > x0) {
      x = x0;
      y += 18;
    }
    switch (it.kind) {
      case LegendItem::Kind::swatch:
        body_ += "<rect x=\"" + num(x) + "\" y=\"" + num(y - 9) + "\" width=\"14\" height=\"11\" fill=\"" +
                 fill_of(it.bar) + "\" stroke=\"" + foot_colour(it.bar.foot) + "\"/>";
        break;
      case LegendItem::Kind::marker:
        body_ += marker_svg(x + 7, y - 4, it.marker, it.colour, 9, 0.9) + "/>";
        break;
      case LegendItem::Kind::line:
        body_ += "<line x1=\"" + num(x) + "\" y1=\"" + num(y - 4) + "\" x2=\"" + num(x + 16) + "\" y2=\"" +
                 num(y - 4) + "\" stroke=\"" + it.colour + "\" stroke-width=\"1.5\"" +
                 (it.dashed ? " stroke-dasharray=\"4 3\"" : "") + "/>";
        break;
    }
    text(x + 20, y, it.label, "start", 12);
    x += w;
  }
  body_ += "</g>";
}

void SvgChart::note(const std::string& s) {
  text((left_ + plot_right()) / 2, (top_ + plot_bottom()) / 2, s, "middle", 13, "fill=\"#666\"");
}

std::string SvgChart::str() const {
  std::string out = "<svg class=\"chart\" id=\"" + html_escape(id_) +
                    "-svg\" viewBox=\"0 0 " + num(width_) + " " + num(height_) +
                    "\" font-family=\"system-ui, -apple-system, 'Segoe UI', Roboto, sans-serif\" fill=\"#222\""
                    " role=\"img\">";
  if (!defs_.empty()) out += "<defs>" + defs_ + "</defs>";
  out += body_;
  out += "</svg>";
  return out;
}

}  // namespace hop
