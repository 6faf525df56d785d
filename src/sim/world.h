// world.h: the ODE world of one run, shared by the run's stages, the physics tests and the benchmarks.
//
// A SimWorld owns one ODE world (with its own threading object), the terrain geom, the obstacles
// and the hopper's bodies, joints and geoms, and steps them: physics_step() is bare ODE stepping
// with contacts (what BM_OdeStepOnly measures). The run's stages (sim/run.h) add sensors, the
// control loop, contact bookkeeping, fall rules and recording (BM_HarnessStep).
#pragma once

#include <ode/ode.h>

#include <algorithm>
#include <iterator>

#include <vector>

#include "model/contact.h"
#include "model/feet.h"
#include "model/hopper_model.h"
#include "sim/params.h"
#include "terrain/terrain.h"

namespace hop {

/// One contact created this step, with what it touched.
struct ContactRec {
  int geom = 0;        ///< index into HopperModel::geoms
  int segment = -1;    ///< terrain segment (ground contacts and the segment under obstacle contacts)
  int obstacle = -1;   ///< obstacle index, -1 = ground
  double px = 0, py = 0, nx = 0, ny = 1;  ///< contact point and normal (ground -> robot)
  double depth = 0;    ///< m, penetration of the part into the ground (or obstacle)
};

/// The hopper's bodies and the world's clock at one moment: what a physics step changes and a flight
/// step taken back puts back (sim/flight_step.cpp). ODE normalises the rotation it is given, so a
/// restored body can differ from the saved one in the last bit of its rotation.
struct WorldSnapshot {
  int n = 0;
  dBodyID body[kMaxHopperBodies] = {};
  dReal pos[kMaxHopperBodies][3], rot[kMaxHopperBodies][12], vel[kMaxHopperBodies][3], avel[kMaxHopperBodies][3];
  double t = 0, last_dt = 0;
  long steps = 0;
  dJointFeedback leg_feedback;
};

/// The world of one run: ODE objects and the per-step contact buffers (allocated once).
class SimWorld {
 public:
  static constexpr int kMaxContacts = 64;
  static constexpr int kPerPair = 8;

  SimWorld(const Terrain& terrain, const SimParams& sim, const SolverParams& solver);
  /// The world keeps a pointer to its terrain: a temporary one would be gone after this line.
  SimWorld(const Terrain&& terrain, const SimParams& sim, const SolverParams& solver) = delete;
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  /// Collide, step (dWorldStep), remove drift, read contact forces, empty the contact group.
  void physics_step();
  /// The same for a step of h seconds. A flight step (sim/flight_step.cpp, which has made sure that no
  /// part can touch anything) skips collision and corrects the integrator's fall under gravity.
  void physics_step(double h, bool flight = false);
  /// The smallest gap, m, between any hopper part and the ground or an obstacle that the part could
  /// close within `horizon` seconds: its bounding box against the highest ground under the box's
  /// reach, less the reach (sim/flight_step.cpp). With horizon 0, the gap now.
  double clearance(double horizon) const;
  /// N, the normal force of the last step's parts that slid (friction state sliding) or whose friction
  /// reached near_limit × its Coulomb bound (a stick about to slip): the load that sim.slide_substeps
  /// is for (touchdown_substeps, sim/run.cpp).
  double slip_risk_load(double near_limit) const;
  /// Joint readings of the present state, read once after each physics step and shared by the
  /// sensors and the next step's springs, leg force and foot stop motor.
  struct JointReadings {
    double foot_deflection = 0;  ///< rad, foot_joint_deflection
    double leg_x = 0;            ///< m, the leg slider's position (<= 0 compressed)
    double leg_rate = 0;         ///< m/s, its rate
  };
  const JointReadings& joints() const {
    if (!joints_read_) {
      joints_.foot_deflection = foot_joint_deflection(model);
      joints_.leg_x = dJointGetPistonPosition(model.slider);
      joints_.leg_rate = dJointGetPistonPositionRate(model.slider);
      joints_read_ = true;
    }
    return joints_;
  }
  /// The bodies were moved or turned outside a physics step (a flight step taken back).
  void state_set() { joints_read_ = false; }
  /// The hopper's bodies and the clock now, and back to them (sim/flight_step.cpp).
  WorldSnapshot snapshot() const;
  void restore(const WorldSnapshot& s);
  /// N, the normal force on the robot of the last step's contact i (its feedback along its normal).
  double normal_force(int i) const {
    const dReal* f = feedback[i].f1;
    return f[0] * recs[i].nx + f[1] * recs[i].ny;
  }

  dWorldID world = nullptr;
  HopperModel model;
  const Terrain* terrain = nullptr;
  SimParams sim;
  SolverParams solver;
  double t = 0;
  long steps = 0;
  double last_dt = 0;  ///< s, the length of the step in progress, then of the last one

  // contacts of the last step and their force on the robot (world frame)
  int n_contacts = 0;
  ContactRec recs[kMaxContacts];
  dJointFeedback feedback[kMaxContacts];
  FrictionState friction[kMaxHopperGeoms];
  dJointFeedback leg_feedback;  ///< the leg slider's constraint force (its stops) in the last step

 private:
  /// What each part's contacts did in a step: summed once after it (physics_step), read by the next
  /// step's collide and by slip_risk_load.
  struct PartFriction {
    double ft[kMaxHopperGeoms] = {};     ///< N, summed friction force along the ground (fdir1)
    double limit[kMaxHopperGeoms] = {};  ///< N, summed mu·max(Fn, 0), with the mu each contact had
    double fn[kMaxHopperGeoms] = {};     ///< N, summed normal force
    int loaded[kMaxHopperGeoms];         ///< the part's most loaded contact, -1: none
    PartFriction() { std::fill(std::begin(loaded), std::end(loaded), -1); }
  };
  PartFriction parts_;  ///< the last step's
  mutable JointReadings joints_;     ///< a cache of the present state's (joints)
  /// per part, the terrain segment under its box's left end at its last query (segment_index_near)
  mutable int segment_hint_[kMaxHopperGeoms] = {};
  mutable bool joints_read_ = false;  ///< joints_ are the present state's
  void sum_part_friction();
  void collide();
  int collide_part(int gi, int target);
  void add_contact(int gi, int target, const dContactGeom& g, bool first);
  void move_obstacles(double h);

  dJointGroupID group_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;
  dGeomID terrain_geom_ = nullptr;
  std::vector<dGeomID> obstacle_geoms_;
  std::vector<dBodyID> obstacle_bodies_;  ///< kinematic bodies of moving obstacles (nullptr = static)
  dContactGeom cg_[kPerPair];
};

}  // namespace hop
