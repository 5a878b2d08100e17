#include "armcap/report/replay_answer.hpp"

#include <sstream>

#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/core/text_distance.hpp"
#include "armcap/io/argument_values.hpp"
#include "armcap/io/bam_file.hpp"
#include "armcap/io/bench_log_file.hpp"

namespace armcap {

namespace {

void choose_supply(const ReplayQuery& q, const Actuator& servo, ReplayedLog& r) {
  if (q.vin == "logged") {
    const auto mean = mean_input_volts(r.log);
    if (!mean)
      throw InputError(r.log.file, "/entries",
                       "--vin logged needs every entry's input_volts, and one has none");
    r.vin = *mean;
    r.vin_source = "the mean of the entries' input_volts";
  } else if (!q.vin.empty()) {
    r.vin = parse_quantity_argument(q.vin, Dimension::Voltage, "vin");
    if (!(r.vin > 0.0))
      throw ArgumentError("vin", "must be a positive voltage or \"logged\", got " + q.vin);
    r.vin_source = "--vin";
  } else if (r.log.vin) {
    r.vin = *r.log.vin;
    r.vin_source = "the log's vin";
  } else {
    r.vin = servo.voltage;
    r.vin_source = "the servo's catalog voltage (the log gives no vin)";
  }
}

}  // namespace

ReplayAnswer replay_answer(const ReplayQuery& q, const ActuatorCatalog& catalog) {
  if (q.logs.empty()) throw ArgumentError("logs", "name at least one bench log");
  if (!(q.dt > 0.0) || q.dt > 1.0)
    throw ArgumentError("dt", "the resampling interval is above 0 and at most 1 s");
  if (q.arm_mass && !(*q.arm_mass >= 0.0))
    throw ArgumentError("arm-mass", "must be a mass of zero or more");
  const Actuator* actuator = catalog.find(q.actuator);
  if (!actuator)
    throw ArgumentError("actuator", quoted_value(q.actuator) + " is not in " + catalog.file +
                                        did_you_mean(q.actuator, catalog.names()));
  ReplayAnswer answer;
  answer.actuator = actuator->name;
  std::optional<BamParameters> model;
  if (!q.model.empty()) model = read_bam_file(q.model);
  answer.servo = bench_servo(*actuator, model ? &*model : nullptr);
  const GearboxFriction& f = answer.servo.friction;
  answer.model = model ? "BAM's m" + std::to_string(f.model) + " from " + q.model
                 : actuator->friction
                     ? "BAM's m" + std::to_string(f.model) + " from the catalog (" + f.source + ")"
                     : "no gearbox friction (the catalog entry gives none)";
  double sum = 0.0;
  for (const std::string& file : q.logs) {
    ReplayedLog r;
    r.log = read_bench_log(file);
    if (q.arm_mass) r.log.arm_mass = *q.arm_mass;
    if (!r.log.dt) {
      r.log = processed_bench_log(r.log, q.dt);
      r.resampled = true;
      if (r.log.entries.empty())
        throw InputError(file, "/entries",
                         "lasts less than one resampling interval (" + fixed(q.dt, 4) + " s)");
    }
    choose_supply(q, *actuator, r);
    r.rollout = replay_bench_log(r.log, answer.servo, r.log.kp, r.vin);
    r.datasheet_stall = actuator->stall_torque * r.vin / actuator->voltage;
    sum += r.rollout.mae;
    answer.logs.push_back(std::move(r));
  }
  answer.mae = sum / static_cast<double>(answer.logs.size());
  return answer;
}

nlohmann::json replay_document(const ReplayAnswer& a) {
  nlohmann::json logs = nlohmann::json::array();
  for (const ReplayedLog& r : a.logs) {
    const BenchRollout& o = r.rollout;
    nlohmann::json hold = nullptr;
    if (o.hold_measured)
      hold = {{"measured_rad", *o.hold_measured}, {"simulated_rad", *o.hold_simulated}};
    logs.push_back({{"file", r.log.file},
                    {"trajectory", r.log.trajectory},
                    {"kp", r.log.kp},
                    {"mass_kg", r.log.mass},
                    {"length_m", r.log.length},
                    {"arm_mass_kg", r.log.arm_mass},
                    {"vin_V", r.vin},
                    {"vin_source", r.vin_source},
                    {"dt_s", *r.log.dt},
                    {"resampled", r.resampled},
                    {"entries", r.log.entries.size()},
                    {"mae_rad", o.mae},
                    {"max_error_rad", o.max_error},
                    {"max_error_time_s", o.max_error_time},
                    {"hold", hold},
                    {"largest_motor_torque_Nm", o.largest_motor_torque},
                    {"datasheet_stall_at_vin_Nm", r.datasheet_stall},
                    {"saturated_entries", o.saturated_entries}});
  }
  const PositionController& c = a.servo.controller;
  nlohmann::json controller = {
      {"error_gain", c.error_gain},
      {"error_gain_ratio", c.fit.error_gain_ratio},
      {"max_duty", c.max_duty},
      {"max_velocity_rad_s",
       c.rate_limit() ? nlohmann::json(*c.rate_limit()) : nlohmann::json(nullptr)}};
  return {{"actuator", a.actuator},
          {"model", a.model},
          {"controller", controller},
          {"motor",
           {{"kt_Nm_per_A", a.servo.motor.kt},
            {"ke_V_s_per_rad", a.servo.motor.ke},
            {"R_ohm", a.servo.motor.R},
            {"source", a.servo.motor.source}}},
          {"armature_kg_m2", a.servo.armature},
          {"q_offset_rad", a.servo.q_offset},
          {"logs", logs},
          {"mae_rad", a.mae}};
}

std::string replay_csv(const ReplayAnswer& a) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "file,t_s,goal_rad,measured_rad,simulated_rad\n";
  for (const ReplayedLog& r : a.logs) {
    // A file name is quoted, its quotes doubled (RFC 4180), where it holds a comma or a quote.
    std::string name = r.log.file;
    if (name.find_first_of(",\"\n") != std::string::npos) {
      std::string quoted = "\"";
      for (const char c : name) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
      name = quoted + "\"";
    }
    for (std::size_t k = 0; k < r.log.entries.size(); ++k) {
      const BenchLogEntry& e = r.log.entries[k];
      csv << name << ',' << e.timestamp << ',' << e.goal_position << ',' << e.position << ','
          << r.rollout.position[k] << '\n';
    }
  }
  return csv.str();
}

}  // namespace armcap
