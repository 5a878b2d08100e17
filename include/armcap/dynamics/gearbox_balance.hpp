#pragma once
// The motor torque a servo with BAM gearbox friction (model/gearbox_friction.hpp) must produce.
// BAM's balance at the output shaft, with the joint torque τj (what an ideal servo would give:
// the arm's inverse dynamics and the servo's own armature·q̈) and the external torque
// τe = armature·q̈ − τj (everything the arm and payload put on the shaft):
//
//   armature·q̈ = τm + τe − s·(F(τm, τe, q̇) + d·|q̇|),  i.e.  τm = τj + d·q̇ + s·F(τm, τe, q̇),
//
// s the sign of q̇; where q̇ = 0 and q̈ ≠ 0 on a path, that of the path's direction (a joint
// arriving at rest keeps the friction of its arrival, one leaving takes that of its departure);
// otherwise that of q̈, the joint starting from rest. At rest (q̇ = q̈ = 0) the friction holds
// what it can: τm is the smallest |τm| with |τm + τe| ≤ F(τm, τe, 0). F is BAM's budget, linear
// or quadratic on each piece of the (τm, τe) plane, so the balance is solved piece by piece,
// exactly: no iteration.

#include <Eigen/Core>
#include <vector>

#include "armcap/dynamics/model.hpp"
#include "armcap/model/gearbox_friction.hpp"

namespace armcap {

struct MotorTorque {
  double torque = 0.0;     // τm, N·m; ±inf where the gears lock (friction grows faster than τm)
  double friction = 0.0;   // τm − τj: what the gearbox takes (or, holding, gives), N·m
  double slope = 1.0;      // dτm/dτj at the same speed, acceleration and armature torque
  double curvature = 0.0;  // d²τm/dτj², 1/(N·m): m6's squares bend τm on a piece
  // Where a load-dependent balance was solved: the sign s, and the budget's sides there seen
  // from s = +1 (the budget is even). A solve near it (the same motion at a nearby joint torque,
  // or the next instant of a motion) starts there.
  double sign = 0.0;
  BudgetSides sides;

  /// A servo without gearbox friction: τm = τj.
  static MotorTorque ideal(double joint_torque) {
    MotorTorque m;
    m.torque = joint_torque;
    return m;
  }
};

/// What the balance needs of a joint's motion at one instant, worked out once per instant.
struct GearboxMotion {
  double speed = 0.0, acceleration = 0.0;  // q̇, q̈
  double armature_torque = 0.0;            // armature·q̈: what drives the servo's own rotor
  double stribeck = 0.0;                   // BAM's Stribeck coefficient at the speed
  // Where q̇ = 0 and q̈ ≠ 0 on a path: the sign of its tangent q' (the way the joint arrives or
  // leaves), which sets the friction's direction before q̈'s does; at rest (q̇ = q̈ = 0) the
  // friction holds whatever it is. 0 off a path.
  double heading = 0.0;
};
GearboxMotion gearbox_motion(const GearboxFriction& f, double armature_torque, double speed,
                             double acceleration);
/// gearbox_motion at every sample of a joint turning at `speed` with `acceleration` (rows of a
/// trajectory's samples) on a rotor of `armature` (kg·m²), into `out`: each of the Stribeck
/// coefficient's steps (GearboxFriction::stribeck_log, ...) for every sample before the next.
using SampleRow = Eigen::Ref<const Eigen::RowVectorXd, 0, Eigen::InnerStride<>>;
void gearbox_motions(const GearboxFriction& f, double armature, const SampleRow& speed,
                     const SampleRow& acceleration, std::vector<GearboxMotion>& out);

/// The heading (GearboxMotion::heading) of a joint at sample k of a motion sampled in time, from
/// its speeds: where q̇ = 0 there, the sign of the speed at the next sample (the joint leaving)
/// or else at the one before (arriving at the motion's end or at a hold); 0 where neither moves.
/// A motion's waypoint sample carries the acceleration leaving it, its last the one arriving,
/// as the fastest timing's do, so that every command judges a waypoint as the timing did.
double sample_heading(const SampleRow& speed, Eigen::Index k);
/// sample_heading of every joint at sample k (speeds: joints × samples).
JointVector sample_headings(const Eigen::MatrixXd& speeds, Eigen::Index k);

/// The motor torque for joint torque `joint_torque` (which includes the armature torque).
/// `near`: an answer nearby (the same motion at a nearby joint torque, or the instant before),
/// whose sides are tried first (the answer is the same, found faster when they still hold).
MotorTorque motor_torque(const GearboxFriction& f, const GearboxMotion& motion, double joint_torque,
                         const MotorTorque* near = nullptr);

/// The smallest payload m ≥ 0 at which |τm| reaches `limit` when the joint torque is t0 + m·t1
/// in the same motion: the balance solved for m with τm = ±limit. Infinite when no payload
/// reaches it. The caller has checked that m = 0 is within the limit.
double payload_at_motor_limit(const GearboxFriction& f, const GearboxMotion& motion, double t0,
                              double t1, double limit);

/// A payload below which |τm| cannot reach `limit` in the same motion (payload_at_motor_limit is
/// at least this), from budget_bound: cheap, so that samples which cannot set a minimum are
/// skipped. −inf where the budget may grow as fast as the external torque.
double payload_at_motor_limit_lower_bound(const GearboxFriction& f, const GearboxMotion& motion,
                                          double t0, double t1, double limit);

/// A bound on |τm| at every payload m ≥ 0 when the joint torque is t0 + m·t1 in the same motion:
/// |τm| ≤ u0 + u1·m + u2·m², from budget_bound. u0 = inf where the budget may grow as fast as the
/// motor torque.
struct MotorTorqueBound {
  double u0 = 0.0, u1 = 0.0, u2 = 0.0;
  double at(double m) const { return u0 + m * (u1 + m * u2); }
};
MotorTorqueBound motor_torque_bound(const GearboxFriction& f, const GearboxMotion& motion,
                                    double t0, double t1);

/// The gearbox friction a servo with BAM's applies in a simulation, d·q̇ + F(τm, τe, q̇)·sign(q̇)
/// (tanh(q̇ / ε) where the terms smooth it), with τm the motor torque and τe = −bias, the torque
/// the arm and payload put on the shaft at the state (gravity, Coriolis and centrifugal): the
/// test bench's bias torque of BAM's own simulator, not the links' inertia, which would make the
/// friction depend on the acceleration it decides. 0 for the other joints, whose friction is the
/// robot file's (in `bias` already).
JointVector gearbox_friction_torques(const DynamicsModel& model, const JointVector& qd,
                                     const JointVector& motor_torque, const JointVector& bias,
                                     const DynamicsTerms& terms);

/// The motor torques of every joint: joint_torque where the joint's servo gives no gearbox
/// friction (the robot file's Coulomb-viscous friction is then in joint_torque already).
/// `slope`, when given: each joint's dτm/dτj (1 where there is no gearbox friction).
/// `heading`, when given: the path's tangent q' at the state (GearboxMotion::heading), so that a
/// joint momentarily at rest on a moving path is judged as the time-optimal planner's path
/// dynamics judge it.
JointVector motor_torques(const DynamicsModel& model, const JointVector& qd, const JointVector& qdd,
                          const JointVector& joint_torque, JointVector* slope = nullptr,
                          const JointVector* heading = nullptr);

}  // namespace armcap
