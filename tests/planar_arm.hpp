#pragma once
// The textbook planar arm, built directly as a RobotDescription, for closed-form checks.

#include "armcap/core/units.hpp"
#include "armcap/model/robot.hpp"

namespace armcap::test {

// A planar arm in the vertical x-y plane (gravity along -y), links along x, as in Spong,
// Hutchinson, Vidyasagar section 7.4.1: link i has length l_i, CoM at lc_i from joint i.
inline RobotDescription planar_arm(int links, const double* l, const double* lc, const double* m,
                                   const double* I) {
  RobotDescription d;
  d.name = "planar";
  d.gravity = Eigen::Vector3d(0, -9.81, 0);
  for (int i = 0; i < links; ++i) {
    JointDescription j;
    j.name = "j" + std::to_string(i + 1);
    j.dh.a = l[i];
    j.limits = {-kPi, kPi, std::nullopt};
    j.link.mass = m[i];
    j.link.com = Eigen::Vector3d(lc[i] - l[i], 0, 0);  // frame i is at the far end of link i
    j.link.inertia = Eigen::Vector3d(I[i] / 2, I[i] / 2, I[i]).asDiagonal();
    d.joints.push_back(j);
  }
  return d;
}

}  // namespace armcap::test
