// contact.h: contact material per contact — friction with stick/slip hysteresis, bounce, softness.
#pragma once

#include <ode/ode.h>

#include "terrain/terrain.h"

namespace hop {

/// What a robot part brings to a contact (besides the ground's material).
struct PartMaterial {
  double mu_cap = 1e9;        ///< 1, the contact's mu is min(ground mu, mu_cap) (slippery toe)
  double stiffness = 0;       ///< N/m, in series with the ground; 0 = rigid part
  double damping = 0;         ///< N·s/m, in series with the ground; 0 = rigid part
};

/// Stick/slip state of one robot part, kept across steps (hysteresis).
struct FrictionState {
  bool sliding = false;
};

/// Updates the stick/slip state from the tangential speed: sliding above slide_speed, sticking
/// below stick_speed, unchanged between.
void update_friction_state(FrictionState& f, double tangential_speed, double stick_speed, double slide_speed);

/// ERP and CFM giving a contact spring kp and damper kd at step h: erp = h·kp/(h·kp+kd),
/// cfm = 1/(h·kp+kd).
void soft_contact(double h, double kp, double kd, double* erp, double* cfm);

/// Effective stiffness/damping of a ground material in series with a part (0 on the part = rigid).
double series(double ground, double part);

/// Fills an ODE contact: dContactApprox1 Coulomb friction with mu_s or mu_k, fdir1 the in-plane
/// tangent, the out-of-plane row off, bounce from restitution (contacts slower than
/// bounce_min_speed do not bounce), softness from stiffness/damping.
void make_contact(dContact& c, const dContactGeom& g, const Material& m, const PartMaterial& part,
                  const FrictionState& f, double h, double bounce_min_speed);

}  // namespace hop
