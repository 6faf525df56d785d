// trace.h: a run's trace (poses and forces every trace period) and its CSV (`replay --trace`).
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace hop {

/// One trace row. Positions m, angles rad (counter-clockwise), forces N, torques N·m.
struct TraceSample {
  double t = 0;                 ///< s
  double pose[4][3] = {};       ///< (x, y, angle) of body, upper leg, lower leg, foot body
  double hip[2] = {};           ///< hip point
  double ankle[2] = {};         ///< ankle point
  double arm[2][2] = {};        ///< balance-arm end points (rear, front)
  double foot_pts[4][2] = {};   ///< foot outline (A: block corners; B: ankle, heel, tip; C: ankle, heel, toe)
  int n_foot_pts = 0;
  double fn = 0, ft = 0;        ///< ground reaction on the foot, normal and tangential
  double arm_fn = 0;            ///< normal force on the arm (arm touch)
  double tb_cmd = 0, tb_applied = 0;  ///< balance torque commanded / after anti-slip
  double thrust_cmd = 0;        ///< hop actuator force commanded (the leg servo's hop-height law)
  double leg_force = 0;         ///< sensed leg axial force Fh: the leg's load cell (spring, bumper, damping, actuator, stops)
  double leg_length = 0;        ///< m
  int stance_law = 0;           ///< 1 = stance PD law in force, 0 = flight
  double ground_angle_est = 0;  ///< the foot's ground-slope estimate
  double ground_angle_true = 0; ///< true slope under the foot (the controller sees it only with controller.ground_angle_oracle)
  double k_used = 0;            ///< anti-slip K in use
  int clipped = 0;              ///< 1 when the anti-slip layer clipped Tb
  double penetration = 0;       ///< m, deepest penetration of a foot part into the ground
};

/// Header + one row per sample; fixed precision (6 decimals), '.' decimal point.
void write_trace_csv(std::ostream& out, const std::vector<TraceSample>& trace);
}  // namespace hop
