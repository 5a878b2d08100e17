#pragma once
// The design report: every analysis of a robot and task collected into one JSON document, and
// the Markdown and SVG plots rendered from that document (one source of truth).

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "armcap/kinematics/workspace.hpp"
#include "armcap/model/robot.hpp"
#include "armcap/model/task.hpp"

namespace armcap::cli {

struct ReportInputs {
  const Robot& robot;
  const Task& task;
  std::string catalog_file;
  std::string objective = "mass";
};

struct Report {
  nlohmann::json json;                     // report.json
  WorkspaceResult workspace;               // for the workspace plot
  std::vector<Eigen::Vector3d> tool_path;  // the task's tool points, drawn over it
};

/// Runs the trajectory, sizing, every payload method and the workspace for the report. A method
/// with no answer is recorded with its reason instead of stopping the report.
Report build_report(const ReportInputs& in, const std::function<void(double)>& progress);

/// report.md from the report's JSON.
std::string report_markdown(const nlohmann::json& report);

/// The plots, file name to SVG text, from the report's JSON (and its workspace).
std::map<std::string, std::string> report_plots(const Report& report);

}  // namespace armcap::cli
