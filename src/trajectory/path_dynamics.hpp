#pragma once
// The dynamics and the limits along a sampled path, the input of the time-optimal timing.

#include <Eigen/Core>
#include <vector>

#include "armcap/dynamics/model.hpp"
#include "armcap/model/task.hpp"
#include "armcap/model/torque_limits.hpp"
#include "armcap/trajectory/trajectory.hpp"

namespace armcap::detail {

/// The path at its grid points, and at the collocation points (the grid points, even columns,
/// and the intervals' midpoints, odd columns) the torque as a function of the timing:
/// τ = a·s̈ + b·ṡ² + c + f·ṡ, per joint (a row), s being the task's time at scale 1. At the grid
/// points the coefficients come from inverse dynamics; at a midpoint they are the mean of its
/// interval's ends.
struct PathDynamics {
  TrajectorySamples path;   // q(s), q'(s), q''(s) in q, qd, qdd at the grid points; t holds s
  Eigen::VectorXd s;        // the collocation points
  Eigen::MatrixXd dq, ddq;  // q'(s), q''(s)
  Eigen::MatrixXd a, b, c;  // M q' (+ rotor), M q'' + C(q, q') q' (+ rotor), g + Coulomb
  Eigen::MatrixXd f;        // viscous friction · q'
  int segments = 0;
  int grid_per_segment = 0;  // grid points of a segment, both ends included
};

/// The path of `spec` on about `grid_points` grid points (the same number in every segment), and
/// its dynamics with `payload`. Throws ArgumentError ("grid_points") when the grid is beyond
/// kMaxGridPoints or the motion's sample limit, or has fewer than 3 points a segment.
PathDynamics path_dynamics(const DynamicsModel& model, const TrajectorySpec& spec,
                           const Payload* payload, int grid_points);

/// Each joint's limits other than torque, from the robot and the task (infinite: none).
struct KinematicLimits {
  std::vector<double> velocity;      // rad/s (m/s): the robot's and the task's max_velocity
  std::vector<double> acceleration;  // rad/s² (m/s²): the task's max_acceleration
};
KinematicLimits kinematic_limits(const Robot& robot, const TrajectorySpec& spec);

}  // namespace armcap::detail
