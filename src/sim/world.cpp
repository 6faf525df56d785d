// world.cpp: the ODE world of one run — terrain geom, obstacles, collision, the physics step.
#include <algorithm>
#include <cstring>

#include "model/feet.h"
#include "model/terrain_collider.h"
#include "sim/world.h"

namespace hop {

SimWorld::SimWorld(const Terrain& terr, const SimParams& s, const SolverParams& sp)
    : terrain(&terr), sim(s), solver(sp), last_dt(s.dt) {
  world = dWorldCreate();
  dWorldSetGravity(world, 0, -sim.gravity, 0);
  dWorldSetERP(world, sim.world_erp);
  dWorldSetCFM(world, sim.world_cfm);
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
  std::memset(&leg_feedback, 0, sizeof leg_feedback);
}

SimWorld::~SimWorld() {
  for (dGeomID g : obstacle_geoms_) dGeomDestroy(g);
  for (int i = 0; i < model.n_geoms; ++i) dGeomDestroy(model.geoms[i].geom);
  if (terrain_geom_) dGeomDestroy(terrain_geom_);
  if (group_) dJointGroupDestroy(group_);
  if (world) dWorldDestroy(world);
  if (threading_) dThreadingFreeImplementation(threading_);
}

void SimWorld::move_obstacles(double h) {
  // kinematic obstacles: velocity that brings them to their pose at t + h
  for (std::size_t i = 0; i < obstacle_bodies_.size(); ++i) {
    dBodyID b = obstacle_bodies_[i];
    if (!b) continue;
    const Obstacle& o = terrain->obstacles[i];
    ObstaclePose p0 = obstacle_pose_at(*terrain, o, t), p1 = obstacle_pose_at(*terrain, o, t + h);
    dBodySetPosition(b, p0.x, p0.y_bottom + 0.5 * o.height, 0);
    dBodySetLinearVel(b, (p1.x - p0.x) / h, (p1.y_bottom - p0.y_bottom) / h, 0);
  }
}

namespace {

// the material a contact of this step or the last one meets: its segment's, or its obstacle's
const Material& contact_material(const Terrain& terrain, int segment, int obstacle) {
  return obstacle < 0 ? terrain.segments[static_cast<std::size_t>(segment)].material
                      : terrain.obstacles[static_cast<std::size_t>(obstacle)].material;
}

// velocity of `body` at (px, py) relative to `other` (nullptr = the ground), along the contact's
// fdir1 (the in-plane tangent of normal (nx, ny))
double tangential_speed(dBodyID body, dBodyID other, double px, double py, double nx, double ny) {
  dVector3 v;
  dBodyGetPointVel(body, px, py, 0, v);
  if (other) {
    const dReal* vo = dBodyGetLinearVel(other);
    v[0] -= vo[0];
    v[1] -= vo[1];
  }
  return v[0] * ny - v[1] * nx;
}

}  // namespace

void SimWorld::sum_part_friction() {
  PartFriction p;
  double fn_max[kMaxHopperGeoms] = {};
  for (int gi = 0; gi < kMaxHopperGeoms; ++gi) p.loaded[gi] = -1;
  for (int i = 0; i < n_contacts; ++i) {
    const ContactRec& r = recs[i];
    const dReal* f = feedback[i].f1;
    const double fn = normal_force(i);
    p.ft[r.geom] += f[0] * r.ny - f[1] * r.nx;  // along fdir1
    p.limit[r.geom] += contact_mu(contact_material(*terrain, r.segment, r.obstacle), model.geoms[r.geom].material,
                                  friction[r.geom]) *
                       std::max(fn, 0.0);
    p.fn[r.geom] += fn;
    if (p.loaded[r.geom] < 0 || fn > fn_max[r.geom]) {
      p.loaded[r.geom] = i;
      fn_max[r.geom] = fn;
    }
  }
  parts_ = p;
}

void SimWorld::collide() {
  // What each part's contacts did in the last step, read before this step's contacts overwrite
  // them (model/contact.h): the summed friction force along the ground against the summed mu·Fn
  // (with the mu each contact had: friction[] is still the state they were made with), and the
  // slip speed now at the most loaded of those contacts (parts_, summed after the last step).
  const PartFriction& p = parts_;
  for (int gi = 0; gi < model.n_geoms; ++gi) {
    FrictionState& f = friction[gi];
    f.had_contact = p.loaded[gi] >= 0;
    if (!f.had_contact) continue;
    const ContactRec& r = recs[p.loaded[gi]];
    dBodyID other = r.obstacle < 0 ? nullptr : obstacle_bodies_[static_cast<std::size_t>(r.obstacle)];
    f.speed = tangential_speed(model.geoms[gi].body, other, r.px, r.py, r.nx, r.ny);
    f.at_limit = friction_at_limit(p.ft[gi], p.limit[gi], f.speed);
  }
  n_contacts = 0;
  // each part: one pass for the ground, then one per obstacle whose box overlaps
  for (int gi = 0; gi < model.n_geoms; ++gi) {
    bool first = true;
    for (int target = -1; target < static_cast<int>(obstacle_geoms_.size()); ++target) {
      int n = collide_part(gi, target);
      for (int k = 0; k < n && n_contacts < kMaxContacts; ++k) {
        add_contact(gi, target, cg_[k], first);
        first = false;
      }
    }
  }
}

double SimWorld::slip_risk_load(double near_limit) const {
  if (n_contacts == 0) return 0;
  const PartFriction& p = parts_;
  double fn = 0;
  for (int gi = 0; gi < model.n_geoms; ++gi) {
    if (p.loaded[gi] < 0) continue;
    const bool near_bound = p.limit[gi] > 0 && std::fabs(p.ft[gi]) >= near_limit * p.limit[gi];
    if (friction[gi].sliding || near_bound) fn += p.fn[gi];
  }
  return fn;
}

int SimWorld::collide_part(int gi, int target) {
  const int stride = static_cast<int>(sizeof(dContactGeom));
  dGeomID part = model.geoms[gi].geom;
  if (target < 0) {
    // broad phase: a part whose box lies wholly above the highest ground under it cannot touch it
    // (exact for the collider's contacts, which need a corner or the sphere below a segment, or a
    // vertex inside the box); saves the narrow phase for the arm and for parts in flight
    dReal a[6];
    dGeomGetAABB(part, a);
    if (a[0] >= terrain->x_min() && a[1] <= terrain->x_max() && a[2] > ground_max_height(*terrain, a[0], a[1], &segment_hint_[gi]))
      return 0;
    return dCollide(part, terrain_geom_, kPerPair, cg_, stride);
  }
  dGeomID box = obstacle_geoms_[static_cast<std::size_t>(target)];
  dReal a[6], b[6];
  dGeomGetAABB(part, a);
  dGeomGetAABB(box, b);
  if (a[1] < b[0] || b[1] < a[0] || a[3] < b[2] || b[3] < a[2]) return 0;
  return dCollide(part, box, kPerPair, cg_, stride);
}

void SimWorld::add_contact(int gi, int target, const dContactGeom& g, bool first) {
  const HopperGeom& hg = model.geoms[gi];
  dBodyID other = target < 0 ? nullptr : obstacle_bodies_[static_cast<std::size_t>(target)];
  int seg = target < 0 ? g.side1 : segment_index_at(*terrain, g.pos[0]);
  const Material& mat = contact_material(*terrain, seg, target);
  if (first) {
    // stick/slip (model/contact.h): from the last step's contacts of this part, or, for a part
    // that was not touching, from its speed at this first contact
    FrictionState& f = friction[gi];
    if (!f.had_contact) {
      f.speed = tangential_speed(hg.body, other, g.pos[0], g.pos[1], g.normal[0], g.normal[1]);
      f.at_limit = false;
    }
    update_friction_state(f, sim.stick_speed, sim.slide_speed);
  }
  dContact c;
  make_contact(c, g, mat, hg.material, friction[gi], last_dt, solver.bounce_min_speed, hg.contact_mass);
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
  r.depth = g.depth;
}

void SimWorld::physics_step() { physics_step(sim.dt); }

void SimWorld::physics_step(double h, bool flight) {
  last_dt = h;  // contact ERP and CFM are tuned to it
  if (model.tuned_dt != h && model.body) tune_soft_joints(&model, h);
  move_obstacles(h);
  // a flight step has made sure nothing can touch (and the last step had no contact)
  if (!flight) collide();
  if (model.body) set_foot_stop_angle(model, joints().foot_deflection);
  PlanarVelocities before;
  if (flight && model.body) before = planar_velocities(model);
  dWorldStep(world, h);
  if (model.body) remove_drift(model);
  // ODE's semi-implicit Euler advances positions by the step's end velocity, where a constant
  // acceleration advances them by the mean: under gravity a body falls g h² in a step where it falls
  // g h²/2, and a leg turned by the hip torque (held for a controller tick) turns by α h² for α h²/2.
  // Over a flight that lowers the path by g h t/2 (6 mm at the apex of a 0.3 m hop at 5 ms, against
  // 1.2 mm at 1 ms) and turns the leg h/t further per tick (10 % of a 50 ms tick's turn at 5 ms).
  // After a flight step the body, the leg and the centre of mass are put at their mean-velocity
  // positions, so that flight under the held commands is the same at any step (docs/performance.md).
  if (flight && model.body) trapezoid_positions(model, before, h);
  // free test bodies stay in the plane too
  for (int gi = 0; gi < model.n_geoms; ++gi) {
    dBodyID b = model.geoms[gi].body;
    if (b == model.body || b == model.upper || b == model.lower || b == model.foot_body || b == model.heel_body)
      continue;
    HopperModel single;
    single.foot_body = b;
    remove_drift(single);
  }
  // contact forces are in `feedback` until the next step; the joints themselves go now
  sum_part_friction();
  dJointGroupEmpty(group_);
  joints_read_ = false;
  t += h;
  ++steps;
}

}  // namespace hop
