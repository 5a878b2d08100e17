#include "armcap/dynamics/servo_sag.hpp"

#include <cmath>

#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/dynamics/gearbox_balance.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "armcap/model/joint_text.hpp"
#include "armcap/model/servo_motor.hpp"

namespace armcap {

namespace {

// Successive substitution stops when no joint moves more than this (rad), or after so many
// rounds: each shrinks the error by the ratio of the arm's gravity stiffness to the servos'.
constexpr double kSagTolerance = 1e-13;
constexpr int kSagRounds = 500;
// N·m: a joint's load below rounding (a vertical axis's gravity torque).
constexpr double kUnloaded = 1e-9;

}  // namespace

std::optional<ServoStiffness> servo_stiffness(const Robot& robot, int i, std::string* why) {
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
  const PositionController& c = *a.controller;
  ServoStiffness s;
  s.kp = j.kp.value_or(c.kp);
  s.kp_from_robot = j.kp.has_value();
  const double full = motor->kt * a.voltage / motor->R;  // N·m at full duty, at rest
  s.stiffness = full * s.kp * c.error_gain * c.fit.error_gain_ratio;
  const double duty_limit = full * c.max_duty, stall = a.peak_torque_at(0.0);
  s.largest_torque = std::min(duty_limit, stall);
  s.largest_torque_limit = duty_limit <= stall ? "the largest duty's torque" : "the stall torque";
  return s;
}

SagResult servo_sag(const DynamicsModel& model, const JointVector& goal, Arrival arrival,
                    const Payload* payload) {
  const Robot& robot = model.robot();
  robot.check_joint_vector(goal, "q");
  const int n = robot.dof();
  std::vector<ServoStiffness> servos;
  for (int i = 0; i < n; ++i) {
    std::string why;
    const auto s = servo_stiffness(robot, i, &why);
    if (!s) throw ArgumentError("q", "the sag needs every joint's servo controller; " + why);
    servos.push_back(*s);
  }
  SagResult r;
  r.error = JointVector::Zero(n);
  r.motor_torque = JointVector::Zero(n);
  DynamicsData data;
  JointVector q = goal;
  for (int round = 0; round < kSagRounds; ++round) {
    const JointVector hold = gravity_torque(model, data, q, payload);
    JointVector next = goal;
    for (int i = 0; i < n; ++i) {
      const Actuator& a = *robot.joint(i).actuator;
      double tm = hold(i);
      if (a.friction) {
        // Arriving at rest against the load (lifting) or with it (lowering): the balance of a
        // joint whose friction keeps its arrival's direction (a heading, and an acceleration of
        // that sign with no armature torque: the instant it stops).
        GearboxMotion m = gearbox_motion(*a.friction, 0.0, 0.0, 0.0);
        // A joint the arm puts (next to) nothing on has no side to arrive from: at rest its
        // friction holds it where it is sent.
        const double along = std::abs(hold(i)) <= kUnloaded ? 0.0 : hold(i) > 0.0 ? 1.0 : -1.0;
        m.heading = arrival == Arrival::Lifting ? along : -along;
        m.acceleration = m.heading;
        tm = motor_torque(*a.friction, m, hold(i)).torque;
      }
      if (!(std::abs(tm) <= servos[i].largest_torque)) {
        r.reason = joint_label(robot, i) + " needs " + fixed(std::abs(tm), 3) +
                   " N·m to hold, beyond " + servos[i].largest_torque_limit + " (" +
                   fixed(servos[i].largest_torque, 3) + " N·m): it stalls and the arm falls";
        return r;
      }
      r.motor_torque(i) = tm;
      next(i) = goal(i) - tm / servos[i].stiffness;
    }
    const double moved = (next - q).cwiseAbs().maxCoeff();
    q = next;
    if (moved <= kSagTolerance) {
      r.held = true;
      r.error = goal - q;
      r.tool_offset = fkine(robot, q).translation() - fkine(robot, goal).translation();
      r.tool_distance = r.tool_offset.norm();
      return r;
    }
  }
  throw NoAnswerError("the sag did not settle in " + std::to_string(kSagRounds) +
                      " rounds: the arm's gravity stiffness is close to its servos'");
}

}  // namespace armcap
