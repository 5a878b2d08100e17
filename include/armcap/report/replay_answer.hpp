#pragma once
// armcap replay: bench logs in BAM's format replayed through a catalog servo (bench_replay.hpp),
// the answer the program prints and the Python module returns.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "armcap/dynamics/bench_replay.hpp"
#include "armcap/model/actuator.hpp"
#include "armcap/model/bench_log.hpp"

namespace armcap {

struct ReplayQuery {
  std::vector<std::string> logs;
  std::string actuator;
  std::string model;  // a BAM parameter file in place of the servo's own, or ""
  /// The supply: "" for each log's header `vin`, "logged" for the mean of its entries'
  /// input_volts, or a voltage ("7.4 V", 7.4).
  std::string vin;
  std::optional<double> arm_mass;     // kg, in place of each log's
  double dt = kBenchProcessInterval;  // s, the interval a raw log is resampled at
};

struct ReplayedLog {
  BenchLog log;  // as replayed: processed, its arm mass the query's where it gives one
  bool resampled = false;
  double vin = 0.0;        // V
  std::string vin_source;  // "the log's vin", "the entries' input_volts", "--vin", ...
  BenchRollout rollout;
  /// N·m: the datasheet's stall torque in proportion to the log's voltage, beside the largest
  /// torque the firmware law asked: the replay, as BAM's rollout, does not cap the motor (its
  /// kt and R, fitted on the bench, are its envelope there).
  double datasheet_stall = 0.0;
};

struct ReplayAnswer {
  std::string actuator;
  std::string model;  // the friction model replayed, as the output names it
  BenchServo servo;
  std::vector<ReplayedLog> logs;
  double mae = 0.0;  // rad, the mean of the logs' MAEs (BAM's score over a set of logs)
};

/// Replays every log. InputError names a log's file and field; ArgumentError ("actuator",
/// "vin", "model", "dt") a bad option.
ReplayAnswer replay_answer(const ReplayQuery& query, const ActuatorCatalog& catalog);
nlohmann::json replay_document(const ReplayAnswer& answer);
/// Every entry of every log: file, t_s, goal_rad, measured_rad, simulated_rad.
std::string replay_csv(const ReplayAnswer& answer);

}  // namespace armcap
