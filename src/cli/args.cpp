#include "args.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "armcap/capacity/fastest_motion.hpp"
#include "armcap/core/error.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/model/joint_limits.hpp"
#include "armcap/model/supply_voltage.hpp"
#include "armcap/sizing/power.hpp"

namespace armcap::cli {

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) items.push_back(item);
  if (!text.empty() && text.back() == ',') items.emplace_back();
  return items;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// A plain number, or nullopt when the text carries a unit.
std::optional<double> plain_number(const std::string& text, const char* option) {
  const std::string t = trim(text);
  if (t.empty()) throw InputError("", option, "has an empty value in the list");
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str()) throw InputError("", option, quoted_value(t) + " is not a number");
  if (*end != '\0') return std::nullopt;
  if (!std::isfinite(v)) throw InputError("", option, quoted_value(t) + " is not a finite number");
  return v;
}

double quantity_text(const std::string& text, std::initializer_list<Dimension> dims,
                     const char* option) {
  try {
    return parse_quantity_text(text, dims).si_value;
  } catch (const std::invalid_argument& e) {
    throw InputError("", option, e.what());
  }
}

// A plain number checked against its dimension's accepted range (units.hpp).
double in_range(double si_value, Dimension dim, const char* option) {
  try {
    check_quantity_range(si_value, dim);
  } catch (const std::invalid_argument& e) {
    throw InputError("", option, e.what());
  }
  return si_value;
}

}  // namespace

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

void TimingArgument::add_to(CLI::App& cmd, bool with_time_scale) {
  if (with_time_scale)
    cmd.add_option("--time-scale", time_scale, "Stretch the task's timing by this factor")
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

TimingOptions TimingArgument::options() const {
  TimingOptions o;
  o.grid_points = grid_points;
  return o;
}

TrajectorySamples TimingArgument::motion(const Robot& robot, const Task& task) const {
  if (!optimal())
    return in_file(task.file,
                   [&] { return sample_trajectory(task.trajectory, &robot, time_scale); });
  if (time_scale != 1.0)
    throw ArgumentError("time_scale",
                        "stretches the task's own timing, which --timing optimal replaces");
  return fastest_motion(robot, task, task.payload.body.mass, options()).motion;
}

std::string TimingArgument::describe(const TrajectorySamples& motion) const {
  if (optimal())
    return "timing: the fastest within the limits for the task's payload (armcap timing), " +
           fixed(motion.duration, 4) + " s";
  return "timing: the task's own" +
         (time_scale != 1.0 ? std::string(", stretched by ") + fixed(time_scale, 3)
                            : std::string()) +
         ", " + fixed(motion.duration, 4) + " s";
}

Robot RobotArgument::load() const {
  if (catalog.empty()) return load_robot(file, nullptr, nullptr, chain);
  const ActuatorCatalog c = load_catalog(catalog);
  return load_robot(file, &c, nullptr, chain);
}

Robot robot_at_task_supply(const RobotArgument& argument, const Robot& robot, const Task& task) {
  if (!task.supply && !robot.description().supply) return robot;
  const ActuatorCatalog catalog = argument.catalog_if_any();
  return in_file(task.file, [&] { return robot_at_supply(robot, task, catalog); });
}

Robot robot_on_task_wiring(const RobotArgument& argument, const Robot& robot, const Task& task) {
  if (!task.supply && !robot.description().supply) return robot;
  return robot_on_its_wiring(robot, task, argument.catalog_if_any());
}

bool RobotArgument::has_catalog() const {
  std::error_code ec;  // a path the system cannot look up is a missing catalog, not an error
  return !catalog.empty() || std::filesystem::exists(catalog_file(), ec);
}

ActuatorCatalog RobotArgument::catalog_if_any() const {
  return has_catalog() ? load_catalog(catalog_file()) : ActuatorCatalog{};
}

ActuatorCatalog RobotArgument::catalog_to_choose_from() const {
  if (!has_catalog())
    throw InputError("", "--catalog",
                     "actuators are chosen from a catalog, and there is none beside the robot (" +
                         catalog_file() +
                         "): give one with --catalog (robots/actuators.json is bundled)");
  return load_catalog(catalog_file());
}

std::string RobotArgument::catalog_file() const {
  if (!catalog.empty()) return catalog;
  return (std::filesystem::path(file).parent_path() / "actuators.json").string();
}

Eigen::VectorXd parse_number_list(const std::string& text, const char* option) {
  const auto items = split(text);
  if (items.empty()) throw InputError("", option, "needs a comma-separated list of numbers");
  if (items.size() > static_cast<std::size_t>(kMaxJoints))
    throw InputError("", option, "has too many values");
  Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto n = plain_number(items[i], option);
    if (!n) throw InputError("", option, quoted_value(trim(items[i])) + " is not a number");
    v(static_cast<Eigen::Index>(i)) = *n;
  }
  return v;
}

JointVector parse_joint_list(const std::string& text, const Robot& robot, bool degrees,
                             const char* option, JointQuantity kind) {
  const auto items = split(text);
  if (items.size() != static_cast<std::size_t>(robot.dof()))
    throw InputError("", option,
                     "needs " + std::to_string(robot.dof()) + " values (one per joint of \"" +
                         robot.name() + "\"), got " + std::to_string(items.size()));
  JointVector q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i)
    q(i) = parse_joint_value(items[static_cast<std::size_t>(i)], robot.joint(i).type, degrees,
                             option, kind);
  return q;
}

double parse_joint_value(const std::string& text, JointType type, bool degrees, const char* option,
                         JointQuantity kind) {
  const bool revolute = type == JointType::Revolute;
  const Dimension dim = [&] {
    switch (kind) {
      case JointQuantity::Rate:
        return revolute ? Dimension::AngularVelocity : Dimension::LinearVelocity;
      case JointQuantity::Acceleration:
        return revolute ? Dimension::AngularAcceleration : Dimension::LinearAcceleration;
      case JointQuantity::Effort:
        return revolute ? Dimension::Torque : Dimension::Force;
      case JointQuantity::Position:
        break;
    }
    return revolute ? Dimension::Angle : Dimension::Length;
  }();
  const bool in_degrees = degrees && revolute && kind != JointQuantity::Effort;
  if (const auto n = plain_number(text, option))
    return in_range(in_degrees ? *n * kPi / 180.0 : *n, dim, option);
  return quantity_text(text, {dim}, option);
}

double parse_quantity_argument(const std::string& text, Dimension dim, const char* option) {
  if (const auto n = plain_number(text, option)) return in_range(*n, dim, option);
  return quantity_text(text, {dim}, option);
}

Eigen::VectorXd parse_quantity_list(const std::string& text, Dimension dim, int count,
                                    const char* option, double plain_scale) {
  return parse_quantity_list(text, std::vector<Dimension>(static_cast<std::size_t>(count), dim),
                             option,
                             std::vector<double>(static_cast<std::size_t>(count), plain_scale));
}

Eigen::VectorXd parse_quantity_list(const std::string& text, const std::vector<Dimension>& dims,
                                    const char* option, const std::vector<double>& plain_scales) {
  const auto items = split(text);
  if (items.size() != dims.size())
    throw InputError("", option,
                     "needs " + std::to_string(dims.size()) + " comma-separated values, got " +
                         std::to_string(items.size()));
  Eigen::VectorXd v(static_cast<Eigen::Index>(dims.size()));
  for (std::size_t i = 0; i < dims.size(); ++i) {
    const double scale = i < plain_scales.size() ? plain_scales[i] : 1.0;
    const auto n = plain_number(items[i], option);
    v(static_cast<Eigen::Index>(i)) =
        n ? in_range(*n * scale, dims[i], option) : quantity_text(items[i], {dims[i]}, option);
  }
  return v;
}

void warn_outside_limits(const Robot& robot, const JointVector& q, bool degrees,
                         const char* option) {
  for (const OutsideLimits& o : joints_outside_limits(robot, q)) {
    std::cerr << "warning: " << option << ": " << outside_limits_text(robot, o);
    if (o.degrees_likely && !degrees)
      std::cerr << "; plain numbers are radians: were degrees meant? add --deg";
    std::cerr << '\n';
  }
}

void print_json(const nlohmann::json& doc) {
  std::cout << json_text(doc, 2) << '\n';
}

}  // namespace armcap::cli
