// contact.cpp: one contact's surface parameters.
#include "model/contact.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hop {

bool friction_at_limit(double ft, double limit, double slip_speed) {
  return limit > 0 && std::fabs(ft) >= (1.0 - kFrictionLimitTol) * limit && std::fabs(slip_speed) > kHoldSpeed;
}

void update_friction_state(FrictionState& f, double stick_speed, double slide_speed) {
  double v = std::fabs(f.speed);
  if (!f.sliding) {
    if (f.at_limit || v > slide_speed) f.sliding = true;
  } else if (v < stick_speed) {
    bool reversed = f.had_contact && f.speed * f.last_speed < 0;
    if (!f.at_limit || reversed) f.sliding = false;
  }
  f.last_speed = f.speed;
}

double contact_mu(const Material& m, const PartMaterial& part, const FrictionState& f) {
  return std::min(f.sliding ? m.mu_k : m.mu_s, part.mu_cap);
}

void soft_contact(double h, double kp, double kd, double* erp, double* cfm) {
  double d = h * kp + kd;
  *erp = h * kp / d;
  *cfm = 1.0 / d;
}

double series(double ground, double part) {
  if (part <= 0) return ground;
  if (ground <= 0) return 0;
  return 1.0 / (1.0 / ground + 1.0 / part);
}

double soft_contact_restitution(double kp, double kd, double m, double h) {
  // one unit of approach speed, met half a step deep; the force is linear in (d, u), so the ratio
  // is the same at any impact speed
  double u = -1.0, d = 0.5 * h;
  const double a = h * kp / m, b = 1.0 + h * (h * kp + kd) / m;
  for (int n = 0; n < 100000 && d > 0; ++n) {
    const double pushed = (u + a * d) / b;  // the implicit spring-damper's speed after the step
    if (kp * d - (h * kp + kd) * pushed > 0) u = pushed;  // else the contact would pull: no force
    d -= h * u;
  }
  return std::max(0.0, u);
}

double damping_for_restitution(double kp, double m, double h, double e) {
  if (soft_contact_restitution(kp, 0.0, m, h) < e) return -1.0;
  // the rebound falls as kd grows: bisect in [lo, hi] after doubling hi past e
  double lo = 0.0, hi = 2.0 * std::sqrt(kp * m);
  while (soft_contact_restitution(kp, hi, m, h) > e && hi < 1e12) hi *= 2;
  for (int i = 0; i < 60 && hi - lo > 1e-6 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (soft_contact_restitution(kp, mid, m, h) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double contact_mass(dBodyID b) {
  // b and what its pins carry with it (ball joints in the plane, hinges; breadth first over at
  // most kMaxBodies bodies)
  constexpr int kMaxBodies = 16;
  dBodyID seen[kMaxBodies] = {b};
  int n = 1;
  double mass = 0;
  for (int i = 0; i < n; ++i) {
    dMass dm;
    dBodyGetMass(seen[i], &dm);
    mass += dm.mass;
    for (int j = 0; j < dBodyGetNumJoints(seen[i]); ++j) {
      dJointID joint = dBodyGetJoint(seen[i], j);
      const int type = dJointGetType(joint);
      if (type != dJointTypeBall && type != dJointTypeHinge) continue;
      for (int k = 0; k < 2; ++k) {
        dBodyID o = dJointGetBody(joint, k);
        if (!o || std::find(seen, seen + n, o) != seen + n || n == kMaxBodies) continue;
        seen[n++] = o;
      }
    }
  }
  return mass;
}

namespace {

// damping_for_restitution is a pure function of its four numbers; the few combinations a run
// meets (its materials × parts × step sizes) are remembered per thread, the last one found first
double memo_damping(double kp, double m, double h, double e) {
  struct Entry {
    double kp, m, h, e, kd;
  };
  constexpr std::size_t kEntries = 64;
  thread_local std::vector<Entry> memo;
  thread_local std::size_t last = 0;
  const auto same = [&](const Entry& x) { return x.kp == kp && x.m == m && x.h == h && x.e == e; };
  if (last < memo.size() && same(memo[last])) return memo[last].kd;
  for (std::size_t i = 0; i < memo.size(); ++i)
    if (same(memo[i])) return memo[last = i].kd;
  if (memo.size() >= kEntries) memo.clear();
  memo.push_back({kp, m, h, e, damping_for_restitution(kp, m, h, e)});
  last = memo.size() - 1;
  return memo[last].kd;
}

}  // namespace

ContactDamping contact_damping(const Material& m, const PartMaterial& part, double mass, double h) {
  // a soft part's own spring and damper, in series with the ground's, set its rebound
  if (part.stiffness > 0) return {part.damping > 0 && m.damping > 0 ? series(m.damping, part.damping) : 0.0, false};
  if (m.restitution <= 0 || mass <= 0) return {m.damping, false};
  const double kd = memo_damping(m.stiffness, mass, h, m.restitution);
  return kd < 0 ? ContactDamping{m.damping, true} : ContactDamping{kd, false};
}

void make_contact(dContact& c, const dContactGeom& g, const Material& m, const PartMaterial& part,
                  const FrictionState& f, double h, double bounce_min_speed, double mass) {
  c = dContact{};
  c.geom = g;
  c.surface.mode = dContactApprox1 | dContactMu2 | dContactFDir1 | dContactSoftERP | dContactSoftCFM;
  c.surface.mu = contact_mu(m, part, f);
  c.surface.mu2 = 0;  // no out-of-plane friction row
  const ContactDamping d = contact_damping(m, part, mass, h);
  if (d.bounce) {
    c.surface.mode |= dContactBounce;
    c.surface.bounce = m.restitution;
    c.surface.bounce_vel = bounce_min_speed;
  }
  double erp, cfm;
  soft_contact(h, series(m.stiffness, part.stiffness), d.kd, &erp, &cfm);
  c.surface.soft_erp = erp;
  c.surface.soft_cfm = cfm;
  // in-plane tangent, +x along the ground
  c.fdir1[0] = g.normal[1];
  c.fdir1[1] = -g.normal[0];
  c.fdir1[2] = 0;
  c.fdir1[3] = 0;
}

}  // namespace hop
