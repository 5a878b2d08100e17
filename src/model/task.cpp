// What a trajectory specification implies before it is sampled: segment durations, the total
// duration and the sample count.

#include "armcap/model/task.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace armcap {

Task task_carrying(const Task& task, std::optional<double> kg) {
  Task out = task;
  if (!kg) return out;
  RigidBody& body = out.payload.body;
  body.inertia =
      body.mass > 0.0 ? Eigen::Matrix3d(body.inertia * (*kg / body.mass)) : Eigen::Matrix3d::Zero();
  body.mass = *kg;
  return out;
}

long long max_samples(std::size_t joints) {
  return kMaxJointSamples / static_cast<long long>(std::max<std::size_t>(joints, 1));
}

double trapezoid_duration(double distance, double vmax, double amax) {
  const double d = std::abs(distance);
  if (d == 0.0) return 0.0;
  if (d <= vmax * vmax / amax) return 2.0 * std::sqrt(d / amax);  // triangular
  return d / vmax + vmax / amax;
}

std::vector<double> segment_durations(const TrajectorySpec& spec) {
  if (!spec.durations.empty()) return spec.durations;
  const auto limit = [](const std::vector<double>& v, std::size_t j) {
    return v.size() == 1 ? v[0] : v[j];
  };
  std::vector<double> out;
  std::size_t holds = 0;
  for (std::size_t s = 0; s + 1 < spec.waypoints.size(); ++s) {
    double T = 0.0;
    for (std::size_t j = 0; j < spec.waypoints[s].size(); ++j)
      T = std::max(
          T, trapezoid_duration(spec.waypoints[s + 1][j] - spec.waypoints[s][j],
                                limit(spec.max_velocity, j), limit(spec.max_acceleration, j)));
    if (T == 0.0)  // a hold: no distance for the limits to time
      T = spec.hold_time.empty() ? kUnstatedHold : limit(spec.hold_time, holds++);
    out.push_back(T);
  }
  return out;
}

bool stops_at_every_waypoint(const TrajectorySpec& spec) {
  if (spec.space == TrajectorySpace::Cartesian || spec.profile == TrajectoryProfile::Trapezoidal)
    return true;
  return (spec.profile == TrajectoryProfile::Cubic || spec.profile == TrajectoryProfile::Quintic) &&
         spec.velocities.empty() && spec.accelerations.empty();
}

std::vector<double> scaled_segment_durations(const TrajectorySpec& spec, double time_scale) {
  std::vector<double> out = segment_durations(spec);
  const bool stops = stops_at_every_waypoint(spec);
  for (std::size_t s = 0; s < out.size(); ++s)
    if (!(stops && spec.waypoints[s] == spec.waypoints[s + 1])) out[s] *= time_scale;
  return out;
}

SamplingPlan sampling_plan(const TrajectorySpec& spec, double time_scale) {
  const std::vector<double> durations = scaled_segment_durations(spec, time_scale);
  SamplingPlan plan;
  plan.duration = std::accumulate(durations.begin(), durations.end(), 0.0);
  if (spec.profile == TrajectoryProfile::Blended && spec.blend_time)
    plan.duration += time_scale * *spec.blend_time;
  // Counted in doubles first: a tiny step over a long motion must not overflow the count.
  const double count =
      spec.dt ? std::floor(plan.duration / *spec.dt + 1e-9) + 2.0
              : 1.0 + static_cast<double>(durations.size()) *
                          static_cast<double>(spec.samples_per_segment.value_or(100) - 1);
  plan.samples = count > 9e18 ? static_cast<long long>(9e18) : static_cast<long long>(count);
  return plan;
}

}  // namespace armcap
