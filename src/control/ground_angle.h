// ground_angle.h: each foot's own estimate of the ground slope, from its joint sensor and the leg
// angle — never from the terrain. Pure geometry: the model reads the joint, these do the sums.
//
// Angles in rad, counter-clockwise; leg_angle from the vertical; the result is the ground slope,
// uphill towards +x positive.
#pragma once

namespace hop {

/// Feet A and C: the sole lies on the ground, so its angle is the leg angle plus the ankle
/// deflection (foot angle minus leg angle).
double sole_ground_angle(double leg_angle, double ankle_deflection);

/// Foot B: the line tangent below the heel (radius heel_radius) and the probe tip (probe_radius),
/// probe_length apart; probe_deflection is the probe's angle from the leg normal.
double probe_ground_angle(double leg_angle, double probe_deflection, double heel_radius, double probe_radius,
                          double probe_length);

}  // namespace hop
