// contact.cpp: one contact's surface parameters.
#include "model/contact.h"

#include <algorithm>
#include <cmath>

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

void make_contact(dContact& c, const dContactGeom& g, const Material& m, const PartMaterial& part,
                  const FrictionState& f, double h, double bounce_min_speed) {
  c = dContact{};
  c.geom = g;
  c.surface.mode = dContactApprox1 | dContactMu2 | dContactFDir1 | dContactSoftERP | dContactSoftCFM;
  c.surface.mu = contact_mu(m, part, f);
  c.surface.mu2 = 0;  // no out-of-plane friction row
  if (m.restitution > 0) {
    c.surface.mode |= dContactBounce;
    c.surface.bounce = m.restitution;
    c.surface.bounce_vel = bounce_min_speed;
  }
  double kp = series(m.stiffness, part.stiffness);
  double kd = part.stiffness > 0 ? (part.damping > 0 && m.damping > 0 ? series(m.damping, part.damping) : 0.0)
                                 : m.damping;
  double erp, cfm;
  soft_contact(h, kp, kd, &erp, &cfm);
  c.surface.soft_erp = erp;
  c.surface.soft_cfm = cfm;
  // in-plane tangent, +x along the ground
  c.fdir1[0] = g.normal[1];
  c.fdir1[1] = -g.normal[0];
  c.fdir1[2] = 0;
  c.fdir1[3] = 0;
}

}  // namespace hop
