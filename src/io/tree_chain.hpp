#pragma once
// One serial chain of a tree of links, in urdfdom's model of it: a URDF as urdfdom reads it, or
// an MJCF's compiled bodies put in the same form (mjcf_file.cpp). The chain's rules are the
// file formats of docs/urdf.md and docs/mjcf.md.

#include <urdf_model/model.h>

#include <map>
#include <string>
#include <vector>

#include "armcap/io/urdf_file.hpp"
#include "armcap/model/robot.hpp"

namespace armcap::detail {

/// What the file calls things, for the description's source and its messages.
struct TreeFormat {
  std::string name = "URDF";  // the format, first word of the description's source
  std::string link = "link";  // what the file calls a link ("body" in MJCF)
  /// The error for a revolute or prismatic joint without position limits.
  std::string no_limit = "has no <limit>, which a revolute or prismatic joint needs";
  /// Whether an effort limit of 0 is worth a warning (URDF's effort="0" is a placeholder; an
  /// MJCF joint without an actuator simply has none).
  bool warn_zero_effort = true;
  /// Joint name -> what the file calls its type, where urdfdom's (floating, planar) would not
  /// say it: an MJCF ball joint.
  std::map<std::string, std::string> joint_kinds;
};

/// The chain's robot (urdf_description says what is read and what is refused).
RobotDescription tree_chain(const std::string& path, const urdf::ModelInterface& model,
                            const UrdfChain& chain, const TreeFormat& format,
                            std::vector<std::string>* warnings);

/// A urdfdom pose as a transform; an exact identity rotation where the pose has none.
Eigen::Isometry3d pose_of(const urdf::Pose& p);

}  // namespace armcap::detail
