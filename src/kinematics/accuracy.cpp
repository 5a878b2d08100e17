#include "armcap/kinematics/accuracy.hpp"

#include <cmath>

#include "armcap/core/error.hpp"
#include "armcap/kinematics/kinematics.hpp"

namespace armcap {

AccuracyResult position_accuracy(const Robot& robot, const JointVector& q,
                                 const JointVector& resolution) {
  robot.check_joint_vector(q, "q");
  robot.check_joint_vector(resolution, "resolution");
  const int n = robot.dof();
  if (n > kMaxAccuracyJoints)
    throw InputError(
        "", "q",
        "the corner enumeration is limited to " + std::to_string(kMaxAccuracyJoints) + " joints");
  if ((resolution.array() < 0).any()) throw ArgumentError("resolution", "must not be negative");

  AccuracyResult r;
  r.nominal = fkine(robot, q).translation();
  const Eigen::Matrix<double, 3, Eigen::Dynamic> Jv = jacob0(robot, q).topRows<3>();
  r.corners = 1LL << n;
  r.worst_axis.setZero();
  r.worst_norm = 0.0;
  r.worst_corner = JointVector::Zero(n);
  r.linear_norm = 0.0;
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  for (long long corner = 0; corner < r.corners; ++corner) {
    JointVector delta(n);
    for (int i = 0; i < n; ++i) delta(i) = ((corner >> i) & 1) ? resolution(i) : -resolution(i);
    const Eigen::Vector3d e = fkine(robot, q + delta).translation() - r.nominal;
    r.worst_axis = r.worst_axis.cwiseMax(e.cwiseAbs());
    sum_sq += e.cwiseAbs2();
    if (e.norm() > r.worst_norm) {
      r.worst_norm = e.norm();
      r.worst_corner = delta;
    }
    r.linear_norm = std::max(r.linear_norm, (Jv * delta).norm());
  }
  r.rms_axis = (sum_sq / static_cast<double>(r.corners)).cwiseSqrt();
  r.rms_norm = std::sqrt(sum_sq.sum() / static_cast<double>(r.corners));
  r.linear_axis = Jv.cwiseAbs() * resolution;
  return r;
}

}  // namespace armcap
