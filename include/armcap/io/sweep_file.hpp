#pragma once
// Reading sweep files ("schema": "armcap.sweep/1").

#include <cstddef>
#include <functional>
#include <nlohmann/json_fwd.hpp>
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

/// The longest line of armcap sweep's output read back: a design of 64 joints is a few
/// kilobytes.
inline constexpr std::size_t kMaxDesignLineBytes = 1024 * 1024;

/// Reads armcap sweep's output, calling `design` with each non-empty line's object and its line
/// number. The file need not fit in memory (it is read a line at a time), but like every input
/// it must be a regular file, and a line longer than kMaxDesignLineBytes, one that is not a JSON
/// object with `index` and `design`, is an InputError naming the file and line.
void read_design_lines(const std::string& path,
                       const std::function<void(const nlohmann::json&, std::size_t)>& design);

}  // namespace armcap
