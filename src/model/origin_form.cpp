#include "armcap/model/origin_form.hpp"

#include <algorithm>

namespace armcap {

Robot origin_form(const Robot& robot) {
  RobotDescription d = robot.description();
  if (std::all_of(d.joints.begin(), d.joints.end(),
                  [](const JointDescription& j) { return j.origin.has_value(); })) {
    // URDF and MJCF chains start at the world: the base goes into the first joint's origin.
    if (d.joints.empty() || is_identity(d.base)) return robot;
    JointOrigin& first = *d.joints.front().origin;
    const PoseDescription moved =
        transform_pose(pose_transform(d.base) * pose_transform({first.xyz, first.rpy}));
    first.xyz = moved.xyz;
    first.rpy = moved.rpy;
    d.base = PoseDescription{};
    return Robot(std::move(d));
  }
  // Joint i's own frame is link_{i-1} · before_i · motion_i(q): its origin in joint i-1's frame
  // is after_{i-1} · before_i (placement 0's `before` holds the base), and the joint offset is
  // the first part of the motion.
  Eigen::Isometry3d previous_after = Eigen::Isometry3d::Identity();
  for (int i = 0; i < robot.dof(); ++i) {
    JointDescription& j = d.joints[static_cast<std::size_t>(i)];
    const JointPlacement& p = robot.placement(i);
    Eigen::Isometry3d origin = previous_after * p.before;
    const double offset = j.origin ? 0.0 : j.dh.offset;
    if (j.type == JointType::Revolute)
      origin.rotate(Eigen::AngleAxisd(offset, Eigen::Vector3d::UnitZ()));
    else
      origin.translate(offset * Eigen::Vector3d::UnitZ());
    const PoseDescription pose = transform_pose(origin);
    j.origin = JointOrigin{pose.xyz, pose.rpy, Eigen::Vector3d::UnitZ()};
    j.dh = DhParameters{};
    // The link moves from its own frame (after `after`) into the joint's frame.
    j.link.com = p.after * j.link.com;
    j.link.inertia = p.after.linear() * j.link.inertia * p.after.linear().transpose();
    previous_after = p.after;
  }
  d.tool = transform_pose(previous_after * robot.tool());
  d.payload_frame = transform_pose(previous_after * robot.payload_frame());
  d.base = PoseDescription{};
  return Robot(std::move(d));
}

}  // namespace armcap
