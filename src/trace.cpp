// trace.cpp: trace CSV and the strobe picture (outline every strobe period, as the paper's Figure 2).
#include "trace.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace hop {

void write_trace_csv(std::ostream& out, const std::vector<TraceSample>& trace) {
  out << "t,body_x,body_y,body_angle,upper_x,upper_y,upper_angle,lower_x,lower_y,lower_angle,foot_x,foot_y,"
         "foot_angle,hip_x,hip_y,ankle_x,ankle_y,fn,ft,arm_fn,tb_cmd,tb_applied,thrust_cmd,leg_force,leg_length,"
         "stance_law,ground_angle_est,ground_angle_true,k_used,clipped\n";
  char buf[64];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.6f", v);
    out << buf;
  };
  for (const TraceSample& s : trace) {
    num(s.t);
    for (int b = 0; b < 4; ++b)
      for (int k = 0; k < 3; ++k) { out << ','; num(s.pose[b][k]); }
    const double vals[] = {s.hip[0], s.hip[1], s.ankle[0], s.ankle[1], s.fn, s.ft, s.arm_fn, s.tb_cmd,
                           s.tb_applied, s.thrust_cmd, s.leg_force, s.leg_length};
    for (double v : vals) { out << ','; num(v); }
    out << ',' << s.stance_law;
    out << ','; num(s.ground_angle_est);
    out << ','; num(s.ground_angle_true);
    out << ','; num(s.k_used);
    out << ',' << s.clipped << '\n';
  }
}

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
  auto X = [&](double x) { return (x - x0) * scale; };
  auto Y = [&](double y) { return 30 + (y1 - y) * scale; };
  std::ostringstream o;
  char b[256];
  std::snprintf(b, sizeof b,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.1f %.1f\">\n",
                W, H, W, H);
  o << b << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  std::string t = title;
  for (char& c : t) if (c == '<' || c == '>' || c == '&') c = ' ';
  o << "<text x=\"10\" y=\"20\" font-family=\"sans-serif\" font-size=\"14\">" << t << "</text>\n";
  // ground: filled profile, segments coloured by friction
  o << "<g stroke-width=\"2\">\n";
  for (const Segment& g : terrain.segments) {
    if (g.x1 < x0 || g.x0 > x1) continue;
    // clip the segment to the view
    double ax = std::max(g.x0, x0), bx = std::min(g.x1, x1);
    double ay = g.y0 + (ax - g.x0) / (g.x1 - g.x0) * (g.y1 - g.y0);
    double by = g.y0 + (bx - g.x0) / (g.x1 - g.x0) * (g.y1 - g.y0);
    int shade = static_cast<int>(std::clamp(200.0 - 150.0 * g.material.mu_s, 30.0, 200.0));
    std::snprintf(b, sizeof b,
                  "<polygon points=\"%.1f,%.1f %.1f,%.1f %.1f,%.1f %.1f,%.1f\" fill=\"rgb(%d,%d,%d)\" stroke=\"none\"/>\n",
                  X(ax), Y(ay), X(bx), Y(by), X(bx), H, X(ax), H, 210, 190 - shade / 4, shade);
    o << b;
  }
  o << "</g>\n";
  for (const Obstacle& ob : terrain.obstacles) {
    ObstaclePose p = obstacle_pose_at(terrain, ob, 0);
    std::snprintf(b, sizeof b, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"#888\"/>\n",
                  X(p.x - 0.5 * ob.width), Y(p.y_bottom + ob.height), ob.width * scale, ob.height * scale);
    o << b;
  }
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
