#include "armcap/dynamics/servo_sag.hpp"

#include <cmath>

#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/dynamics/gearbox_balance.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "armcap/model/joint_text.hpp"

namespace armcap {

namespace {

// Successive substitution stops when no joint moves more than this (rad), or after so many
// rounds: each shrinks the error by the ratio of the arm's gravity stiffness to the servos'.
constexpr double kSagTolerance = 1e-13;
constexpr int kSagRounds = 500;
// N·m: a joint's load below rounding (a vertical axis's gravity torque).
constexpr double kUnloaded = 1e-9;

}  // namespace

SagResult servo_sag(const DynamicsModel& model, const JointVector& goal, Arrival arrival,
                    const Payload* payload) {
  const Robot& robot = model.robot();
  robot.check_joint_vector(goal, "q");
  const int n = robot.dof();
  std::vector<ServoDrive> servos;
  std::vector<double> largest(static_cast<std::size_t>(n));
  std::vector<std::string> limit(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    std::string why;
    const auto s = servo_drive(robot, i, &why);
    if (!s) throw ArgumentError("q", "the sag needs every joint's servo controller; " + why);
    servos.push_back(*s);
    largest[static_cast<std::size_t>(i)] =
        s->largest_torque_at_rest(&limit[static_cast<std::size_t>(i)]);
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
      const auto k = static_cast<std::size_t>(i);
      if (!(std::abs(tm) <= largest[k])) {
        r.reason = joint_label(robot, i) + " needs " + fixed(std::abs(tm), 3) +
                   " N·m to hold, beyond " + limit[k] + " (" + fixed(largest[k], 3) +
                   " N·m): it stalls and the arm falls";
        return r;
      }
      r.motor_torque(i) = tm;
      next(i) = goal(i) - tm / servos[k].stiffness();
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
  // Where the load's gravity stiffens faster than the servos do, no rest is near the pose.
  r.reason = "the arm does not settle near the pose in " + std::to_string(kSagRounds) +
             " rounds: the load's gravity stiffness is as large as the servos'";
  return r;
}

}  // namespace armcap
