// svg_chart.h: a small SVG chart builder for report.html — axes with ticks and units, marks,
// legends and real SVG text, scaled by viewBox. Every string that goes in is escaped.
#pragma once

#include <string>
#include <vector>

namespace hop {

/// HTML/XML-escapes & < > " ' (for text and attribute values alike).
std::string html_escape(const std::string& s);

/// v with `decimals` fixed decimals ("-0" printed as "0"); "–" for NaN.
std::string fmt_fixed(double v, int decimals);
/// v with about `digits` significant digits, no exponent for |v| in [1e-4, 1e6); "–" for NaN.
std::string fmt_sig(double v, int digits = 3);

/// "Nice" tick positions (steps of 1, 2 or 5 × 10^k) covering [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
/// nice_ticks extended by a step at either end where needed, so that they cover [lo, hi].
std::vector<double> covering_ticks(double lo, double hi, int target = 6);
/// Decimals that print every tick of `ticks` distinctly (0 for integer steps).
int tick_decimals(const std::vector<double>& ticks);

/// Colour of a foot design (Okabe–Ito, colour-blind safe): A orange, B blue, C bluish green.
std::string foot_colour(const std::string& foot);
/// A light tint of the foot's colour (table cells, backgrounds).
std::string foot_tint(const std::string& foot);

/// Fill of a bar of one foot and one variant index: variant 0 solid, 1 hatched, 2 dotted,
/// 3 cross-hatched, then repeating. Uses patterns that `SvgChart::use_pattern` defines.
struct BarStyle {
  std::string foot;
  int variant = 0;
};

/// Marker shapes of scatter points.
enum class Marker { circle, square, triangle, diamond, cross };

/// One legend entry: a bar swatch, a marker, or a line.
struct LegendItem {
  std::string label;
  std::string colour;
  enum class Kind { swatch, marker, line };
  Kind kind = Kind::swatch;
  BarStyle bar;                      ///< for swatch
  Marker marker = Marker::circle;    ///< for marker
  bool dashed = false;               ///< for line
};

/// A chart in an SVG of viewBox width × height: a plot area inside margins, data ranges on x and y.
class SvgChart {
 public:
  /// width, height: viewBox size (px); margins around the plot area (px).
  SvgChart(std::string id, double width, double height, double left = 64, double right = 16,
           double top = 40, double bottom = 56);

  /// Data ranges mapped onto the plot area (hi > lo; an empty range is widened).
  void set_x(double lo, double hi);
  void set_y(double lo, double hi);
  double px(double x) const;
  double py(double y) const;
  double plot_left() const { return left_; }
  double plot_right() const { return width_ - right_; }
  double plot_top() const { return top_; }
  double plot_bottom() const { return height_ - bottom_; }

  /// Title centred above the plot area.
  void title(const std::string& text);
  /// Numeric x axis: ticks, grid lines (optional), tick labels, axis label with unit.
  void x_axis(const std::string& label, const std::vector<double>& ticks, bool grid = false,
              const std::string& suffix = "");
  /// Numeric y axis (ticks multiplied by `scale` for the labels, e.g. 100 for %).
  void y_axis(const std::string& label, const std::vector<double>& ticks, bool grid = true,
              double scale = 1.0, const std::string& suffix = "");
  /// Category labels under the plot area at data x positions (rotated when `rotate`).
  void x_categories(const std::vector<std::pair<double, std::string>>& labels, bool rotate = false);
  /// Axis label under the x axis without ticks (for category axes).
  void x_label(const std::string& label);

  /// A bar from y = base to y = value at data x centre, width in px, with a tooltip.
  void bar(double x_centre, double width_px, double base, double value, const BarStyle& style,
           const std::string& tooltip);
  /// A vertical interval whisker at data x from y lo to hi, cap width in px.
  void whisker(double x, double lo, double hi, double cap_px, const std::string& colour);
  /// A marker at data (x, y), size in px, with a tooltip.
  void point(double x, double y, Marker m, const std::string& colour, double size_px,
             const std::string& tooltip, double opacity = 0.85);
  /// A polyline through data points.
  void polyline(const std::vector<std::pair<double, double>>& pts, const std::string& colour,
                double width_px = 1.0, bool dashed = false, double opacity = 1.0);
  /// Text at view (not data) coordinates; anchor start, middle or end.
  void text(double x_view, double y_view, const std::string& s, const std::string& anchor = "middle",
            double size = 12, const std::string& extra_attrs = "");
  /// Rows that legend() takes for `items` from view x in a chart of this width (18 px each).
  static int legend_rows(double width, double x_view, const std::vector<LegendItem>& items);
  /// A legend in rows starting at view (x, y); wraps at the chart's right edge.
  void legend(double x_view, double y_view, const std::vector<LegendItem>& items);
  /// A note centred in the plot area (e.g. "no data").
  void note(const std::string& s);
  /// Raw SVG markup, already escaped by the caller.
  void raw(const std::string& markup) { body_ += markup; }

  /// The whole <svg> element.
  std::string str() const;

 private:
  void use_pattern(const BarStyle& s);
  std::string fill_of(const BarStyle& s);
  std::string marker_svg(double cx, double cy, Marker m, const std::string& colour, double size,
                         double opacity) const;

  std::string id_;
  double width_, height_, left_, right_, top_, bottom_;
  double x_lo_ = 0, x_hi_ = 1, y_lo_ = 0, y_hi_ = 1;
  std::string defs_, body_;
  std::vector<std::string> patterns_;
};

}  // namespace hop
