// The dynamics along a path: three inverse-dynamics passes a point split the torque into its
// parts in s̈, ṡ² and 1, and the robot's friction gives the parts in ṡ.

#include "trajectory/path_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "armcap/core/error.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/trajectory/time_optimal.hpp"

namespace armcap::detail {

PathDynamics path_dynamics(const DynamicsModel& model, const TrajectorySpec& spec,
                           const Payload* payload, int grid_points) {
  const Robot& robot = model.robot();
  const int n = robot.dof();
  PathDynamics out;
  out.segments = static_cast<int>(segment_durations(spec).size());
  if (grid_points < 2 * out.segments + 1 || grid_points > kMaxGridPoints)
    throw ArgumentError("grid_points", "must be between " + std::to_string(2 * out.segments + 1) +
                                           " (3 a segment) and " + std::to_string(kMaxGridPoints) +
                                           ", got " + std::to_string(grid_points));
  // Grid points per segment, both ends included.
  const int per = std::max(3, (grid_points - 1 + out.segments - 1) / out.segments + 1);
  out.grid_per_segment = per;
  const long long points = 1LL + out.segments * (per - 1LL);
  if (points > max_samples(static_cast<std::size_t>(n)))
    throw ArgumentError("grid_points",
                        "needs " + std::to_string(points) + " samples, beyond the " +
                            std::to_string(max_samples(static_cast<std::size_t>(n))) +
                            " a motion of " + std::to_string(n) + " joints may have");
  TrajectorySpec sampled = spec;
  sampled.dt.reset();
  sampled.samples_per_segment = per;
  out.path = sample_trajectory(sampled, &robot, 1.0);

  const Eigen::Index N = out.path.t.size(), C = 2 * N - 1;
  out.s.resize(C);
  out.dq.resize(n, C);
  out.ddq.resize(n, C);
  out.a.resize(n, C);
  out.b.resize(n, C);
  out.c.resize(n, C);
  out.f.resize(n, C);
  DynamicsData data;
  DynamicsTerms inertial;
  inertial.gravity = false;
  inertial.friction = false;
  const JointVector zero = JointVector::Zero(n);
  for (Eigen::Index i = 0; i < N; ++i) {
    const Eigen::Index k = 2 * i;
    const JointVector q = out.path.q.col(i), dq = out.path.qd.col(i), ddq = out.path.qdd.col(i);
    out.s(k) = out.path.t(i);
    out.dq.col(k) = dq;
    out.ddq.col(k) = ddq;
    out.a.col(k) = rnea(model, data, q, zero, dq, payload, inertial);
    out.b.col(k) = rnea(model, data, q, dq, ddq, payload, inertial);
    out.c.col(k) = gravity_torque(model, data, q, payload);
    for (int j = 0; j < n; ++j) {
      const Friction& friction = robot.joint(j).friction;
      const double v = dq(j);
      // ṡ > 0, so q̇ has the sign of q': Coulomb friction is a constant of the point.
      out.c(j, k) += friction.coulomb * static_cast<double>((v > 0) - (v < 0));
      out.f(j, k) = friction.viscous * v;
    }
  }
  for (Eigen::Index k = 1; k < C; k += 2)
    for (Eigen::MatrixXd* m : {&out.dq, &out.ddq, &out.a, &out.b, &out.c, &out.f})
      m->col(k) = 0.5 * (m->col(k - 1) + m->col(k + 1));
  for (Eigen::Index k = 1; k < C; k += 2) out.s(k) = 0.5 * (out.s(k - 1) + out.s(k + 1));
  return out;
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
