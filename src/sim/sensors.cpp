// sensors.cpp: the sense stage — what the hopper's own sensors read after a physics step: the
// contact forces on the foot (the 2-axis "ankle" sensor), the leg's length and force, joint angles
// and rates, the foot's ground-angle estimate, the slip speed of its loaded part, the ankle force
// ratio and the foot's speed from leg kinematics.
#include <algorithm>
#include <cmath>

#include "model/feet.h"
#include "sim/run.h"

namespace hop {

double leg_passive_force(const HopperParams& hp, double x, double v) {
  double f = -hp.leg_spring * x;
  double depth = -x - (hp.leg_travel - hp.leg_bumper_travel);
  if (hp.leg_bumper_travel > 0 && depth > 0)
    f += std::max(0.0, hp.leg_bumper_stiffness * depth + hp.leg_bumper_damping * std::max(0.0, -v));
  return f;
}

namespace {

// the ground forces of the last physics step: foot total, arm normal force, the foot's main contact
FootContact step_contact(const SimWorld& w) {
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

double step_leg_force(const SimWorld& w, const RunState& st, double ux, double uy) {
  // the leg's load cell (compression positive) along the leg's unit axis (ux, uy): the forces the
  // leg applied in the last step — spring, bumper, damping and hop actuator — and the stops'
  // constraint force on the lower leg
  const dReal* fs = w.leg_feedback.f2;
  return st.leg_axial_applied - (fs[0] * ux + fs[1] * uy);
}

}  // namespace

double contact_tangential_speed(const SimWorld& w, int i) {
  const ContactRec& r = w.recs[i];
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

double ground_slip_speed(const SimWorld& w) {
  // The foot slips only where no loaded point of it holds: of its contacts that carry at least
  // kLoadedShare of its load, the slowest one's speed, and 0 when two of them move in opposite
  // directions (the foot turns about a point between them). A block rocking on a corner or a heel
  // rolling on the ground has a loaded point that stands still, so it does not slip, whatever its
  // other corner or a grazing part does; a foot that slides as a whole slides at every point.
  constexpr double kLoadedShare = 0.1;
  double load = 0;
  for (int i = 0; i < w.n_contacts; ++i)
    if (w.model.geoms[w.recs[i].geom].is_foot) load += std::max(w.normal_force(i), 0.0);
  double slowest = 0;
  bool any = false;
  for (int i = 0; i < w.n_contacts; ++i) {
    if (!w.model.geoms[w.recs[i].geom].is_foot || w.normal_force(i) < kLoadedShare * load) continue;
    const double v = contact_tangential_speed(w, i);
    if (any && v * slowest <= 0) return 0.0;
    if (!any || std::fabs(v) < std::fabs(slowest)) slowest = v;
    any = true;
  }
  return slowest;
}

void sense_substep(const SimWorld& w, RunState& st) {
  PeriodSums& sums = st.period;
  const FootContact c = step_contact(w);
  sums.fx += c.fx;
  sums.fy += c.fy;
  sums.arm_fn += c.arm_fn;
  sums.max_depth = std::max(sums.max_depth, c.max_depth);
  const double leg_angle = body_angle(w.model.upper);
  sums.leg_force += step_leg_force(w, st, -std::sin(leg_angle), std::cos(leg_angle));
  ++sums.n;
}

namespace {

void read_contacts(const SimWorld& w, RunState& st) {
  FootContact& contact = st.contact;
  const PeriodSums& sums = st.period;
  // a sensor sampled once per servo period reads the period's mean force (the impulse over the
  // period, as a load cell's anti-aliasing filter would): with landing substeps the last substep
  // alone would catch only the sharpest part of the impact; the main contact is the last one's
  contact = step_contact(w);
  if (sums.n > 0) {
    const double n = sums.n + 1;
    contact.fx = (sums.fx + contact.fx) / n;
    contact.fy = (sums.fy + contact.fy) / n;
    contact.arm_fn = (sums.arm_fn + contact.arm_fn) / n;
    contact.max_depth = std::max(sums.max_depth, contact.max_depth);
  }
}

double foot_slip_speed(const SimWorld& w, const FootContact& contact) {
  // tangential speed of the loaded foot part at its main contact point (leg and foot kinematics),
  // relative to a moving obstacle when it stands on one
  return contact.main < 0 ? 0.0 : contact_tangential_speed(w, contact.main);
}

/// cos and sin of an angle, taken once for every reading that needs them
struct Turn {
  double c, s;
  explicit Turn(double a) : c(std::cos(a)), s(std::sin(a)) {}
};

// the ankle force sensor's |Ft|/Fn in the ground frame of the slope estimate g: tangent
// (cos g, sin g), normal (-sin g, cos g)
double ankle_force_ratio(double fx, double fy, const Turn& g) {
  const double fn = -fx * g.s + fy * g.c, ft = fx * g.c + fy * g.s;
  return fn > 0 ? std::fabs(ft) / fn : 0.0;
}

// the ankle's speed along the estimated ground g from leg kinematics (leg angle psi): ankle = hip +
// L·(sin psi, -cos psi), so its velocity is the hip's plus L'·(sin psi, -cos psi) + L·psi'·(cos psi, sin psi)
double kinematic_foot_speed(const HopperModel& m, const SensorReadings& rd, const Turn& psi, const Turn& g) {
  dVector3 hip;
  dBodyGetRelPointVel(m.body, 0, m.hip_in_body_y, 0, hip);
  const double vx = hip[0] + rd.leg_length_rate * psi.s + rd.leg_length * rd.leg_angle_rate * psi.c;
  const double vy = hip[1] - rd.leg_length_rate * psi.c + rd.leg_length * rd.leg_angle_rate * psi.s;
  return vx * g.c + vy * g.s;
}

// controller.ground_angle_oracle: the true slope under the foot
double oracle_ground_angle(const SimWorld& w, const FootContact& contact) {
  // the slope under the main contact point, or under the ankle in flight (the point the trace's
  // ground_angle_true is taken at, so the stride's ground-angle error is then 0)
  double x, y;
  if (contact.main >= 0) x = w.recs[contact.main].px;
  else ankle_point(w.model, &x, &y);
  return ground_slope_at(*w.terrain, x);
}

void read_sensors(const RunModel& rm, SimWorld& w, RunState& st) {
  const SimSetup& setup = rm.setup;
  const FootContact& contact = st.contact;
  SensorReadings& rd = st.sensors;
  const HopperModel& m = w.model;
  const HopperParams& hp = setup.hopper;
  const SimWorld::JointReadings& j = w.joints();
  rd.leg_length = hp.leg_rest_length + j.leg_x;
  rd.leg_length_rate = j.leg_rate;
  rd.leg_angle = body_angle(m.upper);
  rd.leg_angle_rate = dBodyGetAngularVel(m.upper)[2];
  rd.body_pitch = body_angle(m.body);
  rd.body_pitch_rate = dBodyGetAngularVel(m.body)[2];
  const dReal* v = dBodyGetLinearVel(m.body);
  rd.body_vx = v[0];
  rd.body_vy = v[1];
  // the 2-axis "ankle" sensor: ground force on the foot in the leg frame
  const Turn psi(rd.leg_angle);
  const double ux = -psi.s, uy = psi.c;
  rd.foot_axial = contact.fx * ux + contact.fy * uy;
  rd.foot_lateral = contact.fx * uy - contact.fy * ux;
  // the leg's load cell, over the servo period as the ground forces above
  const double leg_force = step_leg_force(w, st, ux, uy);
  rd.leg_force = st.period.n > 0 ? (st.period.leg_force + leg_force) / (st.period.n + 1) : leg_force;
  st.period = PeriodSums{};
  const double joint = foot_joint_angle(m, j.foot_deflection);
  rd.ground_angle = setup.controller.ground_angle_oracle ? oracle_ground_angle(w, contact)
                                                         : foot_ground_angle(m, setup.feet, rd.leg_angle, joint);
  rd.foot_spring_energy = foot_spring_energy(m, setup.feet, joint);
  rd.foot_moment = -foot_joint_torque(m, j.foot_deflection);
  rd.foot_slip_speed = foot_slip_speed(w, contact);
  const Turn ground(rd.ground_angle);
  rd.ankle_force_ratio = ankle_force_ratio(contact.fx, contact.fy, ground);
  rd.foot_speed = kinematic_foot_speed(m, rd, psi, ground);
}

}  // namespace

void sense(const RunModel& m, SimWorld& w, RunState& s) {
  read_contacts(w, s);
  if (w.n_contacts == 0) s.contact_since = -1;
  else if (s.contact_since < 0) s.contact_since = w.t;
  read_sensors(m, w, s);
  hip_point(w.model, &s.hip_x, &s.hip_y);
}

}  // namespace hop
