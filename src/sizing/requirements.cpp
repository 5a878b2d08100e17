// Per-joint requirements of a task from inverse dynamics along its samples.

#include "armcap/sizing/requirements.hpp"
#include "armcap/dynamics/gearbox_balance.hpp"
#include "armcap/dynamics/rnea.hpp"

#include <cmath>

namespace armcap {

TaskRequirements task_requirements(const DynamicsModel& model, const TrajectorySamples& samples,
                                   const Payload* payload) {
  const int n = model.dof();
  const Eigen::Index count = samples.t.size();
  TaskRequirements out;
  out.torque.resize(n, count);
  DynamicsData data;
  // The servos' torques: the joint torques, through the gearbox's friction where BAM gives it.
  for (Eigen::Index k = 0; k < count; ++k)
    out.torque.col(k) = motor_torques(
        model, samples.qd.col(k), samples.qdd.col(k),
        rnea(model, data, samples.q.col(k), samples.qd.col(k), samples.qdd.col(k), payload));
  out.weights = cycle_weights(samples);
  const JointVector rest = JointVector::Zero(n);
  out.hold = motor_torques(model, rest, rest,
                           rnea(model, data, samples.q.col(count - 1), rest, rest, payload));
  for (int j = 0; j < n; ++j) {
    JointRequirement r;
    Eigen::Index peak = 0;
    r.peak_torque = out.torque.row(j).cwiseAbs().maxCoeff(&peak);
    r.peak_torque_sample = static_cast<std::size_t>(peak);
    r.rms_torque = out.weights.rms(out.torque.row(j).transpose(), out.hold(j));
    r.peak_speed = samples.qd.row(j).cwiseAbs().maxCoeff();
    r.peak_power = out.torque.row(j).cwiseProduct(samples.qd.row(j)).cwiseAbs().maxCoeff();
    out.joints.push_back(r);
  }
  return out;
}

}  // namespace armcap
