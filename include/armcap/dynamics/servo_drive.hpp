#pragma once
// A joint's servo as its firmware drives it: the position controller's duty from the joint's
// error (position_controller.hpp), the DC motor's torque at that duty from the servo's supply
// (servo_motor.hpp), capped by the servo's torque-speed envelope and protection as every other
// analysis caps it.

#include <optional>
#include <string>

#include "armcap/model/position_controller.hpp"
#include "armcap/model/robot.hpp"
#include "armcap/model/servo_motor.hpp"

namespace armcap {

struct ServoDrive {
  const Actuator* actuator = nullptr;
  PositionController controller;
  MotorConstants motor;
  double volts = 0.0;  // V, the servo's (at the supply it is taken at)
  double kp = 0.0;     // the joint's, else the controller's factory gain
  bool kp_from_robot = false;

  /// N·m at full duty, at rest: kt·V/R.
  double full_duty_torque() const { return motor.kt * volts / motor.R; }
  /// N·m per radian of error below the largest duty: (kt·V/R)·kp·error_gain.
  double stiffness() const {
    return full_duty_torque() * kp * controller.error_gain * controller.fit.error_gain_ratio;
  }
  /// The most it gives at rest (N·m): the largest duty's torque or the stall torque (its
  /// envelope and current limit at rest), whichever is the smaller; `which` names it.
  double largest_torque_at_rest(std::string* which = nullptr) const;
  /// The motor torque at position error `error` (rad, goal − q) and speed `speed` (rad/s): the
  /// firmware law's, capped by the envelope at that speed where it drives the motion and by
  /// the stall torque where it brakes it; `capped` set when the cap binds.
  double torque(double error, double speed, bool* capped = nullptr) const;
};

/// Joint i's servo drive; nullopt (with `why`: the joint and what it lacks) where the joint has
/// no servo, its servo no controller, or neither BAM's kt and R nor a stall current.
std::optional<ServoDrive> servo_drive(const Robot& robot, int i, std::string* why = nullptr);

}  // namespace armcap
