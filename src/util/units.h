// units.h: the project's one pi and its angle conversions.
#pragma once

namespace hop {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHalfPi = 0.5 * kPi;

/// degrees to radians: deg * pi / 180 (in this order, so every conversion rounds the same way)
constexpr double rad_from_deg(double deg) { return deg * kPi / 180.0; }
/// radians to degrees: rad * 180 / pi
constexpr double deg_from_rad(double rad) { return rad * 180.0 / kPi; }

}  // namespace hop
