#pragma once
// Torques of a robot at the same random states, for comparing two readings of one arm.

#include <algorithm>
#include <random>
#include <vector>

#include <doctest/doctest.h>
#include "armcap/dynamics/model.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/kinematics/kinematics.hpp"

namespace armcap::test {

// Torques at a few random states.
inline std::vector<JointVector> torques(const Robot& robot) {
  const DynamicsModel model(robot);
  DynamicsData data;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<JointVector> out;
  for (int s = 0; s < 50; ++s) {
    JointVector q(robot.dof()), qd(robot.dof()), qdd(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
      q(i) = 0.05 * u(rng);  // inside every joint's range, the slide's included
      qd(i) = u(rng);
      qdd(i) = 3.0 * u(rng);
    }
    out.push_back(rnea(model, data, q, qd, qdd));
  }
  return out;
}

inline double largest_difference(const std::vector<JointVector>& a,
                                 const std::vector<JointVector>& b) {
  double worst = 0.0;
  for (std::size_t s = 0; s < a.size(); ++s)
    worst = std::max(worst, (a[s] - b[s]).cwiseAbs().maxCoeff());
  return worst;
}

/// Checks that `reread`, a robot written out and read back, is `original`: its joints, their
/// position limits and friction, its torques (every term) and its tool pose.
inline void check_same_arm(const Robot& original, const Robot& reread) {
  REQUIRE(reread.dof() == original.dof());
  CHECK(largest_difference(torques(original), torques(reread)) < 1e-12);
  const JointVector q = JointVector::Constant(original.dof(), 0.3);
  CHECK((fkine(original, q).matrix() - fkine(reread, q).matrix()).cwiseAbs().maxCoeff() < 1e-12);
  for (int i = 0; i < original.dof(); ++i) {
    CHECK(reread.joint(i).limits.lower == original.joint(i).limits.lower);
    CHECK(reread.joint(i).limits.upper == original.joint(i).limits.upper);
    CHECK(reread.joint(i).friction.viscous == original.joint(i).friction.viscous);
  }
}

}  // namespace armcap::test
