#include "armcap/dynamics/robot_lint.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "armcap/core/number_text.hpp"
#include "armcap/dynamics/model.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/model/joint_text.hpp"
#include "armcap/model/supply_voltage.hpp"

namespace armcap {

namespace {

constexpr double kPlaceholderFactor = 3.0;
constexpr double kNearMassless = 1e-6;    // kg
constexpr double kFarCenterOfMass = 1.0;  // m

std::string effort_unit(const JointDescription& j) {
  return j.type == JointType::Revolute ? " N·m" : " N";
}

// The torque a joint may use at rest: its actuator's stall torque, else its effort limit.
std::optional<double> holding_limit(const JointDescription& j) {
  if (j.actuator) return j.actuator->stall_torque;
  return j.effort_limit;
}

}  // namespace

std::vector<std::string> lint_robot(const Robot& robot) {
  std::vector<std::string> found;
  const int n = robot.dof();
  // One effort on every joint is a placeholder unless it is what the servos give: a URDF
  // written from identical servos carries their stall torque as every joint's effort.
  bool same_effort = n > 1, all_stall_torques = true;
  for (int i = 0; i < n; ++i) {
    const JointDescription& j = robot.joint(i);
    same_effort = same_effort && j.effort_limit && *j.effort_limit == *robot.joint(0).effort_limit;
    all_stall_torques = all_stall_torques && j.actuator && j.effort_limit &&
                        *j.effort_limit == j.actuator->stall_torque;
  }
  same_effort = same_effort && !all_stall_torques;
  if (same_effort)
    found.push_back("every joint has the effort limit " + fixed(*robot.joint(0).effort_limit, 3) +
                    effort_unit(robot.joint(0)) +
                    ": a placeholder? Give each joint an actuator or its real limit");
  for (int i = 0; i < n; ++i) {
    const JointDescription& j = robot.joint(i);
    const std::string who = joint_label(robot, i);
    if (j.actuator && j.effort_limit &&
        *j.effort_limit > kPlaceholderFactor * j.actuator->stall_torque)
      found.push_back(who + ": effort limit " + fixed(*j.effort_limit, 3) + effort_unit(j) +
                      " is more than 3 times the stall torque of its " + j.actuator->name + " (" +
                      fixed(j.actuator->stall_torque, 3) + effort_unit(j) +
                      "); the actuator's envelope is used");
    if (j.actuator && j.limits.velocity && *j.limits.velocity > j.actuator->no_load_speed * 1.0001)
      found.push_back(who + ": velocity limit " + fixed(*j.limits.velocity, 3) +
                      " rad/s is above the no-load speed of its " + j.actuator->name + " (" +
                      fixed(j.actuator->no_load_speed, 3) + " rad/s)");
    if (j.actuator && !j.actuator->stall_current)
      found.push_back(who + ": its " + j.actuator->name +
                      " has no stall_current, so `armcap power` cannot give its current (the "
                      "other commands need none)");
    if (j.link.mass <= kNearMassless)
      found.push_back(who + ": its link's mass " + scientific(j.link.mass, 2) +
                      " kg is near zero (a link left out of the CAD export?)");
    const double reach = (robot.placement(i).after * j.link.com).norm();
    if (reach > kFarCenterOfMass)
      found.push_back(who + ": its link's center of mass is " + fixed(reach, 3) +
                      " m from the joint (a unit slip, mm read as m?)");
  }
  // A geared servo's rotor, seen through its gearbox, is often the largest inertia of a small
  // arm (the STS3215's 0.028 kg·m², BAM): one warning per servo that gives none.
  const auto without_armature = joints_by(
      robot, [](const Actuator& a) { return a.output_inertia() > 0.0 ? std::string() : a.name; });
  for (const auto& [name, joints] : without_armature)
    found.push_back(name + " (" + joints_text(joints) +
                    ") gives no armature or rotor inertia: timings and peak limits are "
                    "optimistic without it");
  // Thermal data no maker publishes are an estimate: `thermal` says which it leans on.
  const auto estimated_heat = joints_by(robot, [](const Actuator& a) {
    return a.thermal && a.thermal->estimated ? a.name : std::string();
  });
  for (const auto& [name, joints] : estimated_heat)
    found.push_back(name + " (" + joints_text(joints) +
                    ") has estimated thermal data (no maker publishes it; its thermal \"source\" "
                    "says how it was made): temperatures from `armcap thermal` are as good as "
                    "that estimate");
  // The firmware's position controller is what turns a load into a sag; a servo without one
  // cannot be replayed or followed through its controller.
  const auto without_controller =
      joints_by(robot, [](const Actuator& a) { return a.controller ? std::string() : a.name; });
  std::string uncontrolled;
  for (const auto& [name, joints] : without_controller)
    uncontrolled += (uncontrolled.empty() ? "" : ", ") + name + " (" + joints_text(joints) + ")";
  if (!uncontrolled.empty())
    found.push_back(
        "no position controller (a \"controller\", the firmware's gains) in the "
        "entry of " +
        uncontrolled + ": `armcap replay`, `simulate --goal` and the sag need one");
  const DynamicsModel model(robot);
  DynamicsData data;
  const JointVector hold = gravity_torque(model, data, JointVector::Zero(n));
  for (int i = 0; i < n; ++i) {
    const auto limit = holding_limit(robot.joint(i));
    if (limit && std::abs(hold(i)) > *limit)
      found.push_back(joint_label(robot, i) + ": holding the arm up at its zero pose takes " +
                      fixed(std::abs(hold(i)), 3) + effort_unit(robot.joint(i)) +
                      ", more than its limit of " + fixed(*limit, 3) + effort_unit(robot.joint(i)));
  }
  if (const auto w = mixed_voltages_warning(robot)) found.push_back(*w);
  return found;
}

}  // namespace armcap
