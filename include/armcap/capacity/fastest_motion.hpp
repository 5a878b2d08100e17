#pragma once
// How fast the arm can make a task's motion with a payload: the time-optimal timing of the task's
// path for the arm as it moves, and the minimum cycle time against the payload, beside the best
// uniform time scaling's.

#include <string>
#include <vector>

#include "armcap/model/robot.hpp"
#include "armcap/model/task.hpp"
#include "armcap/trajectory/time_optimal.hpp"

namespace armcap {

/// The time-optimal timing of `task`'s path for `robot` (its actuators' masses added when its
/// link masses exclude them, as every payload method does) carrying `payload_kg` of the task's
/// payload shape, within the task's torque limits. Errors name the task file.
TimeOptimalTiming fastest_motion(const Robot& robot, const Task& task, double payload_kg,
                                 const TimingOptions& options = {});

/// The timing's own error from its grid, relative to its duration, estimated by the same
/// timing on half as many grid points, T(N/2) − T(N): where the error falls as the spacing (the
/// paths kept in the task's time) that is T(N) − T(∞); where it falls faster (straight segments)
/// it is more. NaN where half the grid would have fewer than 3 points a segment.
double grid_error_estimate(const Robot& robot, const Task& task, double payload_kg,
                           const TimingOptions& options, const TimeOptimalTiming& timing);

/// The minimum cycle time (motion and the task's rest) at one payload, time-optimal and uniformly
/// scaled; NaN, with the reason, where the arm cannot carry that payload along the path at all.
struct CycleTimePoint {
  double payload_kg = 0.0;
  double optimal_cycle = 0.0, uniform_cycle = 0.0;  // s
  std::string reason;
};
std::vector<CycleTimePoint> cycle_time_vs_payload(const Robot& robot, const Task& task,
                                                  const std::vector<double>& payloads_kg,
                                                  const TimingOptions& options = {});

}  // namespace armcap
