#pragma once
// Reading actuator-catalog files (format: docs/file-formats.md). Every error is an InputError
// naming the file and the JSON Pointer of the value.

#include <string>

#include "armcap/model/actuator.hpp"

namespace armcap {

inline constexpr const char* kCatalogSchema = "armcap.catalog/1";

ActuatorCatalog load_catalog(const std::string& path);

/// The catalog a robot's analyses read: `catalog` where given, else actuators.json beside the
/// robot file (as the robot file's actuator names are looked up).
std::string catalog_path_for(const std::string& robot_file, const std::string& catalog);
/// That catalog loaded, or an empty one when `catalog` is empty and none lies beside the robot
/// (inline actuators need none).
ActuatorCatalog catalog_if_any(const std::string& robot_file, const std::string& catalog);
/// The catalog actuators are chosen from; ArgumentError ("catalog") when `catalog` is empty and
/// none lies beside the robot.
ActuatorCatalog catalog_to_choose_from(const std::string& robot_file, const std::string& catalog);

}  // namespace armcap
