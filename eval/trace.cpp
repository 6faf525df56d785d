// trace.cpp: the trace CSV of `hopbench replay --trace`.
#include "eval/trace.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace hop {

void write_trace_csv(std::ostream& out, const std::vector<TraceSample>& trace) {
  out << "t,body_x,body_y,body_angle,upper_x,upper_y,upper_angle,lower_x,lower_y,lower_angle,foot_x,foot_y,"
         "foot_angle,hip_x,hip_y,ankle_x,ankle_y,fn,ft,arm_fn,tb_cmd,tb_applied,thrust_cmd,leg_force,leg_length,"
         "stance_law,ground_angle_est,ground_angle_true,k_used,clipped,penetration\n";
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
    out << ',' << s.clipped;
    out << ','; num(s.penetration);
    out << '\n';
  }
}

}  // namespace hop
