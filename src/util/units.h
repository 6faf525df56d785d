// units.h: the project's one pi and its angle conversions.
#pragma once

namespace hop {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHalfPi = 0.5 * kPi;
constexpr double kDegPerRad = 180.0 / kPi;
constexpr double kRadPerDeg = kPi / 180.0;

}  // namespace hop
