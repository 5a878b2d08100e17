#include "armcap/trajectory/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/model/joint_limits.hpp"
#include "trajectory/detail.hpp"

namespace armcap {

namespace {

// A rest-to-rest profile is q0 + Δq·f(s), s = t / T: f and its first two derivatives in s.
struct Shape {
  double f, df, ddf;
};
Shape cubic_shape(double s) {
  return {s * s * (3 - 2 * s), 6 * s * (1 - s), 6 - 12 * s};
}
Shape quintic_shape(double s) {
  const double s2 = s * s;
  return {s2 * s * (10 - 15 * s + 6 * s2), 30 * s2 * (1 - 2 * s + s2),
          60 * s * (1 - 3 * s + 2 * s2)};
}

ProfilePoint scale_shape(double q0, double q1, double inv_T, const Shape& shape) {
  const double d = q1 - q0;
  return {q0 + d * shape.f, d * shape.df * inv_T, d * shape.ddf * inv_T * inv_T};
}

}  // namespace

ProfilePoint cubic_profile(double q0, double q1, double T, double t) {
  return scale_shape(q0, q1, 1.0 / T, cubic_shape(std::clamp(t / T, 0.0, 1.0)));
}

ProfilePoint quintic_profile(double q0, double q1, double T, double t) {
  return scale_shape(q0, q1, 1.0 / T, quintic_shape(std::clamp(t / T, 0.0, 1.0)));
}

namespace {

// Σ c_i τ^i and its first two derivatives, by Horner's rule.
ProfilePoint polynomial(const double* c, int degree, double tau) {
  double q = 0.0, qd = 0.0, qdd = 0.0;
  for (int i = degree; i >= 0; --i) {
    qdd = qdd * tau + 2.0 * qd;
    qd = qd * tau + q;
    q = q * tau + c[i];
  }
  return {q, qd, qdd};
}

}  // namespace

ProfilePoint cubic_profile(double q0, double q1, double T, double t, const SegmentBoundary& b) {
  const double d = q1 - q0, tau = std::clamp(t, 0.0, T);
  const double c[] = {q0, b.v0, (3 * d - (2 * b.v0 + b.v1) * T) / (T * T),
                      (-2 * d + (b.v0 + b.v1) * T) / (T * T * T)};
  return polynomial(c, 3, tau);
}

ProfilePoint quintic_profile(double q0, double q1, double T, double t, const SegmentBoundary& b) {
  const double d = q1 - q0, tau = std::clamp(t, 0.0, T), T2 = T * T, T3 = T2 * T;
  const double c[] = {
      q0,
      b.v0,
      0.5 * b.a0,
      (20 * d - (8 * b.v1 + 12 * b.v0) * T - (3 * b.a0 - b.a1) * T2) / (2 * T3),
      (-30 * d + (14 * b.v1 + 16 * b.v0) * T + (3 * b.a0 - 2 * b.a1) * T2) / (2 * T3 * T),
      (12 * d - 6 * (b.v1 + b.v0) * T - (b.a0 - b.a1) * T2) / (2 * T3 * T2)};
  return polynomial(c, 5, tau);
}

ProfilePoint TrapezoidalProfile::at(double t) const {
  const double d = q1 - q0;
  if (d == 0.0 || T <= 0.0) return {q0, 0.0, 0.0};
  const double v = d / (T - tb);  // signed cruise velocity
  const double a = v / tb;        // signed blend acceleration
  t = std::clamp(t, 0.0, T);
  if (t < tb) return {q0 + 0.5 * a * t * t, a * t, a};
  if (t <= T - tb) return {q0 + v * (t - 0.5 * tb), v, 0.0};
  const double r = T - t;
  return {q1 - 0.5 * a * r * r, a * r, -a};
}

TrapezoidalProfile TrapezoidalProfile::over(double q0, double q1, double T) {
  return {q0, q1, T, T / 3.0};
}

TrapezoidalProfile TrapezoidalProfile::fastest(double q0, double q1, double vmax, double amax) {
  // The blend lasts until vmax is reached, or half the move when it never is (triangular).
  const double T = trapezoid_duration(q1 - q0, vmax, amax);
  return {q0, q1, T, std::min(vmax / amax, 0.5 * T)};
}

TrapezoidalProfile TrapezoidalProfile::synchronized(double q0, double q1, double T, double amax) {
  const double d = std::abs(q1 - q0);
  if (d == 0.0) return {q0, q1, T, T / 3.0};
  // d = amax·tb·(T − tb): the smaller root is the blend of the slower profile.
  const double disc = std::max(0.0, T * T - 4 * d / amax);
  return {q0, q1, T, 0.5 * (T - std::sqrt(disc))};
}

namespace {

// Natural cubic spline through (t_k, y_k) with clamped zero end velocities: continuous q, q̇, q̈.
struct ClampedSpline {
  std::vector<double> t, y, m;  // m: second derivatives at the knots

  ClampedSpline(std::vector<double> knots, std::vector<double> values)
      : t(std::move(knots)), y(std::move(values)) {
    const std::size_t n = t.size();
    m.assign(n, 0.0);
    // Tridiagonal system for the knot accelerations with y'(t0) = y'(tn) = 0 (Thomas algorithm).
    std::vector<double> a(n), b(n), c(n), r(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double hl = k > 0 ? t[k] - t[k - 1] : 0.0, hr = k + 1 < n ? t[k + 1] - t[k] : 0.0;
      a[k] = hl / 6;
      b[k] = (hl + hr) / 3;
      c[k] = hr / 6;
      const double sl = k > 0 ? (y[k] - y[k - 1]) / hl : 0.0,
                   sr = k + 1 < n ? (y[k + 1] - y[k]) / hr : 0.0;
      r[k] = sr - sl;
    }
    for (std::size_t k = 1; k < n; ++k) {
      const double w = a[k] / b[k - 1];
      b[k] -= w * c[k - 1];
      r[k] -= w * r[k - 1];
    }
    m[n - 1] = r[n - 1] / b[n - 1];
    for (std::size_t k = n - 1; k-- > 0;) m[k] = (r[k] - c[k] * m[k + 1]) / b[k];
  }

  ProfilePoint at(std::size_t k, double tau) const {  // segment k, local time tau
    const double h = t[k + 1] - t[k], A = (h - tau) / h, B = tau / h;
    return {
        A * y[k] + B * y[k + 1] + ((A * A * A - A) * m[k] + (B * B * B - B) * m[k + 1]) * h * h / 6,
        (y[k + 1] - y[k]) / h + (-(3 * A * A - 1) * m[k] + (3 * B * B - 1) * m[k + 1]) * h / 6,
        A * m[k] + B * m[k + 1]};
  }
};

}  // namespace

namespace detail {

void sample_times(const TrajectorySpec& spec, const std::vector<double>& durations,
                  TrajectorySamples& out) {
  std::vector<double> knots = {0.0};
  for (const double T : durations) knots.push_back(knots.back() + T);
  const std::size_t segments = durations.size();
  const double duration = knots.back();
  // Per segment, or on a fixed step.
  if (spec.dt) {
    const double count = std::floor(duration / *spec.dt + 1e-9);  // within sampling_plan's
    const Eigen::Index steps = static_cast<Eigen::Index>(count);
    const bool tail = duration - static_cast<double>(steps) * *spec.dt > 1e-12;
    out.t.resize(steps + 1 + (tail ? 1 : 0));
    for (Eigen::Index k = 0; k <= steps; ++k) out.t(k) = static_cast<double>(k) * *spec.dt;
    if (tail) out.t(steps + 1) = duration;
  } else {
    const int per = spec.samples_per_segment.value_or(100);
    out.t.resize(static_cast<Eigen::Index>(1 + segments * static_cast<std::size_t>(per - 1)));
    Eigen::Index k = 0;
    for (std::size_t s = 0; s < segments; ++s)
      for (int i = s == 0 ? 0 : 1; i < per; ++i)
        out.t(k++) = knots[s] + durations[s] * i / (per - 1);
  }
}

void check_joint_limits(const Robot& robot, const TrajectorySpec& spec, TrajectorySamples& out) {
  const int n = robot.dof();
  for (Eigen::Index k = 0; k < out.t.size() && !out.first_violation; ++k)
    for (int j = 0; j < n && !out.first_violation; ++j) {
      const JointLimits& l = robot.joint(j).limits;
      const double q = out.q(j, k), v = std::abs(out.qd(j, k));
      if (q < l.lower - 1e-12 || q > l.upper + 1e-12)
        out.first_violation =
            LimitViolation{static_cast<std::size_t>(k),    out.t(k), j, "position", q,
                           q < l.lower ? l.lower : l.upper};
      else if (l.velocity && v > *l.velocity * (1 + 1e-12))
        out.first_violation =
            LimitViolation{static_cast<std::size_t>(k), out.t(k), j, "velocity", v, *l.velocity};
    }
  const auto& v = out.first_violation;
  if (!v || v->what != "position" || spec.allow_outside_limits) return;
  std::string why =
      "the motion leaves the joints' position limits: at t = " + fixed(v->t, 4) + " s";
  for (const OutsideLimits& o :
       joints_outside_limits(robot, out.q.col(static_cast<Eigen::Index>(v->sample))))
    if (o.joint == v->joint) why += ", " + outside_limits_text(robot, o);
  throw InputError("", "/trajectory",
                   why + " (\"allow_outside_limits\": true analyses such a motion anyway)");
}

// A motion whose speed or acceleration is beyond what armcap computes with (docs/file-formats.md,
// "Accepted ranges": 10⁴ rad/s, 10⁷ rad/s²; 10³ m/s, 10⁵ m/s²) has no answer: no servo moves so,
// and the torques, currents and powers of such a motion would be numbers without meaning (10²² A
// from durations of 1 µs). Without a robot every joint is taken as revolute.
void check_rates_in_range(const Robot* robot, const TrajectorySamples& out) {
  for (Eigen::Index j = 0; j < out.qd.rows(); ++j) {
    const bool prismatic = robot && robot->joint(static_cast<int>(j)).type == JointType::Prismatic;
    const auto check = [&](const Eigen::MatrixXd& m, Dimension d, const char* what) {
      Eigen::Index k = 0;
      const double peak = m.row(j).cwiseAbs().maxCoeff(&k);
      const double largest = quantity_range(d).largest;
      if (peak > largest)
        throw NoAnswerError("the motion needs " + std::string(what) + " of " + scientific(peak, 2) +
                            " " + std::string(si_unit(d)) + " at joint " + std::to_string(j + 1) +
                            " (t = " + fixed(out.t(k), 6) + " s), beyond the " +
                            scientific(largest, 0) + " " + std::string(si_unit(d)) +
                            " armcap computes with: no servo moves so; lengthen the durations");
    };
    check(out.qd, prismatic ? Dimension::LinearVelocity : Dimension::AngularVelocity, "a speed");
    check(out.qdd, prismatic ? Dimension::LinearAcceleration : Dimension::AngularAcceleration,
          "an acceleration");
  }
}

void sample_path(const TrajectorySpec& spec, const Robot* robot, double time_scale,
                 TrajectorySamples& out) {
  if (!(time_scale > 0.0) || !std::isfinite(time_scale))
    throw ArgumentError("time_scale", "must be a positive factor");
  out.rest = spec.rest;
  const std::size_t joints = spec.space == TrajectorySpace::Cartesian && robot
                                 ? static_cast<std::size_t>(robot->dof())
                                 : spec.waypoints.front().size();
  const SamplingPlan plan = sampling_plan(spec, time_scale);
  if (plan.duration > kMaxDuration || plan.samples > max_samples(joints)) {
    const std::string what = fixed(plan.duration, 1) + " s and " + std::to_string(plan.samples) +
                             " samples, beyond the limits of " + fixed(kMaxDuration, 0) +
                             " s and " + std::to_string(max_samples(joints)) + " samples for " +
                             std::to_string(joints) + " joints";
    if (time_scale != 1.0) throw ArgumentError("time_scale", "stretches the motion to " + what);
    throw InputError("", "/trajectory", "gives " + what);
  }
  if (spec.space == TrajectorySpace::Cartesian) {
    if (!robot)
      throw InputError("", "/trajectory/space",
                       "a Cartesian path needs the robot, to solve it to joint values");
    detail::sample_cartesian(spec, *robot, time_scale, out);
    return;
  }
  const int n = static_cast<int>(spec.waypoints.front().size());
  if (robot && robot->dof() != n)
    throw InputError("", "/trajectory/waypoints/0",
                     "has " + std::to_string(n) + " values, but robot \"" + robot->name() +
                         "\" has " + std::to_string(robot->dof()) + " joints");
  if (spec.profile == TrajectoryProfile::Blended) {
    detail::sample_blended(spec, robot, time_scale, out);
    return;
  }
  const std::size_t segments = spec.waypoints.size() - 1;
  const auto wp = [&](std::size_t k, int j) {
    return spec.waypoints[k][static_cast<std::size_t>(j)];
  };
  const auto limit = [](const std::vector<double>& v, int j) {
    return v.size() == 1 ? v[0] : v[static_cast<std::size_t>(j)];
  };

  out.durations = scaled_segment_durations(spec, time_scale);
  out.first_violation.reset();
  std::vector<double> knots = {0.0};
  for (const double T : out.durations) knots.push_back(knots.back() + T);
  out.duration = knots.back();

  detail::sample_times(spec, out.durations, out);
  const Eigen::Index N = out.t.size();
  out.q.resize(n, N);
  out.qd.resize(n, N);
  out.qdd.resize(n, N);

  // Given waypoint velocities / accelerations, re-timed with the motion (0 when not given).
  const bool given_boundaries = !spec.velocities.empty() || !spec.accelerations.empty();
  const auto boundary = [](const std::vector<std::vector<double>>& v, std::size_t w, int j,
                           double scale) {
    return v.empty() ? 0.0 : v[w][static_cast<std::size_t>(j)] / scale;
  };
  std::vector<ClampedSpline> splines;
  if (spec.profile == TrajectoryProfile::Spline)
    for (int j = 0; j < n; ++j) {
      std::vector<double> y;
      for (std::size_t k = 0; k <= segments; ++k) y.push_back(wp(k, j));
      splines.emplace_back(knots, y);
    }
  std::size_t s = 0;
  for (Eigen::Index k = 0; k < N; ++k) {
    const double t = out.t(k);
    while (s + 1 < segments && t > knots[s + 1]) ++s;
    const double tau = t - knots[s], T = out.durations[s], inv_T = 1.0 / T;
    // The polynomial shapes are the same for every joint of a segment: evaluated once.
    const double u = std::clamp(tau * inv_T, 0.0, 1.0);
    const Shape shape =
        spec.profile == TrajectoryProfile::Cubic ? cubic_shape(u) : quintic_shape(u);
    for (int j = 0; j < n; ++j) {
      ProfilePoint p{};
      switch (spec.profile) {
        case TrajectoryProfile::Cubic:
        case TrajectoryProfile::Quintic:
          if (given_boundaries) {
            const SegmentBoundary b{
                boundary(spec.velocities, s, j, time_scale),
                boundary(spec.velocities, s + 1, j, time_scale),
                boundary(spec.accelerations, s, j, time_scale * time_scale),
                boundary(spec.accelerations, s + 1, j, time_scale * time_scale)};
            p = spec.profile == TrajectoryProfile::Cubic
                    ? cubic_profile(wp(s, j), wp(s + 1, j), T, tau, b)
                    : quintic_profile(wp(s, j), wp(s + 1, j), T, tau, b);
          } else {
            p = scale_shape(wp(s, j), wp(s + 1, j), inv_T, shape);
          }
          break;
        case TrajectoryProfile::Trapezoidal:
          p = (spec.durations.empty()
                   ? TrapezoidalProfile::synchronized(
                         wp(s, j), wp(s + 1, j), T,
                         limit(spec.max_acceleration, j) / (time_scale * time_scale))
                   : TrapezoidalProfile::over(wp(s, j), wp(s + 1, j), T))
                  .at(tau);
          break;
        case TrajectoryProfile::Spline:
          p = splines[static_cast<std::size_t>(j)].at(s, tau);
          break;
        case TrajectoryProfile::Blended:  // sampled by sample_blended
          break;
      }
      out.q(j, k) = p.q;
      out.qd(j, k) = p.qd;
      out.qdd(j, k) = p.qdd;
    }
  }
  if (robot) detail::check_joint_limits(*robot, spec, out);
}

}  // namespace detail

TrajectorySamples sample_trajectory(const TrajectorySpec& spec, const Robot* robot,
                                    double time_scale) {
  TrajectorySamples out;
  sample_trajectory(spec, robot, time_scale, out);
  return out;
}

void sample_trajectory(const TrajectorySpec& spec, const Robot* robot, double time_scale,
                       TrajectorySamples& out) {
  detail::sample_path(spec, robot, time_scale, out);
  detail::check_rates_in_range(robot, out);
}

TrajectorySummary summarize(const TrajectorySamples& samples) {
  return {samples.qd.cwiseAbs().rowwise().maxCoeff(), samples.qdd.cwiseAbs().rowwise().maxCoeff()};
}

Eigen::VectorXd time_weights(const Eigen::VectorXd& t) {
  const Eigen::Index n = t.size();
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    const double h = 0.5 * (t(k + 1) - t(k));
    w(k) += h;
    w(k + 1) += h;
  }
  const double total = w.sum();
  return total > 0.0 ? Eigen::VectorXd(w / total) : Eigen::VectorXd::Constant(n, 1.0 / n);
}

CycleWeights cycle_weights(const TrajectorySamples& samples) {
  const double cycle = samples.duration + samples.rest;
  const double motion_share = cycle > 0.0 ? samples.duration / cycle : 1.0;
  return {time_weights(samples.t) * motion_share, 1.0 - motion_share};
}

}  // namespace armcap
