#include "armcap/dynamics/servo_drive.hpp"

#include <algorithm>
#include <cmath>

#include "armcap/model/joint_text.hpp"

namespace armcap {

double ServoDrive::largest_torque_at_rest(std::string* which) const {
  const double duty_limit = full_duty_torque() * controller.max_duty;
  const double stall = actuator->peak_torque_at(0.0);
  if (which) *which = duty_limit <= stall ? "the largest duty's torque" : "the stall torque";
  return std::min(duty_limit, stall);
}

double ServoDrive::torque(double error, double speed, bool* capped) const {
  const double duty = firmware_duty(controller, kp, error);
  const double tau = dc_motor_torque(motor, volts, duty, speed);
  // Driving the motion the envelope at its speed bounds the torque; braking it, the stall's.
  const bool drives = tau * speed > 0.0;
  const double cap = actuator->peak_torque_at(drives ? std::abs(speed) : 0.0);
  if (capped) *capped = std::abs(tau) > cap;
  return std::clamp(tau, -cap, cap);
}

std::optional<ServoDrive> servo_drive(const Robot& robot, int i, std::string* why) {
  const JointDescription& j = robot.joint(i);
  const auto fail = [&](const std::string& text) {
    if (why) *why = joint_label(robot, i) + ": " + text;
    return std::nullopt;
  };
  if (!j.actuator) return fail("no servo");
  const Actuator& a = *j.actuator;
  if (!a.controller) return fail("its " + a.name + " has no position controller in the catalog");
  const auto motor = motor_constants(a);
  if (!motor) return fail("its " + a.name + " has neither BAM's kt and R nor a stall current");
  ServoDrive d;
  d.actuator = &a;
  d.controller = *a.controller;
  d.motor = *motor;
  d.volts = a.voltage;
  d.kp = j.kp.value_or(a.controller->kp);
  d.kp_from_robot = j.kp.has_value();
  return d;
}

}  // namespace armcap
