#pragma once
// The dynamics and the limits along a sampled path, the input of the time-optimal timing.

#include <Eigen/Core>
#include <vector>

#include "armcap/dynamics/model.hpp"
#include "armcap/model/task.hpp"
#include "armcap/model/torque_limits.hpp"
#include "armcap/trajectory/trajectory.hpp"

namespace armcap::detail {

/// At collocation point k (a column) and joint j (a row), the torque along the path as a
/// function of the timing: τ = a·s̈ + b·ṡ² + c + f·ṡ, where s is the task's time at scale 1.
struct PathDynamics {
  TrajectorySamples path;   // q(s), q'(s), q''(s) in q, qd, qdd; t holds s
  Eigen::MatrixXd a, b, c;  // M q' (+ rotor), M q'' + C(q, q') q' (+ rotor), g + Coulomb
  Eigen::MatrixXd f;        // viscous friction · q'
  int segments = 0;
  int points_per_segment = 0;  // collocation points of a segment, both ends included
};

/// The path of `spec` sampled at 2·(grid points per segment) − 1 points a segment (the grid
/// points and the intervals' midpoints), and its dynamics with `payload`. Throws ArgumentError
/// ("grid_points") when the grid is beyond kMaxGridPoints or the samples beyond the motion limit.
PathDynamics path_dynamics(const DynamicsModel& model, const TrajectorySpec& spec,
                           const Payload* payload, int grid_points);

/// Each joint's limits other than torque, from the robot and the task (infinite: none).
struct KinematicLimits {
  std::vector<double> velocity;      // rad/s (m/s): the robot's and the task's max_velocity
  std::vector<double> acceleration;  // rad/s² (m/s²): the task's max_acceleration
};
KinematicLimits kinematic_limits(const Robot& robot, const TrajectorySpec& spec);

}  // namespace armcap::detail
