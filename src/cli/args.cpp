#include "args.hpp"

#include <iostream>

#include "armcap/io/catalog_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/model/joint_limits.hpp"
#include "armcap/model/supply_voltage.hpp"

namespace armcap::cli {

void RobotArgument::add_to(CLI::App& cmd) {
  cmd.add_option("robot", file,
                 "Robot: a robot file (robots/*.json), a URDF file (*.urdf), a MuJoCo MJCF file "
                 "(*.xml) or an overlay robot file naming a URDF or MJCF file")
      ->required()
      ->type_name("ROBOT");
  cmd.add_option("--catalog", catalog,
                 "Actuator catalog (default: actuators.json beside the robot)")
      ->type_name("FILE");
  cmd.add_option("--tip", chain.tip,
                 "URDF and MJCF robots: the chain's last link or body (a link after a fixed "
                 "joint, or an MJCF site, is a point on the chain; default: the last moving "
                 "link, when the movable joints do not branch)")
      ->type_name("LINK");
  cmd.add_option("--base", chain.base,
                 "URDF and MJCF robots: the chain's first link or body (default: the root; an "
                 "MJCF base keeps its pose in MuJoCo's world)")
      ->type_name("LINK");
}

void add_task_argument(CLI::App& cmd, std::string& file) {
  cmd.add_option("task", file, "Task file (robots/tasks/*.json)")->required()->type_name("TASK");
}

void PayloadArgument::add_to(CLI::App& cmd, const char* help) {
  cmd.add_option("--payload", mass, help)->type_name("KG");
}

std::optional<double> PayloadArgument::kg() const {
  if (mass.empty()) return std::nullopt;
  return parse_payload_argument(mass, "--payload");
}

void TimingArgument::add_to(CLI::App& cmd, bool with_time_scale) {
  if (with_time_scale)
    cmd.add_option("--time-scale", time_scale,
                   "Stretch the task's timing by this factor (a hold keeps its length)")
        ->check(CLI::Range(1e-3, 1e3));
  cmd.add_option("--timing", timing,
                 "task (default): the task's own timing; optimal: its fastest timing within the "
                 "limits for the task's payload, as armcap timing finds it")
      ->check(CLI::IsMember({"task", "optimal"}));
  cmd.add_option("--grid", grid_points,
                 "Grid points of the fastest timing (default 1000, or 20 a segment on a path of "
                 "more than 49 segments, within 20000)")
      ->check(CLI::Range(3, kMaxGridPoints));
}

Robot RobotArgument::load() const {
  if (catalog.empty()) return load_robot(file, nullptr, nullptr, chain);
  const ActuatorCatalog c = load_catalog(catalog);
  return load_robot(file, &c, nullptr, chain);
}

ActuatorCatalog RobotArgument::catalog_if_any() const {
  return armcap::catalog_if_any(file, catalog);
}

ActuatorCatalog RobotArgument::catalog_to_choose_from() const {
  return armcap::catalog_to_choose_from(file, catalog);
}

void warn_of_mixed_voltages(const GlobalOptions& g, const RobotArgument& file, const Robot& robot,
                            const Task* task) {
  if (g.json) return;
  if (const auto w = mixed_voltages_warning(robot, task))
    std::cerr << "warning: " << file.file << ": " << *w << '\n';
}

Task load_analysed_task(const GlobalOptions& g, const std::string& task_file,
                        const RobotArgument& file, const Robot& robot) {
  Task task = load_task(task_file, &robot);
  warn_of_mixed_voltages(g, file, robot, &task);
  return task;
}

void warn_outside_limits(const Robot& robot, const JointVector& q, bool degrees,
                         const char* option) {
  for (const std::string& w : outside_limits_warnings(robot, q, degrees, option, "add --deg"))
    std::cerr << "warning: " << w << '\n';
}

void print_json(const nlohmann::json& doc) {
  std::cout << json_text(doc, 2) << '\n';
}

}  // namespace armcap::cli
