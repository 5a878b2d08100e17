#pragma once
// Loading and checking robot, task and actuator-catalog files (formats: README, "File
// formats"). Every error is an InputError naming the file and the JSON Pointer of the value.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "armcap/actuator.hpp"
#include "armcap/robot.hpp"
#include "armcap/task.hpp"

namespace armcap {

inline constexpr const char* kRobotSchema = "armcap.robot/1";
inline constexpr const char* kTaskSchema = "armcap.task/1";
inline constexpr const char* kCatalogSchema = "armcap.catalog/1";

/// Messages about values that are legal but suspicious (e.g. principal moments that break
/// the triangle inequality, as classic published models do).
using Warnings = std::vector<std::string>;

ActuatorCatalog load_catalog(const std::string& path);

/// Loads a robot. Actuator names are looked up in `catalog`, or when it is null in
/// `actuators.json` beside the robot file (only if the robot names any).
Robot load_robot(const std::string& path, const ActuatorCatalog* catalog = nullptr,
                 Warnings* warnings = nullptr);

/// Loads a task. With a robot, joint counts, joint types and check_joints are checked against
/// it; without one, against the robot the task names in "robot" if it does.
Task load_task(const std::string& path, const Robot* robot = nullptr);

/// The robot as a robot file (SI numbers), loadable again by load_robot.
nlohmann::json robot_to_json(const Robot& robot);

enum class FileKind { Robot, Task, Catalog, Unknown };
const char* file_kind_name(FileKind kind);

struct ValidationResult {
  std::string file;
  FileKind kind = FileKind::Unknown;
  bool ok = false;
  std::vector<std::string> errors;
  Warnings warnings;
};

/// Checks one file of any kind (told apart by its "schema"); never throws for bad input.
ValidationResult validate_file(const std::string& path, const ActuatorCatalog* catalog = nullptr,
                               const Robot* robot = nullptr);

}  // namespace armcap
