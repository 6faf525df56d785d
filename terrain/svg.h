// svg.h: pictures of a terrain (ground coloured by friction, obstacles, axes in metres).
#pragma once

#include <string>

#include "terrain.h"

namespace hop {

/// World window and picture size. x and y scales may differ (vertical exaggeration).
struct SvgView {
  double x_min = 0, x_max = 100;  ///< world x range, m
  double y_min = -1, y_max = 1;   ///< world y range, m
  double width_px = 1200;         ///< drawing area width, px
  double height_px = 300;         ///< drawing area height, px
  double left_px = 60;            ///< offset of the drawing area, px
  double top_px = 20;
  double px(double x) const { return left_px + (x - x_min) / (x_max - x_min) * width_px; }
  double py(double y) const { return top_px + (y_max - y) / (y_max - y_min) * height_px; }
};

/// A view that frames the whole terrain with a margin (vertical exaggeration as needed).
SvgView terrain_view(const Terrain& t, double width_px = 1200, double height_px = 300);
/// The ground (filled, segments coloured by mu_s) and the obstacles as SVG elements in view v.
std::string terrain_svg_body(const Terrain& t, const SvgView& v);
/// Axes with ticks and labels in metres below and left of the drawing area of v (a <g class="axes">).
std::string svg_axes_metres(const SvgView& v);
/// How many times the vertical scale of v exceeds the horizontal one (px per m up / px per m across).
double vertical_exaggeration(const SvgView& v);
/// A whole SVG document: the body, axes in metres with ticks, the vertical exaggeration factor in
/// the title, a friction colour legend and, when the terrain has obstacles, a legend of the
/// obstacle symbols (a moving one: dashed, with a bar over its range of motion).
std::string terrain_svg(const Terrain& t);

}  // namespace hop
