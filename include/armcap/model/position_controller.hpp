#pragma once
// A servo's own position controller, as its firmware runs it: the PWM duty proportional to the
// position error, duty = kp · error_gain · (goal − q), clipped at the largest duty (BAM,
// bam/actuator.py, VoltageControlledActuator.compute_control), with the goal followed at no more
// than a rate limit where the firmware has one (BAM's STS3215, bam/feetech/actuator.py).

#include <algorithm>
#include <optional>
#include <string>

namespace armcap {

/// What a BAM parameter file identifies of the controller (BAM's STS3215 class fits both): a
/// factor on the error gain, and the goal's rate limit.
struct ControllerFit {
  double error_gain_ratio = 1.0;
  std::optional<double> max_velocity;  // rad/s
};

struct PositionController {
  double error_gain = 0.0;             // duty per radian of error per unit of the gain kp
  double max_duty = 1.0;               // the largest duty the firmware gives, 0 to 1
  std::optional<double> max_velocity;  // rad/s: how fast the firmware moves its own goal
  double kp = 0.0;                     // the factory default of the firmware's gain
  std::string source;
  ControllerFit fit;  // the servo's BAM file's, where it gives them

  /// The goal's rate limit in force: the BAM file's where it gives one, else the firmware's.
  std::optional<double> rate_limit() const {
    return fit.max_velocity ? fit.max_velocity : max_velocity;
  }
};

/// The duty the firmware gives at position error `error` (rad) with gain `kp`.
/// Multiplied in BAM's order, so that a replay is BAM's to the last bit.
inline double firmware_duty(const PositionController& c, double kp, double error) {
  return std::clamp(error * kp * c.error_gain * c.fit.error_gain_ratio, -c.max_duty, c.max_duty);
}

/// The goal the firmware steers to after `dt` when its user asks for `goal`: `previous` moved
/// toward `goal` by at most max_velocity·dt, or `goal` itself without a rate limit.
inline double rate_limited_goal(const PositionController& c, double previous, double goal,
                                double dt) {
  const auto limit = c.rate_limit();
  if (!limit) return goal;
  const double step = *limit * dt;
  return std::clamp(goal, previous - step, previous + step);
}

}  // namespace armcap
