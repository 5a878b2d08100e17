// The datasheet's test motion for the dynamic payload (dynamic_payload.hpp).

#include "armcap/capacity/dynamic_payload.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "armcap/capacity/payload_exact.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/model/joint_text.hpp"

namespace armcap {

namespace {

// The line through `pose` from pose − half to pose + half, sampled at kDynamicTestSamples
// instants evenly over `duration`, its coordinate σ (0 to 1) and σ's rates at t given by
// `at(t)`. The middle sample is the pose itself (each profile here is at σ = 1/2 at half time).
template <typename Profile>
void sample_on_line(const JointVector& pose, const JointVector& half, double duration,
                    const Profile& at, TrajectorySamples& out) {
  const Eigen::Index n = pose.size(), N = kDynamicTestSamples;
  out.t.resize(N);
  out.q.resize(n, N);
  out.qd.resize(n, N);
  out.qdd.resize(n, N);
  for (Eigen::Index k = 0; k < N; ++k) {
    const double t = duration * static_cast<double>(k) / static_cast<double>(N - 1);
    const ProfilePoint p = at(t);
    out.t(k) = t;
    out.q.col(k) = 2 * k == N - 1 ? pose : JointVector(pose + (2.0 * p.q - 1.0) * half);
    out.qd.col(k) = 2.0 * p.qd * half;
    out.qdd.col(k) = 2.0 * p.qdd * half;
  }
  out.durations = {duration};
  out.duration = duration;
  out.rest = 0.0;
}

// The line timed by a trapezoid of σ: cruising at σ̇ = speed, accelerating at σ̈ = acceleration.
void sample_line(const JointVector& pose, const JointVector& half, double speed,
                 double acceleration, TrajectorySamples& out) {
  const TrapezoidalProfile sigma = TrapezoidalProfile::fastest(0.0, 1.0, speed, acceleration);
  sample_on_line(
      pose, half, sigma.T, [&](double t) { return sigma.at(t); }, out);
}

// The same line crossed at a constant σ̇ = speed, every sample cruising (q̈ = 0 on a straight
// joint-space line).
void sample_cruise(const JointVector& pose, const JointVector& half, double speed,
                   TrajectorySamples& out) {
  sample_on_line(
      pose, half, 1.0 / speed,
      [&](double t) {
        return ProfilePoint{t * speed, speed, 0.0};
      },
      out);
}

bool within_limits(const PeakUtilization& u) {
  return u.ratio <= 1.0 + kPayloadAtLimit;
}

}  // namespace

DynamicTestMotion dynamic_test_motion(const DynamicsModel& model, const TorqueLimits& limits,
                                      const JointVector& pose, const JointVector& max_speed) {
  const Robot& robot = model.robot();
  const int n = robot.dof();
  DynamicTestMotion out;
  JointVector half(n);
  double speed = std::numeric_limits<double>::infinity();  // of σ
  for (int j = 0; j < n; ++j) {
    const JointLimits& l = robot.joint(j).limits;
    const double range = std::isfinite(l.upper - l.lower) ? l.upper - l.lower : 2.0 * M_PI;
    half(j) = std::max(0.0, std::min({0.5 * kDynamicTestRangeShare * range, pose(j) - l.lower,
                                      l.upper - pose(j)}));
    if (half(j) > 0.0 && std::isfinite(max_speed(j)) && max_speed(j) > 0.0)
      speed = std::min(speed, kDynamicPayloadFraction * max_speed(j) / (2.0 * half(j)));
  }
  if (half.maxCoeff() <= 0.0) {
    out.reason = "the worst pose is at a limit of every joint: no test motion passes through it";
    return out;
  }
  DynamicsData data;
  if (!std::isfinite(speed)) {
    // No moving joint gives a max speed (a file of effort limits only): the speed is the one at
    // which the unloaded arm, cruising along the line, reaches a limit by its velocity products.
    const auto cruise_holds = [&](double v) {
      sample_cruise(pose, half, v, out.samples);
      return within_limits(peak_utilization(model, data, out.samples, nullptr, limits));
    };
    double slow = 1e-3, fast = 2e-3;
    if (!cruise_holds(slow)) {
      out.reason = "even unloaded and slowly, the arm cannot make the test motion";
      return out;
    }
    for (int i = 0; i < 60 && cruise_holds(fast); ++i) slow = fast, fast *= 2.0;
    for (int i = 0; i < 100 && fast - slow > 1e-12 * fast; ++i) {
      const double mid = 0.5 * (slow + fast);
      (cruise_holds(mid) ? slow : fast) = mid;
    }
    speed = kDynamicPayloadFraction * slow;
  }
  // The largest σ̈ with which the unloaded arm stays within its limits: from a slow start (the
  // line covered mostly accelerating, nearly at rest), doubling, then bisection.
  const auto holds = [&](double a) {
    sample_line(pose, half, speed, a, out.samples);
    return within_limits(peak_utilization(model, data, out.samples, nullptr, limits));
  };
  double lo = 1e-3 * speed * speed;
  if (!holds(lo)) {
    const PeakUtilization u = peak_utilization(model, data, out.samples, nullptr, limits);
    out.reason = "even unloaded and slowly, " + limits.joint_label(u.joint) + " reaches " +
                 fixed(100.0 * u.ratio, 1) + " % of its limit on the test motion, at the pose " +
                 pose_text(robot, out.samples.q.col(static_cast<Eigen::Index>(u.sample)));
    return out;
  }
  double hi = 2.0 * lo;
  for (int i = 0; i < 200 && holds(hi); ++i) lo = hi, hi *= 2.0;
  for (int i = 0; i < 100 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (holds(mid) ? lo : hi) = mid;
  }
  sample_line(pose, half, speed, kDynamicPayloadFraction * lo, out.samples);
  return out;
}

}  // namespace armcap
