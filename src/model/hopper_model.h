// hopper_model.h: the planar hopper as ODE bodies, joints and collision geoms.
//
// Bodies: the body (balance arm, root, Plane2D), the upper leg (z hinge at the hip), the lower leg
// (slider along the leg axis, hard stops at full extension and full compression) and the foot's
// bodies (feet.h). Angles counter-clockwise about +z; a leg-frame body's local +y is the leg axis
// u (ankle -> hip) and local +x the leg normal s (forward when the leg is vertical).
#pragma once

#include <ode/ode.h>

#include "model/contact.h"
#include "model/params.h"
#include "util/foot.h"

namespace hop {

/// What a collision geom is, for bookkeeping (forces per foot part, arm touches).
enum class PartKind : unsigned char { arm, heel, toe, sole, block, probe };

/// One collision geom of the hopper.
struct HopperGeom {
  dGeomID geom = nullptr;
  dBodyID body = nullptr;
  PartKind kind = PartKind::arm;
  PartMaterial material;
  bool is_foot = false;
  double contact_mass = 0;  ///< kg, what a contact of this part stops (model/contact.h contact_mass), set at build
};

/// Where and how the hopper starts.
struct HopperPose {
  double hip_x = 0, hip_y = 1.2;  ///< m
  double body_pitch = 0;          ///< rad
  double leg_angle = 0;           ///< rad from vertical
  double vx = 0, vy = 0;          ///< m/s, every body
};

constexpr int kMaxHopperGeoms = 6;

/// The built hopper: ODE handles (owned by the world) plus the geometry the sensors need.
struct HopperModel {
  Foot foot = Foot::C;
  dBodyID body = nullptr, upper = nullptr, lower = nullptr;
  dBodyID foot_body = nullptr;  ///< A: block, B: probe, C: foot (toe and sole)
  dBodyID heel_body = nullptr;  ///< C: the rubbery heel on its sprung slider (nullptr for A, B)
  dBodyID foot_parent = nullptr;  ///< the body the foot joint hangs from (lower leg; C: the heel)
  dJointID hip = nullptr;          ///< ball joint
  dJointID slider = nullptr;       ///< the leg: a piston (a slider free to turn about its axis)
  dJointID ankle = nullptr;        ///< the foot joint: a ball joint (A: ankle, B: probe, C: toe hinge)
  dJointID ankle_stops = nullptr;  ///< the foot joint's stops: a one-axis angular motor (feet.cpp)
  dJointID heel_slider = nullptr;  ///< C: heel slider along the leg axis (a piston)
  HopperGeom geoms[kMaxHopperGeoms];
  int n_geoms = 0;
  double hip_in_body_y = -0.4;  ///< hip in the body frame (0, this)
  double hip_in_upper_y = 0.3;  ///< hip in the upper-leg frame (0, this)
  double ankle_in_lower_y = -0.2;  ///< ankle in the lower-leg frame (0, this)
  // foot joint spring (A: ankle, B: probe, C: ankle)
  double joint_spring = 0, joint_damping = 0, joint_rest = 0;
  double joint_offset = 0;  ///< rad, foot joint angle when the joint is as built
  double ankle_zero = 0;    ///< rad, foot body angle minus its parent's as built
  // C's heel slider: an implicit spring whose stop ERP and CFM depend on the step (soft_contact)
  double heel_stiffness = 0, heel_damping = 0;  ///< N/m, N·s/m
  double tuned_dt = 0;  ///< s, the step the soft joints are tuned to now (tune_soft_joints)
};

constexpr int kMaxHopperBodies = 5;
/// The hopper's bodies (body, upper leg, lower leg, foot body, and C's heel); returns the count.
int hopper_bodies(const HopperModel& m, dBodyID out[kMaxHopperBodies]);
/// Total mass of the hopper's bodies, kg.
double hopper_mass(const HopperModel& m);
/// Mass below the leg spring (lower leg, foot body, C's heel), kg.
double unsprung_mass(const HopperModel& m);

/// Builds the hopper with foot `foot` at pose `p` in world w. Geoms are created in no space.
/// dt: the physics step the soft elements are tuned to.
void build_hopper(dWorldID w, const HopperParams& h, const FeetParams& f, const SolverParams& sp, double dt,
                  Foot foot, const HopperPose& p, HopperModel* m);

/// Sets the step-dependent parameters of the soft joints (C's heel slider: stop ERP and CFM from its
/// stiffness and damping) for a physics step of h seconds, so that the spring is the same at every step.
void tune_soft_joints(HopperModel* m, double h);

/// Planar angle of a body about z, rad.
double body_angle(dBodyID b);
/// Removes out-of-plane drift from every hopper body (z, vz, rotation and spin about x and y).
void remove_drift(const HopperModel& m);
/// Moves every hopper body by (dx, dy) (joints follow).
void translate_hopper(const HopperModel& m, double dx, double dy);

/// Planar velocities of the hopper's bodies (x, y, spin about z), in hopper_bodies order.
struct PlanarVelocities {
  int n = 0;
  double v[kMaxHopperBodies][3];
};
PlanarVelocities planar_velocities(const HopperModel& m);
/// After a flight step of h seconds that began with velocities `before`: puts the hopper where the
/// mean velocity over the step takes it rather than the end velocity (semi-implicit Euler's error
/// under a constant acceleration: g h²/2 under gravity, likewise for a leg turned by a steady hip
/// torque). The body and the leg (with the foot) each turn about the hip by -(their spin's change)
/// h/2, and the whole moves so that its centre of mass gets -(its velocity's change) h/2. Every joint
/// holds exactly; the foot springs and the leg's stop are left to ODE's step (see the .cpp).
void trapezoid_positions(const HopperModel& m, const PlanarVelocities& before, double h);
/// Lowest point of the hopper's foot geoms, m.
double lowest_foot_point(const HopperModel& m);
/// Hip and ankle in world coordinates.
void hip_point(const HopperModel& m, double* x, double* y);
void ankle_point(const HopperModel& m, double* x, double* y);

/// Gives body b a point mass with the same rotational inertia about every axis (only z matters
/// in the plane).
void set_mass(dBodyID b, double mass, double inertia);

}  // namespace hop
