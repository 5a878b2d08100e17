#pragma once
// Turning command-line text into SI values, and the bits of output every command shares.

#include <Eigen/Core>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "armcap/core/units.hpp"
#include "armcap/model/robot.hpp"
#include "command.hpp"

namespace armcap::cli {

/// ROBOT and --catalog, shared by every command that reads a robot.
struct RobotArgument {
  std::string file;
  std::string catalog;
  void add_to(CLI::App& cmd);
  Robot load() const;
  /// The catalog: --catalog, else actuators.json beside the robot file.
  std::string catalog_file() const;
};

/// The TASK positional argument of the commands that run a task file.
void add_task_argument(CLI::App& cmd, std::string& file);

/// A comma-separated list of plain numbers ("30,45,60,0"); `option` names it in errors.
Eigen::VectorXd parse_number_list(const std::string& text, const char* option);

/// One joint value: a plain number is rad (m for prismatic), degrees for a revolute joint with
/// --deg; text with a unit ("1 deg", "2 mm") is converted.
double parse_joint_value(const std::string& text, JointType type, bool degrees, const char* option);

/// One value per joint: plain numbers are rad (m for prismatic joints), or degrees for revolute
/// joints with --deg; an element may carry its own unit ("30 deg").
JointVector parse_joint_list(const std::string& text, const Robot& robot, bool degrees,
                             const char* option);

/// A single quantity: a plain SI number or "VALUE UNIT".
double parse_quantity_argument(const std::string& text, Dimension dim, const char* option);

nlohmann::json matrix_json(const Eigen::MatrixXd& m);
nlohmann::json vector_json(const Eigen::VectorXd& v);

/// Fixed-point text with `digits` decimals.
std::string fixed(double v, int digits);
/// Scientific text with `digits` decimals in the mantissa.
std::string scientific(double v, int digits);
/// A joint value for people: degrees for revolute joints, mm for prismatic ones.
std::string joint_value_text(const Robot& robot, int i, double q);

/// Writes `content` to `path` through a temporary file and a rename, so a failure never
/// leaves a partial file.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace armcap::cli
