// The exact payload limit from the affine decomposition τ = τ₀ + m·τ₁, and the direct check
// every other method judges a payload by.

#include <algorithm>
#include <cmath>
#include <deque>
#include <new>
#include <sstream>

#include "armcap/capacity/payload_exact.hpp"

#include "armcap/capacity/payload_thermal.hpp"
#include "armcap/core/error.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/model/thermal_cycle.hpp"
#include "dynamics/detail.hpp"

namespace armcap {

namespace {

constexpr double kAtLimit = kPayloadAtLimit;
// gearbox_lower_bounds' mark for a sample already at its limit unloaded (within kAtLimit).
constexpr double kAtLimitUnloaded = -1.0;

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

// The mean square over the cycle of joint j's servo torque with payload m + Δ, each sample's
// torque taken on its second-order expansion at m, τ + σ·Δ + κ·Δ²/2 (σ, κ the torque's first
// and second derivatives in m): c + 2b·Δ + a·Δ² + d·Δ³ + e·Δ⁴, c the mean square at m itself.
// On a budget piece the expansion is the torque itself (BAM's squares make it a parabola in m),
// except for an m6 sample whose balance is a quadratic in τm (the load driving the motor).
struct MeanSquare {
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0, e = 0.0;
  double at(double x) const { return c + x * (2.0 * b + x * (a + x * (d + x * e))); }
  double rate(double x) const { return 2.0 * b + x * (2.0 * a + x * (3.0 * d + x * 4.0 * e)); }
  /// One sample's servo torque t (weight `weight` in the cycle, payload torque t1 per kg).
  void add(double weight, const MotorTorque& t, double t1) {
    const double slope = t.slope * t1, bend = t.curvature * t1 * t1;  // dτm/dm, d²τm/dm²
    a += weight * (slope * slope + t.torque * bend);
    b += weight * t.torque * slope;
    c += weight * t.torque * t.torque;
    d += weight * slope * bend;
    e += weight * 0.25 * bend * bend;
  }
};
// The samples a pass over a joint's cycle visits: every `stride`-th, weighted by `weights`, and
// the rest.
struct SampleGrid {
  Eigen::Index stride = 1;
  const Eigen::VectorXd& weights;  // of samples 0, stride, 2·stride, ...
  double rest = 0.0;
};
// The weights of every stride-th sample, each standing for the samples nearest it: their
// weights' sum.
Eigen::VectorXd coarse_weights(const CycleWeights& w, Eigen::Index stride) {
  const Eigen::Index count = w.samples.size();
  Eigen::VectorXd coarse((count + stride - 1) / stride);
  for (Eigen::Index i = 0; i < coarse.size(); ++i) {
    const Eigen::Index from = std::max<Eigen::Index>(0, i * stride - stride / 2);
    const Eigen::Index to = i + 1 < coarse.size() ? (i + 1) * stride - stride / 2 : count;
    coarse(i) = w.samples.segment(from, to - from).sum();
  }
  return coarse;
}

// The expansion at payload m over the grid. `solved` holds each grid sample's servo torque at
// the last payload tried, if any (and then the hold's), each replaced by its answer at m. A
// sample's balance starts on the sides of the one before it at m (a step in m moves many samples
// across a side, a step in time few); the first, and the hold, on their own at the last payload.
MeanSquare gearbox_mean_square(const PayloadTorques& torques, const SampleGrid& grid, int j,
                               double m, std::vector<MotorTorque>& solved) {
  MeanSquare ms;
  const GearboxFriction& f = *torques.gearbox[static_cast<std::size_t>(j)];
  const auto& motions = torques.motions[static_cast<std::size_t>(j)];
  // servo_torque's balance with the joint's friction and motions looked up once. Built in place,
  // not assigned: an assignment copies the answer through the stack, where the copy's 16-byte
  // loads of the callee's 8-byte stores wait for them to reach memory.
  const auto solve = [&](Eigen::Index i, const MotorTorque& near) {
    const Eigen::Index k = i * grid.stride;
    MotorTorque& t = solved[static_cast<std::size_t>(i)];
    ::new (&t) MotorTorque(motor_torque(f, motions[static_cast<std::size_t>(k)],
                                        torques.tau0(j, k) + m * torques.tau1(j, k), &near));
    ms.add(grid.weights(i), t, torques.tau1(j, k));
  };
  if (grid.weights.size() > 0) solve(0, MotorTorque(solved[0]));  // a copy: it is rebuilt
  for (Eigen::Index i = 1; i < grid.weights.size(); ++i)
    solve(i, solved[static_cast<std::size_t>(i) - 1]);
  if (grid.rest > 0.0) {
    MotorTorque& t = solved.back();
    t = torques.servo_hold(j, m, &t);
    ms.add(grid.rest, t, torques.hold1(j));
  }
  return ms;
}

// The step Δ to where the expanded mean square first reaches R2: Newton's method on the quartic
// from the root of its quadratic part; inf where that part has none.
double step_to_rating(const MeanSquare& ms, double R2) {
  const double disc = ms.b * ms.b - ms.a * (ms.c - R2);
  if (!(ms.a > 0.0 && disc >= 0.0)) return std::numeric_limits<double>::infinity();
  double x = (-ms.b + std::sqrt(disc)) / ms.a;
  for (int i = 0; i < 50; ++i) {
    const double rate = ms.rate(x);
    if (!(rate > 0.0)) break;
    const double dx = (ms.at(x) - R2) / rate;
    x -= dx;
    if (std::abs(dx) <= 1e-16 * std::abs(x)) break;
  }
  return x;
}

// The first payload at which joint j's mean square servo torque over the grid reaches R2, below
// R2 unloaded, from payload m. Newton's method on the cycle: every sample's servo torque is a
// polynomial of degree at most two in m on its budget piece (affine for m1-m5), so the
// expansions' mean square is the true one until a sample changes piece (or is one of m6's
// load-driven ones), and its first crossing is the next m: exact once no sample does. A step that
// leaves the bracket of payloads known below and above R2 is replaced by bisection. It stops at a
// step below `settle` of the payload.
double gearbox_continuous_bound(const PayloadTorques& torques, const SampleGrid& grid, int j,
                                double R2, double m, double settle) {
  constexpr double kHeaviest = 1e7;  // kg: beyond it, no limit
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<MotorTorque> solved(static_cast<std::size_t>(grid.weights.size()) + 1);
  MeanSquare at = gearbox_mean_square(torques, grid, j, m, solved);
  double lo = 0.0, hi = kInf;
  for (int step = 0; step < 200; ++step) {
    (at.c <= R2 ? lo : hi) = m;
    double next = m + step_to_rating(at, R2);
    if (!(next > lo && next < hi)) next = std::isfinite(hi) ? 0.5 * (lo + hi) : 2.0 * lo + 1e-6;
    if (next > kHeaviest) return kInf;
    if (std::abs(next - m) <= settle * next || (std::isfinite(hi) && hi - lo <= 1e-15 * hi))
      return next;
    m = next;
    at = gearbox_mean_square(torques, grid, j, m, solved);
  }
  return m;
}

// A bound on joint j's mean square servo torque over the cycle at every payload up to m, a
// quartic in m: every sample's motor_torque_bound (which only grows with the payload), squared.
// Summed once, it bounds the joint at any payload the others reach.
struct MeanSquareBound {
  double c0 = 0.0, c1 = 0.0, c2 = 0.0, c3 = 0.0, c4 = 0.0;
  double at(double m) const {
    if (!std::isfinite(m)) return m;
    return c0 + m * (c1 + m * (c2 + m * (c3 + m * c4)));
  }
  /// The payload where the bound reaches R2, which the joint's mean square reaches no sooner
  /// (to rounding): 0 where the bound is past R2 unloaded. Newton's method from zero: on a
  /// convex increasing polynomial (every coefficient is ≥ 0) its first step lands past the root,
  /// and it descends to it from there.
  double payload_at(double R2) const {
    if (!(at(0.0) < R2)) return 0.0;
    double m = 0.0;
    for (int i = 0; i < 100; ++i) {
      const double rate = c1 + m * (2.0 * c2 + m * (3.0 * c3 + m * 4.0 * c4));
      if (!(rate > 0.0)) break;
      const double step = (at(m) - R2) / rate;
      m -= step;
      if (std::abs(step) <= 1e-12 * m) break;
    }
    return m;
  }
  void add(double weight, const MotorTorqueBound& u) {
    c0 += weight * u.u0 * u.u0;
    c1 += weight * 2.0 * u.u0 * u.u1;
    c2 += weight * (u.u1 * u.u1 + 2.0 * u.u0 * u.u2);
    c3 += weight * 2.0 * u.u1 * u.u2;
    c4 += weight * u.u2 * u.u2;
  }
};
MeanSquareBound mean_square_bound(const PayloadTorques& torques, const CycleWeights& w, int j) {
  const GearboxFriction& f = *torques.gearbox[static_cast<std::size_t>(j)];
  const auto& bounds = torques.bounds[static_cast<std::size_t>(j)];
  MeanSquareBound sum;
  const auto add = [&](double weight, const MotorTorqueBound& u) {
    if (std::isfinite(u.u0)) return sum.add(weight, u);
    sum = {std::numeric_limits<double>::infinity(), 0.0, 0.0, 0.0, 0.0};
  };
  for (Eigen::Index k = 0; k < w.samples.size() && std::isfinite(sum.c0); ++k)
    add(w.samples(k), bounds[static_cast<std::size_t>(k)]);
  if (w.rest > 0.0 && std::isfinite(sum.c0))
    add(w.rest, motor_torque_bound(f, gearbox_motion(f, 0.0, 0.0, 0.0), torques.hold0(j),
                                   torques.hold1(j)));
  return sum;
}

// A gearbox joint's squared continuous rating, its limit without the friction, and the bound on
// its mean square, while it waits for its passes.
struct GearboxRating {
  int joint = 0;
  double R2 = 0.0, frictionless = 0.0;
  MeanSquareBound bound;
};

// A sample beyond its peak limit unloaded, which the payload brings back within it (its torque
// pushed the other way: a payload whose weight helps the motion): the payloads from `lowest`,
// where it comes within the limit, to `highest`, where it leaves on the other side.
struct RecoveringSample {
  int joint = 0;
  Eigen::Index sample = 0;
  double lowest = 0.0, highest = 0.0;
};

// The payloads at which |τm(m)| ≤ L on a sample where it is not at m = 0 and τm moves towards
// zero with m (BAM's τm rises with τj): by bisection on the balance itself, as few samples are
// (a motion timed to its limits for a payload whose weight helps it has some).
RecoveringSample recover_by_payload(const PayloadTorques& torques, int j, Eigen::Index k,
                                    double L) {
  const auto within = [&](double m) { return std::abs(torques.servo_torque(j, k, m).torque) <= L; };
  const auto beyond_side = [&](double m) {  // past the limit on the side the payload pushes to
    return torques.servo_torque(j, k, m).torque * std::copysign(1.0, torques.tau1(j, k)) > L;
  };
  RecoveringSample r{j, k, 0.0, std::numeric_limits<double>::infinity()};
  // The first payload within the limit: the frictionless one is a start, doubled until it holds.
  double hi = std::max(1e-9, (std::abs(torques.tau0(j, k)) - L) / std::abs(torques.tau1(j, k)));
  while (!within(hi) && !beyond_side(hi) && hi < 1e7) hi *= 2.0;
  if (!within(hi)) {  // jumped over the band, or none within 10⁷ kg: no payload holds
    r.lowest = r.highest = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  double lo = 0.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i)
    (within(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
  r.lowest = hi;
  // The last payload within it, beyond which the torque leaves on the other side.
  double top = 2.0 * hi;
  while (!beyond_side(top) && top < 1e7) top *= 2.0;
  if (!beyond_side(top)) return r;
  lo = hi;
  for (int i = 0; i < 200 && top - lo > 1e-15 * top; ++i)
    (beyond_side(0.5 * (lo + top)) ? top : lo) = 0.5 * (lo + top);
  r.highest = lo;
  return r;
}

// Gearbox joint j's peak-limit lower bounds (payload_at_motor_limit_lower_bound) at every sample
// into row j of `lower` (inf where the payload is not felt, or where the sample is beyond its
// limit unloaded and the payload brings it back: `recovering`, with its payloads); returns the
// payload at the least of them, the balance solved there.
double gearbox_lower_bounds(const PayloadTorques& torques, const TrajectorySamples& samples,
                            const TorqueLimits& limits, int j, Eigen::MatrixXd& lower,
                            std::vector<RecoveringSample>& recovering) {
  const Eigen::Index count = samples.t.size();
  if (lower.size() == 0)
    lower.setConstant(limits.dof(), count, std::numeric_limits<double>::infinity());
  const GearboxFriction& f = *torques.gearbox[static_cast<std::size_t>(j)];
  const auto& motions = torques.motions[static_cast<std::size_t>(j)];
  Eigen::Index least = -1;
  for (Eigen::Index k = 0; k < count; ++k) {
    const double L = limits.peak(j, samples.qd(j, k));
    const GearboxMotion& motion = motions[static_cast<std::size_t>(k)];
    const double t0 = torques.tau0(j, k), t1 = torques.tau1(j, k);
    // The balance unloaded is solved only where the bound on it does not settle the check.
    if (!(torques.bounds[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)].u0 <= L)) {
      const double unloaded = motor_torque(f, motion, t0).torque;
      if (std::abs(unloaded) > L * (1.0 + kAtLimit)) {
        if (!payload_felt(t1, L) || unloaded * t1 > 0.0)
          throw NoAnswerError(
              cannot_hold(limits, j, samples.t(k), samples.qd(j, k), std::abs(unloaded), L));
        recovering.push_back(recover_by_payload(torques, j, k, L));
        continue;
      }
      // At the limit already, within kAtLimit (a motion timed to it): no payload, which the scan
      // takes from the mark kAtLimitUnloaded.
      if (std::abs(unloaded) > L) {
        lower(j, k) = kAtLimitUnloaded;
        least = k;
        continue;
      }
    }
    if (!payload_felt(t1, L)) continue;
    lower(j, k) = payload_at_motor_limit_lower_bound(f, motion, t0, t1, L);
    if (least < 0 || lower(j, k) < lower(j, least)) least = k;
  }
  if (least < 0) return std::numeric_limits<double>::infinity();
  if (lower(j, least) == kAtLimitUnloaded) return 0.0;
  return payload_at_motor_limit(f, motions[static_cast<std::size_t>(least)], torques.tau0(j, least),
                                torques.tau1(j, least), limits.peak(j, samples.qd(j, least)));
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
  out.motions.resize(static_cast<std::size_t>(n));
  out.bounds.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const auto& f = k.gearbox[static_cast<std::size_t>(j)];
    auto& motion = out.motions[static_cast<std::size_t>(j)];
    auto& bound = out.bounds[static_cast<std::size_t>(j)];
    if (!f) {
      motion.clear();
      bound.clear();
      continue;
    }
    // Resized, not cleared: a second call on the same samples writes each once.
    gearbox_motions(*f, k.body(j).reflected_inertia, samples.qd.row(j), samples.qdd.row(j), motion);
    bound.resize(static_cast<std::size_t>(count));
    // Built in place, not assigned (as in gearbox_mean_square).
    for (Eigen::Index i = 0; i < count; ++i) {
      const auto at = static_cast<std::size_t>(i);
      ::new (&bound[at])
          MotorTorqueBound(motor_torque_bound(*f, motion[at], out.tau0(j, i), out.tau1(j, i)));
    }
  }
}

MotorTorque PayloadTorques::servo_torque(int j, Eigen::Index k, double m,
                                         const MotorTorque* near) const {
  const double tau = tau0(j, k) + m * tau1(j, k);
  const auto& f = gearbox[static_cast<std::size_t>(j)];
  if (!f) return MotorTorque::ideal(tau);
  return motor_torque(*f, motions[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)], tau,
                      near);
}

MotorTorque PayloadTorques::servo_hold(int j, double m, const MotorTorque* near) const {
  const double tau = hold0(j) + m * hold1(j);
  const auto& f = gearbox[static_cast<std::size_t>(j)];
  if (!f) return MotorTorque::ideal(tau);
  return motor_torque(*f, gearbox_motion(*f, 0.0, 0.0, 0.0), tau, near);
}

PayloadLimit exact_peak_limit(const PayloadTorques& torques, const TrajectorySamples& samples,
                              const TorqueLimits& limits) {
  PayloadLimit best;
  best.reason = kUnfeltReason;
  const Eigen::Index count = samples.t.size();
  // The least bound, the first sample's among equals in joint order, whatever the order the
  // bounds are found in.
  const auto take = [&](double bound, int j, Eigen::Index k) {
    if (bound < best.payload_kg || (bound == best.payload_kg && j < best.joint)) {
      const PayloadLimit::Least least = best.least;
      best = {bound, j, static_cast<std::size_t>(k), samples.t(k), false, "", false};
      best.least = least;
    }
  };
  // Samples beyond their limit unloaded that a payload brings back (its weight helping the
  // motion: a motion timed to its limits for a payload has them): the payloads that hold are
  // then an interval, from the largest of their lowest payloads.
  std::vector<RecoveringSample> recovering;
  const auto recover = [&](const RecoveringSample& r) {
    if (std::isnan(r.lowest))
      throw NoAnswerError(cannot_hold(limits, r.joint, samples.t(r.sample),
                                      samples.qd(r.joint, r.sample),
                                      std::abs(torques.tau0(r.joint, r.sample)),
                                      limits.peak(r.joint, samples.qd(r.joint, r.sample))));
    take(r.highest, r.joint, r.sample);
    if (r.lowest > best.least.kg)
      best.least = {r.lowest, r.joint, static_cast<std::size_t>(r.sample), samples.t(r.sample)};
  };
  // A gearbox joint's balance is solved only where its answer could be below the best so far:
  // every sample's cheap lower bound first (gearbox_lower_bounds), then the scan, with the
  // payload at each joint's least bound as a cap (the scan alone picks the answer and its
  // sample, as without the cap: the sample that sets the minimum has its bound below it).
  Eigen::MatrixXd lower;
  double cap = std::numeric_limits<double>::infinity();
  for (int j = 0; j < limits.dof(); ++j) {
    if (!limits.checked(j)) continue;
    if (torques.gearbox[static_cast<std::size_t>(j)]) {
      cap = std::min(cap, gearbox_lower_bounds(torques, samples, limits, j, lower, recovering));
      continue;
    }
    for (Eigen::Index k = 0; k < count; ++k) {
      const double L = limits.peak(j, samples.qd(j, k));
      const double t0 = torques.tau0(j, k), t1 = torques.tau1(j, k);
      const bool felt = payload_felt(t1, L);
      if (std::abs(t0) > L * (1.0 + kAtLimit)) {
        if (!felt || t0 * t1 > 0.0)
          throw NoAnswerError(
              cannot_hold(limits, j, samples.t(k), samples.qd(j, k), std::abs(t0), L));
        // |t0 + m·t1| = L from outside, and on the payload's side.
        recovering.push_back({j, k, (std::abs(t0) - L) / std::abs(t1), payload_bound(t0, t1, L)});
        continue;
      }
      if (!felt) continue;
      // Within kAtLimit above the limit unloaded (a motion timed to the limit): no payload.
      const double bound = payload_bound(t0, t1, L);
      take(std::abs(t0) > L ? std::max(bound, 0.0) : bound, j, k);
    }
  }
  for (const RecoveringSample& r : recovering) recover(r);
  for (int j = 0; j < limits.dof(); ++j) {
    const auto& gearbox = torques.gearbox[static_cast<std::size_t>(j)];
    if (!limits.checked(j) || !gearbox) continue;
    for (Eigen::Index k = 0; k < count; ++k) {
      if (!(lower(j, k) < std::min(best.payload_kg, cap))) continue;
      if (lower(j, k) == kAtLimitUnloaded) {
        take(0.0, j, k);
        continue;
      }
      take(payload_at_motor_limit(
               *gearbox, torques.motions[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)],
               torques.tau0(j, k), torques.tau1(j, k), limits.peak(j, samples.qd(j, k))),
           j, k);
    }
  }
  // The interval is empty (within kAtLimit of the least payload, the rounding of a motion timed
  // to its limits): no payload holds.
  if (best.least.kg > best.payload_kg * (1.0 + kAtLimit) + kAtLimit) {
    std::ostringstream msg;
    msg.precision(6);
    msg << "no payload is within the peak limits along the motion: "
        << limits.joint_label(best.least.joint) << " needs at least " << best.least.kg
        << " kg (at t = " << best.least.time << " s; less is beyond its limit), "
        << limits.joint_label(best.joint) << " allows at most " << best.payload_kg
        << " kg (at t = " << best.time << " s); time the motion with armcap timing";
    throw NoAnswerError(msg.str());
  }
  return best;
}

PayloadLimit exact_continuous_limit(const PayloadTorques& torques, const TrajectorySamples& samples,
                                    const TorqueLimits& limits) {
  PayloadLimit best;
  best.rms = true;
  best.reason = kUnfeltReason;
  bool rated = false;
  // The least bound, the first joint's among equals (as in joint order, whatever the order the
  // bounds are found in).
  const auto take = [&](double bound, int j, bool thermal) {
    if (bound < best.payload_kg || (bound == best.payload_kg && j < best.joint))
      best = {bound, j, 0, 0.0, true, "", false, thermal};
  };
  // Gearbox joints' Newton passes wait until every other joint is known (GearboxRating).
  std::vector<GearboxRating> gearbox_joints;
  // mean over the cycle of (t0 + m t1)² = a m² + 2 b m + c ≤ R²: the larger root.
  const CycleWeights w = cycle_weights(samples);
  for (int j = 0; j < limits.dof(); ++j) {
    if (const auto& heat = limits.heat(j)) {
      rated = true;
      const double bound = thermal_payload_bound(torques, samples, j, *heat, limits.ambient(),
                                                 limits.continuous_factor());
      if (std::isnan(bound)) {
        std::ostringstream why;
        why.precision(4);
        why << "even unloaded, " << limits.joint_label(j) << "'s winding settles at "
            << steady_state_peak(torques, samples, j, *heat, limits.ambient(), 0.0,
                                 limits.continuous_factor())
            << " °C on the repeated cycle, above its limit of " << heat->network.limit << " °C";
        if (limits.has_rms(j))
          throw NoAnswerError("the arm cannot hold even zero payload: " + why.str());
        return {std::numeric_limits<double>::quiet_NaN(), j, 0, 0.0, true, why.str(), false, true};
      }
      take(bound, j, true);
      continue;
    }
    if (!limits.checked(j) || !limits.has_rating(j)) continue;
    rated = true;
    const Eigen::ArrayXd t0 = torques.tau0.row(j).transpose().array();
    const Eigen::ArrayXd t1 = torques.tau1.row(j).transpose().array();
    const double h0 = torques.hold0(j), h1 = torques.hold1(j);
    const double a = w.mean((t1 * t1).matrix(), h1 * h1), b = w.mean((t0 * t1).matrix(), h0 * h1);
    double c = w.mean((t0 * t0).matrix(), h0 * h0);
    const double R = limits.rms(j), R2 = R * R;
    const bool gearbox = torques.gearbox[static_cast<std::size_t>(j)].has_value();
    // Without the friction, the larger root (NaN where the arm is past its rating unloaded).
    const double frictionless = (-b + std::sqrt(b * b - a * (c - R2))) / a;
    MeanSquareBound bound;
    if (gearbox) {
      // The unloaded balances are solved only where the bound on their mean square does not
      // keep it under the rating.
      bound = mean_square_bound(torques, w, j);
      c = bound.at(0.0);
      if (c > R2) {
        std::vector<MotorTorque> solved(static_cast<std::size_t>(w.samples.size()) + 1);
        c = gearbox_mean_square(torques, {1, w.samples, w.rest}, j, 0.0, solved).c;
      }
    }
    if (c > R2) {
      std::ostringstream why;
      why.precision(6);
      why << "even unloaded, " << limits.joint_label(j) << " needs an RMS of " << std::sqrt(c)
          << " N·m over the cycle, above its continuous rating of " << R << " N·m";
      if (limits.has_rms(j))
        throw NoAnswerError("the arm cannot hold even zero payload: " + why.str());
      return {std::numeric_limits<double>::quiet_NaN(), j, 0, 0.0, true, why.str(), false};
    }
    if (!payload_felt(std::sqrt(a), R)) continue;  // the RMS of τ₁ per kg
    if (gearbox)
      gearbox_joints.push_back({j, R2, std::isnan(frictionless) ? 0.0 : frictionless, bound});
    else
      take(frictionless, j, false);
  }
  // Each gearbox joint's passes run only where its limit could be below the best so far: the
  // likeliest lowest first (as without the friction), each skipped where the bound on its servo
  // torques keeps its mean square below the rating up to the best.
  std::sort(gearbox_joints.begin(), gearbox_joints.end(),
            [](const GearboxRating& x, const GearboxRating& y) {
              return x.frictionless < y.frictionless;
            });
  for (const GearboxRating& g : gearbox_joints) {
    if (g.bound.at(best.payload_kg) < g.R2) continue;
    // Newton's method starts where the bound reaches the rating (below the answer) and, where
    // the samples are 1,600 or more, first runs on every 16th: their answer is near enough the
    // whole cycle's that the cycle's first step from it lands within rounding of its crossing,
    // and a second pass confirms it (two passes of the cycle, not three from the bound's root).
    double start = g.bound.payload_at(g.R2);
    if (samples.t.size() >= 1600) {
      const Eigen::VectorXd coarse = coarse_weights(w, 16);
      const double answer =
          gearbox_continuous_bound(torques, {16, coarse, w.rest}, g.joint, g.R2, start, 1e-5);
      if (std::isfinite(answer)) start = answer;
    }
    // Newton's error after a step is of the order of the step squared: below 1e-9 of the
    // payload, the step lands within rounding of the crossing.
    take(gearbox_continuous_bound(torques, {1, w.samples, w.rest}, g.joint, g.R2, start, 1e-9),
         g.joint, false);
  }
  if (!rated) best.reason = kUnratedReason;
  return best;
}

PayloadLimit exact_overload_limit(const PayloadTorques& torques, const TrajectorySamples& samples,
                                  const TorqueLimits& limits) {
  PayloadLimit best;
  best.overload = true;
  best.reason = kUnfeltReason;
  const std::size_t count = static_cast<std::size_t>(samples.t.size());
  const bool rest = samples.rest > 0.0;
  // The samples, and the rest as one more point at its end (its torque is the hold's).
  std::vector<double> times(count + (rest ? 1 : 0)), over(times.size());
  for (std::size_t k = 0; k < count; ++k) times[k] = samples.t(static_cast<Eigen::Index>(k));
  if (rest) times[count] = times[count - 1] + samples.rest;
  for (int j = 0; j < limits.dof(); ++j) {
    const auto protection = limits.overload(j);
    if (!protection) continue;
    const auto& gearbox = torques.gearbox[static_cast<std::size_t>(j)];
    // The payload from which each point's servo torque is above the threshold.
    const auto passes = [&](double t0, double t1, const MotorTorque& unloaded,
                            const GearboxMotion* motion) {
      if (std::abs(unloaded.torque) > protection->threshold) return 0.0;
      if (!payload_felt(t1, protection->threshold)) return std::numeric_limits<double>::infinity();
      return gearbox ? payload_at_motor_limit(*gearbox, *motion, t0, t1, protection->threshold)
                     : payload_bound(t0, t1, protection->threshold);
    };
    MotorTorque unloaded;  // each instant's balance started on the sides of the one before
    for (std::size_t k = 0; k < count; ++k) {
      const auto i = static_cast<Eigen::Index>(k);
      unloaded = torques.servo_torque(j, i, 0.0, k > 0 ? &unloaded : nullptr);
      over[k] = passes(torques.tau0(j, i), torques.tau1(j, i), unloaded,
                       gearbox ? &torques.motions[static_cast<std::size_t>(j)][k] : nullptr);
    }
    if (rest) {
      // Still, as servo_hold has it: the Stribeck coefficient at zero speed, not zero.
      const GearboxMotion still =
          gearbox ? gearbox_motion(*gearbox, 0.0, 0.0, 0.0) : GearboxMotion{};
      over[count] = passes(torques.hold0(j), torques.hold1(j), torques.servo_hold(j, 0.0),
                           gearbox ? &still : nullptr);
    }
    // Every stretch [k, l] lasting the protection time trips it at its largest `over`; the
    // answer is the least of those (the stretches by two pointers, their maxima by a deque).
    std::deque<std::size_t> window;  // indices of decreasing `over`
    std::size_t l = 0, pushed = 0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      l = std::max(l, k);
      while (l < times.size() && times[l] - times[k] < protection->time) ++l;
      if (l == times.size()) break;
      for (; pushed <= l; ++pushed) {
        while (!window.empty() && over[window.back()] <= over[pushed]) window.pop_back();
        window.push_back(pushed);
      }
      while (window.front() < k) window.pop_front();
      const std::size_t at = window.front();
      if (!(over[at] < best.payload_kg)) continue;
      const std::size_t sample = std::min(at, count - 1);
      best = {over[at], j, sample, samples.t(static_cast<Eigen::Index>(sample)), false, "", true};
    }
  }
  if (best.joint >= 0 && best.payload_kg <= 0.0) {
    std::ostringstream why;
    why.precision(6);
    why << "the arm cannot hold even zero payload: " << limits.joint_label(best.joint)
        << "'s servo stays above its overload threshold of "
        << limits.overload(best.joint)->threshold << " N·m for its protection time of "
        << limits.overload(best.joint)->time << " s, up to t = " << best.time << " s";
    throw NoAnswerError(why.str());
  }
  return best;
}

const PayloadLimit& PayloadLimits::governing() const {
  const PayloadLimit* best = &peak;
  if (overload_checked && overload.payload_kg < best->payload_kg) best = &overload;
  if (continuous_checked && continuous.payload_kg < best->payload_kg) best = &continuous;
  return *best;
}

namespace {

// The limits side by side; the continuous one only where the task checks it, when `all` is
// false (it cannot govern otherwise, and a servo's heat makes it the costliest).
PayloadLimits exact_limits(const PayloadTorques& torques, const TrajectorySamples& samples,
                           const TorqueLimits& limits, bool all) {
  bool overload = false;
  for (int j = 0; j < limits.dof(); ++j) overload = overload || limits.overload(j).has_value();
  PayloadLimits out{
      exact_peak_limit(torques, samples, limits), {}, limits.checks_rms(), {}, overload};
  if (all || out.continuous_checked)
    out.continuous = exact_continuous_limit(torques, samples, limits);
  if (overload) out.overload = exact_overload_limit(torques, samples, limits);
  return out;
}

}  // namespace

PayloadLimits exact_payload_limits(const PayloadTorques& torques, const TrajectorySamples& samples,
                                   const TorqueLimits& limits) {
  return exact_limits(torques, samples, limits, true);
}

PayloadLimit exact_payload_limit(const PayloadTorques& torques, const TrajectorySamples& samples,
                                 const TorqueLimits& limits) {
  return exact_limits(torques, samples, limits, false).governing();
}

Eigen::MatrixXd torque_utilization(const PayloadTorques& torques, const TrajectorySamples& samples,
                                   const TorqueLimits& limits, double payload_kg) {
  Eigen::MatrixXd u(torques.tau0.rows(), torques.tau0.cols());
  for (Eigen::Index j = 0; j < u.rows(); ++j)
    for (Eigen::Index k = 0; k < u.cols(); ++k) {
      u(j, k) = utilization_ratio(torques.servo_torque(static_cast<int>(j), k, payload_kg).torque,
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
  Eigen::MatrixXd torque(n, count);  // the servos' motor torques, for the heat
  for (Eigen::Index k = 0; k < count; ++k) {
    const JointVector heading = sample_headings(samples.qd, k);
    torque.col(k) = motor_torques(
        model, samples.qd.col(k), samples.qdd.col(k),
        rnea(model, data, samples.q.col(k), samples.qd.col(k), samples.qdd.col(k), payload),
        nullptr, &heading);
    for (int j = 0; j < n; ++j) {
      if (!limits.checked(j)) continue;
      const double tau = torque(j, k);
      mean_square(j) += w.samples(k) * tau * tau;
      const double ratio = utilization_ratio(tau, limits.peak(j, samples.qd(j, k)));
      if (ratio > peak.ratio) peak = {ratio, j, static_cast<std::size_t>(k), false};
    }
  }
  const JointVector rest = JointVector::Zero(n);
  const JointVector hold =
      samples.rest > 0.0
          ? motor_torques(model, rest, rest,
                          rnea(model, data, samples.q.col(count - 1), rest, rest, payload))
          : rest;
  mean_square += w.rest * hold.cwiseAbs2();
  for (int j = 0; j < n; ++j) {
    if (!limits.has_rms(j)) continue;
    // A servo with a heat network is judged by its heat, as the exact continuous limit and size
    // judge it: the cycle repeated without end, the torques times the continuous factor.
    double ratio = std::sqrt(mean_square(j)) / limits.rms(j);
    if (const auto& heat = limits.heat(j)) {
      const double peak = repeated_cycle_peak(
          heat->network, limits.ambient(), heat->motor, samples.t, samples.qd.row(j).transpose(),
          torque.row(j).transpose(), samples.rest, hold(j), limits.continuous_factor());
      ratio = heat_utilization(heat->network, limits.ambient(), peak);
    }
    if (ratio > peak.ratio) peak = {ratio, j, 0, true};
  }
  return peak;
}

void require_unloaded_arm_holds(const DynamicsModel& model, DynamicsData& data,
                                const TrajectorySamples& samples, const TorqueLimits& limits) {
  const PeakUtilization zero = peak_utilization(model, data, samples, nullptr, limits);
  if (zero.ratio > 1.0 + kAtLimit)
    throw NoAnswerError("the arm cannot hold even zero payload: " + limits.joint_label(zero.joint) +
                        " reaches " + std::to_string(zero.ratio * 100.0) +
                        " % of its limit at t = " +
                        std::to_string(samples.t(static_cast<Eigen::Index>(zero.sample))) + " s");
}

}  // namespace armcap
