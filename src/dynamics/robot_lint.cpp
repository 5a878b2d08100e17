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
  // written from identical servos carries their stall torque as every joint's effort. Only the
  // joints without an actuator count: an actuator's envelope replaces the file's limit
  // (superseded_limits says so).
  std::vector<int> bare;
  for (int i = 0; i < n; ++i)
    if (!robot.joint(i).actuator && robot.joint(i).effort_limit) bare.push_back(i);
  const bool same_effort =
      bare.size() > 1 && std::all_of(bare.begin(), bare.end(), [&](int i) {
        return *robot.joint(i).effort_limit == *robot.joint(bare.front()).effort_limit;
      });
  if (same_effort) {
    const JointDescription& first = robot.joint(bare.front());
    found.push_back((static_cast<int>(bare.size()) == n ? std::string("every joint")
                                                        : "every joint without an actuator") +
                    " has the effort limit " + fixed(*first.effort_limit, 3) + effort_unit(first) +
                    ": a placeholder? Give each joint an actuator or its real limit");
  }
  for (int i = 0; i < n; ++i) {
    const JointDescription& j = robot.joint(i);
    const std::string who = joint_label(robot, i);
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

std::vector<std::string> superseded_limits(const Robot& robot) {
  // The file's figure, when it is above the servo's, is never used: the envelope of the servo
  // bounds the joint. One note per servo and kind of limit, naming the joints.
  std::vector<std::string> notes;
  const auto note = [&](const char* kind, const char* servo_kind, const std::string& unit,
                        double factor, auto file_value, auto servo_value) {
    std::map<std::string, std::vector<int>> joints;
    std::map<std::string, std::vector<double>> values;
    for (int i = 0; i < robot.dof(); ++i) {
      const JointDescription& j = robot.joint(i);
      const std::optional<double> v = file_value(j);
      if (!j.actuator || !v || *v <= factor * servo_value(*j.actuator)) continue;
      joints[j.actuator->name].push_back(i);
      values[j.actuator->name].push_back(*v);
    }
    for (const auto& [name, js] : joints) {
      const Actuator& a = *robot.joint(js.front()).actuator;
      const auto [lo, hi] = std::minmax_element(values[name].begin(), values[name].end());
      const std::string figure =
          *lo == *hi ? fixed(*lo, 3) : fixed(*lo, 3) + " to " + fixed(*hi, 3);
      notes.push_back(joints_text(js) + ": the file's " + kind + " limit " + figure + unit +
                      " is above the " + servo_kind + " of their " + name + " (" +
                      fixed(servo_value(a), 3) + unit + "): the servo's envelope is used");
    }
  };
  note(
      "effort", "stall torque", " N·m", kPlaceholderFactor,
      [](const JointDescription& j) { return j.effort_limit; },
      [](const Actuator& a) { return a.stall_torque; });
  note(
      "velocity", "no-load speed", " rad/s", 1.0001,
      [](const JointDescription& j) { return j.limits.velocity; },
      [](const Actuator& a) { return a.no_load_speed; });
  return notes;
}

}  // namespace armcap
