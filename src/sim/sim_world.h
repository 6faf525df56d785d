// sim_world.h: internals of one run, shared by the sim's files, the physics tests and the benchmarks.
//
// A SimWorld owns one ODE world (with its own threading object), the terrain geom, the obstacles
// and the hopper, and steps them: physics_step() is bare ODE stepping with contacts (what
// BM_OdeStepOnly measures). SimRun::harness_step() adds sensors, the control loop, contact
// bookkeeping, fall rules and recording (BM_HarnessStep).
#pragma once

#include <ode/ode.h>

#include <algorithm>
#include <iterator>

#include <string>
#include <vector>

#include "control/control_loop.h"
#include "model/contact.h"
#include "model/feet.h"
#include "model/hopper_model.h"
#include "sim/simulation.h"

namespace hop {

/// One contact created this step, with what it touched.
struct ContactRec {
  int geom = 0;        ///< index into HopperModel::geoms
  int segment = -1;    ///< terrain segment (ground contacts and the segment under obstacle contacts)
  int obstacle = -1;   ///< obstacle index, -1 = ground
  double px = 0, py = 0, nx = 0, ny = 1;  ///< contact point and normal (ground -> robot)
  double depth = 0;    ///< m, penetration of the part into the ground (or obstacle)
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
  /// is for (SimRun::touchdown_substeps).
  double slip_risk_load(double near_limit) const;
  /// Joint readings of the present state, read once after each physics step and shared by the
  /// sensors and the next step's springs, leg force and foot stop motor.
  struct JointReadings {
    double foot_deflection = 0;  ///< rad, foot_joint_deflection
    double leg_x = 0;            ///< m, the leg slider's position (<= 0 compressed)
    double leg_rate = 0;         ///< m/s, its rate
  };
  const JointReadings& joints() {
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
  JointReadings joints_;
  bool joints_read_ = false;  ///< joints_ are the present state's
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

/// A hand-built world for physics tests: one free body with a sphere or a box geom on the terrain.
struct TestBody {
  dBodyID body = nullptr;
  dGeomID geom = nullptr;
};
/// Adds a free body (mass kg) with a sphere (radius r) to w's hopper-less world, in the plane.
TestBody add_test_sphere(SimWorld& w, double mass, double r, double x, double y);
/// Adds a free box (mass kg, size lx × ly), rotated by angle, in the plane.
TestBody add_test_box(SimWorld& w, double mass, double lx, double ly, double x, double y, double angle);

/// Where the ground pushes the foot, summed over this step's contacts (sim/sensors.cpp).
struct FootContact {
  double fx = 0, fy = 0;   ///< N, total ground force on the foot parts (world frame)
  double arm_fn = 0;       ///< N, normal force on the balance arm
  int main = -1;           ///< the foot contact with the largest normal force, -1 = none
  double max_depth = 0;    ///< m, deepest penetration of a foot part
};

/// A full run in progress.
class SimRun {
 public:
  SimRun(const Terrain& terrain, const SimSetup& setup, const RunOptions& opt);
  SimRun(const Terrain&& terrain, const SimSetup& setup, const RunOptions& opt) = delete;  ///< see SimWorld

  /// One physics step of the full harness; false once the run has ended (see record.end).
  bool harness_step();
  /// Runs to the end; fills record.end.
  void run();
  /// Applies a balance torque and hop force plus the model's own springs (leg, foot joints);
  /// harness_step calls it, and a benchmark replays recorded commands with it.
  void apply_actuators(double tb, double thrust);
  /// The commands applied in the last harness step.
  double last_tb() const { return act_.tb; }
  double last_thrust() const { return act_.thrust; }
  /// Physics steps the last harness step took (landing substeps; 1 otherwise), each of w.last_dt.
  int last_substeps() const { return substeps_; }
  /// Ends the run as sim_error with `msg` (an exception escaped the step).
  void fail(const std::string& msg);

  const SimSetup& setup;
  SimWorld w;
  RunResult result;

 private:
  void place_hopper(const Terrain& terrain);
  // sensors.cpp
  /// The ground forces of the last physics step (contact_ and the load cell read their mean over
  /// the servo period: with substeps, this step's and the earlier substeps' in period_).
  FootContact step_contact() const;
  double step_leg_force(double ux, double uy) const;  ///< the load cell along the leg axis (ux, uy)
  struct PeriodSums {
    double fx = 0, fy = 0, arm_fn = 0, max_depth = 0, leg_force = 0;
    int n = 0;
  };
  PeriodSums period_;  ///< the earlier substeps of this servo period
  void add_substep();
  void read_contacts();
  void read_sensors();
  double foot_slip_speed() const;
  double oracle_ground_angle() const;  ///< controller.ground_angle_oracle: the true slope under the foot
  // flight_step.cpp: the longer step of free flight
  struct BodyStates {
    int n = 0;
    dBodyID body[kMaxHopperBodies] = {};
    dReal pos[kMaxHopperBodies][3], rot[kMaxHopperBodies][12], vel[kMaxHopperBodies][3], avel[kMaxHopperBodies][3];
    double t = 0, last_dt = 0;
    long steps = 0;
    dJointFeedback leg_feedback;
  };
  /// Servo periods the next physics step may take: sim.flight_dt / sim.dt in free flight, else 1.
  long flight_steps() const;
  /// Physics steps for the next servo period of sim.dt: sim.touchdown_substeps while a landing is
  /// resolved, sim.slide_substeps while loaded parts slide or are about to (the larger if both), else
  /// 1 (run.cpp).
  int touchdown_substeps() const;
  BodyStates save_bodies() const;
  void restore_bodies(const BodyStates& s);
  // run.cpp
  void step_with(long n);
  void record_sample();
  void record_trace(const ServoSample& smp);
  // falls.cpp
  /// The fall rules and the end of the run, on the hip point and the ground under it (hip_).
  bool check_end();
  bool diverged(double ground);
  bool fell(double ground);
  void end(Outcome o, FallCause c, const std::string& msg);

  double contact_since_ = -1;     ///< s, when the present contact began (-1: none)
  int substeps_ = 1;              ///< physics steps of the last harness step
  double leg_axial_applied_ = 0;  ///< N, spring + bumper + damping + thrust applied in the last step
  double end_of_travel_x_ = 0;    ///< slider position at which the leg is at the end of its travel
  double energy_limit_ = 0;       ///< J, above the local ground: beyond it the run is a sim_error
  /// The hopper's bodies and their masses (fixed for the run), for the divergence checks.
  int n_bodies_ = 0;
  dBodyID bodies_[kMaxHopperBodies] = {};
  double body_mass_[kMaxHopperBodies] = {}, body_izz_[kMaxHopperBodies] = {};
  double hip_x_ = 0, hip_y_ = 0;  ///< m, the hip after the last step (read once for the record and the rules)
  ControlLoopParams loop_;
  ControlState ctl_;
  Actuation act_;
  SensorReadings s_;
  FootContact contact_;
  double next_trace_ = 0, trace_period_ = 0;
  double last_unloaded_t_ = 0, arm_touch_since_ = -1;
  long step_periods_ = 1;  ///< servo periods of the last physics step (> 1: a flight step)
  bool ended_ = false;
};

/// Passive axial force of the leg (N, > 0 extends it) at slider position x (m, <= 0 when
/// compressed) and rate v: the spring, plus the rubber bumper over the last leg_bumper_travel of
/// the travel (its damping acts only while it is being compressed further).
double leg_passive_force(const HopperParams& hp, double x, double v);

}  // namespace hop
