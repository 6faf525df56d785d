// feet.h: feet A, B and C — their bodies, joint springs and their own ground-angle estimates.
#pragma once

#include <ode/ode.h>

#include "control/controller.h"
#include "model/hopper_model.h"

namespace hop {

/// Adds foot `m->foot` to the hopper below the ankle (ax, ay) with leg angle psi.
/// dt: the physics step (C's heel spring is an implicit soft constraint, tuned to it).
void build_foot(dWorldID w, const FeetParams& f, const SolverParams& sp, double dt, double ax, double ay,
                double psi, HopperModel* m);
/// Deflection of the foot joint (A, C: foot angle minus leg angle; B: probe angle from the leg normal),
/// rad, from the joint's turn from its built pose (deflection: foot_joint_deflection(m)).
double foot_joint_angle(const HopperModel& m, double deflection);
/// The foot joint's turn from its built pose (what a hinge there would read), rad in (-pi, pi].
double foot_joint_deflection(const HopperModel& m);
/// Gives the foot joint's stop motor the deflection it holds the stops on (call before every step);
/// deflection: foot_joint_deflection(m) now.
void set_foot_stop_angle(const HopperModel& m, double deflection);
/// N·m, the foot joint's spring and damper torque on the foot body about z (its parent, the leg,
/// gets the opposite): the joint's known spring and damper at the encoder's angle and rate.
double foot_joint_torque(const HopperModel& m, double deflection);
/// Applies the foot joint's spring and damper torques (call every physics step); deflection as above.
void apply_foot_springs(const HopperModel& m, double deflection);
/// The foot's own estimate of the ground slope (rad, uphill towards +x > 0), from its joint sensor
/// and the leg angle — never from the terrain (the geometry: control/ground_angle.h).
/// joint_angle: foot_joint_angle, read once per step by the sensors.
double foot_ground_angle(const HopperModel& m, const FeetParams& f, double leg_angle, double joint_angle);
/// J, the energy in the foot's springs as its sensors give it: the foot joint's spring from the
/// joint encoder, and C's rubbery heel from its slider's deflection.
double foot_spring_energy(const HopperModel& m, const FeetParams& f, double joint_angle);
/// m, the lever arm of the foot joint's stops: the distance from the foot joint to the foot's farthest
/// point, so that a turn past a stop times it is how far that point went past.
double foot_stop_lever(const HopperModel& m, const FeetParams& f);
/// The foot's contact as the anti-slip layer knows it (control/controller.h, FootLevers): A the
/// block's ends from the ankle, B the probe tip and the heel's radius, C the toe and the heel's
/// radius (both hinged at the heel centre), with B's tip and C's toe at their own friction.
FootLevers foot_levers(const HopperModel& m, const FeetParams& f);
/// Outline points of the foot for drawing (up to 4; returns the count).
int foot_outline(const HopperModel& m, const FeetParams& f, double* xs, double* ys);

}  // namespace hop
