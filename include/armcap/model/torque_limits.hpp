#pragma once
// The torque each joint may use along a task: the task's constant limit, or the actuator's
// torque-speed envelope at the joint's speed, or the joint's effort limit when it has no
// actuator, divided by the peak factor; and, when the task
// asks, the continuous (RMS) limit from the actuator's rating, divided by the continuous factor.

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "armcap/model/robot.hpp"
#include "armcap/model/task.hpp"

namespace armcap {

/// |tau| as a fraction of the torque `allowed`: infinite when nothing is allowed (beyond the
/// no-load speed) but something is needed.
inline double utilization_ratio(double tau, double allowed) {
  const double need = std::abs(tau);
  return allowed > 0.0 ? need / allowed
                       : (need > 0.0 ? std::numeric_limits<double>::infinity() : 0.0);
}

class TorqueLimits {
 public:
  /// The limits `task` sets for `robot`'s joints. Throws InputError (naming the task file) when
  /// a checked joint has neither a torque limit in the task nor an actuator (which the RMS check
  /// needs too).
  TorqueLimits(const Robot& robot, const Task& task);

  int dof() const { return static_cast<int>(checked_.size()); }
  /// Whether joint j (0-based) limits the payload (the task's check_joints; all by default).
  bool checked(int j) const { return checked_[static_cast<std::size_t>(j)] != 0; }
  /// Peak torque joint j may use at output speed |q̇| (N·m, N for prismatic joints).
  double peak(int j, double speed) const;
  /// Whether joint j's RMS torque is limited, and to what (N·m).
  bool has_rms(int j) const { return rms_[static_cast<std::size_t>(j)] > 0.0; }
  double rms(int j) const { return rms_[static_cast<std::size_t>(j)]; }
  /// Where joint j's peak limit comes from, for reports: "task", the actuator's name or
  /// "effort limit".
  const std::string& source(int j) const { return sources_[static_cast<std::size_t>(j)]; }
  /// "joint 2 (shoulder)", for messages.
  const std::string& joint_label(int j) const { return labels_[static_cast<std::size_t>(j)]; }

 private:
  std::vector<double> constant_;  // the task's limit; NaN: the actuator's envelope
  std::vector<std::optional<Actuator>> actuators_;  // copies: the limits outlive any robot
  std::vector<double> rms_;                         // 0: not checked
  std::vector<char> checked_;
  std::vector<std::string> sources_;
  std::vector<std::string> labels_;
  double peak_factor_ = 1.0;
};

}  // namespace armcap
