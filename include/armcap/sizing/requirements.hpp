#pragma once
// What each joint must deliver along a task: peak and RMS torque, peak speed and mechanical
// power, and the operating points (|q̇|, |τ|) to hold against an actuator's envelope.

#include <Eigen/Core>
#include <vector>

#include "armcap/dynamics/model.hpp"
#include "armcap/trajectory/trajectory.hpp"

namespace armcap {

struct JointRequirement {
  double peak_torque = 0.0;  // max |τ| (N·m, N for prismatic joints)
  double rms_torque = 0.0;   // over the cycle: the motion's time, and the rest after it
  double peak_speed = 0.0;   // max |q̇| (rad/s, m/s)
  double peak_power = 0.0;   // max |τ·q̇| (W)
  std::size_t peak_torque_sample = 0;
};

struct TaskRequirements {
  std::vector<JointRequirement> joints;
  /// joints x samples, signed: the servos' torques, friction and rotor inertia included (through
  /// the gearbox's friction where a servo gives BAM's)
  Eigen::MatrixXd torque;
  JointVector hold;      // holding the last pose during the cycle's rest
  CycleWeights weights;  // of the samples and the rest, for every mean over the cycle
  /// The joint torques before the gearbox (the robot's own servos' armature and the friction
  /// joint_friction applies included, which `armature` and `friction` give per joint), for
  /// judging other servos on the same motion; `file_armature` and `file_friction`, the joints'
  /// own (JointDescription), stay where a servo gives none.
  Eigen::MatrixXd joint_torque;
  JointVector joint_hold, armature, file_armature;
  std::vector<Friction> friction, file_friction;
};

/// The torques servo `a` would give at `joint` along the same motion (joints x samples of one
/// row) and holding: the joint torques with a's armature and joint friction (joint_friction) in
/// place of the robot's own servo's, through a's gearbox friction where it gives BAM's.
struct ServoTorques {
  Eigen::VectorXd torque;
  double hold = 0.0;
};
ServoTorques servo_torques(const Actuator& a, int joint, const TrajectorySamples& samples,
                           const TaskRequirements& requirements);

/// Inverse dynamics at every sample with the payload (nullptr: none), and the per-joint figures.
TaskRequirements task_requirements(const DynamicsModel& model, const TrajectorySamples& samples,
                                   const Payload* payload);

}  // namespace armcap
