// The dynamics along a path: three inverse-dynamics passes a point split the torque into its
// parts in s̈, ṡ² and 1, and the robot's friction gives the parts in ṡ.

#include "trajectory/path_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "armcap/core/error.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/trajectory/time_optimal.hpp"

namespace armcap::detail {

namespace {

// Whether segment shapes are straight lines.
bool straight(const TrajectorySpec& spec) {
  return spec.space == TrajectorySpace::Joint && stops_at_every_waypoint(spec) &&
         (spec.profile != TrajectoryProfile::Trapezoidal || !spec.durations.empty());
}

// The shape σ of a straight segment over T at local time τ, with its time derivatives: every
// joint's profile is q₀ + Δq·σ.
ProfilePoint segment_shape(const TrajectorySpec& spec, double T, double tau) {
  switch (spec.profile) {
    case TrajectoryProfile::Cubic:
      return cubic_profile(0.0, 1.0, T, tau);
    case TrajectoryProfile::Trapezoidal:
      return TrapezoidalProfile::over(0.0, 1.0, T).at(tau);
    default:
      return quintic_profile(0.0, 1.0, T, tau);
  }
}

// The samples [first, last] of a motion.
TrajectorySamples slice(const TrajectorySamples& all, Eigen::Index first, Eigen::Index last) {
  TrajectorySamples out;
  const Eigen::Index n = last - first + 1;
  out.t = all.t.segment(first, n);
  out.q = all.q.middleCols(first, n);
  out.qd = all.qd.middleCols(first, n);
  out.qdd = all.qdd.middleCols(first, n);
  out.duration = out.t(n - 1) - out.t(0);
  return out;
}

void piece_dynamics(const DynamicsModel& model, const Payload* payload, PathPiece& piece) {
  const Robot& robot = model.robot();
  const int n = robot.dof();
  const Eigen::Index N = piece.path.t.size(), C = 2 * N - 1;
  for (Eigen::MatrixXd* m : {&piece.a, &piece.b, &piece.c, &piece.f}) m->resize(n, C);
  DynamicsData data;
  DynamicsTerms inertial;
  inertial.gravity = false;
  inertial.friction = false;
  const JointVector zero = JointVector::Zero(n);
  for (Eigen::Index i = 0; i < N; ++i) {
    const Eigen::Index k = 2 * i;
    const JointVector q = piece.path.q.col(i), dq = piece.dq.col(k), ddq = piece.ddq.col(k);
    piece.a.col(k) = rnea(model, data, q, zero, dq, payload, inertial);
    piece.b.col(k) = rnea(model, data, q, dq, ddq, payload, inertial);
    piece.c.col(k) = gravity_torque(model, data, q, payload);
    for (int j = 0; j < n; ++j) {
      const auto& a = robot.joint(j).actuator;
      const Friction friction = joint_friction(a ? &*a : nullptr, robot.joint(j).friction);
      double coulomb = friction.coulomb, viscous = friction.viscous;
      // A servo's gearbox friction (in place of the joint's own) adds its base budget and its
      // viscous term: all of BAM's m1, the part of the other models that depends on neither the
      // load nor the speed.
      if (a && a->friction) {
        coulomb += a->friction->friction_base;
        viscous += a->friction->friction_viscous;
      }
      const double v = dq(j);
      // ṗ > 0, so q̇ has the sign of q': Coulomb friction is a constant of the point.
      piece.c(j, k) += coulomb * static_cast<double>((v > 0) - (v < 0));
      piece.f(j, k) = viscous * v;
    }
  }
}

}  // namespace

void midpoints(PathPiece& piece) {
  const Eigen::Index C = 2 * piece.path.t.size() - 1;
  for (Eigen::Index k = 1; k < C; k += 2) {
    for (Eigen::MatrixXd* m : {&piece.dq, &piece.ddq, &piece.a, &piece.b, &piece.c, &piece.f})
      if (m->cols() == C) m->col(k) = 0.5 * (m->col(k - 1) + m->col(k + 1));
    piece.p(k) = 0.5 * (piece.p(k - 1) + piece.p(k + 1));
  }
}

std::vector<PathPiece> path_pieces(const DynamicsModel& model, const TrajectorySpec& spec,
                                   const Payload* payload, int grid_points, bool dynamics) {
  const Robot& robot = model.robot();
  const int n = robot.dof();
  const int segments = static_cast<int>(segment_durations(spec).size());
  const int fewest = 2 * segments + 1;  // 3 grid points a segment, ends shared
  if (grid_points == 0) {
    if (fewest > kMaxGridPoints)
      throw InputError("", "/trajectory/waypoints",
                       "make " + std::to_string(segments) +
                           " segments; a timing needs 3 grid points a segment and takes at most " +
                           std::to_string(kMaxGridPoints) + ", so at most " +
                           std::to_string((kMaxGridPoints - 1) / 2) + " segments");
    // At least 20 points a segment where the grid allows: at 3 the timing of a rest-to-rest
    // segment is far slower than its optimum.
    grid_points =
        std::max({kDefaultGridPoints, std::min(kMaxGridPoints, 20 * segments + 1), fewest});
  }
  if (grid_points < fewest || grid_points > kMaxGridPoints)
    throw ArgumentError("grid", "must be between " + std::to_string(fewest) +
                                    " (3 a segment of the task's " + std::to_string(segments) +
                                    ") and " + std::to_string(kMaxGridPoints) + ", got " +
                                    std::to_string(grid_points));
  // Grid points per segment, both ends included.
  const int per = std::max(3, (grid_points - 1 + segments - 1) / segments + 1);
  const long long points = 1LL + segments * (per - 1LL);
  if (points > max_samples(static_cast<std::size_t>(n)))
    throw ArgumentError("grid", "needs " + std::to_string(points) + " samples, beyond the " +
                                    std::to_string(max_samples(static_cast<std::size_t>(n))) +
                                    " a motion of " + std::to_string(n) + " joints may have");
  TrajectorySpec sampled = spec;
  sampled.dt.reset();
  sampled.samples_per_segment = per;
  const TrajectorySamples all = sample_trajectory(sampled, &robot, 1.0);
  const double largest_rate = all.qd.cwiseAbs().maxCoeff();

  std::vector<PathPiece> pieces;
  const bool each_segment = stops_at_every_waypoint(spec), lines = straight(spec);
  for (int seg = 0; seg < (each_segment ? segments : 1); ++seg) {
    PathPiece piece;
    piece.first_segment = seg;
    piece.segments = each_segment ? 1 : segments;
    const Eigen::Index first = seg * (per - 1LL), last = first + piece.segments * (per - 1LL);
    piece.path = slice(all, first, last);
    piece.hold = piece.path.qd.cwiseAbs().maxCoeff() <= kStillRateFraction * largest_rate;
    piece.straight = lines && !piece.hold;
    const Eigen::Index N = piece.path.t.size();
    piece.p.resize(2 * N - 1);
    piece.dp.resize(N);
    piece.d2p.resize(N);
    piece.dq.resize(n, 2 * N - 1);
    piece.ddq.resize(n, 2 * N - 1);
    const double s0 = piece.path.t(0), T = piece.path.duration;
    for (Eigen::Index i = 0; i < N; ++i) {
      const double s = piece.path.t(i);
      if (piece.straight) {
        const ProfilePoint sigma = segment_shape(spec, T, s - s0);
        piece.p(2 * i) = s0 + T * sigma.q;
        piece.dp(i) = T * sigma.qd;
        piece.d2p(i) = T * sigma.qdd;
        piece.dq.col(2 * i) = (piece.path.q.col(N - 1) - piece.path.q.col(0)) / T;
        piece.ddq.col(2 * i).setZero();
      } else {
        piece.p(2 * i) = s;
        piece.dp(i) = 1.0;
        piece.d2p(i) = 0.0;
        piece.dq.col(2 * i) = piece.path.qd.col(i);
        piece.ddq.col(2 * i) = piece.path.qdd.col(i);
      }
    }
    if (!piece.hold && dynamics) piece_dynamics(model, payload, piece);
    if (!piece.hold) midpoints(piece);
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

KinematicLimits kinematic_limits(const Robot& robot, const TrajectorySpec& spec) {
  const int n = robot.dof();
  const double none = std::numeric_limits<double>::infinity();
  const auto given = [](const std::vector<double>& v, int j) {
    return v.size() == 1 ? v[0] : v[static_cast<std::size_t>(j)];
  };
  KinematicLimits out{std::vector<double>(static_cast<std::size_t>(n), none),
                      std::vector<double>(static_cast<std::size_t>(n), none)};
  for (int j = 0; j < n; ++j) {
    double& v = out.velocity[static_cast<std::size_t>(j)];
    if (const auto& robot_limit = robot.joint(j).limits.velocity) v = *robot_limit;
    if (!spec.max_velocity.empty()) v = std::min(v, given(spec.max_velocity, j));
    if (!spec.max_acceleration.empty())
      out.acceleration[static_cast<std::size_t>(j)] = given(spec.max_acceleration, j);
  }
  return out;
}

}  // namespace armcap::detail
