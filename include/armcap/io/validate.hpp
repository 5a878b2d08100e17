#pragma once
// Checking a robot, task or catalog file of any kind, told apart by its "schema".

#include <memory>
#include <string>
#include <vector>

#include "armcap/io/robot_file.hpp"

namespace armcap {

enum class FileKind { Robot, Task, Catalog, Sweep, Unknown };
const char* file_kind_name(FileKind kind);

struct ValidationResult {
  std::string file;
  FileKind kind = FileKind::Unknown;
  bool ok = false;
  std::vector<std::string> errors;
  Warnings warnings;
  /// For a URDF robot: what the model merged and held (RobotDescription::notes).
  std::vector<std::string> lumped;
  /// Notes on what the analyses use instead of the file's figures (superseded_limits).
  std::vector<std::string> notes;
  /// The robot a robot file described, for checks above this layer (lint_robot).
  std::shared_ptr<const Robot> robot;
};

/// Checks one file of any kind (a *.urdf file is a robot); never throws for bad input. `chain`
/// picks the chain of URDF robots and overlays. A task is checked on `robot` (else the robot it
/// names), its supply against `catalog`, else `robot_catalog` (the catalog `robot`'s servos came
/// from), else the catalog beside the robot it names.
ValidationResult validate_file(const std::string& path, const ActuatorCatalog* catalog = nullptr,
                               const Robot* robot = nullptr, const UrdfChain& chain = {},
                               const ActuatorCatalog* robot_catalog = nullptr);

}  // namespace armcap
