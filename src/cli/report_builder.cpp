// Collecting the design report: every analysis of the robot and task into one JSON document.

#include <cmath>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "armcap/sizing/requirements.hpp"
#include "payload_methods.hpp"
#include "report.hpp"
#include "sizing_output.hpp"

namespace armcap::cli {

namespace {

nlohmann::json task_json(const Task& task, const TrajectorySamples& samples) {
  return {{"name", task.name},
          {"source", task.source},
          {"waypoints", task.trajectory.waypoints.size()},
          {"duration_s", samples.duration},
          {"samples", samples.t.size()},
          {"payload_kg", task.payload.body.mass},
          {"payload_com_m", vector_json(task.payload.body.com)},
          {"peak_factor", task.peak_factor},
          {"continuous_factor", task.continuous_factor},
          {"torque_limits_Nm", task.torque_limits.empty() ? nlohmann::json("from the actuators")
                                                          : nlohmann::json(task.torque_limits)},
          {"check_joints", task.check_joints}};
}

nlohmann::json envelope_json(const Actuator* a) {
  if (!a) return nullptr;
  nlohmann::json speed = nlohmann::json::array(), torque = nlohmann::json::array();
  if (a->curve.empty()) {
    speed = {0.0, a->no_load_speed};
    torque = {a->stall_torque, 0.0};
  } else {
    for (const auto& p : a->curve) speed.push_back(p.speed), torque.push_back(p.torque);
  }
  return {{"actuator", a->name}, {"speed_rad_s", speed}, {"torque_Nm", torque}};
}

// One payload method, or the reason it has no answer.
template <typename Run>
nlohmann::json payload_method(const char* name, Run run) {
  nlohmann::json out = {{"method", name}};
  try {
    run(out);
  } catch (const NoAnswerError& e) {
    out = {{"method", name}, {"error", e.what()}};
  } catch (const InputError& e) {
    out = {{"method", name}, {"error", e.message()}};
  }
  return out;
}

}  // namespace

Report build_report(const ReportInputs& in, const std::function<void(double)>& progress) {
  const Robot& robot = in.robot;
  const Task& task = in.task;
  const int n = robot.dof();
  const auto step = [&](double f) {
    if (progress) progress(f);
  };
  Report report;
  const TrajectorySamples samples = sample_trajectory(task.trajectory, &robot);
  const DynamicsModel model(robot);
  const TorqueLimits limits(robot, task);
  const Payload* payload = task.payload.body.mass > 0.0 ? &task.payload.body : nullptr;
  const TaskRequirements req = task_requirements(model, samples, payload);
  nlohmann::json& out = report.json;
  out["schema"] = "armcap.report/1";
  out["robot"] = robot_to_json(robot);  // the robot file's own form
  out["task"] = task_json(task, samples);
  step(0.1);

  const ActuatorCatalog catalog = load_catalog(in.catalog_file);
  try {
    out["sizing"] = run_sizing(robot, task, samples, catalog, parse_objective(in.objective), false);
  } catch (const NoAnswerError& e) {
    out["sizing"] = {{"error", e.what()}};
  } catch (const InputError& e) {  // a question sizing cannot ask of this arm (prismatic joints)
    out["sizing"] = {{"error", e.message()}};
  }
  step(0.3);

  // The motion's torques against the limits the task sets (its own, or the robot's actuators).
  Eigen::MatrixXd limit(n, samples.t.size());
  for (int j = 0; j < n; ++j)
    for (Eigen::Index k = 0; k < samples.t.size(); ++k)
      limit(j, k) = limits.peak(j, samples.qd(j, k));
  nlohmann::json envelopes = nlohmann::json::array();
  for (int j = 0; j < n; ++j) {
    const auto& sized = out["sizing"];
    const Actuator* chosen = sized.contains("joints")
                                 ? catalog.find(sized["joints"][j]["actuator"].get<std::string>())
                                 : nullptr;
    envelopes.push_back(
        {{"joint", j + 1},
         {"chosen", envelope_json(chosen)},
         {"given", envelope_json(robot.joint(j).actuator ? &*robot.joint(j).actuator : nullptr)}});
  }
  out["series"] = {{"t_s", vector_json(samples.t)},
                   {"q", matrix_json(samples.q)},
                   {"qd", matrix_json(samples.qd)},
                   {"torque_Nm", matrix_json(req.torque)},
                   {"limit_Nm", matrix_json(limit)},
                   {"limit_source", [&] {
                      nlohmann::json s = nlohmann::json::array();
                      for (int j = 0; j < n; ++j) s.push_back(limits.source(j));
                      return s;
                    }()}};
  out["envelopes"] = envelopes;

  const Payload unit = unit_payload(task.payload.body);
  DynamicsData data;
  PayloadTorques torques;
  payload_torques(model, data, samples, unit, torques);
  const PayloadProblem p{robot, task, samples, limits, model, unit, torques};
  nlohmann::json methods;
  methods["exact"] = payload_method("exact", [&](nlohmann::json& m) {
    const PayloadLimit l = run_exact(m, p, false);
    add_utilization(m, p, l.payload_kg, false);
    m.erase("t");  // the series' t_s
  });
  methods["increment"] =
      payload_method("increment", [&](nlohmann::json& m) { run_increment(m, p, false); });
  methods["paper"] = payload_method(
      "paper", [&](nlohmann::json& m) { run_paper(m, p, task.search.paper_reading, false); });
  step(0.5);
  methods["optimize"] = payload_method("optimize", [&](nlohmann::json& m) {
    OptimizeOptions o;
    o.progress = false;  // the report's own bar covers it
    run_optimize(m, p, o, false);
  });
  out["payload"] = methods;
  step(0.8);

  // Workspace: uniform random poses in the joint-limit box, which fill the projections more evenly
  // than a grid of the same size whatever the joint count.
  WorkspaceOptions ws;
  ws.random = 400'000;
  report.workspace = sample_workspace(robot, ws);
  const Eigen::Index stride = std::max<Eigen::Index>(1, samples.t.size() / 1000);
  for (Eigen::Index k = 0; k < samples.t.size(); k += stride)
    report.tool_path.push_back(fkine(robot, samples.q.col(k)).translation());
  out["workspace"] = {{"poses", report.workspace.poses},
                      {"sampling", "uniform random in the joint-limit box"},
                      {"reach_m", report.workspace.reach},
                      {"horizontal_reach_m", report.workspace.horizontal_reach},
                      {"min_m", vector_json(report.workspace.min)},
                      {"max_m", vector_json(report.workspace.max)}};
  out["plots"] = {"torques.svg", "operating_points.svg", "payload_duration.svg", "workspace.svg"};
  step(1.0);
  return report;
}

}  // namespace armcap::cli
