#pragma once
// A servo's bench log in Rhoban BAM's format: a pendulum (a point mass on an arm of a given mass
// and length) driven through the servo's own position controller, its goal, gain and supply
// logged with the positions it reached (bam/<family>/record.py). A raw log is sampled when the
// servo answered; a processed one (bam/process.py) every `dt`.

#include <optional>
#include <string>
#include <vector>

namespace armcap {

struct BenchLogEntry {
  double timestamp = 0.0;  // s
  double position = 0.0;   // rad
  double speed = 0.0;      // rad/s (0 where the entry gives none)
  double goal_position = 0.0;
  bool torque_enable = true;
  std::optional<double> input_volts;  // V, where the servo reported it
};

struct BenchLog {
  std::string file;
  std::string trajectory;     // the bench's name for the goal's motion ("sin_sin", "lift_and_drop")
  double mass = 0.0;          // kg, at the end of the arm
  double length = 0.0;        // m
  double arm_mass = 0.0;      // kg, the arm itself (a uniform rod)
  double kp = 0.0;            // the firmware gain it ran with
  std::optional<double> vin;  // V, the header's supply voltage
  std::optional<double> dt;   // s: a processed log's sample interval
  std::vector<BenchLogEntry> entries;
};

/// BAM's process.py default sample interval (s).
inline constexpr double kBenchProcessInterval = 0.005;

/// A raw log resampled every `dt` as bam/process.py does: at t = 0, dt, 2·dt, … below the last
/// entry's timestamp, each value linear between the two entries around t, torque enabled where
/// the interpolated flag is above one half.
BenchLog processed_bench_log(const BenchLog& raw, double dt);

/// The mean of the entries' input_volts (V), nullopt where one gives none.
std::optional<double> mean_input_volts(const BenchLog& log);

}  // namespace armcap
