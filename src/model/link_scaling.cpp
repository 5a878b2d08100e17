#include "armcap/model/link_scaling.hpp"

#include <cmath>

#include "armcap/core/error.hpp"

namespace armcap {

Robot with_link_scaled(const Robot& robot, int joint, double factor) {
  RobotDescription d = robot.description();
  JointDescription& j = d.joints[static_cast<std::size_t>(joint)];
  if (j.origin) {
    const std::size_t next = static_cast<std::size_t>(joint) + 1;
    if (next < d.joints.size() && d.joints[next].origin)
      d.joints[next].origin->xyz *= factor;
    else
      d.tool.xyz *= factor;
  } else {
    if (d.convention == DhConvention::Modified)
      throw InputError("", "/axes/links",
                       "scales links of standard-DH or origin-and-axis robots; robot \"" +
                           robot.name() + "\" is modified DH");
    j.dh.a *= factor;
    j.dh.d *= factor;
  }
  j.link.mass *= factor;
  j.link.com *= factor;
  j.link.inertia *= factor * factor * factor;
  return Robot(d);
}

}  // namespace armcap
