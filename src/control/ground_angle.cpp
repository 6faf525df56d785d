// ground_angle.cpp: the feet's ground-slope estimates.
#include "control/ground_angle.h"

#include <algorithm>
#include <cmath>

namespace hop {

double sole_ground_angle(double leg_angle, double ankle_deflection) { return leg_angle + ankle_deflection; }

double probe_ground_angle(double leg_angle, double probe_deflection, double heel_radius, double probe_radius,
                          double probe_length) {
  // the tangent line under both circles is tilted from the heel-to-tip line by asin((R - r) / l)
  double r = std::clamp((heel_radius - probe_radius) / probe_length, -1.0, 1.0);
  return leg_angle + probe_deflection + std::asin(r);
}

}  // namespace hop
