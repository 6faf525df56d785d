// contact.cpp: one contact's surface parameters.
#include "model/contact.h"

#include <algorithm>
#include <cmath>

namespace hop {

void update_friction_state(FrictionState& f, double tangential_speed, double stick_speed, double slide_speed) {
  double v = std::fabs(tangential_speed);
  if (v > slide_speed) f.sliding = true;
  else if (v < stick_speed) f.sliding = false;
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
  double mu = f.sliding ? m.mu_k : m.mu_s;
  c.surface.mode = dContactApprox1 | dContactMu2 | dContactFDir1 | dContactSoftERP | dContactSoftCFM;
  c.surface.mu = std::min(mu, part.mu_cap);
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
