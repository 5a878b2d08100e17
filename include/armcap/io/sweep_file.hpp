#pragma once
// Reading sweep files ("schema": "armcap.sweep/1").

#include <cstddef>
#include <cstdint>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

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

/// The most design lines armcap pareto reads over all its files, and their largest total size.
inline constexpr std::size_t kMaxDesignLines = 1'000'000;
inline constexpr std::uintmax_t kMaxDesignBytes = 512ull * 1024 * 1024;

/// Reads armcap sweep's output, calling `design` with each non-empty line's object, its text and
/// its line number.
/// The file need not fit in memory (it is read a line at a time), but like every input it must
/// be a regular file. Each line is checked as armcap sweep writes it, and a line that is not is
/// an InputError naming the file and "line N" (with the JSON Pointer of a bad value): longer
/// than kMaxDesignLineBytes, not JSON, a key twice, a key sweep does not write, `index` not a
/// whole number of 0 or more, `design` not an object, masses (`payload_kg`,
/// `continuous_payload_kg`: or null; `actuator_mass_kg`) not of 0 to 10⁴ kg, `cost` not a number
/// of 0 or more or null, `duration_s` not a positive time, `feasible` not true or false.
void read_design_lines(
    const std::string& path,
    const std::function<void(const nlohmann::json&, const std::string&, std::size_t)>& design);

/// Reads the design lines of `files` as one sweep's (read_design_lines): every index once over
/// all files (the same file twice, or shards that overlap, are refused naming both places), every
/// design of one shape (as many servos, the same links scaled), at most kMaxDesignLines lines and
/// kMaxDesignBytes bytes (checked by the files' sizes before any is read).
void read_sweep_designs(
    const std::vector<std::string>& files,
    const std::function<void(const nlohmann::json&, const std::string&, std::size_t)>& design);

}  // namespace armcap
