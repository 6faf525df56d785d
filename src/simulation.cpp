// simulation.cpp: one run of the ODE hopper — world set-up, the physics step with contacts, the
// harness step (sensors, controller, anti-slip, recording, fall checks) and the public interface.
#include "simulation.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "feet.h"
#include "sim_world.h"
#include "terrain_collider.h"

namespace hop {

namespace {

constexpr double kGravity = 9.81;

/// Passive axial force of the leg (N, > 0 extends it) at slider position x (m, <= 0 when
/// compressed) and rate v: the spring, plus the rubber bumper over the last leg_bumper_travel of
/// the travel (its damping acts only while it is being compressed further).
double leg_passive_force(const HopperParams& hp, double x, double v) {
  double f = -hp.leg_spring * x;
  double depth = -x - (hp.leg_travel - hp.leg_bumper_travel);
  if (hp.leg_bumper_travel > 0 && depth > 0)
    f += std::max(0.0, hp.leg_bumper_stiffness * depth + hp.leg_bumper_damping * std::max(0.0, -v));
  return f;
}

/// An ODE error or debug message, turned into a C++ exception that ends the run as sim_error.
struct OdeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void ode_fail(int num, const char* msg, va_list ap) {
  char buf[400];
  std::vsnprintf(buf, sizeof buf, msg, ap);
  char out[480];
  std::snprintf(out, sizeof out, "ODE error %d: %s", num, buf);
  throw OdeError(out);
}
void ode_error_handler(int num, const char* msg, va_list ap) { ode_fail(num, msg, ap); }
void ode_message_handler(int, const char*, va_list) {}  // warnings: the run's own checks decide

bool finite3(const dReal* v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

}  // namespace

// --- process and thread set-up -----------------------------------------------------------------

void ode_init_process() {
  static bool done = false;
  if (done) return;
  done = true;
  dInitODE2(0);
  dSetErrorHandler(&ode_error_handler);
  dSetDebugHandler(&ode_error_handler);
  dSetMessageHandler(&ode_message_handler);
  register_terrain_geom_class();
}

void ode_init_thread() { dAllocateODEDataForThread(dAllocateMaskAll); }

// --- the world -----------------------------------------------------------------------------------

SimWorld::SimWorld(const Terrain& terr, const SimParams& s) : terrain(&terr), sim(s) {
  world = dWorldCreate();
  dWorldSetGravity(world, 0, -kGravity, 0);
  dWorldSetERP(world, 0.2);
  dWorldSetCFM(world, 1e-9);
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading_), threading_);
  group_ = dJointGroupCreate(0);
  terrain_geom_ = create_terrain_geom(terrain);
  // obstacles: static boxes, or kinematic bodies when they move
  for (const Obstacle& o : terrain->obstacles) {
    ObstaclePose p = obstacle_pose_at(*terrain, o, 0.0);
    dGeomID g = dCreateBox(nullptr, o.width, o.height, 0.2);
    dBodyID b = nullptr;
    if (o.vx != 0 && o.travel > 0) {
      b = dBodyCreate(world);
      dBodySetKinematic(b);
      dGeomSetBody(g, b);
    }
    dGeomSetPosition(g, p.x, p.y_bottom + 0.5 * o.height, 0);
    obstacle_geoms_.push_back(g);
    obstacle_bodies_.push_back(b);
  }
  std::memset(feedback, 0, sizeof feedback);
}

SimWorld::~SimWorld() {
  for (dGeomID g : obstacle_geoms_) dGeomDestroy(g);
  for (int i = 0; i < model.n_geoms; ++i) dGeomDestroy(model.geoms[i].geom);
  if (terrain_geom_) dGeomDestroy(terrain_geom_);
  if (group_) dJointGroupDestroy(group_);
  if (world) dWorldDestroy(world);
  if (threading_) dThreadingFreeImplementation(threading_);
}

void SimWorld::move_obstacles() {
  // kinematic obstacles: velocity that brings them to their pose at t + dt
  for (std::size_t i = 0; i < obstacle_bodies_.size(); ++i) {
    dBodyID b = obstacle_bodies_[i];
    if (!b) continue;
    const Obstacle& o = terrain->obstacles[i];
    ObstaclePose p0 = obstacle_pose_at(*terrain, o, t), p1 = obstacle_pose_at(*terrain, o, t + sim.dt);
    dBodySetPosition(b, p0.x, p0.y_bottom + 0.5 * o.height, 0);
    dBodySetLinearVel(b, (p1.x - p0.x) / sim.dt, (p1.y_bottom - p0.y_bottom) / sim.dt, 0);
  }
}

void SimWorld::collide() {
  n_contacts = 0;
  const int stride = static_cast<int>(sizeof(dContactGeom));
  for (int gi = 0; gi < model.n_geoms; ++gi) {
    const HopperGeom& hg = model.geoms[gi];
    bool first = true;
    // one pass for the ground, then one per obstacle whose box overlaps
    for (int target = -1; target < static_cast<int>(obstacle_geoms_.size()); ++target) {
      int n;
      if (target < 0) {
        n = dCollide(hg.geom, terrain_geom_, kPerPair, cg_, stride);
      } else {
        dReal a[6], b[6];
        dGeomGetAABB(hg.geom, a);
        dGeomGetAABB(obstacle_geoms_[static_cast<std::size_t>(target)], b);
        if (a[1] < b[0] || b[1] < a[0] || a[3] < b[2] || b[3] < a[2]) continue;
        n = dCollide(hg.geom, obstacle_geoms_[static_cast<std::size_t>(target)], kPerPair, cg_, stride);
      }
      dBodyID other = target < 0 ? nullptr : obstacle_bodies_[static_cast<std::size_t>(target)];
      for (int k = 0; k < n && n_contacts < kMaxContacts; ++k) {
        const dContactGeom& g = cg_[k];
        int seg = target < 0 ? g.side1 : segment_index_at(*terrain, g.pos[0]);
        const Material& mat = target < 0 ? terrain->segments[static_cast<std::size_t>(seg)].material
                                         : terrain->obstacles[static_cast<std::size_t>(target)].material;
        if (first) {
          // stick/slip from the tangential speed of this part at its contact
          dVector3 v;
          dBodyGetPointVel(hg.body, g.pos[0], g.pos[1], 0, v);
          if (other) {
            const dReal* vo = dBodyGetLinearVel(other);
            v[0] -= vo[0];
            v[1] -= vo[1];
          }
          update_friction_state(friction[gi], v[0] * g.normal[1] - v[1] * g.normal[0], sim.stick_speed,
                                sim.slide_speed);
          first = false;
        }
        dContact c;
        make_contact(c, g, mat, hg.material, friction[gi], sim.dt);
        dJointID j = dJointCreateContact(world, group_, &c);
        dJointAttach(j, hg.body, other);
        dJointFeedback* fb = &feedback[n_contacts];
        std::memset(fb, 0, sizeof *fb);
        dJointSetFeedback(j, fb);
        ContactRec& r = recs[n_contacts++];
        r.geom = gi;
        r.segment = seg;
        r.obstacle = target;
        r.px = g.pos[0];
        r.py = g.pos[1];
        r.nx = g.normal[0];
        r.ny = g.normal[1];
      }
    }
  }
}

void SimWorld::physics_step() {
  move_obstacles();
  collide();
  dWorldStep(world, sim.dt);
  if (model.body) remove_drift(model);
  // free test bodies stay in the plane too
  for (int gi = 0; gi < model.n_geoms; ++gi) {
    dBodyID b = model.geoms[gi].body;
    if (b == model.body || b == model.upper || b == model.lower || b == model.foot_body) continue;
    HopperModel single;
    single.foot_body = b;
    remove_drift(single);
  }
  // contact forces are in `feedback` until the next step; the joints themselves go now
  dJointGroupEmpty(group_);
  t += sim.dt;
  ++steps;
}

namespace {

TestBody add_test_geom(SimWorld& w, double mass, dGeomID g, double x, double y, double angle, double inertia) {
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
  HopperGeom& hg = w.model.geoms[w.model.n_geoms++];
  hg.geom = g;
  hg.body = tb.body;
  hg.kind = PartKind::block;
  hg.is_foot = true;
  return tb;
}

}  // namespace

TestBody add_test_sphere(SimWorld& w, double mass, double r, double x, double y) {
  return add_test_geom(w, mass, dCreateSphere(nullptr, r), x, y, 0, 0.4 * mass * r * r);
}

TestBody add_test_box(SimWorld& w, double mass, double lx, double ly, double x, double y, double angle) {
  return add_test_geom(w, mass, dCreateBox(nullptr, lx, ly, 0.1), x, y, angle, mass * (lx * lx + ly * ly) / 12);
}

// --- a full run ------------------------------------------------------------------------------------

SimRun::SimRun(const Terrain& terrain, char foot, const Config& c, const std::string& variant,
               const RunOptions& opt)
    : w(terrain, c.sim), cfg(c) {
  dRandSetSeed(static_cast<unsigned long>(opt.seed));
  const ControllerParams& cp = cfg.controller;
  const HopperParams& hp = cfg.hopper;
  RunRecord& rec = result.record;
  rec.terrain = terrain.index;
  rec.terrain_class = terrain.terrain_class;
  rec.foot = foot;
  rec.variant = variant;
  rec.dt = cfg.sim.dt;
  duration_ = cfg.batch.duration_s;
  rec.samples.reserve(static_cast<std::size_t>(std::ceil(duration_ / cfg.sim.dt)) + 2);
  trace_period_ = opt.trace_period_s;
  if (trace_period_ > 0) result.trace.reserve(static_cast<std::size_t>(duration_ / trace_period_) + 2);
  control_every_ = std::max(1L, std::lround(cp.control_period_s / cfg.sim.dt));
  bound_every_ = cp.anti_slip_period_s > 0 ? std::max(1L, std::lround(cp.anti_slip_period_s / cfg.sim.dt)) : 1;
  adaptive_ = adaptive_start(cp);
  k_used_ = anti_slip_k(cp, adaptive_);

  // start in flight over the run-up, moving at the desired speed, the leg at its neutral angle
  HopperPose pose;
  pose.hip_x = terrain.start_x;
  pose.vx = cp.desired_speed;
  SensorReadings s0;
  s0.body_vx = cp.desired_speed;
  s0.leg_length = hp.leg_rest_length;
  pose.leg_angle = flight_leg_angle(cp, s0);
  double g0 = ground_height_at(terrain, pose.hip_x);
  pose.hip_y = g0 + hp.leg_rest_length + 0.5;
  build_hopper(w.world, hp, cfg.feet, foot, pose, &w.model);
  double low = lowest_foot_point(w.model);
  translate_hopper(w.model, 0, g0 + hp.start_height - low);
  double hx, hy;
  hip_point(w.model, &hx, &hy);
  rec.start_x = hx;
  e0_ = energy();
  read_sensors();
  if (trace_period_ > 0) {
    // the start pose is the first trace row
    ServoSample smp;
    smp.foot_x = static_cast<float>(hx);
    record_trace(smp);
  }
}

double SimRun::energy() const {
  double e = 0;
  dBodyID bodies[] = {w.model.body, w.model.upper, w.model.lower, w.model.foot_body};
  for (dBodyID b : bodies) {
    dMass m;
    dBodyGetMass(b, &m);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* a = dBodyGetAngularVel(b);
    const dReal* p = dBodyGetPosition(b);
    e += 0.5 * m.mass * (v[0] * v[0] + v[1] * v[1]) + 0.5 * m.I[10] * a[2] * a[2] + m.mass * kGravity * p[1];
  }
  return e;
}

void SimRun::read_sensors() {
  const HopperModel& m = w.model;
  const HopperParams& hp = cfg.hopper;
  s_.leg_length = hp.leg_rest_length + dJointGetSliderPosition(m.slider);
  s_.leg_length_rate = dJointGetSliderPositionRate(m.slider);
  s_.leg_angle = body_angle(m.upper);
  s_.leg_angle_rate = dBodyGetAngularVel(m.upper)[2];
  s_.body_pitch = body_angle(m.body);
  s_.body_pitch_rate = dBodyGetAngularVel(m.body)[2];
  const dReal* v = dBodyGetLinearVel(m.body);
  s_.body_vx = v[0];
  s_.body_vy = v[1];
  // the 2-axis "ankle" sensor: ground force on the foot in the leg frame
  double ux = -std::sin(s_.leg_angle), uy = std::cos(s_.leg_angle);
  s_.foot_axial = foot_fx_ * ux + foot_fy_ * uy;
  s_.foot_lateral = foot_fx_ * uy - foot_fy_ * ux;
  s_.leg_force = leg_passive_force(hp, s_.leg_length - hp.leg_rest_length, 0.0) + thrust_applied_;
  s_.ground_angle = foot_ground_angle(m, cfg.feet, s_.leg_angle);
}

bool SimRun::harness_step() {
  if (ended_) return false;
  const ControllerParams& cp = cfg.controller;
  const HopperParams& hp = cfg.hopper;
  // locomotion controller at its own period; commands held between ticks
  if (w.steps % control_every_ == 0) cmd_ = control_step(cp, hp, s_);
  // anti-slip layer: final authority over Tb while the foot is loaded
  bool loaded = s_.foot_axial > cp.touchdown_load;
  // sensed slip: speed of the loaded foot part at its contact point (leg and foot kinematics)
  // (only while the leg pushes: a toe dragging at liftoff is not a friction limit)
  bool pushing = loaded && s_.leg_force > cp.touchdown_load;
  if (cp.friction_adaptive) adaptive_update(cp, adaptive_, pushing, last_slip_, cfg.sim.dt, &slipping_);
  k_used_ = anti_slip_k(cp, adaptive_);
  tb_applied_ = cmd_.tb;
  clipped_ = false;
  if (cp.anti_slip && loaded) {
    if (w.steps % bound_every_ == 0)
      bounds_ = anti_slip_bounds(s_.leg_length, s_.leg_force, s_.leg_angle - s_.ground_angle, k_used_);
    tb_applied_ = anti_slip_clip(cmd_.tb, bounds_, &clipped_);
  }
  thrust_applied_ = cmd_.thrust;
  apply_actuators(tb_applied_, thrust_applied_);

  w.physics_step();
  const HopperModel& m = w.model;

  // contact bookkeeping: foot total, arm normal force, the foot's main contact
  foot_fx_ = foot_fy_ = arm_fn_ = 0;
  main_contact_ = -1;
  double best_fn = 0;
  for (int i = 0; i < w.n_contacts; ++i) {
    const ContactRec& r = w.recs[i];
    const dReal* f = w.feedback[i].f1;
    double fn = f[0] * r.nx + f[1] * r.ny;
    if (m.geoms[r.geom].is_foot) {
      foot_fx_ += f[0];
      foot_fy_ += f[1];
      if (fn > best_fn) {
        best_fn = fn;
        main_contact_ = i;
      }
    } else {
      arm_fn_ += fn;
    }
  }
  read_sensors();
  record_sample();
  return !check_end();
}

void SimRun::apply_actuators(double tb, double thrust) {
  const HopperModel& m = w.model;
  const HopperParams& hp = cfg.hopper;
  dBodyAddTorque(m.upper, 0, 0, tb);
  dBodyAddTorque(m.body, 0, 0, -tb);
  // leg spring and bumper (model physics) plus the hop actuator
  double x = dJointGetSliderPosition(m.slider), v = dJointGetSliderPositionRate(m.slider);
  dJointAddSliderForce(m.slider, leg_passive_force(hp, x, v) - hp.leg_damping * v + thrust);
  apply_foot_springs(m);
}

void SimRun::record_sample() {
  const HopperModel& m = w.model;
  ServoSample smp;
  smp.t = w.t;
  double hx, hy;
  hip_point(m, &hx, &hy);
  smp.hip_x = static_cast<float>(hx);
  smp.hip_y = static_cast<float>(hy);
  smp.body_pitch = static_cast<float>(s_.body_pitch);
  smp.leg_angle = static_cast<float>(s_.leg_angle);
  double nx = 0, ny = 1;
  std::uint8_t flags = 0;
  if (main_contact_ >= 0) {
    const ContactRec& r = w.recs[main_contact_];
    smp.foot_x = static_cast<float>(r.px);
    smp.foot_y = static_cast<float>(r.py);
    nx = r.nx;
    ny = r.ny;
    smp.segment = r.segment;
    dVector3 v;
    dBodyGetPointVel(m.geoms[r.geom].body, r.px, r.py, 0, v);
    double vt = v[0] * ny - v[1] * nx;
    if (r.obstacle >= 0) {
      flags |= kObstacle;
      const Obstacle& o = w.terrain->obstacles[static_cast<std::size_t>(r.obstacle)];
      // relative to the (possibly moving) obstacle
      ObstaclePose p0 = obstacle_pose_at(*w.terrain, o, w.t - w.sim.dt), p1 = obstacle_pose_at(*w.terrain, o, w.t);
      double ovx = (p1.x - p0.x) / w.sim.dt, ovy = (p1.y_bottom - p0.y_bottom) / w.sim.dt;
      vt -= ovx * ny - ovy * nx;
    }
    smp.slip_speed = static_cast<float>(vt);
    last_slip_ = vt;
  } else {
    last_slip_ = 0;
    double ax, ay;
    ankle_point(m, &ax, &ay);
    smp.foot_x = static_cast<float>(ax);
    smp.foot_y = static_cast<float>(ay);
    smp.segment = segment_index_at(*w.terrain, hx);
  }
  double fn = foot_fx_ * nx + foot_fy_ * ny;
  smp.fn = static_cast<float>(std::max(fn, 0.0));
  smp.ft = static_cast<float>(foot_fx_ * ny - foot_fy_ * nx);
  smp.tb_cmd = static_cast<float>(cmd_.tb);
  smp.tb_applied = static_cast<float>(tb_applied_);
  smp.fh = static_cast<float>(s_.leg_force);
  smp.ground_angle_est = static_cast<float>(s_.ground_angle);
  if (fn > cfg.controller.touchdown_load) flags |= kFootContact;
  if (clipped_) flags |= kTbClipped;
  if (arm_fn_ > 0) flags |= kArmTouch;
  if (cmd_.law == ControlLaw::stance) flags |= kStanceLaw;
  smp.flags = flags;
  result.record.samples.push_back(smp);

  // trace at its own period
  if (trace_period_ > 0 && w.t + 1e-9 >= next_trace_) record_trace(smp);
}

void SimRun::record_trace(const ServoSample& smp) {
  const HopperModel& m = w.model;
  double hx = smp.hip_x, hy = smp.hip_y;
  hip_point(m, &hx, &hy);
  {
    next_trace_ += trace_period_;
    TraceSample tr;
    tr.t = w.t;
    dBodyID bodies[4] = {m.body, m.upper, m.lower, m.foot_body};
    for (int b = 0; b < 4; ++b) {
      const dReal* p = dBodyGetPosition(bodies[b]);
      tr.pose[b][0] = p[0];
      tr.pose[b][1] = p[1];
      tr.pose[b][2] = body_angle(bodies[b]);
    }
    tr.hip[0] = hx;
    tr.hip[1] = hy;
    ankle_point(m, &tr.ankle[0], &tr.ankle[1]);
    double half = 0.5 * cfg.hopper.arm_length, c = std::cos(s_.body_pitch), s = std::sin(s_.body_pitch);
    tr.arm[0][0] = tr.pose[0][0] - half * c;
    tr.arm[0][1] = tr.pose[0][1] - half * s;
    tr.arm[1][0] = tr.pose[0][0] + half * c;
    tr.arm[1][1] = tr.pose[0][1] + half * s;
    double xs[4], ys[4];
    tr.n_foot_pts = foot_outline(m, cfg.feet, xs, ys);
    for (int k = 0; k < tr.n_foot_pts; ++k) {
      tr.foot_pts[k][0] = xs[k];
      tr.foot_pts[k][1] = ys[k];
    }
    tr.fn = smp.fn;
    tr.ft = smp.ft;
    tr.arm_fn = arm_fn_;
    tr.tb_cmd = cmd_.tb;
    tr.tb_applied = tb_applied_;
    tr.thrust_cmd = cmd_.thrust;
    tr.leg_force = s_.leg_force;
    tr.leg_length = s_.leg_length;
    tr.stance_law = cmd_.law == ControlLaw::stance ? 1 : 0;
    tr.ground_angle_est = s_.ground_angle;
    tr.ground_angle_true = ground_slope_at(*w.terrain, smp.foot_x);
    tr.k_used = k_used_;
    tr.clipped = clipped_ ? 1 : 0;
    result.trace.push_back(tr);
  }
}

void SimRun::end(Outcome o, FallCause c, const std::string& msg) {
  ended_ = true;
  RunEnd& e = result.record.end;
  e.outcome = o;
  e.cause = c;
  e.sim_time_s = w.t;
  e.message = msg;
  if (o != Outcome::completed) {
    e.fall_time_s = w.t;
    if (w.model.body) {
      double hx, hy;
      hip_point(w.model, &hx, &hy);
      e.fall_x_m = std::isfinite(hx) ? hx : 0.0;
    }
  }
}

bool SimRun::check_end() {
  const HopperModel& m = w.model;
  // divergence
  dBodyID bodies[] = {m.body, m.upper, m.lower, m.foot_body};
  for (dBodyID b : bodies) {
    if (!finite3(dBodyGetPosition(b)) || !finite3(dBodyGetLinearVel(b)) || !finite3(dBodyGetAngularVel(b))) {
      end(Outcome::sim_error, FallCause::sim_error, "non-finite body state (NaN or infinity)");
      return true;
    }
  }
  // a body turning more than 2 rad per step: the integration is meaningless, and the next step may
  // reach NaN inside dWorldStep, where ODE's error (dNormalize4) aborts the process instead of
  // ending the run (the exception cannot unwind through ODE's stepper jobs)
  for (dBodyID b : bodies) {
    const dReal* av = dBodyGetAngularVel(b);
    if (std::sqrt(av[0] * av[0] + av[1] * av[1] + av[2] * av[2]) * cfg.sim.dt > 2.0) {
      end(Outcome::sim_error, FallCause::sim_error, "runaway rotation: a body turns more than 2 rad per step");
      return true;
    }
  }
  double e = energy() - e0_;
  if (e > cfg.sim.max_energy) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "runaway energy: %.3g J above the start (limit %.3g J)", e, cfg.sim.max_energy);
    end(Outcome::sim_error, FallCause::sim_error, buf);
    return true;
  }
  const EvalParams& ev = cfg.eval;
  double hx, hy;
  hip_point(m, &hx, &hy);
  // falls
  if (std::fabs(s_.body_pitch) > ev.max_tilt_deg * M_PI / 180.0) {
    end(Outcome::fell, FallCause::tilt, "");
    return true;
  }
  if (hy - ground_height_at(*w.terrain, hx) < ev.collapse_fraction * cfg.hopper.leg_rest_length) {
    end(Outcome::fell, FallCause::collapse, "");
    return true;
  }
  if (arm_fn_ > 0) {
    if (arm_touch_since_ < 0) arm_touch_since_ = w.t;
    if (arm_fn_ > cfg.sim.arm_touch_force || w.t - arm_touch_since_ > cfg.sim.arm_touch_s) {
      end(Outcome::fell, FallCause::body_contact, "");
      return true;
    }
  } else {
    arm_touch_since_ = -1;
  }
  if (!(result.record.samples.back().flags & kFootContact)) last_unloaded_t_ = w.t;
  if (w.t - last_unloaded_t_ > ev.stall_s) {
    end(Outcome::stalled, FallCause::stall, "");
    return true;
  }
  // end of terrain or of time
  if (hx >= w.terrain->x_max() - 0.5 || hx <= w.terrain->x_min() + 0.1 || w.t + 0.5 * w.sim.dt >= duration_) {
    end(Outcome::completed, FallCause::none, "");
    return true;
  }
  return false;
}

void SimRun::run() {
  while (harness_step()) {
  }
}

// --- public interface -------------------------------------------------------------------------------

RunResult simulate_run(const Terrain& terrain, char foot, const Config& cfg, const std::string& variant,
                       const RunOptions& opt) {
  RunResult out;
  try {
    SimRun run(terrain, foot, cfg, variant, opt);
    try {
      run.run();
    } catch (const std::exception& e) {
      run.result.record.end = RunEnd{};
      RunEnd& end = run.result.record.end;
      end.outcome = Outcome::sim_error;
      end.cause = FallCause::sim_error;
      end.sim_time_s = end.fall_time_s = run.w.t;
      end.message = e.what();
    }
    out = std::move(run.result);
  } catch (const std::exception& e) {
    out.record.terrain = terrain.index;
    out.record.terrain_class = terrain.terrain_class;
    out.record.foot = foot;
    out.record.variant = variant;
    out.record.dt = cfg.sim.dt;
    out.record.end.outcome = Outcome::sim_error;
    out.record.end.cause = FallCause::sim_error;
    out.record.end.message = std::string("set-up failed: ") + e.what();
  }
  return out;
}

namespace {

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= c[i];
      h *= 1099511628211ull;
    }
  }
  template <class T>
  void add(const T& v) {
    bytes(&v, sizeof v);
  }
};

}  // namespace

std::uint64_t record_hash(const RunRecord& r) {
  Fnv f;
  for (const ServoSample& s : r.samples) {
    f.add(s.t); f.add(s.hip_x); f.add(s.hip_y); f.add(s.body_pitch); f.add(s.leg_angle);
    f.add(s.foot_x); f.add(s.foot_y); f.add(s.fn); f.add(s.ft); f.add(s.slip_speed);
    f.add(s.tb_cmd); f.add(s.tb_applied); f.add(s.fh); f.add(s.ground_angle_est);
    f.add(s.segment); f.add(s.flags);
  }
  f.add(static_cast<int>(r.end.outcome));
  f.add(static_cast<int>(r.end.cause));
  f.add(r.end.sim_time_s);
  return f.h;
}

}  // namespace hop
