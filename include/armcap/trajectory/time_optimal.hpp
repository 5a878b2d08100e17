#pragma once
// The fastest timing of a task's path: time-optimal path parameterization by reachability
// analysis (TOPP-RA; Pham and Pham, "A New Approach to Time-Optimal Path Parameterization
// Based on Reachability Analysis", IEEE Transactions on Robotics 34(3), 2018).
//
// The path q(s) is the task's own, s being the task's time at time scale 1, so a uniform time
// scaling by k is ṡ = 1/k. Along it the dynamics are τ = a(s)·s̈ + b(s)·ṡ² + c(s) + f(s)·ṡ
// (a = M q', b = M q'' + C(q, q') q', c = g + Coulomb friction, f = viscous friction · q'). With
// x = ṡ² and u = s̈ constant over each grid interval, x is linear in s and every limit is linear in
// (u, x) except the envelope's speed dependence and viscous friction, both in ṡ = √x. Those are
// replaced by linear bounds on √x that are never looser (a tangent from above where √x makes a
// limit tighter, min(x/ȳ, ȳ) from below where it loosens one), exact at ȳ, and the solution is
// iterated with ȳ at the previous solution: each pass is feasible for the exact limits and no
// slower than the one before.
//
// Soundness: the limits are imposed at both ends of every grid interval, with the interval's
// own p̈, so the motion is within them at every grid point under the p̈ of either interval, which
// are the output samples (re-checked by full inverse dynamics: max_utilization). On a path kept
// in the task's time they are also imposed at every interval's midpoint, with the coefficients
// interpolated from its ends: where that path stops (q' = 0) no limit bounds ṡ at the stop itself,
// and the midpoint keeps the torque between it and its neighbours near theirs. (A straight
// segment, timed along its length, has no such points.)

#include <Eigen/Core>
#include <string>
#include <vector>

#include "armcap/dynamics/model.hpp"
#include "armcap/model/task.hpp"
#include "armcap/model/torque_limits.hpp"
#include "armcap/trajectory/trajectory.hpp"

namespace armcap {

struct TimingOptions {
  /// Grid points s_0..s_N along the path (segment ends among them), at least 3 per segment;
  /// 0: kDefaultGridPoints, or 20 a segment on a path of more than 49 segments, within
  /// kMaxGridPoints (3 a segment at the least).
  int grid_points = 0;
  /// Passes of the linearized envelope; they end once the duration changes by less than
  /// `tolerance` (relative).
  int max_iterations = 30;
  double tolerance = 1e-4;
  /// Velocity and acceleration limits only, the torques left free (and never computed), as a
  /// kinematic planner times an arm; also taken where no joint has a torque limit at all.
  bool kinematic = false;
};

/// The most grid points a timing may use, and the grid it uses unless told otherwise.
inline constexpr int kMaxGridPoints = 20'000;
inline constexpr int kDefaultGridPoints = 1'000;

enum class TimingLimit { Torque, Velocity, Acceleration };
/// "torque", "velocity", "acceleration".
const char* timing_limit_name(TimingLimit limit);

/// The limit a sample is closest to: the joint, which limit and the fraction of it used.
struct ActiveLimit {
  int joint = -1;  // 0-based
  TimingLimit limit = TimingLimit::Torque;
  double utilization = 0.0;
};

struct TimeOptimalTiming {
  /// The re-timed motion at the grid points: t, q = the path at s, q̇ = q'·ṡ,
  /// q̈ = q'·s̈ + q''·ṡ², with s̈ the following interval's (the last sample: the last interval's);
  /// durations per segment; the task's rest.
  TrajectorySamples motion;
  Eigen::VectorXd s;  // the task's own time (at scale 1) at each sample: where on the path it is
  /// Per sample, by full inverse dynamics with the payload: the limit it uses most, under the s̈
  /// of either interval it joins (the output's q̈ is the following one's).
  std::vector<ActiveLimit> active;
  ActiveLimit max;  // the largest over the samples: max.utilization is at most 1 up to rounding
  std::size_t max_sample = 0;
  /// Per segment: the joint whose limit is active (within 1 %) at most of its samples, or, where
  /// none is, the joint closest to its limit; -1 for a hold. A hold is a segment that does not
  /// move (a repeated waypoint): it keeps the task's duration in both timings.
  std::vector<int> segment_limiting_joint;
  /// The share of the grid points where the arm moves at which some limit is active (within 1 %).
  double active_share = 0.0;
  double duration = 0.0;  // s
  /// The best uniform time scaling of the task on the same points: every duration times k.
  double uniform_time_scale = 0.0;
  double uniform_duration = 0.0;  // s
  std::vector<double> uniform_segment_durations;
  int grid_points = 0;
  int iterations = 0;
  bool kinematic = false;  // timed by velocity and acceleration limits alone, no dynamics
  /// How far the linearized limits lie inside the exact ones at the solution: the largest
  /// |difference| / limit over every joint, line and sample. 0 when no limit depends on speed.
  double envelope_gap = 0.0;
};

/// The minimum-time timing of `spec`'s path for `model`'s robot carrying `payload` (nullptr:
/// none), within the checked joints' peak limits (`limits`, speed-dependent), every joint's
/// velocity limit (the robot's and the task's max_velocity) and the task's max_acceleration. The
/// motion starts and ends at rest. Where no joint's torque is checked (TorqueLimits::none) the
/// path's dynamics are never computed. Throws NoAnswerError when no timing follows the path (the
/// arm cannot hold a pose of it), ArgumentError for a grid beyond kMaxGridPoints or the sample
/// limit.
TimeOptimalTiming time_optimal_timing(const DynamicsModel& model, const TrajectorySpec& spec,
                                      const TorqueLimits& limits, const Payload* payload = nullptr,
                                      const TimingOptions& options = {});

}  // namespace armcap
