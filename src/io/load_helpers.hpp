#pragma once
// Pieces shared by the robot, task and catalog loaders.

#include <Eigen/Core>
#include <string>

#include "armcap/io/robot_file.hpp"
#include "armcap/model/actuator.hpp"
#include "armcap/model/robot.hpp"
#include "io/json_reader.hpp"

namespace armcap::detail {

/// Checks root["schema"] equals `expected`.
void expect_schema(const JsonNode& root, const char* expected);

/// A length (within its accepted range, units.hpp).
double length(const JsonNode& node);
/// A non-negative mass.
double mass(const JsonNode& node);
/// A position [x, y, z] of lengths.
Eigen::Vector3d position(const JsonNode& node);
/// A pose {"xyz": position, "rpy": angles}, either part optional (zero).
PoseDescription pose(const JsonNode& node);
/// A supply {"voltage", "current_limit", "capacity", "regeneration", "output_resistance",
/// "chain"}; voltage required. The chain's joints are resolved against a robot later
/// (chain_joints), which also refuses one named twice.
Supply supply(const JsonNode& node);
/// The air around the arm (°C): between −50 °C and 150 °C, where the copper coefficient and
/// servo electronics hold.
double ambient_temperature(const JsonNode& node);
/// A robot file's `claims`: {"payload": {"value": "500 g", "source": "..."}, ...}, each a
/// positive quantity of its kind with the source that states it.
std::vector<MakerClaim> maker_claims(const JsonNode& node);
/// `claims` as a robot file writes them.
nlohmann::json maker_claims_json(const std::vector<MakerClaim>& claims);
/// An actuator's `controller`: error_gain, max_duty, kp and source required, max_velocity
/// optional.
PositionController position_controller(const JsonNode& node);
/// A servo's `thermal` object {r_winding_housing, r_housing_ambient, tau_winding, tau_housing,
/// limit, source, estimated}; an estimate must say in `source` how it was made.
ThermalNetwork thermal_network(const JsonNode& node);
/// A rigid body {"mass", "com", "inertia"} (link or payload); inertia warnings go to `warnings`.
RigidBody rigid_body(const JsonNode& node, Warnings* warnings);

/// A quantity that must be > 0.
double positive(const JsonNode& node, Dimension dim);
/// A quantity that must be >= 0.
double non_negative(const JsonNode& node, Dimension dim);

/// An inertia tensor about the center of mass: {"xx","yy","zz","xy","xz","yz"}, a principal
/// [xx, yy, zz] or a 3x3 array. Checks symmetry and positive semi-definiteness; principal
/// moments that break the triangle inequality go to `warnings`.
Eigen::Matrix3d inertia_tensor(const JsonNode& node, Warnings* warnings);

/// One actuator object, as in the catalog or inline in a robot file.
Actuator actuator(const JsonNode& node);

/// `name` resolved against the directory of `relative_to` (a file path).
std::string sibling_path(const std::string& relative_to, const std::string& name);

/// One of `choices` (for enumerations such as "revolute" / "prismatic").
std::string choice(const JsonNode& node, const std::vector<std::string>& choices);

}  // namespace armcap::detail
