#pragma once
// Reading a bench log in BAM's format (model/bench_log.hpp): a JSON object with the bench's
// `mass`, `length` and `kp` (required), `arm_mass` (or the Dynamixel recorder's `arm-mass`,
// default 0), `vin`, `trajectory`, `motor`, `dt` (a processed log's), and `entries`, each with
// `timestamp`, `position` and `goal_position` (required), `speed`, `torque_enable`, and any of
// `input_volts`, `temp`, `current`, `torque`, `load`.

#include <string>

#include "armcap/model/bench_log.hpp"

namespace armcap {

/// The most entries a log may have.
inline constexpr std::size_t kMaxBenchLogEntries = 10'000'000;

/// Reads the log. Throws InputError naming the file and the JSON pointer: a missing field, a
/// value that is not a finite number, timestamps that do not increase, no entries (two, where
/// the log is raw and must be resampled), a mass, length or gain that is not positive.
BenchLog read_bench_log(const std::string& path);

}  // namespace armcap
