#pragma once
// Robot descriptions that load but look wrong: what `armcap validate` warns about (and refuses
// with --strict). Published URDFs carry placeholder limits, and CAD exports massless or
// misplaced links; each finding names the joint or link, with the numbers that raised it.

#include <string>
#include <vector>

#include "armcap/model/robot.hpp"

namespace armcap {

/// Checks, each one message:
///  - effort limits that look like placeholders: the same value on every joint without an
///    actuator (a joint with one is bounded by its envelope, whatever the file says);
///  - an actuator without a stall current, which the power analysis needs;
///  - a near-massless link (at most 1e-6 kg) on the chain;
///  - a joint whose torque limit (actuator stall torque, else effort limit) cannot hold the arm
///    up against gravity at its zero pose;
///  - a link's center of mass more than 1 m from its joint.
std::vector<std::string> lint_robot(const Robot& robot);

/// The file's limits that the servos replace, for a note rather than a warning: an effort limit
/// more than 3 times the joint's actuator's stall torque, a velocity limit above its no-load
/// speed (a URDF's placeholders, which an overlay's servos make harmless). One line per servo
/// and kind of limit, naming the joints.
std::vector<std::string> superseded_limits(const Robot& robot);

}  // namespace armcap
