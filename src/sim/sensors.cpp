// sensors.cpp: what the hopper's own sensors read after a physics step — the contact forces on the
// foot (the 2-axis "ankle" sensor), the leg's length and force, joint angles and rates, the foot's
// ground-angle estimate and the slip speed of its loaded part.
#include <algorithm>
#include <cmath>

#include "model/feet.h"
#include "sim/sim_world.h"

namespace hop {

double leg_passive_force(const HopperParams& hp, double x, double v) {
  double f = -hp.leg_spring * x;
  double depth = -x - (hp.leg_travel - hp.leg_bumper_travel);
  if (hp.leg_bumper_travel > 0 && depth > 0)
    f += std::max(0.0, hp.leg_bumper_stiffness * depth + hp.leg_bumper_damping * std::max(0.0, -v));
  return f;
}

FootContact SimRun::step_contact() const {
  // foot total, arm normal force, the foot's main contact
  const HopperModel& m = w.model;
  FootContact c;
  double best_fn = 0;
  for (int i = 0; i < w.n_contacts; ++i) {
    const ContactRec& r = w.recs[i];
    const dReal* f = w.feedback[i].f1;
    const double fn = w.normal_force(i);
    if (m.geoms[r.geom].is_foot) {
      c.fx += f[0];
      c.fy += f[1];
      c.max_depth = std::max(c.max_depth, r.depth);
      if (fn > best_fn) {
        best_fn = fn;
        c.main = i;
      }
    } else {
      c.arm_fn += fn;
    }
  }
  return c;
}

double SimRun::step_leg_force(double ux, double uy) const {
  // the leg's load cell (compression positive) along the leg's unit axis (ux, uy): the forces the
  // leg applied in the last step — spring, bumper, damping and hop actuator — and the stops'
  // constraint force on the lower leg
  const dReal* fs = w.leg_feedback.f2;
  return leg_axial_applied_ - (fs[0] * ux + fs[1] * uy);
}

void SimRun::add_substep() {
  const FootContact c = step_contact();
  period_.fx += c.fx;
  period_.fy += c.fy;
  period_.arm_fn += c.arm_fn;
  period_.max_depth = std::max(period_.max_depth, c.max_depth);
  const double leg_angle = body_angle(w.model.upper);
  period_.leg_force += step_leg_force(-std::sin(leg_angle), std::cos(leg_angle));
  ++period_.n;
}

void SimRun::read_contacts() {
  // a sensor sampled once per servo period reads the period's mean force (the impulse over the
  // period, as a load cell's anti-aliasing filter would): with landing substeps the last substep
  // alone would catch only the sharpest part of the impact; the main contact is the last one's
  contact_ = step_contact();
  if (period_.n > 0) {
    const double n = period_.n + 1;
    contact_.fx = (period_.fx + contact_.fx) / n;
    contact_.fy = (period_.fy + contact_.fy) / n;
    contact_.arm_fn = (period_.arm_fn + contact_.arm_fn) / n;
    contact_.max_depth = std::max(period_.max_depth, contact_.max_depth);
  }
}

double SimRun::foot_slip_speed() const {
  // tangential speed of the loaded foot part at its main contact point (leg and foot kinematics),
  // relative to a moving obstacle when it stands on one
  if (contact_.main < 0) return 0;
  const ContactRec& r = w.recs[contact_.main];
  dVector3 v;
  dBodyGetPointVel(w.model.geoms[r.geom].body, r.px, r.py, 0, v);
  double vt = v[0] * r.ny - v[1] * r.nx;
  if (r.obstacle >= 0) {
    const Obstacle& o = w.terrain->obstacles[static_cast<std::size_t>(r.obstacle)];
    ObstaclePose p0 = obstacle_pose_at(*w.terrain, o, w.t - w.last_dt), p1 = obstacle_pose_at(*w.terrain, o, w.t);
    double ovx = (p1.x - p0.x) / w.last_dt, ovy = (p1.y_bottom - p0.y_bottom) / w.last_dt;
    vt -= ovx * r.ny - ovy * r.nx;
  }
  return vt;
}

double SimRun::oracle_ground_angle() const {
  // the slope under the main contact point, or under the ankle in flight (the point the trace's
  // ground_angle_true is taken at, so the stride's ground-angle error is then 0)
  double x, y;
  if (contact_.main >= 0) x = w.recs[contact_.main].px;
  else ankle_point(w.model, &x, &y);
  return ground_slope_at(*w.terrain, x);
}

void SimRun::read_sensors() {
  const HopperModel& m = w.model;
  const HopperParams& hp = setup.hopper;
  const SimWorld::JointReadings& j = w.joints();
  s_.leg_length = hp.leg_rest_length + j.leg_x;
  s_.leg_length_rate = j.leg_rate;
  s_.leg_angle = body_angle(m.upper);
  s_.leg_angle_rate = dBodyGetAngularVel(m.upper)[2];
  s_.body_pitch = body_angle(m.body);
  s_.body_pitch_rate = dBodyGetAngularVel(m.body)[2];
  const dReal* v = dBodyGetLinearVel(m.body);
  s_.body_vx = v[0];
  s_.body_vy = v[1];
  // the 2-axis "ankle" sensor: ground force on the foot in the leg frame
  double ux = -std::sin(s_.leg_angle), uy = std::cos(s_.leg_angle);
  s_.foot_axial = contact_.fx * ux + contact_.fy * uy;
  s_.foot_lateral = contact_.fx * uy - contact_.fy * ux;
  // the leg's load cell, over the servo period as the ground forces above
  const double leg_force = step_leg_force(ux, uy);
  s_.leg_force = period_.n > 0 ? (period_.leg_force + leg_force) / (period_.n + 1) : leg_force;
  period_ = PeriodSums{};
  const double joint = foot_joint_angle(m, j.foot_deflection);
  s_.ground_angle = setup.controller.ground_angle_oracle ? oracle_ground_angle()
                                                         : foot_ground_angle(m, setup.feet, s_.leg_angle, joint);
  s_.foot_spring_energy = foot_spring_energy(m, setup.feet, joint);
  s_.foot_slip_speed = foot_slip_speed();
}

}  // namespace hop
