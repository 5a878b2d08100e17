// report.json: the report's every number, from the Report struct.

#include <nlohmann/json.hpp>

#include "armcap/io/robot_file.hpp"
#include "armcap/report/datasheet_tables.hpp"
#include "armcap/report/report.hpp"
#include "armcap/report/result_json.hpp"

namespace armcap {

namespace {

using nlohmann::json;

json task_json(const Task& task, const TrajectorySamples& samples) {
  return {{"name", task.name},
          {"source", task.source},
          {"waypoints", task.trajectory.waypoints.size()},
          {"duration_s", samples.duration},
          {"samples", samples.t.size()},
          {"payload_kg", task.payload.body.mass},
          {"payload_com_m", vector_json(task.payload.body.com)},
          {"peak_factor", task.peak_factor},
          {"continuous_factor", task.continuous_factor},
          {"torque_limits_Nm",
           task.torque_limits.empty() ? json("from the actuators") : json(task.torque_limits)},
          {"check_joints", task.check_joints}};
}

json envelope_json(const Actuator* a) {
  if (!a) return nullptr;
  json speed = json::array(), torque = json::array();
  for (const TorqueSpeedPoint& p : a->envelope())
    speed.push_back(p.speed), torque.push_back(p.torque);
  return {{"actuator", a->name}, {"speed_rad_s", speed}, {"torque_Nm", torque}};
}

// A method's result with its name, or its name and why it has no answer.
template <typename T>
json method_json(const char* name, const PayloadProblem& p, const Outcome<T>& o) {
  if (!o.value) return {{"method", name}, {"error", o.error}};
  json out = payload_json(p, *o.value);
  out["method"] = name;
  return out;
}

}  // namespace

json report_json(const Report& r) {
  const PayloadProblem& p = *r.problem;
  const int n = p.robot.dof();
  json out;
  out["schema"] = "armcap.report/1";
  out["robot"] = robot_to_json(p.robot);  // the robot file's own form
  out["task"] = task_json(p.task, p.samples);
  out["datasheet"] = r.datasheet.value ? datasheet_json(*r.datasheet.value)
                                       : nlohmann::json{{"error", r.datasheet.error}};
  out["sizing"] = r.sizing.value ? sizing_json(*r.sizing.value, p.robot, p.samples)
                                 : json{{"error", r.sizing.error}};
  out["power"] =
      r.power.value ? power_json(*r.power.value, p.robot) : json{{"error", r.power.error}};
  out["thermal"] =
      r.thermal.value ? thermal_json(*r.thermal.value, p.robot) : json{{"error", r.thermal.error}};
  out["timing"] = r.fastest_timing ? "optimal" : "task";
  if (r.fastest.value) {
    json fastest = timing_summary_json(*r.fastest.value, p.robot);
    json cycle = json::array();
    for (const CycleTimePoint& c : r.cycle_times)
      cycle.push_back({{"payload_kg", c.payload_kg},
                       {"optimal_cycle_s", c.reason.empty() ? json(c.optimal_cycle) : json()},
                       {"uniform_cycle_s", c.reason.empty() ? json(c.uniform_cycle) : json()},
                       {"reason", c.reason}});
    fastest["holding_limit_kg"] = r.holding_limit_kg;
    fastest["cycle_time_vs_payload"] = cycle;
    out["fastest"] = fastest;
  } else {
    out["fastest"] = {{"error", r.fastest.error}};
  }
  json sources = json::array(), envelopes = json::array();
  for (int j = 0; j < n; ++j) {
    sources.push_back(p.limits.source(j));
    const Actuator* chosen =
        r.sizing.value
            ? r.sizing.value->result.joints[static_cast<std::size_t>(j)].chosen.actuator.get()
            : nullptr;
    const auto& given = p.robot.joint(j).actuator;
    envelopes.push_back({{"joint", j + 1},
                         {"chosen", envelope_json(chosen)},
                         {"given", envelope_json(given ? &*given : nullptr)}});
  }
  out["series"] = {
      {"t_s", vector_json(p.samples.t)},       {"q", matrix_json(p.samples.q)},
      {"qd", matrix_json(p.samples.qd)},       {"torque_Nm", matrix_json(r.requirements.torque)},
      {"limit_Nm", matrix_json(r.peak_limit)}, {"limit_source", sources}};
  out["envelopes"] = envelopes;
  out["payload"] = {{"exact", method_json("exact", p, r.exact)},
                    {"increment", method_json("increment", p, r.increment)},
                    {"paper", method_json("paper", p, r.paper)},
                    {"optimize", method_json("optimize", p, r.optimize)}};
  out["workspace"] = {{"poses", r.workspace.poses},
                      {"sampling", "uniform random in the joint-limit box"},
                      {"reach_m", r.workspace.reach},
                      {"horizontal_reach_m", r.workspace.horizontal_reach},
                      {"reach_from_axis_m", r.workspace.reach_from_axis},
                      {"min_m", vector_json(r.workspace.min)},
                      {"max_m", vector_json(r.workspace.max)}};
  out["plots"] = {"torques.svg", "operating_points.svg", "payload_duration.svg", "workspace.svg"};
  if (r.power.value) out["plots"].push_back("bus_current.svg");
  if (r.thermal.value) out["plots"].push_back("winding_temperature.svg");
  if (!r.cycle_times.empty()) out["plots"].push_back("cycle_time.svg");
  return out;
}

}  // namespace armcap
