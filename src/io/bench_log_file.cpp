#include "armcap/io/bench_log_file.hpp"

#include "io/json_reader.hpp"
#include "io/load_helpers.hpp"

namespace armcap {

using detail::JsonNode;

namespace {

BenchLogEntry bench_entry(const JsonNode& node) {
  node.expect_object({"timestamp", "position", "speed", "goal_position", "torque_enable",
                      "input_volts", "temp", "current", "torque", "load", "control"});
  BenchLogEntry e;
  e.timestamp = node.at("timestamp").number();
  e.position = node.at("position").number();
  e.goal_position = node.at("goal_position").number();
  if (const auto n = node.find("speed")) e.speed = n->number();
  // A processed log's flag is a boolean; bam/process.py's interpolation reads it as 0 or 1.
  if (const auto n = node.find("torque_enable"))
    e.torque_enable = n->json().is_boolean() ? n->boolean() : n->number() > 0.5;
  if (const auto n = node.find("input_volts"))
    e.input_volts = detail::positive(*n, Dimension::Voltage);
  for (const char* other : {"temp", "current", "torque", "load", "control"})
    if (const auto n = node.find(other)) n->number();
  return e;
}

}  // namespace

BenchLog read_bench_log(const std::string& path) {
  const nlohmann::json doc = detail::read_json_file(path);
  const JsonNode root(doc, path);
  root.expect_object({"mass", "arm_mass", "arm-mass", "length", "kp", "vin", "motor", "trajectory",
                      "dt", "entries", "source", "notes"});
  BenchLog log;
  log.file = path;
  log.mass = detail::non_negative(root.at("mass"), Dimension::Mass);
  if (root.has("arm_mass") && root.has("arm-mass"))
    root.at("arm-mass").fail("gives the arm's mass that \"arm_mass\" gives: keep one of them");
  for (const char* key : {"arm_mass", "arm-mass"})
    if (const auto n = root.find(key)) log.arm_mass = detail::non_negative(*n, Dimension::Mass);
  log.length = detail::positive(root.at("length"), Dimension::Length);
  if (!(log.mass + log.arm_mass > 0.0))
    root.at("mass").fail("the pendulum has no mass: mass and arm_mass are both zero");
  log.kp = detail::positive(root.at("kp"), Dimension::Dimensionless);
  if (const auto n = root.find("vin")) log.vin = detail::positive(*n, Dimension::Voltage);
  if (const auto n = root.find("trajectory")) log.trajectory = n->string();
  for (const char* key : {"motor", "source", "notes"})
    if (const auto n = root.find(key)) n->string();
  if (const auto n = root.find("dt")) {
    log.dt = detail::positive(*n, Dimension::Time);
    if (*log.dt > 1.0) n->fail("a bench log's sample interval is at most 1 s, got " + n->shown());
  }
  const JsonNode entries = root.at("entries");
  // A raw log is resampled between its entries, so it needs two.
  const std::size_t count = entries.expect_array(log.dt ? 1 : 2, kMaxBenchLogEntries);
  log.entries.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const JsonNode e = entries.at(k);
    log.entries.push_back(bench_entry(e));
    if (k > 0 && !(log.entries[k].timestamp > log.entries[k - 1].timestamp))
      e.at("timestamp")
          .fail("runs backwards or stands still: " + e.at("timestamp").shown() + " s after " +
                entries.at(k - 1).at("timestamp").shown() +
                " s (each entry's timestamp must be later than the one before)");
  }
  return log;
}

}  // namespace armcap
