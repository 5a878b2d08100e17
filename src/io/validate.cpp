// Checking files of any kind, told apart by their "schema" tag.

#include "armcap/io/validate.hpp"

#include <exception>
#include <new>
#include <optional>

#include "armcap/core/error.hpp"
#include "armcap/core/text_distance.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/mjcf_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/sweep_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/model/supply_voltage.hpp"
#include "armcap/model/supply_wiring.hpp"
#include "io/input_file.hpp"
#include "io/load_helpers.hpp"

namespace armcap {

namespace {

FileKind detect_kind(const std::string& path) {
  if (is_urdf_path(path) || is_xml_path(path)) return FileKind::Robot;
  const nlohmann::json doc = detail::read_json_file(path);
  if (doc.is_array()) return FileKind::Catalog;
  const detail::JsonNode root(doc, path);
  if (!doc.is_object()) root.fail("must be a robot, task, catalog or sweep object");
  const std::vector<std::string> schemas = {kRobotSchema, kTaskSchema, kCatalogSchema,
                                            kSweepSchema};
  const detail::JsonNode schema = root.at("schema");
  const std::string tag = schema.string();
  if (tag == kRobotSchema) return FileKind::Robot;
  if (tag == kTaskSchema) return FileKind::Task;
  if (tag == kCatalogSchema) return FileKind::Catalog;
  if (tag == kSweepSchema) return FileKind::Sweep;
  throw schema.error("unknown schema " + quoted_value(tag) +
                     ", expected \"armcap.robot/1\", \"armcap.task/1\", "
                     "\"armcap.catalog/1\" or \"armcap.sweep/1\"" +
                     did_you_mean(tag, schemas));
}

// The servos at the supply's voltage, as the commands will take them: a supply outside the
// voltages a servo is described at is refused here, not by the first command to run the task.
void check_supply(const Task& task, const Robot* robot, const ActuatorCatalog* catalog,
                  const ActuatorCatalog* robot_catalog) {
  if (!catalog) catalog = robot ? robot_catalog : nullptr;
  std::optional<Robot> named;
  if (!robot && task.robot_file) robot = &named.emplace(load_robot(*task.robot_file, catalog));
  if (!robot || (!task.supply && !robot->description().supply)) return;
  ActuatorCatalog beside;
  if (!catalog && task.robot_file) {
    const std::string file = detail::sibling_path(*task.robot_file, "actuators.json");
    if (detail::path_exists(file)) beside = load_catalog(file);
  }
  in_file(task.file, [&] { return robot_at_supply(*robot, task, catalog ? *catalog : beside); });
  // Its chain's joints, which only the robot can name (a robot's own: when it is read).
  if (task.supply) in_file(task.file, [&] { return chain_joints(*robot, *task.supply); });
}

}  // namespace

const char* file_kind_name(FileKind kind) {
  switch (kind) {
    case FileKind::Robot:
      return "robot";
    case FileKind::Task:
      return "task";
    case FileKind::Catalog:
      return "catalog";
    case FileKind::Sweep:
      return "sweep";
    case FileKind::Unknown:
      break;
  }
  return "unknown";
}

ValidationResult validate_file(const std::string& path, const ActuatorCatalog* catalog,
                               const Robot* robot, const UrdfChain& chain,
                               const ActuatorCatalog* robot_catalog) {
  ValidationResult result;
  result.file = path;
  try {
    result.kind = detect_kind(path);
    switch (result.kind) {
      case FileKind::Robot:
        result.robot =
            std::make_shared<const Robot>(load_robot(path, catalog, &result.warnings, chain));
        result.lumped = result.robot->description().notes;
        break;
      case FileKind::Task:
        check_supply(load_task(path, robot, &result.warnings), robot, catalog, robot_catalog);
        break;
      case FileKind::Catalog:
        load_catalog(path);
        break;
      case FileKind::Sweep:
        load_sweep(path);
        break;
      case FileKind::Unknown:
        break;
    }
    result.ok = true;
  } catch (const InputError& e) {
    result.errors.push_back(e.what());
  } catch (const std::bad_alloc&) {  // resource errors: still a report, never a crash
    result.errors.push_back(path + ": out of memory");
  } catch (const std::exception& e) {
    result.errors.push_back(path + ": internal failure (" + e.what() + ")");
  }
  return result;
}

}  // namespace armcap
