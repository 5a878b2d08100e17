#pragma once
// Robots from URDF files, parsed by urdfdom. A URDF is a tree of links joined by joints; armcap
// models one serial chain of it, from a base link to a tip link. Bodies off the chain ride
// rigidly on the chain link they hang from (their joints held still), bodies past the tip ride
// on the tip, and fixed joints merge their links' inertias. Meshes are never opened.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "armcap/model/robot.hpp"

namespace armcap {

/// Which chain of the tree becomes the robot, and where the joints that do not move are held.
struct UrdfChain {
  std::string tip;   // empty: the last moving link, when the movable joints form one chain
  std::string base;  // empty: the tree's root link
  /// Joint name -> value (rad or m) for joints held still; a held joint on the chain becomes a
  /// fixed one. Joints off the chain not named here are held at 0 (mimic joints follow).
  std::map<std::string, double> frozen;
};

/// Whether `path` names a URDF file (by its extension, .urdf or .xacro).
bool is_urdf_path(const std::string& path);

/// The chain's robot: joints from the URDF's revolute, continuous and prismatic joints on the
/// chain (origin and axis as given, position and velocity limits, effort as the joint's torque
/// limit, damping and friction as viscous and Coulomb friction), link bodies merged by the
/// parallel-axis rule, the tip link's origin as the tool point, and `notes` saying what was
/// merged and held. Throws InputError naming the file and the element: malformed XML (with its
/// line), a xacro file, a link with two parents, a floating or planar joint on the chain, a
/// zero axis, a negative mass, an unknown or branching tip.
/// Legal but suspicious values (a link's principal moments that break the triangle inequality,
/// effort="0") go to `warnings`, each naming the file and the element.
RobotDescription urdf_description(const std::string& path, const UrdfChain& chain = {},
                                  std::vector<std::string>* warnings = nullptr);
/// The same of the file's `text`, already read (so that a loader reads a file once).
RobotDescription urdf_description(const std::string& path, const std::string& text,
                                  const UrdfChain& chain, std::vector<std::string>* warnings);

/// The text of the URDF's `<armcap>` element, a child of `<robot>` that other URDF readers
/// ignore: the JSON of an overlay (docs/urdf.md) without "urdf", which names the file
/// itself. Written by robot_to_urdf so that the file reads back as the robot it was (its tip,
/// actuators, gravity, supply). std::nullopt when the file has none. `text` is the file's.
std::optional<std::string> urdf_armcap_element(const std::string& path, const std::string& text);

/// The robot as a URDF document: links base_link, link1..linkN and tool_link (the tool point),
/// joints by origin and axis (origin_form), inertials, position and velocity limits, the effort
/// limit (the actuator's stall torque, else the joint's effort limit, else 0: none), damping and
/// friction, and an `<armcap>` element (urdf_overlay_json) with the rest. Meant for RViz,
/// MoveIt, Gazebo, DART or Pinocchio, and for reading back as the same robot.
std::string robot_to_urdf(const Robot& robot);

}  // namespace armcap
