#pragma once
// One payload question, set up once: a robot, a task and its sampled motion, the torque limits,
// the payload's shape and the torques τ₀ + m·τ₁ along the samples, which every payload method
// and the utilization curves share.

#include <vector>

#include "armcap/capacity/payload_exact.hpp"
#include "armcap/dynamics/model.hpp"
#include "armcap/model/robot.hpp"
#include "armcap/model/task.hpp"
#include "armcap/model/torque_limits.hpp"
#include "armcap/trajectory/trajectory.hpp"

namespace armcap {

class PayloadProblem {
 public:
  /// Samples the task's motion, its timing stretched by `time_scale`, and decomposes the torques.
  /// The robot is the arm as it moves: its actuators' masses added when its link masses exclude
  /// them, as the sizing adds them.
  /// Keeps its own copies of the robot and the task. It holds the whole sampled motion, so it
  /// is shared (by reference, or a shared_ptr as the report does), never copied.
  PayloadProblem(const Robot& robot, const Task& task, double time_scale = 1.0);
  /// The same on a given motion of the task's path (its fastest timing, fastest_motion), at time
  /// scale 1.
  PayloadProblem(const Robot& robot, const Task& task, TrajectorySamples motion);
  /// The same task and motion as `same_motion` on `robot`, whose servos differ from its only in
  /// the voltage they run at (their envelopes and currents, not their masses, armature or
  /// friction): the torques are the same, copied rather than computed again.
  PayloadProblem(const Robot& robot, const PayloadProblem& same_motion);
  PayloadProblem(const PayloadProblem&) = delete;
  PayloadProblem& operator=(const PayloadProblem&) = delete;

  const Robot robot;
  const Task task;
  const double time_scale;
  const TrajectorySamples samples;
  const TorqueLimits limits;
  const DynamicsModel model;
  const Payload unit;  // the task's payload shape per kilogram
  const PayloadTorques torques;
};

/// Whether `peak` (a peak limit of p) binds where its joint's servo's current limit is below its
/// torque-speed envelope: the current limit, not the envelope, governs it.
bool peak_at_current_limit(const PayloadProblem& p, const PayloadLimit& peak);

/// One joint along the motion at a given payload.
struct JointUtilization {
  int joint = 0;             // 0-based
  double peak_torque = 0.0;  // the largest |τ| over the samples, N·m (N)
  std::size_t peak_torque_sample = 0;
  double peak_utilization = 0.0;  // |τ| / limit, the largest over the samples (inf past no-load)
  std::size_t peak_sample = 0;    // where the utilization peaks
  double torque_at_peak_utilization = 0.0;  // |τ| there, N·m (N): the limit is speed-dependent
  Eigen::VectorXd utilization;              // at every sample
  double rms_torque = 0.0;                  // over the cycle (the rest included), N·m (N)
  /// The continuous utilization, whether or not the task checks it (above 1 the servo
  /// overheats on a repeating cycle), on the basis its continuous limit has: where the servo
  /// gives thermal data (`thermal`), the winding's rise in the periodic steady state over the
  /// rise its limit allows, as size judges it; else rms_torque against the continuous rating
  /// over the continuous factor. NaN without either.
  double rms_utilization = 0.0;
  bool thermal = false;
};

/// Every joint's utilization along the motion with `payload_kg` (an unbounded payload is shown
/// unloaded), unchecked joints too.
std::vector<JointUtilization> joint_utilization(const PayloadProblem& p, double payload_kg);

}  // namespace armcap
