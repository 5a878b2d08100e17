#include "armcap/dynamics/servo_tracking.hpp"

#include <algorithm>
#include <cmath>

#include "armcap/core/error.hpp"
#include "armcap/dynamics/servo_drive.hpp"
#include "armcap/kinematics/kinematics.hpp"

namespace armcap {

namespace {

// The firmware's own goal at each of the path's samples: the asked-for goal followed at no more
// than its rate limit, from the first one (where the servo is when it starts).
GoalPath rate_limited(const GoalPath& path, const std::vector<ServoDrive>& drives) {
  GoalPath out = path;
  for (Eigen::Index k = 1; k < path.t.size(); ++k)
    for (Eigen::Index i = 0; i < path.q.rows(); ++i)
      out.q(i, k) = rate_limited_goal(drives[static_cast<std::size_t>(i)].controller,
                                      out.q(i, k - 1), path.q(i, k), path.t(k) - path.t(k - 1));
  return out;
}

}  // namespace

JointVector GoalPath::at(double time) const {
  const Eigen::Index n = t.size();
  if (time <= t(0)) return q.col(0);
  if (time >= t(n - 1)) return q.col(n - 1);
  const auto k =
      static_cast<Eigen::Index>(std::upper_bound(t.data(), t.data() + n, time) - t.data());
  const double w = (time - t(k - 1)) / (t(k) - t(k - 1));
  return (1.0 - w) * q.col(k - 1) + w * q.col(k);
}

TrackingResult track_goal(const DynamicsModel& model, const GoalPath& goal,
                          const SimulationOptions& options, const Payload* payload) {
  const Robot& robot = model.robot();
  const int n = robot.dof();
  std::vector<ServoDrive> drives;
  for (int i = 0; i < n; ++i) {
    std::string why;
    const auto d = servo_drive(robot, i, &why);
    if (!d)
      throw ArgumentError("goal",
                          "following a motion needs every joint's servo controller; " + why);
    drives.push_back(*d);
  }
  const GoalPath firmware_goal = rate_limited(goal, drives);
  TrackingResult r;
  r.capped.assign(static_cast<std::size_t>(n), false);
  const TorqueLaw law = [&](double t, const JointVector& q, const JointVector& qd,
                            JointVector& tau) {
    const JointVector g = firmware_goal.at(t);
    for (int i = 0; i < n; ++i) {
      bool capped = false;
      tau(i) = drives[static_cast<std::size_t>(i)].torque(g(i) - q(i), qd(i), &capped);
      if (capped) r.capped[static_cast<std::size_t>(i)] = true;
    }
  };
  const JointVector q0 = goal.q.col(0);
  r.run = simulate(model, q0, JointVector::Zero(n), law, options, payload);
  r.max_error = JointVector::Zero(n);
  r.max_error_time.assign(static_cast<std::size_t>(n), 0.0);
  for (std::size_t k = 0; k < r.run.t.size(); ++k) {
    const JointVector g = goal.at(r.run.t[k]);
    r.goal.push_back(g);
    for (int i = 0; i < n; ++i) {
      const double e = std::abs(g(i) - r.run.q[k](i));
      if (e > r.max_error(i)) {
        r.max_error(i) = e;
        r.max_error_time[static_cast<std::size_t>(i)] = r.run.t[k];
      }
    }
    const double tool =
        (fkine(robot, r.run.q[k]).translation() - fkine(robot, g).translation()).norm();
    if (tool > r.tool_max) {
      r.tool_max = tool;
      r.tool_max_time = r.run.t[k];
    }
  }
  return r;
}

}  // namespace armcap
