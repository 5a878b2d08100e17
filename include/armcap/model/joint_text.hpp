#pragma once
// Joint values for people, in the units every table and message uses.

#include <string>

#include "armcap/model/robot.hpp"

namespace armcap {

/// Joint i's value q: degrees for a revolute joint, mm for a prismatic one ("33.3320°").
std::string joint_value_text(const Robot& robot, int i, double q);

/// "joint 2 (shoulder)": joint i (0-based) as every message names it.
std::string joint_label(const Robot& robot, int i);

/// A whole pose, each joint in its unit: "[0.0000°, 30.0000°, 12.500 mm]".
std::string pose_text(const Robot& robot, const JointVector& q);

}  // namespace armcap
