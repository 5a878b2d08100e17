#pragma once
// The dynamics and the limits along a sampled path, the input of the time-optimal timing.

#include <Eigen/Core>
#include <vector>

#include "armcap/dynamics/model.hpp"
#include "armcap/model/task.hpp"
#include "armcap/model/torque_limits.hpp"
#include "armcap/trajectory/trajectory.hpp"

namespace armcap::detail {

/// Where a path stands still: every joint's rate at most this fraction of the path's largest
/// rate (the round-off of a rate that is zero). One rule for holds, stops and still intervals.
inline constexpr double kStillRateFraction = 1e-9;

/// A stretch of the path timed on its own: one segment of a profile that stops at every waypoint
/// (the arm is at rest between them, so their timings do not interact), or the whole path of one
/// that does not (a spline, blends, given waypoint velocities).
///
/// Its parameter p is the task's time s, except on a segment that is a straight line in joint
/// space (cubic, quintic or trapezoid over given durations: every joint the same shape σ(s)),
/// where p = s₀ + T·σ: q' = Δq/T never vanishes there, as the task's q'(s) does at the
/// waypoints, where a timing in s is free to run fast and the grid cannot follow it.
///
/// At collocation point k (even: the grid points; odd: the intervals' midpoints) and joint j (a
/// row), the torque is τ = a·p̈ + b·ṗ² + c + f·ṗ. At the grid points the coefficients come from
/// inverse dynamics; at a midpoint they are the mean of its interval's ends.
struct PathPiece {
  TrajectorySamples path;  // the task at scale 1 at the grid points: t holds s, qd q'(s), ...
  bool hold = false;       // the arm does not move: the piece keeps its duration
  bool straight = false;   // a straight line in joint space, timed along its length
  int first_segment = 0, segments = 0;
  Eigen::VectorXd p;           // the parameter at the collocation points
  Eigen::VectorXd dp, d2p;     // dp/ds and d²p/ds² at the grid points (the task's own timing)
  Eigen::MatrixXd dq, ddq;     // dq/dp, d²q/dp²
  Eigen::MatrixXd a, b, c, f;  // M q' (+ rotors), M q'' + C(q, q') q' (+ rotors), g + Coulomb,
                               // viscous friction · q' (q' = dq/dp)
};

/// The midpoints' path (and dynamics, when computed): the mean of their interval's ends.
void midpoints(PathPiece& piece);

/// The pieces of `spec`'s path, on about `grid_points` grid points over the whole path (the same
/// number in every segment; 0: kDefaultGridPoints, or 20 a segment on a path of more than 49
/// segments within kMaxGridPoints, 3 at the least), with their dynamics with `payload`. Throws
/// ArgumentError ("grid") when the grid has fewer than 3 points a segment or more than
/// kMaxGridPoints, or needs more samples than a motion may have, and InputError
/// (/trajectory/waypoints) when the path has more segments than any grid allows. Without
/// `dynamics` (no torque is limited) a, b, c and f are left empty: the path alone.
std::vector<PathPiece> path_pieces(const DynamicsModel& model, const TrajectorySpec& spec,
                                   const Payload* payload, int grid_points, bool dynamics);

/// Each joint's limits other than torque, from the robot and the task (infinite: none).
struct KinematicLimits {
  std::vector<double> velocity;      // rad/s (m/s): the robot's and the task's max_velocity
  std::vector<double> acceleration;  // rad/s² (m/s²): the task's max_acceleration
};
KinematicLimits kinematic_limits(const Robot& robot, const TrajectorySpec& spec);

}  // namespace armcap::detail
