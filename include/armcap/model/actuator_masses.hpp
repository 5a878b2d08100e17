#pragma once
// Actuators as masses on the arm, for robots whose link masses exclude them
// (link_masses_include_actuators: false).

#include <vector>

#include "armcap/model/actuator.hpp"
#include "armcap/model/robot.hpp"

namespace armcap {

/// The robot with each given actuator (per joint, nullptr: none) fixed to the link before its
/// joint as a point mass at the joint's origin; joint 1's actuator sits on the base. The result's
/// link masses include the actuators (link_masses_include_actuators: true).
Robot with_actuator_masses(const Robot& robot, const std::vector<const Actuator*>& actuators);

/// The robot with `masses[j]` (kg, per joint; negative takes mass out) fixed where joint j's
/// servo sits, as with_actuator_masses places it: a point mass at the joint's origin on the link
/// before it (nothing for joint 1, whose servo sits on the base). A servo swapped on an arm whose
/// link masses include the servos it was drawn with: each link takes the difference of the two
/// servos' masses. InputError-free: the caller checks that no link is left without mass.
Robot with_masses_at_joints(const Robot& robot, const std::vector<double>& masses);

/// The robot as it moves: its own actuators' masses added when its link masses exclude them,
/// else the robot unchanged.
Robot with_own_actuator_masses(const Robot& robot);

}  // namespace armcap
