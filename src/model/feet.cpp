// feet.cpp: the three foot designs. Each foot's sensing comes from its own joint encoder.
#include "model/feet.h"

#include <algorithm>
#include <cmath>

#include "control/ground_angle.h"
#include "util/units.h"

namespace hop {

namespace {

// a body at (x, y) rotated by angle
dBodyID make_body(dWorldID w, double x, double y, double angle, double mass, double inertia) {
  dBodyID b = dBodyCreate(w);
  set_mass(b, mass, inertia);
  dBodySetPosition(b, x, y, 0);
  dMatrix3 R;
  dRFromAxisAndAngle(R, 0, 0, 1, angle);
  dBodySetRotation(b, R);
  return b;
}

// The foot joint between b1 and b2 at (x, y), its deflection (b2's angle - b1's angle, 0 as built)
// limited to [lo, hi]. A hinge would have five rows of which two act in the plane; this is a ball
// joint (the anchor's x, y and z) plus a one-axis angular motor that only holds the stops: it adds
// a row only while the deflection is at a stop, reading the deflection that set_foot_stop_angle
// gives it before each step (the plane is kept by remove_drift)
void make_foot_joint(dWorldID w, const SolverParams& sp, dBodyID b1, dBodyID b2, double x, double y, double lo,
                     double hi, HopperModel* m) {
  m->ankle = dJointCreateBall(w, nullptr);
  dJointAttach(m->ankle, b1, b2);
  dJointSetBallAnchor(m->ankle, x, y, 0);
  m->ankle_zero = body_angle(b2) - body_angle(b1);
  m->ankle_stops = dJointCreateAMotor(w, nullptr);
  dJointAttach(m->ankle_stops, b1, b2);
  dJointSetAMotorMode(m->ankle_stops, dAMotorUser);
  dJointSetAMotorNumAxes(m->ankle_stops, 1);
  // ODE's motor angle grows as b1 turns about the axis relative to b2: about -z it is b2 - b1
  dJointSetAMotorAxis(m->ankle_stops, 0, 1, 0, 0, -1);
  dJointSetAMotorParam(m->ankle_stops, dParamFMax, 0);
  dJointSetAMotorParam(m->ankle_stops, dParamLoStop, lo);
  dJointSetAMotorParam(m->ankle_stops, dParamHiStop, hi);
  dJointSetAMotorParam(m->ankle_stops, dParamStopERP, sp.joint_stop_erp);
  dJointSetAMotorParam(m->ankle_stops, dParamStopCFM, sp.foot_stop_cfm);
}

HopperGeom& add_geom(HopperModel* m, dGeomID g, dBodyID b, PartKind kind, double ox, double oy) {
  dGeomSetBody(g, b);
  dGeomSetOffsetPosition(g, ox, oy, 0);
  HopperGeom& hg = m->geoms[m->n_geoms++];
  hg.geom = g;
  hg.body = b;
  hg.kind = kind;
  hg.is_foot = true;
  return hg;
}

// world point of local (lx, ly) in a frame at (x, y) rotated by a
void rot(double x, double y, double a, double lx, double ly, double* ox, double* oy) {
  *ox = x + std::cos(a) * lx - std::sin(a) * ly;
  *oy = y + std::sin(a) * lx + std::cos(a) * ly;
}

// foot A: a block hanging from the ankle hinge, its top face at the ankle
void build_foot_a(dWorldID w, const FootAParams& p, const SolverParams& sp, double ax, double ay, double psi,
                  HopperModel* m) {
  double cx, cy;
  rot(ax, ay, psi, -p.toe_ahead, -0.5 * p.height, &cx, &cy);
  m->foot_body = make_body(w, cx, cy, psi, p.mass, p.mass * (p.length * p.length + p.height * p.height) / 12);
  make_foot_joint(w, sp, m->lower, m->foot_body, ax, ay, -p.ankle_limit, p.ankle_limit, m);
  m->joint_spring = p.ankle_spring;
  m->joint_damping = p.ankle_damping;
  m->joint_rest = 0;
  m->joint_offset = 0;
  add_geom(m, dCreateBox(nullptr, p.length, p.height, 0.1), m->foot_body, PartKind::block, 0, 0);
}

// foot B: a round heel fixed to the lower leg; a probe hinged at the heel centre, sprung tip-down
void build_foot_b(dWorldID w, const FootBParams& p, const SolverParams& sp, double ax, double ay, double psi,
                  HopperModel* m) {
  double lower_ankle = m->ankle_in_lower_y;
  add_geom(m, dCreateSphere(nullptr, p.heel_radius), m->lower, PartKind::heel, 0, lower_ankle - p.heel_radius);
  double hx, hy;
  rot(ax, ay, psi, 0, -p.heel_radius, &hx, &hy);
  double a = psi + p.probe_rest, l = p.probe_length;
  m->foot_body = make_body(w, hx + 0.5 * l * std::cos(a), hy + 0.5 * l * std::sin(a), a, p.probe_mass,
                           p.probe_mass * l * l / 12);
  make_foot_joint(w, sp, m->lower, m->foot_body, hx, hy, -p.probe_limit, p.probe_limit, m);
  m->joint_spring = p.probe_spring;
  m->joint_damping = p.probe_damping;
  m->joint_rest = p.probe_rest;
  m->joint_offset = p.probe_rest;
  HopperGeom& tip = add_geom(m, dCreateSphere(nullptr, p.probe_radius), m->foot_body, PartKind::probe, 0.5 * l, 0);
  tip.material.mu_cap = p.probe_mu;
}

// foot C: sprung toe, rubbery heel, slippery toe, crest-sensing sole and the rope
void build_foot_c(dWorldID w, const FootCParams& p, const SolverParams& sp, double dt, double ax, double ay,
                  double psi, HopperModel* m) {
  // C: a round rubbery heel on a sprung slider under the lower leg (it bears the leg's load, as B's
  // heel), and a foot carrying the slippery toe and the sole, hinged at the heel centre and sprung
  // toe-down, hanging on the rope. The hinge at the heel centre means the leg force goes into the heel,
  // whatever the leg tilt: the toe carries only the spring's torque over the foot length. (With
  // the hinge at the ankle, 2 heel radii above the sole, the leg force crossed the sole up to
  // ±5 cm from the ankle with the leg tilt, and the toe took a large share of the load.)
  double d0 = -std::min(p.toe_preload, p.rope_limit);
  double a = psi + d0, rh = p.heel_radius, len = p.length;
  double hx, hy;
  rot(ax, ay, psi, p.heel_ahead, -rh, &hx, &hy);
  // the rubbery heel: a sphere on its own body, on a short slider along the leg axis whose stops
  // coincide at 0 — ODE then makes the slider a two-sided soft constraint, an implicit spring and
  // damper (stop ERP and CFM from stiffness and damping, as soft contacts are): stable for a light
  // heel at any stiffness, where an explicit spring force would not be
  m->heel_body = make_body(w, hx, hy, psi, p.heel_mass, 0.4 * p.heel_mass * rh * rh);
  // (a piston: a slider free to turn about its axis, which nothing in the plane excites; one row fewer)
  m->heel_slider = dJointCreatePiston(w, nullptr);
  dJointAttach(m->heel_slider, m->lower, m->heel_body);
  dJointSetPistonAnchor(m->heel_slider, hx, hy, 0);
  dJointSetPistonAxis(m->heel_slider, -std::sin(psi), std::cos(psi), 0);
  dJointSetPistonParam(m->heel_slider, dParamLoStop, 0.0);
  dJointSetPistonParam(m->heel_slider, dParamHiStop, 0.0);
  m->heel_stiffness = p.heel_stiffness;
  m->heel_damping = p.heel_damping;
  tune_soft_joints(m, dt);
  m->foot_parent = m->heel_body;
  add_geom(m, dCreateSphere(nullptr, rh), m->heel_body, PartKind::heel, 0, 0);
  double cx, cy;
  rot(hx, hy, a, 0.5 * len, 0, &cx, &cy);
  m->foot_body = make_body(w, cx, cy, a, p.mass, p.mass * len * len / 12);
  make_foot_joint(w, sp, m->heel_body, m->foot_body, hx, hy, -p.rope_limit - d0, p.heel_limit - d0, m);
  m->joint_spring = p.toe_spring;
  m->joint_damping = p.toe_damping;
  m->joint_rest = -p.toe_preload;
  m->joint_offset = d0;
  HopperGeom& toe = add_geom(m, dCreateSphere(nullptr, p.toe_radius), m->foot_body, PartKind::toe, 0.5 * len,
                             -rh + p.toe_radius);
  toe.material.mu_cap = p.toe_mu;
  // sole between heel and toe, recessed by half a heel radius: it touches only a crest
  if (!p.sole) return;
  double sole_len = std::max(len - rh - p.toe_radius, 0.01);
  double sole_x = 0.5 * (rh - p.toe_radius);
  add_geom(m, dCreateBox(nullptr, sole_len, p.sole_thickness, 0.1), m->foot_body, PartKind::sole, sole_x,
           -0.5 * rh + 0.5 * p.sole_thickness);
}

// each foot's builder, in the order of the foot table (util/foot.h)
using FootBuilder = void (*)(dWorldID w, const FeetParams& f, const SolverParams& sp, double dt, double ax,
                             double ay, double psi, HopperModel* m);
constexpr FootBuilder kFootBuilders[kFootCount] = {
    [](dWorldID w, const FeetParams& f, const SolverParams& sp, double, double ax, double ay, double psi,
       HopperModel* m) { build_foot_a(w, f.A, sp, ax, ay, psi, m); },
    [](dWorldID w, const FeetParams& f, const SolverParams& sp, double, double ax, double ay, double psi,
       HopperModel* m) { build_foot_b(w, f.B, sp, ax, ay, psi, m); },
    [](dWorldID w, const FeetParams& f, const SolverParams& sp, double dt, double ax, double ay, double psi,
       HopperModel* m) { build_foot_c(w, f.C, sp, dt, ax, ay, psi, m); },
};

}  // namespace

void build_foot(dWorldID w, const FeetParams& f, const SolverParams& sp, double dt, double ax, double ay,
                double psi, HopperModel* m) {
  m->foot_parent = m->lower;
  kFootBuilders[static_cast<int>(m->foot)](w, f, sp, dt, ax, ay, psi, m);
  m->tuned_dt = dt;
}

void tune_soft_joints(HopperModel* m, double h) {
  m->tuned_dt = h;
  if (!m->heel_slider) return;
  double erp, cfm;
  soft_contact(h, m->heel_stiffness, m->heel_damping, &erp, &cfm);
  dJointSetPistonParam(m->heel_slider, dParamStopERP, erp);
  dJointSetPistonParam(m->heel_slider, dParamStopCFM, cfm);
}

double foot_joint_angle(const HopperModel& m, double deflection) { return deflection + m.joint_offset; }

double foot_joint_deflection(const HopperModel& m) {
  // the turn from the parent to the foot about z, from the quaternions (w, x, y, z) of the two planar
  // bodies: the z and w parts of conj(q_parent) q_foot, one atan2 (read once a step: SimWorld::joints)
  const dReal* p = dBodyGetQuaternion(m.foot_parent);
  const dReal* f = dBodyGetQuaternion(m.foot_body);
  const double turn = 2 * std::atan2(p[0] * f[3] - p[3] * f[0], p[0] * f[0] + p[3] * f[3]);
  return std::remainder(turn - m.ankle_zero, 2 * kPi);
}

void set_foot_stop_angle(const HopperModel& m, double deflection) {
  dJointSetAMotorAngle(m.ankle_stops, 0, deflection);
}

double foot_joint_torque(const HopperModel& m, double deflection) {
  const double d = foot_joint_angle(m, deflection);
  double rate = dBodyGetAngularVel(m.foot_body)[2] - dBodyGetAngularVel(m.foot_parent)[2];
  return -m.joint_spring * (d - m.joint_rest) - m.joint_damping * rate;
}

void apply_foot_springs(const HopperModel& m, double deflection) {
  const double tau = foot_joint_torque(m, deflection);
  dBodyAddTorque(m.foot_body, 0, 0, tau);
  dBodyAddTorque(m.foot_parent, 0, 0, -tau);
}

double foot_ground_angle(const HopperModel& m, const FeetParams& f, double leg_angle, double d) {
  if (m.foot == Foot::B) return probe_ground_angle(leg_angle, d, f.B.heel_radius, f.B.probe_radius, f.B.probe_length);
  return sole_ground_angle(leg_angle, d);
}

double foot_spring_energy(const HopperModel& m, const FeetParams& f, double joint_angle) {
  const double d = joint_angle - m.joint_rest;
  double e = 0.5 * m.joint_spring * d * d;
  // C's rubbery heel: the slider's coinciding stops are its spring (heel_stiffness)
  if (m.heel_slider) {
    const double x = dJointGetPistonPosition(m.heel_slider);
    e += 0.5 * f.C.heel_stiffness * x * x;
  }
  return e;
}

double foot_stop_lever(const HopperModel& m, const FeetParams& f) {
  // A: the block's far bottom corner from the ankle at its top face; B: the probe tip; C: the toe
  if (m.foot == Foot::A) return std::hypot(0.5 * f.A.length + std::fabs(f.A.toe_ahead), f.A.height);
  if (m.foot == Foot::B) return f.B.probe_length + f.B.probe_radius;
  return std::hypot(f.C.length, f.C.heel_radius - f.C.toe_radius) + f.C.toe_radius;
}

FootLevers foot_levers(const HopperModel& m, const FeetParams& f) {
  if (m.foot == Foot::A) return {0.5 * f.A.length - f.A.toe_ahead, 0.5 * f.A.length + f.A.toe_ahead};
  if (m.foot == Foot::B) return {f.B.probe_length + f.B.probe_radius, f.B.heel_radius, f.B.probe_mu};
  return {f.C.length + f.C.toe_radius, f.C.heel_radius, f.C.toe_mu};
}

int foot_outline(const HopperModel& m, const FeetParams& f, double* xs, double* ys) {
  const dReal* p = dBodyGetPosition(m.foot_body);
  double a = body_angle(m.foot_body);
  if (m.foot == Foot::A) {
    double hx = 0.5 * f.A.length, hy = 0.5 * f.A.height;
    const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
    for (int k = 0; k < 4; ++k) rot(p[0], p[1], a, sx[k] * hx, sy[k] * hy, &xs[k], &ys[k]);
    return 4;
  }
  if (m.foot == Foot::B) {
    double l = f.B.probe_length;
    ankle_point(m, &xs[0], &ys[0]);
    rot(p[0], p[1], a, -0.5 * l, 0, &xs[1], &ys[1]);
    rot(p[0], p[1], a, 0.5 * l, 0, &xs[2], &ys[2]);
    return 3;
  }
  double l = f.C.length;
  ankle_point(m, &xs[0], &ys[0]);
  rot(p[0], p[1], a, -0.5 * l, 0, &xs[1], &ys[1]);
  rot(p[0], p[1], a, 0.5 * l, -f.C.heel_radius + f.C.toe_radius, &xs[2], &ys[2]);
  xs[3] = xs[0];
  ys[3] = ys[0];
  return 4;
}

}  // namespace hop
