#pragma once
// Rigid-body dynamics of a serial chain: inverse dynamics by the recursive Newton-Euler
// algorithm, the mass matrix by the composite-rigid-body algorithm, the Coriolis matrix from
// Christoffel symbols, gravity and friction (Craig ch. 6; Featherstone, Rigid Body Dynamics
// Algorithms, ch. 5-6; Spong, Hutchinson, Vidyasagar ch. 7).
//
// Model and data apart (as Pinocchio): DynamicsModel holds the constants derived from a Robot
// once, DynamicsData the buffers one evaluation needs, so a loop over samples allocates nothing.
// Body frames sit on the joint axes (frame_{i-1} · before_i · motion_i(q)), with each link's
// centre of mass and inertia moved into them at construction.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "armcap/robot.hpp"

namespace armcap {

/// A square matrix over the joints (mass matrix, Coriolis matrix), at most kMaxJoints wide.
using JointMatrix = Eigen::MatrixXd;

struct DynamicsTerms {
  bool gravity = true;
  bool friction = true;       // viscous B·q̇ and Coulomb Tc·sign(q̇) from the robot file
  bool rotor_inertia = true;  // N²·J_m·q̈ from the actuators' gear ratio and rotor inertia
  /// Coulomb friction as Tc·tanh(q̇ / ε) instead of Tc·sign(q̇): continuous, for integration.
  bool smooth_coulomb = false;
  double coulomb_epsilon = 1e-3;  // rad/s (m/s)
};

/// A rigid body's inertia about a frame origin: mass, first moment h = m·c and rotational
/// inertia about the origin (parallel-axis theorem) — the form in which the Newton-Euler wrench
/// and the composite-body sums need no centre-of-mass shifts (Featherstone §2.13).
struct OriginInertia {
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotational = Eigen::Matrix3d::Zero();

  /// From mass m, centre of mass c and inertia I_c about c: I_o = I_c + m (cᵀc 1 − c cᵀ).
  static OriginInertia of_body(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& Ic);
};

class DynamicsModel {
 public:
  /// Derives the constants from `robot`, which must outlive the model (it is referred to for
  /// names and input checks).
  explicit DynamicsModel(const Robot& robot);

  struct Body {
    Eigen::Matrix3d fixed_rotation;  // from the parent body frame to this joint's pre-motion frame
    Eigen::Vector3d fixed_translation;
    // cos α, sin α, cos 2α, sin 2α when fixed_rotation is Rx(α) (see revolute_dh_chain)
    double cos_twist, sin_twist, cos_twice_twist, sin_twice_twist;
    bool revolute;
    double offset;
    double mass;
    Eigen::Vector3d com;      // in this body frame
    Eigen::Matrix3d inertia;  // about the centre of mass, this body frame's axes
    OriginInertia at_origin;  // the same, about this body frame's origin
    double viscous, coulomb;
    double reflected_inertia;  // N² J_m
  };

  int dof() const { return static_cast<int>(bodies_.size()); }
  const Body& body(int i) const { return bodies_[static_cast<std::size_t>(i)]; }
  const Eigen::Vector3d& gravity() const { return gravity_; }
  /// Last link frame expressed in the last body frame (where payloads are given).
  const Eigen::Matrix3d& last_link_rotation() const { return last_link_rotation_; }
  const Eigen::Vector3d& last_link_translation() const { return last_link_translation_; }
  const Robot& robot() const { return *robot_; }
  /// Whether any joint has friction / a reflected rotor inertia (lets rnea skip the terms).
  bool has_friction() const { return has_friction_; }
  bool has_rotor_inertia() const { return has_rotor_inertia_; }
  /// Whether every joint is revolute and every fixed transform a twist Rx(α) with its origin at
  /// (a, 0, d), as DH parameters give in either convention: the recursions then run a version
  /// compiled for that shape.
  bool revolute_dh_chain() const { return revolute_dh_chain_; }

 private:
  const Robot* robot_;
  std::vector<Body> bodies_;
  Eigen::Vector3d gravity_;
  Eigen::Matrix3d last_link_rotation_;
  Eigen::Vector3d last_link_translation_;
  bool has_friction_ = false;
  bool has_rotor_inertia_ = false;
  bool revolute_dh_chain_ = true;
};

/// Per-evaluation buffers (fixed capacity: nothing is allocated during a call).
struct DynamicsData {
  struct Joint {
    // Parent body frame -> this body frame: R = fixed_rotation · Rz(θ) and the origin in the
    // parent frame. sin θ and cos θ (0 and 1 for a prismatic joint) are what the recursions
    // use. The origin is filled by the recursions only where it can differ from the body's
    // fixed_translation (any chain but a revolute DH one), the full rotation only by
    // detail::joint_kinematics, for the algorithms that need it.
    double sin, cos;
    Eigen::Vector3d translation;
    Eigen::Matrix3d rotation;
    // Newton-Euler wrench of this body alone, about its origin, from the last rnea call (for
    // body 0 only the axis components, the only ones a joint torque needs).
    Eigen::Vector3d force, moment;
  };
  std::array<Joint, kMaxJoints> joints;
  /// The last body's angular velocity, its rate and its origin's acceleration (gravity
  /// included) at the last rnea call, in the last body frame: what a payload's wrench needs.
  Eigen::Vector3d last_omega, last_omega_dot, last_accel;
};

/// A payload: a rigid body fixed to the last link frame, with its mass, centre of mass and
/// inertia about that centre (both in the last link frame). Never merged into the link.
using Payload = RigidBody;

/// τ = M(q) q̈ + C(q, q̇) q̇ + g(q) + friction(q̇) [+ N² J_m q̈] by the recursive Newton-Euler
/// algorithm (Luh, Walker and Paul 1980; Craig eq. 6.45-6.53). Corke: rne.
JointVector rnea(const DynamicsModel& model, DynamicsData& data, const JointVector& q,
                 const JointVector& qd, const JointVector& qdd, const Payload* payload = nullptr,
                 const DynamicsTerms& terms = {});

/// The joint torques a payload adds at the state of the last rnea call on `data` (same model,
/// payload left out of that call). τ is affine in the payload's mass for a fixed centre of mass
/// and shape, τ(m) = τ(0) + m·τ₁, so with a payload of 1 kg this is τ₁: one backward pass
/// instead of a second inverse dynamics.
JointVector payload_torque(const DynamicsModel& model, const DynamicsData& data,
                           const Payload& payload);

/// Mass (joint-space inertia) matrix by the composite-rigid-body algorithm (Walker and Orin
/// 1982; Featherstone ch. 6), including the reflected rotor inertias when `terms` asks for them.
void crba(const DynamicsModel& model, DynamicsData& data, const JointVector& q, JointMatrix& M,
          const Payload* payload = nullptr, const DynamicsTerms& terms = {});

/// Gravity vector g(q) = ∂P/∂q (Corke: gravload).
JointVector gravity_torque(const DynamicsModel& model, DynamicsData& data, const JointVector& q,
                           const Payload* payload = nullptr);

/// Friction torques for the joint rates: viscous plus Coulomb (sign or tanh).
JointVector friction_torque(const DynamicsModel& model, const JointVector& qd,
                            const DynamicsTerms& terms = {});

/// Christoffel symbols of the first kind, Γ[k](i, j) = ½(∂M_kj/∂q_i + ∂M_ki/∂q_j − ∂M_ij/∂q_k),
/// from the exact derivatives of the mass matrix (Jacobian derivatives of every body).
std::vector<JointMatrix> christoffel_symbols(const DynamicsModel& model, const JointVector& q,
                                             const Payload* payload = nullptr);

/// Coriolis and centrifugal matrix C(q, q̇), C_kj = Σ_i Γ[k](i, j) q̇_i, so that Ṁ − 2C is
/// skew-symmetric and C q̇ is the velocity term of rnea.
JointMatrix coriolis_matrix(const DynamicsModel& model, const JointVector& q, const JointVector& qd,
                            const Payload* payload = nullptr);

/// Forward dynamics q̈ = M⁻¹ (τ − C q̇ − g − friction) with a Cholesky (LLT) solve (Corke: accel).
/// Throws InputError when M is not positive definite (a massless chain).
JointVector forward_dynamics(const DynamicsModel& model, DynamicsData& data, const JointVector& q,
                             const JointVector& qd, const JointVector& tau,
                             const Payload* payload = nullptr, const DynamicsTerms& terms = {});

/// Kinetic and potential energy of the arm (and payload), for checks and for simulations.
double kinetic_energy(const DynamicsModel& model, DynamicsData& data, const JointVector& q,
                      const JointVector& qd, const Payload* payload = nullptr,
                      const DynamicsTerms& terms = {});
double potential_energy(const DynamicsModel& model, const JointVector& q,
                        const Payload* payload = nullptr);

}  // namespace armcap
