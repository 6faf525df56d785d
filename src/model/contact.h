// contact.h: contact material per contact — friction with stick/slip hysteresis, softness, and the
// damping that gives the ground's restitution.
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
  bool sliding = false;      ///< mu_k in use (else mu_s)
  // set by the world before the part's first contact of a step (sim/world.cpp):
  bool had_contact = false;  ///< the part touched something in the last step
  bool at_limit = false;     ///< ... and ODE did not hold it: friction at its Coulomb bound, slipping
  double speed = 0;          ///< m/s, slip speed along the ground now: at the last step's most loaded
                             ///< contact, or at this step's first contact for a part that was not touching
  double last_speed = 0;     ///< m/s, `speed` at the previous update
};

/// Relative margin for "at the bound": |sum Ft| >= (1 - kFrictionLimitTol) · sum(mu · Fn).
constexpr double kFrictionLimitTol = 1e-6;
/// m/s: a contact point slower than this after a step was held by ODE (a held contact creeps at
/// world_cfm × its friction force, 1e-9 m/s per N, plus the contact point's own shift in a step).
constexpr double kHoldSpeed = 1e-4;

/// Whether a part's contacts were at their friction limit in the last step and slipped: the summed
/// friction force ft (N, along the ground) at the summed bound `limit` (N, sum of mu·Fn; false for
/// an unloaded part) and the slip speed above kHoldSpeed. ODE's Dantzig solver computes the bound
/// from the normal forces before the friction rows are solved, so the final forces alone can read
/// a little above or below the bound; the slip speed confirms that the contact did not hold.
bool friction_at_limit(double ft, double limit, double slip_speed);

/// Updates the stick/slip state at the part's first contact of a step, from f.had_contact,
/// f.at_limit and f.speed (Coulomb friction with hysteresis):
/// - sticking -> sliding when the last step's friction was at the mu_s limit and the part slipped
///   (the static force it needed exceeded mu_s·Fn: friction demand, not speed), or when its speed
///   exceeds slide_speed (a part landing while moving);
/// - sliding -> sticking when its speed is below stick_speed and either ODE held it under mu_k in
///   the last step (friction below the mu_k limit, or no slip) or its velocity reversed since the
///   last step (it passed through rest: mu_s applies at the turning point).
/// Under a steady load the state changes at most once per start or stop: a part that keeps
/// slipping stays at the mu_k limit and its speed moves away from zero without reversing; one that
/// mu_s cannot hold at a turning point goes back to mu_k after one step and then speeds up the
/// other way. Deterministic (no clock, no random numbers).
void update_friction_state(FrictionState& f, double stick_speed, double slide_speed);

/// The friction coefficient of a contact of part `part` on material m in state f (mu_s or mu_k,
/// capped by the part's mu_cap).
double contact_mu(const Material& m, const PartMaterial& part, const FrictionState& f);

/// ERP and CFM giving a contact spring kp and damper kd at step h: erp = h·kp/(h·kp+kd),
/// cfm = 1/(h·kp+kd).
void soft_contact(double h, double kp, double kd, double* erp, double* cfm);

/// Effective stiffness/damping of a ground material in series with a part (0 on the part = rigid).
double series(double ground, double part);

/// Restitution of ODE's soft contact (spring kp, damper kd, both per contact point) stopping a mass
/// m with steps of h: the contact force is kp·d − (h·kp + kd)·u (d the depth before the step, u the
/// separating speed after it), never pulling; the mass meets the ground half a step deep, without
/// gravity (the ratio does not depend on the impact speed). The step's own loss is part of it: a
/// 0.25 kg part on 2e5 N/m rebounds at most at 0.39 with steps of 1 ms (kd = 0), 0.55 with 0.5 ms.
double soft_contact_restitution(double kp, double kd, double m, double h);

/// The damping kd at which soft_contact_restitution(kp, kd, m, h) is e (within 1e-3 of it), or -1
/// when even kd = 0 rebounds less than e (the step's own loss is more than e leaves).
double damping_for_restitution(double kp, double m, double h, double e);

/// kg, the mass a contact of body b stops along the ground normal: b and the bodies pinned to it
/// (ball joints, which are the model's planar pins, and hinges: a foot part and its lower leg; not
/// across a piston, whose spring is soft beside the ground's).
double contact_mass(dBodyID b);

/// A contact's damping, and whether it needs ODE's bounce velocity as well.
struct ContactDamping {
  double kd = 0;        ///< N·s/m
  bool bounce = false;  ///< kd = 0 still rebounds less than the restitution: add ODE's bounce
};

/// The damping of a contact of a part on material m at step h. A rigid part on ground of
/// restitution e > 0: the damping that makes the part's mass `mass` rebound at e on the ground's
/// stiffness (the damping column is then not used); where even no damping rebounds less (stiff
/// ground, a light part, a long step), the damping column and ODE's bounce velocity e (exact on a
/// hard contact, short of e on a soft one). Restitution 0: the damping column. A soft part (its
/// own stiffness): its damping in series with the column's, as its own spring sets its rebound.
ContactDamping contact_damping(const Material& m, const PartMaterial& part, double mass, double h);

/// Fills an ODE contact: dContactApprox1 Coulomb friction with mu_s or mu_k, fdir1 the in-plane
/// tangent, the out-of-plane row off, softness from stiffness and contact_damping, ODE's bounce
/// where contact_damping asks for it (contacts slower than bounce_min_speed do not bounce). `mass`
/// is contact_mass of the part's body.
void make_contact(dContact& c, const dContactGeom& g, const Material& m, const PartMaterial& part,
                  const FrictionState& f, double h, double bounce_min_speed, double mass);

}  // namespace hop
