#include "armcap/capacity/fastest_motion.hpp"

#include <limits>

#include "armcap/capacity/payload_exact.hpp"
#include "armcap/core/error.hpp"
#include "armcap/dynamics/model.hpp"
#include "armcap/model/actuator_masses.hpp"
#include "armcap/model/torque_limits.hpp"

namespace armcap {

TimeOptimalTiming fastest_motion(const Robot& robot, const Task& task, double payload_kg,
                                 const TimingOptions& options) {
  const Robot moving = with_own_actuator_masses(robot);
  // An arm without a torque limit anywhere (an industrial URDF's velocity limits and the task's
  // accelerations) is timed kinematically, as it is when asked.
  const bool kinematic = options.kinematic || !TorqueLimits::any_given(moving, task);
  const TorqueLimits limits = in_file(task.file, [&] {
    return kinematic ? TorqueLimits::none(moving) : TorqueLimits(moving, task);
  });
  const DynamicsModel model(moving);
  const Payload payload = scaled_payload(unit_payload(task.payload.body), payload_kg);
  return in_file(task.file, [&] {
    return time_optimal_timing(model, task.trajectory, limits,
                               payload_kg > 0.0 ? &payload : nullptr, options);
  });
}

double grid_error_estimate(const Robot& robot, const Task& task, double payload_kg,
                           const TimingOptions& options, const TimeOptimalTiming& timing) {
  const int segments = static_cast<int>(timing.motion.durations.size());
  TimingOptions half = options;
  half.grid_points = (timing.grid_points + 1) / 2;
  if (half.grid_points < 2 * segments + 1) return std::numeric_limits<double>::quiet_NaN();
  const TimeOptimalTiming coarse = fastest_motion(robot, task, payload_kg, half);
  return (coarse.duration - timing.duration) / timing.duration;
}

std::vector<CycleTimePoint> cycle_time_vs_payload(const Robot& robot, const Task& task,
                                                  const std::vector<double>& payloads_kg,
                                                  const TimingOptions& options) {
  std::vector<CycleTimePoint> out;
  const double none = std::numeric_limits<double>::quiet_NaN();
  for (const double kg : payloads_kg) {
    CycleTimePoint point{kg, none, none, ""};
    try {
      const TimeOptimalTiming timing = fastest_motion(robot, task, kg, options);
      point.optimal_cycle = timing.duration + task.trajectory.rest;
      point.uniform_cycle = timing.uniform_duration + task.trajectory.rest;
    } catch (const NoAnswerError& e) {
      point.reason = e.what();
    }
    out.push_back(point);
  }
  return out;
}

}  // namespace armcap
