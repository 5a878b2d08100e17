// The exact payload limit from the affine decomposition τ = τ₀ + m·τ₁, and the direct check
// every other method judges a payload by.

#include <cmath>
#include <sstream>

#include "armcap/capacity/payload_exact.hpp"
#include "armcap/core/error.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "dynamics/detail.hpp"

namespace armcap {

namespace {

// Why zero payload is already beyond joint j's limit at time t, turning at `speed`: the servo
// turns faster than it can, or the motion is too fast for its envelope at that speed though it
// would hold the torque at rest, or the torque is beyond even the limit at rest.
std::string cannot_hold(const TorqueLimits& limits, int j, double t, double speed, double needed,
                        double limit) {
  std::ostringstream msg;
  msg.precision(6);
  const double at_rest = limits.peak(j, 0.0);
  if (limit <= 0.0) {
    msg << "the motion is too fast even with zero payload: " << limits.joint_label(j)
        << " turns at " << std::abs(speed) << " rad/s at t = " << t
        << " s, where its servo's torque-speed envelope gives no torque (past its no-load "
           "speed); slow the motion (--time-scale) or time it with armcap timing";
  } else if (needed <= at_rest) {
    msg << "the motion is too fast even with zero payload: " << limits.joint_label(j) << " needs "
        << needed << " N·m at t = " << t << " s turning at " << std::abs(speed)
        << " rad/s, where its torque-speed envelope allows " << limit << " N·m (" << at_rest
        << " N·m at rest); slow the motion (--time-scale) or time it with armcap timing";
  } else {
    msg << "the arm cannot hold even zero payload: " << limits.joint_label(j) << " needs " << needed
        << " N·m at t = " << t << " s, above its limit of " << limit << " N·m";
  }
  return msg.str();
}

// The mean square of joint j's servo torque over the cycle with payload m, and its derivative
// in m, for a servo with gearbox friction.
struct MeanSquare {
  double value = 0.0, slope = 0.0;
};
MeanSquare gearbox_mean_square(const PayloadTorques& torques, const TrajectorySamples& samples,
                               const CycleWeights& w, int j, double m) {
  MeanSquare ms;
  const auto add = [&](double weight, const MotorTorque& t, double t1) {
    ms.value += weight * t.torque * t.torque;
    ms.slope += 2.0 * weight * t.torque * t.slope * t1;
  };
  for (Eigen::Index k = 0; k < samples.t.size(); ++k)
    add(w.samples(k), torques.servo_torque(samples, j, k, m), torques.tau1(j, k));
  if (w.rest > 0.0) add(w.rest, torques.servo_hold(j, m), torques.hold1(j));
  return ms;
}

// The first payload at which joint j's mean square servo torque reaches R2, the mean square at
// zero payload being below it: Newton's method on the mean square (a quadratic in m between
// the payloads where a sample's torque changes budget piece, so a few steps), kept inside a
// bracket that bisection narrows whenever a step would leave it. `guess` is the answer without
// the gearbox's load dependence.
double gearbox_continuous_bound(const PayloadTorques& torques, const TrajectorySamples& samples,
                                const CycleWeights& w, int j, double R2, double guess) {
  constexpr double kHeaviest = 1e7;  // kg: beyond it, no limit
  double lo = 0.0, hi = std::max(guess, 1e-6);
  MeanSquare at = gearbox_mean_square(torques, samples, w, j, hi);
  while (at.value <= R2) {
    lo = hi;
    hi *= 2.0;
    if (hi > kHeaviest) return std::numeric_limits<double>::infinity();
    at = gearbox_mean_square(torques, samples, w, j, hi);
  }
  double m = hi;
  for (int step = 0; step < 100 && hi - lo > 1e-14 * hi; ++step) {
    const double newton = at.slope > 0.0 ? m - (at.value - R2) / at.slope : lo;
    const double next = newton > lo && newton < hi ? newton : 0.5 * (lo + hi);
    if (std::abs(next - m) <= 1e-15 * m) return next;
    m = next;
    at = gearbox_mean_square(torques, samples, w, j, m);
    if (at.value == R2) return m;
    (at.value < R2 ? lo : hi) = m;
  }
  return m;
}

}  // namespace

Payload unit_payload(const RigidBody& task_payload) {
  Payload unit;
  unit.mass = 1.0;
  unit.com = task_payload.com;
  if (task_payload.mass > 0.0) unit.inertia = task_payload.inertia / task_payload.mass;
  return unit;
}

Payload scaled_payload(const Payload& unit, double kg) {
  Payload p = unit;
  p.mass = kg;
  p.inertia = unit.inertia * kg;
  return p;
}

void payload_torques(const DynamicsModel& model, DynamicsData& data,
                     const TrajectorySamples& samples, const Payload& unit, PayloadTorques& out) {
  const int n = model.dof();
  const Eigen::Index count = samples.t.size();
  out.tau0.resize(n, count);
  out.tau1.resize(n, count);
  const detail::PayloadInBody body = detail::payload_in_body(model, unit);
  for (Eigen::Index k = 0; k < count; ++k) {
    out.tau0.col(k) = rnea(model, data, samples.q.col(k), samples.qd.col(k), samples.qdd.col(k));
    out.tau1.col(k) = detail::payload_torque(model, data, body);
  }
  const JointVector rest = JointVector::Zero(n);
  out.hold0 = rnea(model, data, samples.q.col(count - 1), rest, rest);
  out.hold1 = detail::payload_torque(model, data, body);
  const detail::DynamicsConstants& k = detail::constants(model);
  out.gearbox = k.gearbox;
  out.armature_torque.resize(k.has_gearbox_friction ? n : 0, count);
  for (int j = 0; j < out.armature_torque.rows(); ++j)
    out.armature_torque.row(j) = k.body(j).reflected_inertia * samples.qdd.row(j);
}

MotorTorque PayloadTorques::servo_torque(const TrajectorySamples& samples, int j, Eigen::Index k,
                                         double m) const {
  const double tau = tau0(j, k) + m * tau1(j, k);
  const auto& f = gearbox[static_cast<std::size_t>(j)];
  if (!f) return {tau, 0.0, 1.0};
  return motor_torque(*f, tau, armature_torque(j, k), samples.qd(j, k), samples.qdd(j, k));
}

MotorTorque PayloadTorques::servo_hold(int j, double m) const {
  const double tau = hold0(j) + m * hold1(j);
  const auto& f = gearbox[static_cast<std::size_t>(j)];
  if (!f) return {tau, 0.0, 1.0};
  return motor_torque(*f, tau, 0.0, 0.0, 0.0);
}

PayloadLimit exact_peak_limit(const PayloadTorques& torques, const TrajectorySamples& samples,
                              const TorqueLimits& limits) {
  PayloadLimit best;
  best.reason = kUnfeltReason;
  const Eigen::Index count = samples.t.size();
  for (int j = 0; j < limits.dof(); ++j) {
    if (!limits.checked(j)) continue;
    const auto& gearbox = torques.gearbox[static_cast<std::size_t>(j)];
    for (Eigen::Index k = 0; k < count; ++k) {
      const double L = limits.peak(j, samples.qd(j, k));
      const double t0 = torques.tau0(j, k), t1 = torques.tau1(j, k);
      const double unloaded = gearbox ? torques.servo_torque(samples, j, k, 0.0).torque : t0;
      if (std::abs(unloaded) > L)
        throw NoAnswerError(
            cannot_hold(limits, j, samples.t(k), samples.qd(j, k), std::abs(unloaded), L));
      if (!payload_felt(t1, L)) continue;
      const double bound =
          gearbox ? payload_at_motor_limit(*gearbox, t0, t1, torques.armature_torque(j, k),
                                           samples.qd(j, k), samples.qdd(j, k), L)
                  : payload_bound(t0, t1, L);
      if (bound < best.payload_kg)
        best = {bound, j, static_cast<std::size_t>(k), samples.t(k), false, ""};
    }
  }
  return best;
}

PayloadLimit exact_continuous_limit(const PayloadTorques& torques, const TrajectorySamples& samples,
                                    const TorqueLimits& limits) {
  PayloadLimit best;
  best.rms = true;
  best.reason = kUnfeltReason;
  bool rated = false;
  // mean over the cycle of (t0 + m t1)² = a m² + 2 b m + c ≤ R²: the larger root.
  const CycleWeights w = cycle_weights(samples);
  for (int j = 0; j < limits.dof(); ++j) {
    if (!limits.checked(j) || !limits.has_rating(j)) continue;
    rated = true;
    const Eigen::ArrayXd t0 = torques.tau0.row(j).transpose().array();
    const Eigen::ArrayXd t1 = torques.tau1.row(j).transpose().array();
    const double h0 = torques.hold0(j), h1 = torques.hold1(j);
    const double a = w.mean((t1 * t1).matrix(), h1 * h1), b = w.mean((t0 * t1).matrix(), h0 * h1);
    double c = w.mean((t0 * t0).matrix(), h0 * h0);
    const double R = limits.rms(j), R2 = R * R;
    const auto& gearbox = torques.gearbox[static_cast<std::size_t>(j)];
    if (gearbox) c = gearbox_mean_square(torques, samples, w, j, 0.0).value;
    if (c > R2) {
      std::ostringstream why;
      why.precision(6);
      why << "even unloaded, " << limits.joint_label(j) << " needs an RMS of " << std::sqrt(c)
          << " N·m over the cycle, above its continuous rating of " << R << " N·m";
      if (limits.has_rms(j))
        throw NoAnswerError("the arm cannot hold even zero payload: " + why.str());
      return {std::numeric_limits<double>::quiet_NaN(), j, 0, 0.0, true, why.str()};
    }
    if (!payload_felt(std::sqrt(a), R)) continue;  // the RMS of τ₁ per kg
    double bound = (-b + std::sqrt(b * b - a * (c - R2))) / a;
    if (gearbox) bound = gearbox_continuous_bound(torques, samples, w, j, R2, bound);
    if (bound < best.payload_kg) best = {bound, j, 0, 0.0, true, ""};
  }
  if (!rated) best.reason = kUnratedReason;
  return best;
}

const PayloadLimit& PayloadLimits::governing() const {
  if (!continuous_checked || !(continuous.payload_kg < peak.payload_kg)) return peak;
  return continuous;
}

PayloadLimits exact_payload_limits(const PayloadTorques& torques, const TrajectorySamples& samples,
                                   const TorqueLimits& limits) {
  return {exact_peak_limit(torques, samples, limits),
          exact_continuous_limit(torques, samples, limits), limits.checks_rms()};
}

PayloadLimit exact_payload_limit(const PayloadTorques& torques, const TrajectorySamples& samples,
                                 const TorqueLimits& limits) {
  return exact_payload_limits(torques, samples, limits).governing();
}

Eigen::MatrixXd torque_utilization(const PayloadTorques& torques, const TrajectorySamples& samples,
                                   const TorqueLimits& limits, double payload_kg) {
  Eigen::MatrixXd u(torques.tau0.rows(), torques.tau0.cols());
  for (Eigen::Index j = 0; j < u.rows(); ++j)
    for (Eigen::Index k = 0; k < u.cols(); ++k) {
      u(j, k) = utilization_ratio(
          torques.servo_torque(samples, static_cast<int>(j), k, payload_kg).torque,
          limits.peak(static_cast<int>(j), samples.qd(j, k)));
    }
  return u;
}

PeakUtilization peak_utilization(const DynamicsModel& model, DynamicsData& data,
                                 const TrajectorySamples& samples, const Payload* payload,
                                 const TorqueLimits& limits) {
  PeakUtilization peak;
  const int n = model.dof();
  const Eigen::Index count = samples.t.size();
  const CycleWeights w = cycle_weights(samples);
  JointVector mean_square = JointVector::Zero(n);
  for (Eigen::Index k = 0; k < count; ++k) {
    const JointVector tau = motor_torques(
        model, samples.qd.col(k), samples.qdd.col(k),
        rnea(model, data, samples.q.col(k), samples.qd.col(k), samples.qdd.col(k), payload));
    for (int j = 0; j < n; ++j) {
      if (!limits.checked(j)) continue;
      mean_square(j) += w.samples(k) * tau(j) * tau(j);
      const double ratio = utilization_ratio(tau(j), limits.peak(j, samples.qd(j, k)));
      if (ratio > peak.ratio) peak = {ratio, j, static_cast<std::size_t>(k), false};
    }
  }
  if (w.rest > 0.0) {
    const JointVector rest = JointVector::Zero(n);
    const JointVector hold = motor_torques(
        model, rest, rest, rnea(model, data, samples.q.col(count - 1), rest, rest, payload));
    mean_square += w.rest * hold.cwiseAbs2();
  }
  for (int j = 0; j < n; ++j)
    if (limits.has_rms(j)) {
      const double ratio = std::sqrt(mean_square(j)) / limits.rms(j);
      if (ratio > peak.ratio) peak = {ratio, j, 0, true};
    }
  return peak;
}

void require_unloaded_arm_holds(const DynamicsModel& model, DynamicsData& data,
                                const TrajectorySamples& samples, const TorqueLimits& limits) {
  const PeakUtilization zero = peak_utilization(model, data, samples, nullptr, limits);
  if (zero.ratio > 1.0)
    throw NoAnswerError("the arm cannot hold even zero payload: " + limits.joint_label(zero.joint) +
                        " reaches " + std::to_string(zero.ratio * 100.0) +
                        " % of its limit at t = " +
                        std::to_string(samples.t(static_cast<Eigen::Index>(zero.sample))) + " s");
}

}  // namespace armcap
