#pragma once
// Reading task files (format: docs/file-formats.md). Every error is an InputError naming the
// file and the JSON Pointer of the value.

#include <string>

#include "armcap/io/robot_file.hpp"
#include "armcap/model/robot.hpp"
#include "armcap/model/task.hpp"

namespace armcap {

inline constexpr const char* kTaskSchema = "armcap.task/1";

/// Loads a task. With a robot, joint counts, joint types and check_joints are checked against
/// it; without one, against the robot the task names in "robot" if it does. With `warnings`,
/// joint-space waypoints outside that robot's position limits are reported there (a plain number
/// is radians, so "90" for 90° is a slip the limits usually catch).
Task load_task(const std::string& path, const Robot* robot = nullptr, Warnings* warnings = nullptr);

}  // namespace armcap
