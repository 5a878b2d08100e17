#pragma once
// What the servos let the tool do at one pose, held still or starting from rest: the force it
// can push with along an axis, how fast each joint and the tool can accelerate, how fast the tool
// can move. The polytopes of Chiacchio, Bouffard-Vercelli and Pierrot ("Force polytope and force
// ellipsoid for redundant manipulators", J. Robotic Systems 14(8), 1997), as pycapacity computes
// them, answered exactly for the directions a datasheet prints.

#include <array>
#include <string>

#include "armcap/dynamics/model.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "armcap/model/torque_limits.hpp"

namespace armcap {

/// The base frame's axes both ways, in the order a datasheet prints them.
inline constexpr std::array<const char*, 6> kAxisDirections = {"+x", "-x", "+y", "-y", "+z", "-z"};
/// The unit vector of kAxisDirections[k].
Eigen::Vector3d axis_direction(int k);

/// The largest force along a direction, and the joint whose limit stops it (−1: none does).
struct DirectionalForce {
  double newtons = 0.0;  // +inf where no checked joint feels the force
  int joint = -1;
};

/// The largest force f = λ·d (N) the tool exerts on what it pushes, held still at the pose
/// whose Jacobian is J and whose gravity torques are g (the arm's own weight): the joints need
/// τ = g + J_vᵀ·f, so λ = minⱼ (τ̄ⱼ − gⱼ·sign(cⱼ)) / |cⱼ| with c = J_vᵀ·d over the checked joints,
/// τ̄ⱼ the peak limit at rest. 0 where the arm cannot hold itself there. With `model`, a joint
/// whose servo gives BAM's gearbox friction is held by the smallest |τm| that holds (its
/// friction helping, as everywhere at rest): λ where that reaches τ̄ⱼ.
DirectionalForce tool_force_along(const Jacobian& J, const JointVector& g,
                                  const TorqueLimits& limits, const Eigen::Vector3d& d,
                                  const DynamicsModel* model = nullptr);

/// Each joint's largest acceleration from rest, moving alone while the others hold still, in
/// its weaker direction (rad/s², m/s²): τ = M·eᵢ·a + g within the limits, so
/// aᵢ = minⱼ (τ̄ⱼ − |gⱼ|) / |Mⱼᵢ| over the checked joints. 0 where a limit is below what holding
/// needs; +inf where no checked joint resists.
JointVector rest_joint_accelerations(const JointMatrix& M, const JointVector& g,
                                     const TorqueLimits& limits);

/// The largest rate of the tool point in any direction, and the rate it reaches in every
/// direction (the largest ball inside the polytope), at one pose.
struct ToolRates {
  double largest = 0.0, guaranteed = 0.0;
};
/// The tool point's linear speed (m/s) with |q̇ᵢ| ≤ max_speedᵢ: the zonotope J_v·box.
ToolRates tool_speed(const Jacobian& J, const JointVector& max_speed);
/// The tool point's linear acceleration from rest (m/s²) with every joint's torque within its
/// peak limit at rest: ẍ = J_v·M⁻¹·(τ − g), the zonotope J_v·M⁻¹·box shifted by −J_v·M⁻¹·g.
/// +inf where a joint is not checked (nothing limits its torque) or the mass matrix is singular
/// (a massless chain).
ToolRates tool_acceleration_at_rest(const Jacobian& J, const JointMatrix& M, const JointVector& g,
                                    const TorqueLimits& limits);

}  // namespace armcap
