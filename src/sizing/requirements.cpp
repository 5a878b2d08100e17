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
  out.joint_torque.resize(n, count);
  // The servos' torques: the joint torques, through the gearbox's friction where BAM gives it.
  for (Eigen::Index k = 0; k < count; ++k) {
    out.joint_torque.col(k) =
        rnea(model, data, samples.q.col(k), samples.qd.col(k), samples.qdd.col(k), payload);
    const JointVector heading = sample_headings(samples.qd, k);
    out.torque.col(k) = motor_torques(model, samples.qd.col(k), samples.qdd.col(k),
                                      out.joint_torque.col(k), nullptr, &heading);
  }
  out.weights = cycle_weights(samples);
  const JointVector rest = JointVector::Zero(n);
  out.joint_hold = rnea(model, data, samples.q.col(count - 1), rest, rest, payload);
  out.hold = motor_torques(model, rest, rest, out.joint_hold);
  out.armature.resize(n);
  out.file_armature.resize(n);
  for (int j = 0; j < n; ++j) {
    const JointDescription& joint = model.robot().joint(j);
    const Actuator* servo = joint.actuator ? &*joint.actuator : nullptr;
    out.file_armature(j) = joint.armature;
    out.armature(j) = joint_armature(servo, joint.armature);
    out.file_friction.push_back(joint.friction);
    out.friction.push_back(joint_friction(servo, joint.friction));
  }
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

ServoTorques servo_torques(const Actuator& a, int joint, const TrajectorySamples& samples,
                           const TaskRequirements& requirements) {
  ServoTorques out;
  const Eigen::Index count = samples.t.size();
  out.torque.resize(count);
  const double own = requirements.armature(joint),
               armature = joint_armature(&a, requirements.file_armature(joint));
  const std::size_t at = static_cast<std::size_t>(joint);
  const Friction& own_friction = requirements.friction[at];
  const Friction friction = joint_friction(&a, requirements.file_friction[at]);
  const double viscous = friction.viscous - own_friction.viscous,
               coulomb = friction.coulomb - own_friction.coulomb;
  for (Eigen::Index k = 0; k < count; ++k) {
    const double qd = samples.qd(joint, k), qdd = samples.qdd(joint, k);
    const double tau = requirements.joint_torque(joint, k) + (armature - own) * qdd + viscous * qd +
                       coulomb * ((qd > 0.0) - (qd < 0.0));
    if (!a.friction) {
      out.torque(k) = tau;
      continue;
    }
    GearboxMotion motion = gearbox_motion(*a.friction, armature * qdd, qd, qdd);
    motion.heading = sample_heading(samples.qd.row(joint), k);
    out.torque(k) = motor_torque(*a.friction, motion, tau).torque;
  }
  const double hold = requirements.joint_hold(joint);
  out.hold =
      a.friction
          ? motor_torque(*a.friction, gearbox_motion(*a.friction, 0.0, 0.0, 0.0), hold).torque
          : hold;
  return out;
}

}  // namespace armcap
