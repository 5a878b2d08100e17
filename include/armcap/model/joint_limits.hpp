#pragma once
// Joint values beyond a joint's position limits: what the commands warn about before they
// compute with them, and validate warns about in a task's waypoints.

#include <string>
#include <vector>

#include "armcap/model/robot.hpp"

namespace armcap {

struct OutsideLimits {
  int joint;            // 0-based
  double value;         // rad or m, as given
  double lower, upper;  // the joint's position limits, rad or m
  /// A revolute joint whose value, read as degrees, would lie within its limits: the likely
  /// slip is degrees typed where radians were meant.
  bool degrees_likely;
};

/// The joints whose value in `q` lies outside their position limits (q has one value per joint).
std::vector<OutsideLimits> joints_outside_limits(const Robot& robot, const JointVector& q);

/// For people: "joint 2 (shoulder) at 90 rad = 5157° is outside its limits [-90°, 90°]".
std::string outside_limits_text(const Robot& robot, const OutsideLimits& o);
/// The warnings for joint values `q` given by `option` (in degrees when `degrees`): one a joint
/// outside its limits, suggesting degrees (`degrees_hint`: "add --deg") where the value looks
/// like them.
std::vector<std::string> outside_limits_warnings(const Robot& robot, const JointVector& q,
                                                 bool degrees, const std::string& option,
                                                 const std::string& degrees_hint);

}  // namespace armcap
