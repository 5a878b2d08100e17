#pragma once
// Random serial arms for property tests: DH parameters, joint types and inertias drawn from a
// fixed seed, built directly as RobotDescription (no files).

#include <random>

#include "armcap/model/robot.hpp"

namespace armcap::test {

inline RobotDescription random_arm(std::mt19937& rng, int joints, bool allow_prismatic = true,
                                   DhConvention convention = DhConvention::Standard) {
  std::uniform_real_distribution<double> length(-0.3, 0.3), angle(-3.1, 3.1), unit(0.0, 1.0);
  RobotDescription d;
  d.name = "random arm";
  d.convention = convention;
  for (int i = 0; i < joints; ++i) {
    JointDescription j;
    j.name = "j" + std::to_string(i + 1);
    j.type = allow_prismatic && unit(rng) < 0.25 ? JointType::Prismatic : JointType::Revolute;
    j.dh = {length(rng), angle(rng), length(rng), j.type == JointType::Prismatic ? angle(rng) : 0.0,
            angle(rng) * 0.2};
    j.limits = j.type == JointType::Revolute ? JointLimits{-3.0, 3.0, std::nullopt}
                                             : JointLimits{-0.2, 0.2, std::nullopt};
    j.link.mass = 0.05 + unit(rng);
    j.link.com = Eigen::Vector3d(length(rng), length(rng), length(rng)) * 0.5;
    // A physically valid inertia: a random box rotated by a random rotation.
    const Eigen::Vector3d box =
        Eigen::Vector3d(0.02 + 0.2 * unit(rng), 0.02 + 0.2 * unit(rng), 0.02 + 0.2 * unit(rng));
    const double m = j.link.mass;
    const Eigen::Vector3d principal(m / 12 * (box.y() * box.y() + box.z() * box.z()),
                                    m / 12 * (box.x() * box.x() + box.z() * box.z()),
                                    m / 12 * (box.x() * box.x() + box.y() * box.y()));
    std::normal_distribution<double> gauss;
    const Eigen::Matrix3d R = Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng))
                                  .normalized()
                                  .toRotationMatrix();
    j.link.inertia = R * principal.asDiagonal() * R.transpose();
    d.joints.push_back(j);
  }
  d.tool.xyz = Eigen::Vector3d(length(rng), length(rng), length(rng)) * 0.3;
  d.tool.rpy = Eigen::Vector3d(angle(rng), angle(rng) / 2, angle(rng));
  return d;
}

inline JointVector random_configuration(std::mt19937& rng, const Robot& robot) {
  JointVector q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i)
    q(i) = std::uniform_real_distribution<double>(robot.joint(i).limits.lower,
                                                  robot.joint(i).limits.upper)(rng);
  return q;
}

}  // namespace armcap::test
