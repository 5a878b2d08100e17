#pragma once
// What the dynamics algorithms share and nothing outside the dynamics layer sees: the constants
// a DynamicsModel derives from its robot, the per-evaluation buffers of a DynamicsData, and the
// steps several algorithms take.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "armcap/dynamics/model.hpp"
#include "armcap/model/gearbox_friction.hpp"

namespace armcap::detail {

/// A rigid body's inertia about a frame origin: mass, first moment h = m·c and rotational
/// inertia about the origin (parallel-axis theorem) — the form in which the Newton-Euler wrench
/// and the composite-body sums need no center-of-mass shifts (Featherstone §2.13).
struct OriginInertia {
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotational = Eigen::Matrix3d::Zero();

  /// From mass m, center of mass c and inertia I_c about c: I_o = I_c + m (cᵀc 1 − c cᵀ).
  static OriginInertia of_body(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& Ic);
};

/// One body of the chain. Body frames sit on the joint axes (frame_{i-1} · before_i ·
/// motion_i(q)), with the link's center of mass and inertia moved into them.
struct Body {
  Eigen::Matrix3d fixed_rotation;  // from the parent body frame to this joint's pre-motion frame
  Eigen::Vector3d fixed_translation;
  // cos α, sin α, cos 2α, sin 2α when fixed_rotation is Rx(α) (see revolute_dh_chain)
  double cos_twist, sin_twist, cos_twice_twist, sin_twice_twist;
  bool revolute;
  double offset;
  double mass;
  Eigen::Vector3d com;      // in this body frame
  Eigen::Matrix3d inertia;  // about the center of mass, this body frame's axes
  OriginInertia at_origin;  // the same, about this body frame's origin
  double viscous, coulomb;
  double reflected_inertia;  // N² J_m
};

struct DynamicsConstants {
  Robot robot;
  std::vector<Body> bodies;
  Eigen::Vector3d gravity;
  /// The payload frame (the robot's payload_frame in its last link frame) expressed in the
  /// last body frame.
  Eigen::Matrix3d last_link_rotation;
  Eigen::Vector3d last_link_translation;
  /// Whether any joint has friction / a reflected rotor inertia (lets rnea skip the terms).
  bool has_friction = false;
  bool has_rotor_inertia = false;
  // Each joint's servo's gearbox friction, where it gives one (gearbox_balance.hpp).
  std::vector<std::optional<GearboxFriction>> gearbox;
  bool has_gearbox_friction = false;
  /// Whether every joint is revolute and every fixed transform a twist Rx(α) with its origin at
  /// (a, 0, d), as DH parameters give in either convention: the recursions then run a version
  /// compiled for that shape.
  bool revolute_dh_chain = true;

  int dof() const { return static_cast<int>(bodies.size()); }
  const Body& body(int i) const { return bodies[static_cast<std::size_t>(i)]; }
};

/// One joint's state in an evaluation.
struct JointState {
  // Parent body frame -> this body frame: R = fixed_rotation · Rz(θ) and the origin in the
  // parent frame. sin θ and cos θ (0 and 1 for a prismatic joint) are what the recursions
  // use. The origin is filled by the recursions only where it can differ from the body's
  // fixed_translation (any chain but a revolute DH one), the full rotation only by
  // joint_kinematics, for the algorithms that need it.
  double sin, cos;
  Eigen::Vector3d translation;
  Eigen::Matrix3d rotation;
  // Newton-Euler wrench of this body alone, about its origin, from the last rnea call (for
  // body 0 only the axis components, the only ones a joint torque needs).
  Eigen::Vector3d force, moment;
};

struct DynamicsBuffers {
  std::array<JointState, kMaxJoints> joints;
  /// The last body's angular velocity, its rate and its origin's acceleration (gravity
  /// included) at the last rnea call, in the last body frame: what a payload's wrench needs.
  Eigen::Vector3d last_omega, last_omega_dot, last_accel;

  JointState& joint(int i) { return joints[static_cast<std::size_t>(i)]; }
  const JointState& joint(int i) const { return joints[static_cast<std::size_t>(i)]; }
};

inline const DynamicsConstants& constants(const DynamicsModel& model) {
  return *model.constants_;
}
inline DynamicsBuffers& buffers(DynamicsData& data) {
  return *data.buffers_;
}
inline const DynamicsBuffers& buffers(const DynamicsData& data) {
  return *data.buffers_;
}

/// Fills each joint's sin, cos, translation and rotation matrix (parent body frame -> body
/// frame) for q.
void joint_kinematics(const DynamicsConstants& model, DynamicsBuffers& data, const JointVector& q);

/// The direction a friction opposes at joint speed v: sign(v), or tanh(v / ε) where the terms
/// smooth it for an integrator.
inline double friction_direction(double v, const DynamicsTerms& terms) {
  return terms.smooth_coulomb ? std::tanh(v / terms.coulomb_epsilon) : (v > 0) - (v < 0);
}

/// Checks vector lengths and finiteness; throws InputError naming the bad argument.
void check_state(const DynamicsConstants& model, const JointVector& q, const JointVector& qd,
                 const JointVector& qdd);

struct PayloadInBody {
  double mass;
  Eigen::Vector3d com;      // in the last body frame
  Eigen::Matrix3d inertia;  // about the center of mass, last body frame axes
  OriginInertia at_origin;  // the same, about the last body frame's origin
};
PayloadInBody payload_in_body(const DynamicsModel& model, const Payload& payload);
PayloadInBody payload_in_body(const DynamicsConstants& model, const Payload& payload);

/// The joint torques a payload adds at the state of the last rnea call on `data` (same model,
/// payload left out of that call). τ is affine in the payload's mass for a fixed center of mass
/// and shape, τ(m) = τ(0) + m·τ₁, so with a payload of 1 kg this is τ₁: one backward pass
/// instead of a second inverse dynamics. The payload is already in the last body frame (a loop
/// over samples moves it there once).
JointVector payload_torque(const DynamicsModel& model, const DynamicsData& data,
                           const PayloadInBody& payload);

}  // namespace armcap::detail
