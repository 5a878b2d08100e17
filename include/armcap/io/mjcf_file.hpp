#pragma once
// Robots from MuJoCo MJCF files, compiled by MuJoCo's own compiler (libmujoco 2.2) so that every
// default class, childclass, orientation form, angle unit and include means what MuJoCo means;
// the kinematic tree is then read from the compiled model and made one serial chain by the same
// rules as a URDF's (urdf_file.hpp). Mesh, texture, height-field and skin files are never
// opened: armcap needs bodies, joints and inertias only.

#include <optional>
#include <string>
#include <vector>

#include "armcap/io/urdf_file.hpp"
#include "armcap/model/robot.hpp"

namespace armcap {

/// Whether `text` (a file's contents) is an MJCF model: its root element is <mujoco>.
bool is_mjcf_text(const std::string& text);

/// Whether `path` names an XML file by its extension (.xml): an MJCF model, or a URDF by its
/// <robot> root.
bool is_xml_path(const std::string& path);

/// The chain's robot from an MJCF file: bodies as links, hinge and slide joints (several in one
/// body become consecutive joints), each body's inertial (its principal moments turned back into
/// the body's axes), joint ranges (a hinge without one is continuous), `damping` and
/// `frictionloss` as viscous and Coulomb friction, `armature` as the joint's own armature, an
/// actuator's gear times its force range (or, for a motor, its control range) as the joint's
/// effort limit ("mjcf forcerange", "mjcf ctrlrange"), `<option gravity>`, and the base's pose in
/// MuJoCo's world, so that armcap's frames are MuJoCo's. A site may be the tip (`chain.tip`):
/// the tool point is then the site. Names that MuJoCo leaves empty become "body3", "joint2".
/// Throws InputError naming the file with MuJoCo's own message (and line) for what its compiler
/// refuses, and naming the body or joint for: a moving body whose inertia would come from mesh
/// files, a ball or free joint on the chain, an equality constraint or a tendon coupling the
/// chain, a slide joint without a range, an unknown or branching tip. What was not read (the
/// asset files, attributes newer than MuJoCo 2.2) goes to the description's notes; a joint's
/// stiffness (a spring armcap does not model) to `warnings`.
RobotDescription mjcf_description(const std::string& path, const std::string& text,
                                  const UrdfChain& chain, std::vector<std::string>* warnings);

/// The words that open the comment holding armcap's overlay in an MJCF file robot_to_mjcf wrote.
inline constexpr const char* kMjcfOverlayMark = "armcap overlay";

/// The JSON of an MJCF file's armcap overlay: the text from the first "{" of the first comment
/// that opens with kMjcfOverlayMark to the comment's end, as robot_to_mjcf writes it
/// (docs/mjcf.md); std::nullopt when the file has none.
std::optional<std::string> mjcf_armcap_overlay(const std::string& text);

/// The robot as an MJCF document MuJoCo compiles and simulates: a body per joint (link1..linkN)
/// with its inertial by principal axes, hinge and slide joints by axis with their ranges,
/// `armature` (the servo's output inertia, else the joint's own), `damping` and `frictionloss`
/// from the joint friction, a site "tool" at the tool point, gravity, and for each joint with a
/// servo or an effort limit a motor actuator (gear 1) whose force and control ranges are the
/// stall torque (else the effort limit), each value's source in a comment, and a comment with the
/// overlay MJCF has no place for (urdf_overlay_json, tip "tool"): armcap reads the file back as
/// the same robot, servos and supply included; MuJoCo reads the same arm without them. A link
/// whose principal moments break the triangle inequality (Corke's Puma 560), which MuJoCo takes
/// only balanced, keeps its own inertia in the overlay (`inertia`), and `notes`, when given,
/// says what MuJoCo then simulates differently.
std::string robot_to_mjcf(const Robot& robot, std::vector<std::string>* notes = nullptr);

}  // namespace armcap
