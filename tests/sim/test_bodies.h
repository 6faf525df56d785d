// test_bodies.h: hand-built worlds for the physics tests — one free body with a sphere or a box geom
// on the terrain, in a SimWorld that has no hopper.
#pragma once

#include <ode/ode.h>

#include "sim/world.h"

namespace hoptest {

/// A free test body and its geom (owned by the world: SimWorld destroys its model's geoms).
struct TestBody {
  dBodyID body = nullptr;
  dGeomID geom = nullptr;
};

/// Adds a free body (mass kg, the same inertia about every axis) carrying geom g at (x, y), turned by
/// angle, held in the plane by a Plane2D joint; its geom is a foot part, so its contacts are recorded.
inline TestBody add_test_geom(hop::SimWorld& w, double mass, dGeomID g, double x, double y, double angle,
                              double inertia) {
  TestBody tb;
  tb.body = dBodyCreate(w.world);
  dMass m;
  dMassSetZero(&m);
  dMassSetParameters(&m, mass, 0, 0, 0, inertia, inertia, inertia, 0, 0, 0);
  dBodySetMass(tb.body, &m);
  dBodySetPosition(tb.body, x, y, 0);
  dMatrix3 R;
  dRFromAxisAndAngle(R, 0, 0, 1, angle);
  dBodySetRotation(tb.body, R);
  dJointID p = dJointCreatePlane2D(w.world, nullptr);
  dJointAttach(p, tb.body, nullptr);
  tb.geom = g;
  dGeomSetBody(g, tb.body);
  hop::HopperGeom& hg = w.model.geoms[w.model.n_geoms++];
  hg.geom = g;
  hg.body = tb.body;
  hg.kind = hop::PartKind::block;
  hg.is_foot = true;
  hg.contact_mass = hop::contact_mass(tb.body);  // as build_hopper sets it for the hopper's parts
  return tb;
}

/// Adds a free body (mass kg) with a sphere (radius r) to w's hopper-less world, in the plane.
inline TestBody add_test_sphere(hop::SimWorld& w, double mass, double r, double x, double y) {
  return add_test_geom(w, mass, dCreateSphere(nullptr, r), x, y, 0, 0.4 * mass * r * r);
}

/// Adds a free box (mass kg, size lx × ly), rotated by angle, in the plane.
inline TestBody add_test_box(hop::SimWorld& w, double mass, double lx, double ly, double x, double y,
                             double angle) {
  return add_test_geom(w, mass, dCreateBox(nullptr, lx, ly, 0.1), x, y, angle, mass * (lx * lx + ly * ly) / 12);
}

}  // namespace hoptest
