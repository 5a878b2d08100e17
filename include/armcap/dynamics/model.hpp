#pragma once
// Rigid-body dynamics of a serial chain: inverse dynamics by the recursive Newton-Euler
// algorithm, the mass matrix by the composite-rigid-body algorithm, the Coriolis matrix from
// Christoffel symbols, gravity and friction (Craig ch. 6; Featherstone, Rigid Body Dynamics
// Algorithms, ch. 5-6; Spong, Hutchinson, Vidyasagar ch. 7).
//
// Model and data apart (as Pinocchio): DynamicsModel holds the constants derived from a Robot
// once, DynamicsData the buffers one evaluation needs, so a loop over samples allocates nothing.
// Body frames sit on the joint axes (frame_{i-1} · before_i · motion_i(q)), with each link's
// center of mass and inertia moved into them at construction.

#include <Eigen/Core>
#include <memory>

#include "armcap/model/robot.hpp"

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

class DynamicsModel;
class DynamicsData;

namespace detail {
struct DynamicsConstants;
struct DynamicsBuffers;
const DynamicsConstants& constants(const DynamicsModel& model);
DynamicsBuffers& buffers(DynamicsData& data);
const DynamicsBuffers& buffers(const DynamicsData& data);
}  // namespace detail

/// The constants the algorithms derive from a robot, computed once. The model keeps its own
/// copy of the robot (for joint names and input checks) and shares it between copies, so it
/// depends on nothing the caller must keep alive.
class DynamicsModel {
 public:
  explicit DynamicsModel(const Robot& robot);

  int dof() const;
  const Robot& robot() const;
  /// Gravity in the base frame, m/s².
  const Eigen::Vector3d& gravity() const;

 private:
  friend const detail::DynamicsConstants& detail::constants(const DynamicsModel& model);
  std::shared_ptr<const detail::DynamicsConstants> constants_;
};

/// The buffers one evaluation needs, of fixed capacity (allocated once, here, and never during
/// a call). One per thread; any algorithm may overwrite them.
class DynamicsData {
 public:
  DynamicsData();
  ~DynamicsData();
  DynamicsData(const DynamicsData& other);
  DynamicsData& operator=(const DynamicsData& other);
  DynamicsData(DynamicsData&&) noexcept;
  DynamicsData& operator=(DynamicsData&&) noexcept;

 private:
  friend detail::DynamicsBuffers& detail::buffers(DynamicsData& data);
  friend const detail::DynamicsBuffers& detail::buffers(const DynamicsData& data);
  std::unique_ptr<detail::DynamicsBuffers> buffers_;
};

/// A payload: a rigid body fixed to the last link frame, with its mass, center of mass and
/// inertia about that center (both in the last link frame). Never merged into the link.
using Payload = RigidBody;

}  // namespace armcap
