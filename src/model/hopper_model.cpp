// hopper_model.cpp: building the ODE hopper and keeping it in the plane.
#include "model/hopper_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/feet.h"

namespace hop {

void set_mass(dBodyID b, double mass, double inertia) {
  dMass m;
  dMassSetZero(&m);
  dMassSetParameters(&m, mass, 0, 0, 0, inertia, inertia, inertia, 0, 0, 0);
  dBodySetMass(b, &m);
}

namespace {

void place(dBodyID b, double x, double y, double angle) {
  dBodySetPosition(b, x, y, 0);
  dMatrix3 R;
  dRFromAxisAndAngle(R, 0, 0, 1, angle);
  dBodySetRotation(b, R);
}

}  // namespace

double body_angle(dBodyID b) {
  const dReal* R = dBodyGetRotation(b);
  return std::atan2(R[4], R[0]);
}

void build_hopper(dWorldID w, const HopperParams& h, const FeetParams& f, const SolverParams& sp, double dt,
                  Foot foot, const HopperPose& p, HopperModel* m) {
  *m = HopperModel{};
  m->foot = foot;
  double ux = -std::sin(p.leg_angle), uy = std::cos(p.leg_angle);
  double sphi = std::sin(p.body_pitch), cphi = std::cos(p.body_pitch);

  // body: the balance arm. Every body is kept in the plane by remove_drift after each step, not by
  // a Plane2D joint: every force and joint axis of the hopper lies in (or along the normal of) the
  // plane, so the in-plane motion is the same, and the joint's three constraint rows cost 11 % of a
  // step's instructions (docs/performance.md, "Trimming the step")
  m->body = dBodyCreate(w);
  set_mass(m->body, h.body_mass, h.body_inertia);
  m->hip_in_body_y = -h.hip_offset;
  place(m->body, p.hip_x - h.hip_offset * sphi, p.hip_y + h.hip_offset * cphi, p.body_pitch);

  // upper leg (hip joint) and lower leg (slider), split by lower_leg_fraction
  double fl = h.lower_leg_fraction;
  double cu = 0.3 * h.leg_rest_length, cl = 0.2 * h.leg_rest_length;
  m->hip_in_upper_y = cu;
  m->ankle_in_lower_y = -cl;
  m->upper = dBodyCreate(w);
  set_mass(m->upper, h.leg_mass * (1 - fl), h.leg_inertia * (1 - fl));
  place(m->upper, p.hip_x - cu * ux, p.hip_y - cu * uy, p.leg_angle);
  double ax = p.hip_x - h.leg_rest_length * ux, ay = p.hip_y - h.leg_rest_length * uy;
  m->lower = dBodyCreate(w);
  set_mass(m->lower, h.leg_mass * fl, h.leg_inertia * fl);
  place(m->lower, ax + cl * ux, ay + cl * uy, p.leg_angle);

  // the hip: a ball joint. The plane is kept by remove_drift, and of a hinge's five rows only two act
  // in the plane (the anchor's x and y); a ball joint has those and the anchor's z: two rows
  // fewer for the solver (9 % of a step's instructions), and the same motion
  m->hip = dJointCreateBall(w, nullptr);
  dJointAttach(m->hip, m->body, m->upper);
  dJointSetBallAnchor(m->hip, p.hip_x, p.hip_y, 0);

  // the leg: a piston (a slider that may also turn about its own axis). Its position = extension
  // beyond full length (<= 0), with stops at full extension and compression. Of a slider's five rows
  // only two act in the plane (across the axis, and the turn about z); the piston drops the row
  // that stops the turn about the leg's own axis, which no force of the planar hopper excites
  // (remove_drift keeps the plane): one row fewer for the solver
  m->slider = dJointCreatePiston(w, nullptr);
  dJointAttach(m->slider, m->upper, m->lower);
  dJointSetPistonAnchor(m->slider, ax, ay, 0);
  dJointSetPistonAxis(m->slider, ux, uy, 0);
  dJointSetPistonParam(m->slider, dParamLoStop, -h.leg_travel);
  dJointSetPistonParam(m->slider, dParamHiStop, 0.0);
  dJointSetPistonParam(m->slider, dParamStopERP, sp.joint_stop_erp);
  dJointSetPistonParam(m->slider, dParamStopCFM, sp.leg_stop_cfm);
  dJointSetPistonParam(m->slider, dParamBounce, 0.0);

  // arm collision box on the body
  HopperGeom& arm = m->geoms[m->n_geoms++];
  arm.geom = dCreateBox(nullptr, h.arm_length, h.arm_thickness, 0.1);
  dGeomSetBody(arm.geom, m->body);
  arm.body = m->body;
  arm.kind = PartKind::arm;

  build_foot(w, f, sp, dt, ax, ay, p.leg_angle, m);
  // each part's contact mass, once: the joints it walks are fixed for the run
  for (int i = 0; i < m->n_geoms; ++i) m->geoms[i].contact_mass = contact_mass(m->geoms[i].body);

  // every body starts with the same velocity
  dBodyID bodies[kMaxHopperBodies];
  for (int i = 0, n = hopper_bodies(*m, bodies); i < n; ++i) dBodySetLinearVel(bodies[i], p.vx, p.vy, 0);
}

int hopper_bodies(const HopperModel& m, dBodyID out[kMaxHopperBodies]) {
  int n = 0;
  for (dBodyID b : {m.body, m.upper, m.lower, m.foot_body, m.heel_body})
    if (b) out[n++] = b;
  return n;
}

double hopper_mass(const HopperModel& m) {
  dBodyID bodies[kMaxHopperBodies];
  double total = 0;
  for (int i = 0, n = hopper_bodies(m, bodies); i < n; ++i) {
    dMass dm;
    dBodyGetMass(bodies[i], &dm);
    total += dm.mass;
  }
  return total;
}

double unsprung_mass(const HopperModel& m) {
  double total = 0;
  for (dBodyID b : {m.lower, m.foot_body, m.heel_body})
    if (b) {
      dMass dm;
      dBodyGetMass(b, &dm);
      total += dm.mass;
    }
  return total;
}

namespace {

bool plus_zero(double x) { return x == 0 && !std::signbit(x); }

}  // namespace

void remove_drift(const HopperModel& m) {
  dBodyID bodies[kMaxHopperBodies];
  for (int i = 0, n = hopper_bodies(m, bodies); i < n; ++i) {
    dBodyID b = bodies[i];
    const dReal* p = dBodyGetPosition(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* wv = dBodyGetAngularVel(b);
    // every force and joint row of the model lies in the plane or along its normal, so these are
    // exactly +0 after a step (counted over whole runs); set only when they are not
    if (!plus_zero(p[2])) dBodySetPosition(b, p[0], p[1], 0);
    if (!plus_zero(v[2])) dBodySetLinearVel(b, v[0], v[1], 0);
    if (!plus_zero(wv[0]) || !plus_zero(wv[1])) dBodySetAngularVel(b, 0, 0, wv[2]);
    // the rotation about z nearest the body's: its quaternion (w, x, y, z) without the x and y parts
    // (ODE normalises it), which is cheaper than the angle's atan2 and a rotation matrix. With x and
    // y already +0 the set only normalises again what the step normalised; where that would leave
    // w and z as they are (two steps in three), the body already has that rotation and the set,
    // with its rotation matrix, is skipped (ODE's normalisation: each part times 1 / sqrt(q·q))
    const dReal* q = dBodyGetQuaternion(b);
    if (plus_zero(q[1]) && plus_zero(q[2])) {
      const double l = q[0] * q[0] + q[3] * q[3];
      if (l == 1.0) continue;  // 1 / sqrt(1) = 1
      const double r = 1.0 / std::sqrt(l);
      if (q[0] * r == q[0] && q[3] * r == q[3]) continue;
    }
    const dQuaternion planar = {q[0], 0, 0, q[3]};
    dBodySetQuaternion(b, planar);
  }
}

void translate_hopper(const HopperModel& m, double dx, double dy) {
  dBodyID bodies[kMaxHopperBodies];
  for (int i = 0, n = hopper_bodies(m, bodies); i < n; ++i) {
    dBodyID b = bodies[i];
    const dReal* p = dBodyGetPosition(b);
    dBodySetPosition(b, p[0] + dx, p[1] + dy, 0);
  }
}

PlanarVelocities planar_velocities(const HopperModel& m) {
  PlanarVelocities pv;
  dBodyID bodies[kMaxHopperBodies];
  pv.n = hopper_bodies(m, bodies);
  for (int i = 0; i < pv.n; ++i) {
    const dReal* v = dBodyGetLinearVel(bodies[i]);
    pv.v[i][0] = v[0];
    pv.v[i][1] = v[1];
    pv.v[i][2] = dBodyGetAngularVel(bodies[i])[2];
  }
  return pv;
}

void trapezoid_positions(const HopperModel& m, const PlanarVelocities& before, double h) {
  const PlanarVelocities after = planar_velocities(m);
  dBodyID bodies[kMaxHopperBodies];
  const int n = std::min(hopper_bodies(m, bodies), before.n);
  // Two rigid groups turn about the hip: the body, and the leg with its foot (upper leg's spin). The
  // foot springs and the leg's stop keep ODE's own step: the mean-velocity position of an explicit
  // spring gains energy every step (by (ω h)²/2; applied to every body, a run at 10 ms flight steps
  // ended in sim_error).
  double hx, hy;
  hip_point(m, &hx, &hy);
  // each group's turn d: cos and sin of d (positions) and of d/2 (quaternions), group 0 the body
  struct Turn {
    double c, s, half_c, half_s;
  } turn[2];
  for (int g = 0; g < 2; ++g) {
    const double d = -0.5 * h * (after.v[g][2] - before.v[g][2]);
    turn[g] = {std::cos(d), std::sin(d), std::cos(0.5 * d), std::sin(0.5 * d)};
  }
  double mass = 0, mvx = 0, mvy = 0, sx = 0, sy = 0;
  double moved[kMaxHopperBodies][2];
  for (int i = 0; i < n; ++i) {
    dMass dm;
    dBodyGetMass(bodies[i], &dm);
    const double c = turn[i == 0 ? 0 : 1].c, s = turn[i == 0 ? 0 : 1].s;
    const dReal* p = dBodyGetPosition(bodies[i]);
    const double rx = p[0] - hx, ry = p[1] - hy;
    moved[i][0] = hx + c * rx - s * ry;
    moved[i][1] = hy + s * rx + c * ry;
    mass += dm.mass;
    mvx += dm.mass * (after.v[i][0] - before.v[i][0]);
    mvy += dm.mass * (after.v[i][1] - before.v[i][1]);
    sx += dm.mass * (moved[i][0] - p[0]);
    sy += dm.mass * (moved[i][1] - p[1]);
  }
  if (mass <= 0) return;
  // the shift that puts the centre of mass at its own mean-velocity position (under gravity alone a
  // rise of g h²/2)
  const double dx = -0.5 * h * mvx / mass - sx / mass, dy = -0.5 * h * mvy / mass - sy / mass;
  for (int i = 0; i < n; ++i) {
    dBodyID b = bodies[i];
    dBodySetPosition(b, moved[i][0] + dx, moved[i][1] + dy, 0);
    // a turn by d about z: the planar quaternion (w, 0, 0, z) times (cos d/2, 0, 0, sin d/2)
    const double c = turn[i == 0 ? 0 : 1].half_c, s = turn[i == 0 ? 0 : 1].half_s;
    const dReal* q = dBodyGetQuaternion(b);
    const dQuaternion turned = {q[0] * c - q[3] * s, 0, 0, q[3] * c + q[0] * s};
    dBodySetQuaternion(b, turned);
  }
}

double lowest_foot_point(const HopperModel& m) {
  double low = 1e300;
  for (int i = 0; i < m.n_geoms; ++i) {
    const HopperGeom& g = m.geoms[i];
    if (!g.is_foot) continue;
    dReal aabb[6];
    dGeomGetAABB(g.geom, aabb);
    low = std::fmin(low, aabb[2]);
  }
  return low;
}

void hip_point(const HopperModel& m, double* x, double* y) {
  dVector3 r;
  dBodyGetRelPointPos(m.body, 0, m.hip_in_body_y, 0, r);
  *x = r[0];
  *y = r[1];
}

void ankle_point(const HopperModel& m, double* x, double* y) {
  dVector3 r;
  dBodyGetRelPointPos(m.lower, 0, m.ankle_in_lower_y, 0, r);
  *x = r[0];
  *y = r[1];
}

}  // namespace hop
