#pragma once
// Shared internals of the trajectory samplers.

#include "armcap/trajectory/trajectory.hpp"

namespace armcap::detail {

/// Records the first sample beyond a joint's position or velocity limit.
/// Records the samples' first step outside the robot's position or velocity limits; throws an
/// InputError at /trajectory where the motion leaves the position limits and `spec` does not
/// allow it (a plain number read as radians where degrees were meant, usually).
void check_joint_limits(const Robot& robot, const TrajectorySpec& spec, TrajectorySamples& out);

/// Linear segments through via points with parabolic blends (blended_trajectory.cpp); the
/// caller has checked the waypoints' length against the robot.
void sample_blended(const TrajectorySpec& spec, const Robot* robot, double time_scale,
                    TrajectorySamples& out);

/// The sample times: `per` samples a segment over `durations`, or a fixed step over `total`.
void sample_times(const TrajectorySpec& spec, const std::vector<double>& durations,
                  TrajectorySamples& out);

/// Straight lines between tool positions, timed along their length by the spec's profile and
/// solved to joint values on one inverse-kinematics branch (cartesian_trajectory.cpp).
void sample_cartesian(const TrajectorySpec& spec, const Robot& robot, double time_scale,
                      TrajectorySamples& out);

}  // namespace armcap::detail
