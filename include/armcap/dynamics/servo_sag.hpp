#pragma once
// Where an arm rests under its servos' position controllers: each firmware gives a motor
// torque in proportion to its joint's error, τm = k·(goal − q) with the servo stiffness
// k = (kt·V/R)·kp·error_gain (position_controller.hpp, servo_motor.hpp), and at rest that
// torque balances what the arm and payload put on the joint within the gearbox friction's band
// (gearbox_balance.hpp). Arriving by lifting into the pose (each joint moving against its load)
// the friction opposes the motor and the sag is the larger; lowering into it, the friction
// helps and the sag is the smaller: the two ends of where the arm may rest.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "armcap/dynamics/model.hpp"
#include "armcap/dynamics/servo_drive.hpp"

namespace armcap {

enum class Arrival { Lifting, Lowering };

struct SagResult {
  bool held = false;
  std::string reason;        // where not held: which joint, what it needs, what binds
  JointVector error;         // rad, goal − q at rest
  JointVector motor_torque;  // N·m
  Eigen::Vector3d tool_offset = Eigen::Vector3d::Zero();  // m, where the tool rests − goal's
  double tool_distance = 0.0;                             // m
};

/// The rest at `goal` arriving as `arrival` says, with `payload` (nullptr: none): the fixed
/// point q = goal − τm(q)/k, solved by successive substitution (the arm's gravity stiffness is a
/// fraction of the servos'; not held, with the reason, where it does not settle). ArgumentError
/// ("q") when a joint has no controlled servo (the reason servo_drive gives).
SagResult servo_sag(const DynamicsModel& model, const JointVector& goal, Arrival arrival,
                    const Payload* payload = nullptr);

}  // namespace armcap
