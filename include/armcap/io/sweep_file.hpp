#pragma once
// Reading sweep files ("schema": "armcap.sweep/1").

#include <string>

#include "armcap/model/sweep.hpp"

namespace armcap {

inline constexpr const char* kSweepSchema = "armcap.sweep/1";

/// Loads a sweep file: `robot` and `task` relative to it, `catalog` (default: actuators.json
/// beside the robot), and `axes`: `actuators` (candidates per joint, each a non-empty list of
/// names), `time_scale` (default [1]) and `payload` (masses; default: the task's payload).
/// The names are checked against the catalog and the joint count against the robot by the
/// sweep itself (sweep_evaluator). Throws InputError with the JSON Pointer of a bad value.
SweepSpec load_sweep(const std::string& path);

}  // namespace armcap
