#pragma once
// Reading and writing robot files (format: docs/file-formats.md). Every error is an InputError
// naming the file and the JSON Pointer of the value.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "armcap/io/urdf_file.hpp"
#include "armcap/model/actuator.hpp"
#include "armcap/model/robot.hpp"

namespace armcap {

inline constexpr const char* kRobotSchema = "armcap.robot/1";

/// Messages about values that are legal but suspicious (e.g. principal moments that break
/// the triangle inequality, as classic published models do).
using Warnings = std::vector<std::string>;

/// Loads a robot: a robot file (DH or origin-and-axis joints), a URDF file (*.urdf), or an
/// overlay robot file naming a URDF. Actuator names are looked up in `catalog`, or when it is
/// null in `actuators.json` beside the robot file (only if the robot names any). `chain` picks
/// a URDF's chain (and overrides an overlay's tip and base); it is an ArgumentError for a
/// robot file, which has one chain.
Robot load_robot(const std::string& path, const ActuatorCatalog* catalog = nullptr,
                 Warnings* warnings = nullptr, const UrdfChain& chain = {});

/// The robot as a robot file (SI numbers), loadable again by load_robot.
nlohmann::json robot_to_json(const Robot& robot);

/// What a URDF of `robot` (in origin form, as robot_to_urdf writes it) cannot hold, as the
/// overlay its `<armcap>` element carries: tip tool_link, gravity, where payloads go (in
/// tool_link's frame), the supply, every actuator in full and each joint's own armature, so that
/// the file reads back as the same arm without a catalog.
nlohmann::json urdf_overlay_json(const Robot& robot);

}  // namespace armcap
