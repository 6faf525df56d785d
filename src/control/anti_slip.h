// anti_slip.h: the anti-slip torque constraint (Nagle 1995) and the adaptive friction estimate.
//
// Derivation (massless leg, axes and signs as in controller.h): the ground force on the foot is
// F = Fh·u + ((Tb + M)/L)·p, with u the unit leg axis (ankle -> hip) and p = z × u. M is the foot
// joint's torque on the leg (SensorReadings::foot_moment): the ground forces on the part hinged
// there (A's block, B's probe, C's toe plate) have the joint spring's moment about the hinge, so
// their sum crosses the leg as if the hip turned the leg by Tb + M. (C's sprung toe carries about
// 2.7 N·m of preload, which alone turns the force by 0.015 at 200 N.) With θ the leg tilt from the
// ground normal n (counter-clockwise positive; θ = leg_angle - ground_angle, θ > 0 when the foot is
// ahead of the hip), Fn = Fh·cosθ - ((Tb + M)/L)·sinθ and Ft = -Fh·sinθ - ((Tb + M)/L)·cosθ.
// |Ft| <= K·Fn with K = tan α gives  -L·Fh·tan(α + θ) - M <= Tb <= L·Fh·tan(α - θ) - M.
// A foot part pressed on the ground with N at a friction μ below K (C's slippery toe, B's probe tip,
// both 0.2) carries at most μ·N of Ft, so the foot as a whole carries K·Fn − D, D = (K − μ)·N:
// |Ft| <= K·Fn − D takes L·D·cos α / cos(α ∓ θ) off each bound. The part carries the joint spring's
// torque only, N = M / its lever (foot_friction_deficit).
// Left out, because each only narrows the true cone's torque range: B's and C's hinge at the heel
// centre lies a heel radius beyond the ankle (a longer lever than L), and their round heels meet the
// ground a radius below it (the force turns towards the normal).
#pragma once

#include "control/params.h"

namespace hop {

/// Allowed balance torque range [lo, hi] for leg length L, sensed axial force Fh, tilt θ, K.
struct TorqueBounds {
  double lo = 0;
  double hi = 0;
};

/// What the foot adds to the massless leg's model (the derivation above).
struct FootLoad {
  double moment = 0;            ///< N·m, M: the foot joint's torque on the leg as the ground takes it (foot_moment_held)
  double friction_deficit = 0;  ///< N, D: the tangential force a part on less friction than K cannot carry
};

/// The anti-slip bounds, with the foot's torque M and friction deficit D, each side moved in by
/// `moment_margin` (N·m; a range narrower than twice the margin becomes its middle). Fh <= 0
/// (unloaded leg) gives [0, 0]; a side beyond 90° is unbounded.
TorqueBounds anti_slip_bounds(double leg_length, double leg_force, double tilt, double k, const FootLoad& foot,
                              double moment_margin);
/// The foot joint's torque M as far as the foot's load passes it to the ground: a foot part loaded
/// with `load` holds its contact within `front` ahead of and `back` behind its joint, so the ground's
/// moment about the joint is at most load × front (M > 0, the toe pushed down) or load × back; a
/// larger spring torque tips the part instead (foot A's block on an ascent near liftoff: 2.3 N·m
/// on 25 N, 0.06 m to its front edge).
double foot_moment_held(double foot_moment, double load, double front, double back);
/// N, D for a foot whose front part (at `front` m ahead of the joint) has its own friction
/// `front_mu`: pressed down by the held torque M > 0 it carries M / front, of which it holds only
/// front_mu against the cone's k (C: 2.7 N·m of preload over 0.235 m, 11.5 N, at K 0.9 D = 8 N).
double foot_friction_deficit(double held_moment, double k, double front, double front_mu);
/// The friction coefficient of the cone narrowed by `margin` in its half-angle, tan(atan k − margin),
/// at least 0: what the layer holds so that an error of up to `margin` in the tilt keeps the force
/// inside the cone of k.
double anti_slip_cone_k(double k, double margin);
/// Clips tb to the bounds; sets *clipped when it changed.
double anti_slip_clip(double tb, const TorqueBounds& b, bool* clipped);

/// True when no balance torque within ±max_torque can hold the ground force in the friction cone,
/// for a massless leg: the torque turns the ground force only across the leg ((Tb + M) / L), so
/// with the force along the leg `axial` (compression positive) and the leg's tilt θ from the ground
/// normal, the cone is out of reach when the leg leans outside it by more than the actuator can
/// turn the force back, L·axial·tan(|θ| − atan K) > max_torque − sign(θ)·M (the foot's torque M
/// helps a leg leaning back and hinders one leaning forward when M > 0), or when nothing pushes
/// along the leg (axial <= 0).
bool cone_infeasible(double leg_length, double axial, double tilt, double k, double max_torque,
                     double foot_moment);

/// The adaptive friction estimate's state (the only memory below the controller).
struct AdaptiveK {
  double k = 0.3;
  double loaded_s = 0;    ///< s, time the foot has been loaded
  double fast_s = 0;      ///< s, time the sensed foot speed has been above adaptive_slip_speed
  double calm_s = 0;      ///< s, time it has been below half of it
  double ratio_s = 0;     ///< s, ∫ force ratio dt over the fast time (fast_s): its mean is the friction heard
  double ratio_lo = 0;    ///< the lowest and highest force ratio over the fast time
  double ratio_hi = 0;
  bool slipping = false;  ///< inside a sensed slide
};

/// What the adaptive estimate hears in one servo step: only what the robot senses.
struct AdaptiveInput {
  bool loaded = false;       ///< the foot carries load and the leg pushes
  double foot_speed = 0;     ///< m/s, the foot's speed along the ground from leg kinematics
  double force_ratio = 0;    ///< 1, |Ft|/Fn at the ankle force sensor
};

/// Starts the adaptive estimate at adaptive_initial.
AdaptiveK adaptive_start(const ControllerParams& p);
/// One update over dt, the anti-skid brake of the paper made to hear the ground:
/// - a slide is sensed when the loaded foot's speed has stayed above adaptive_slip_speed for
///   adaptive_slip_min_s (after the first adaptive_settle_s of the load) and the ankle force ratio
///   over that time is steady — its range at most adaptive_hear_spread × its mean, as friction at
///   its sliding bound is — with a mean of at least adaptive_hear_ratio; it ends after
///   adaptive_slip_min_s below half the speed;
/// - through a sensed slide the friction force is the sliding friction, so the mean sensed ratio
///   is μk: K falls to at most adaptive_backoff × that mean (a foot that skids gets only μk);
/// - loaded without a slide, K rises by adaptive_rate·dt; within [adaptive_floor, adaptive_ceiling].
void adaptive_update(const ControllerParams& p, AdaptiveK& a, const AdaptiveInput& in, double dt);
/// K the anti-slip layer uses: (adaptive or fixed estimate) × friction_share.
double anti_slip_k(const ControllerParams& p, const AdaptiveK& a);

}  // namespace hop
