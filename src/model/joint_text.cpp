#include "armcap/model/joint_text.hpp"

#include "armcap/core/number_text.hpp"
#include "armcap/core/units.hpp"

namespace armcap {

std::string joint_value_text(const Robot& robot, int i, double q) {
  if (robot.joint(i).type == JointType::Revolute) return fixed(q * 180.0 / kPi, 4) + "°";
  return fixed(q * 1000.0, 3) + " mm";
}

std::string joint_label(const Robot& robot, int i) {
  return "joint " + std::to_string(i + 1) + " (" + robot.joint(i).name + ")";
}

std::string pose_text(const Robot& robot, const JointVector& q) {
  std::string s = "[";
  for (int j = 0; j < robot.dof(); ++j) s += (j ? ", " : "") + joint_value_text(robot, j, q(j));
  return s + "]";
}

std::string joints_text(const std::vector<int>& joints) {
  std::string text = joints.size() == 1 ? "joint " : "joints ";
  for (std::size_t k = 0; k < joints.size(); ++k)
    text += (k ? ", " : "") + std::to_string(joints[k] + 1);
  return text;
}

}  // namespace armcap
