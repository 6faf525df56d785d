// sim_world.h: internals of one run, shared by simulation.cpp, the physics tests and the benchmarks.
//
// A SimWorld owns one ODE world (with its own threading object), the terrain geom, the obstacles
// and the hopper, and steps them: physics_step() is bare ODE stepping with contacts (what
// BM_OdeStepOnly measures); SimRun::harness_step() adds sensors, controller, anti-slip, contact
// bookkeeping, evaluation and recording (BM_HarnessStep).
#pragma once

#include <ode/ode.h>

#include <string>
#include <vector>

#include "anti_slip.h"
#include "config.h"
#include "contact.h"
#include "controller.h"
#include "hopper_model.h"
#include "simulation.h"

namespace hop {

/// One contact created this step, with what it touched.
struct ContactRec {
  int geom = 0;        ///< index into HopperModel::geoms
  int segment = -1;    ///< terrain segment (ground contacts and the segment under obstacle contacts)
  int obstacle = -1;   ///< obstacle index, -1 = ground
  double px = 0, py = 0, nx = 0, ny = 1;  ///< contact point and normal (ground -> robot)
};

/// The world of one run: ODE objects and the per-step contact buffers (allocated once).
class SimWorld {
 public:
  static constexpr int kMaxContacts = 64;
  static constexpr int kPerPair = 8;

  SimWorld(const Terrain& terrain, const SimParams& sim);
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  /// Collide, step (dWorldStep), remove drift, read contact forces, empty the contact group.
  void physics_step();

  dWorldID world = nullptr;
  HopperModel model;
  const Terrain* terrain = nullptr;
  SimParams sim;
  double t = 0;
  long steps = 0;

  // contacts of the last step and their force on the robot (world frame)
  int n_contacts = 0;
  ContactRec recs[kMaxContacts];
  dJointFeedback feedback[kMaxContacts];
  FrictionState friction[kMaxHopperGeoms];

 private:
  void collide();
  void move_obstacles();

  dJointGroupID group_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;
  dGeomID terrain_geom_ = nullptr;
  std::vector<dGeomID> obstacle_geoms_;
  std::vector<dBodyID> obstacle_bodies_;  ///< kinematic bodies of moving obstacles (nullptr = static)
  dContactGeom cg_[kPerPair];
};

/// A hand-built world for physics tests: one free body with a sphere or a box geom on the terrain.
struct TestBody {
  dBodyID body = nullptr;
  dGeomID geom = nullptr;
};
/// Adds a free body (mass kg) with a sphere (radius r) to w's hopper-less world, in the plane.
TestBody add_test_sphere(SimWorld& w, double mass, double r, double x, double y);
/// Adds a free box (mass kg, size lx × ly), rotated by angle, in the plane.
TestBody add_test_box(SimWorld& w, double mass, double lx, double ly, double x, double y, double angle);

/// A full run in progress.
class SimRun {
 public:
  SimRun(const Terrain& terrain, char foot, const Config& cfg, const std::string& variant, const RunOptions& opt);

  /// One physics step of the full harness; false once the run has ended (see record.end).
  bool harness_step();
  /// Runs to the end; fills record.end.
  void run();
  /// Applies a balance torque and hop force plus the model's own springs (leg, foot joints);
  /// harness_step calls it, and a benchmark replays recorded commands with it.
  void apply_actuators(double tb, double thrust);
  /// The commands applied in the last harness step.
  double last_tb() const { return tb_applied_; }
  double last_thrust() const { return thrust_applied_; }

  SimWorld w;
  const Config& cfg;
  RunResult result;

 private:
  void read_sensors();
  void record_sample();
  void record_trace(const ServoSample& smp);
  bool check_end();
  void end(Outcome o, FallCause c, const std::string& msg);
  double energy() const;

  SensorReadings s_;
  Commands cmd_;
  AdaptiveK adaptive_;
  bool slipping_ = false;
  TorqueBounds bounds_;
  bool clipped_ = false;
  double tb_applied_ = 0, thrust_applied_ = 0, k_used_ = 0;
  double last_slip_ = 0;  ///< m/s, slip speed of the foot's main contact in the last step
  long control_every_ = 50, bound_every_ = 1;
  double duration_ = 40, next_trace_ = 0, trace_period_ = 0;
  double e0_ = 0;
  double last_unloaded_t_ = 0, arm_touch_since_ = -1;
  // foot / arm forces of the last step
  double foot_fx_ = 0, foot_fy_ = 0, arm_fn_ = 0;
  int main_contact_ = -1;
  bool ended_ = false;
};

}  // namespace hop
