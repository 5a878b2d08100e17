#pragma once
// Joint values for people, in the units every table and message uses.

#include <map>
#include <string>
#include <vector>

#include "armcap/model/robot.hpp"

namespace armcap {

/// Joint i's value q: degrees for a revolute joint, mm for a prismatic one ("33.3320°").
std::string joint_value_text(const Robot& robot, int i, double q);

/// "joint 2 (shoulder)": joint i (0-based) as every message names it.
std::string joint_label(const Robot& robot, int i);

/// A whole pose, each joint in its unit: "[0.0000°, 30.0000°, 12.500 mm]".
std::string pose_text(const Robot& robot, const JointVector& q);

/// "joint 2" or "joints 1, 3, 4": joints by number, from their 0-based indices.
std::string joints_text(const std::vector<int>& joints);

/// The joints of `robot` whose actuator `key` files under a non-empty key, by key (an actuator's
/// name, a friction model): for one message a key, naming its joints with joints_text.
template <typename Key>
std::map<std::string, std::vector<int>> joints_by(const Robot& robot, Key key) {
  std::map<std::string, std::vector<int>> out;
  for (int i = 0; i < robot.dof(); ++i)
    if (const auto& a = robot.joint(i).actuator)
      if (const std::string k = key(*a); !k.empty()) out[k].push_back(i);
  return out;
}

}  // namespace armcap
