// Time-optimal path parameterization by reachability analysis (Pham and Pham 2018): a backward
// pass computes at every grid point the controllable set of x = ṡ² (those from which the end can
// still be reached within the limits), a forward pass then takes the largest x reachable within
// it, point by point, which is the fastest timing on the grid (Pham and Pham, Theorem 3).

#include "armcap/trajectory/time_optimal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/dynamics/gearbox_balance.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "trajectory/path_dynamics.hpp"
#include "trajectory/stage_lp.hpp"

namespace armcap {

const char* timing_limit_name(TimingLimit limit) {
  switch (limit) {
    case TimingLimit::Torque:
      return "torque";
    case TimingLimit::Velocity:
      return "velocity";
    case TimingLimit::Acceleration:
      return "acceleration";
  }
  return "torque";
}

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// The fastest a timing may run anywhere, as a multiple of the best uniform scaling's ṗ: it keeps
/// every stage program bounded where no limit bounds x (a joint without torque or velocity
/// limits), far above any speed a limit allows.
constexpr double kMaxSpeedUp = 1e3;
/// Timings of a piece at most, with the limits held on BAM's motor torque at the one before, and
/// the change in it (a share of the joint's limit at rest) at which they have settled.
constexpr int kBudgetRounds = 30;
constexpr double kBudgetSettled = 1e-9;
/// The utilization at which a limit counts as active.
constexpr double kActive = 0.99;

struct Row {
  double p, r, w;  // p·u + r·x ≤ w, x = ṡ² at the row's point
};

/// Every joint's limits, the same along every piece of the path: built once.
struct JointBounds {
  JointBounds(const Robot& robot, const TorqueLimits& l, detail::KinematicLimits k)
      : limits(l), kinematic(std::move(k)), joints(robot.dof()) {
    for (int j = 0; j < joints; ++j) {
      envelopes.push_back(limits.checked(j) ? limits.peak_envelope(j)
                                            : PeakEnvelope{{}, kInfinity});
      speed_bound.push_back(
          std::min(kinematic.velocity[static_cast<std::size_t>(j)], envelopes.back().max_speed));
    }
  }

  const TorqueLimits& limits;
  const detail::KinematicLimits kinematic;
  std::vector<PeakEnvelope> envelopes;  // per joint; empty lines: the torque is not checked
  std::vector<double> speed_bound;      // per joint: velocity limit and the envelope's end
  const int joints;
};

/// Everything the passes over one piece need: its dynamics, the joints' limits and the buffers.
struct Problem {
  Problem(const JointBounds& b, const detail::PathPiece& p)
      : limits(b.limits),
        path(p),
        kinematic(b.kinematic),
        envelopes(b.envelopes),
        speed_bound(b.speed_bound),
        joints(b.joints),
        points(p.p.size()),
        row_begin(static_cast<std::size_t>(points) + 1) {}

  const TorqueLimits& limits;
  const detail::PathPiece& path;
  const detail::KinematicLimits& kinematic;
  const std::vector<PeakEnvelope>& envelopes;
  const std::vector<double>& speed_bound;
  const int joints;
  const Eigen::Index points;
  std::vector<Row> rows;               // of every point, for the current linearization
  std::vector<std::size_t> row_begin;  // point k's rows: [row_begin[k], row_begin[k + 1])
  Eigen::VectorXd x_bound;             // per point: the velocity limits' bound on x
  double s(Eigen::Index k) const { return path.p(k); }  // the parameter at point k
};

// The limits at point k as rows in (u, x), with ṡ linearized at ȳ (> 0): a term m·ṡ that
// tightens a limit (m > 0) is bounded by the tangent of √x at ȳ², one that loosens it by
// min(x/ȳ, ȳ), which √x never falls below.
void point_rows(Problem& pb, Eigen::Index k, double ybar) {
  const double inverse = 1.0 / ybar;
  const auto add = [&](double p, double r, double w, double m) {
    if (m > 0.0) {
      pb.rows.push_back({p, r + 0.5 * m * inverse, w - 0.5 * m * ybar});
    } else if (m < 0.0) {
      pb.rows.push_back({p, r + m * inverse, w});
      pb.rows.push_back({p, r, w - m * ybar});
    } else {
      pb.rows.push_back({p, r, w});
    }
  };
  const detail::PathPiece& d = pb.path;
  for (int j = 0; j < pb.joints; ++j) {
    const double dq = d.dq(j, k), ddq = d.ddq(j, k);
    for (const EnvelopeLine& line : pb.envelopes[static_cast<std::size_t>(j)].lines) {
      // |τ| ≤ intercept − slope·|q'|·ṡ, τ = a u + b x + c + f ṡ.
      const double speed_term = line.slope * std::abs(dq);
      add(d.a(j, k), d.b(j, k), line.intercept - d.c(j, k), d.f(j, k) + speed_term);
      add(-d.a(j, k), -d.b(j, k), line.intercept + d.c(j, k), speed_term - d.f(j, k));
    }
    const double amax = pb.kinematic.acceleration[static_cast<std::size_t>(j)];
    if (std::isfinite(amax)) {
      pb.rows.push_back({dq, ddq, amax});
      pb.rows.push_back({-dq, -ddq, amax});
    }
  }
}

void linearize(Problem& pb, const Eigen::VectorXd& ybar) {
  pb.rows.clear();
  for (Eigen::Index k = 0; k < pb.points; ++k) {
    pb.row_begin[static_cast<std::size_t>(k)] = pb.rows.size();
    if (k % 2 == 0 || !pb.path.straight) point_rows(pb, k, ybar(k));  // see stage_program
  }
  pb.row_begin[static_cast<std::size_t>(pb.points)] = pb.rows.size();
}

// Stage i spans points 2i, 2i + 1 (its midpoint) and 2i + 2, over (u, x_i): x at the point a
// distance d along is x_i + 2·d·u, so a row p·u + r·x ≤ w there is (p + 2dr)·u + r·x_i ≤ w.
void stage_program(const Problem& pb, Eigen::Index i, double x_low, double x_high, double next_low,
                   double next_high, detail::StageLp& lp) {
  const Eigen::Index k0 = 2 * i;
  const double delta = pb.s(k0 + 2) - pb.s(k0);
  lp.reset(x_low, x_high,
           pb.row_begin[static_cast<std::size_t>(k0 + 3)] -
               pb.row_begin[static_cast<std::size_t>(k0)] + 5);
  // On a straight piece q' is constant and the coefficients vary smoothly: the midpoint's
  // interpolated limits follow from its ends' up to the square of the spacing, and are left out.
  const Eigen::Index step = pb.path.straight ? 2 : 1;
  for (Eigen::Index k = k0; k <= k0 + 2; k += step) {
    const double two_d = 2.0 * (pb.s(k) - pb.s(k0));
    for (std::size_t r = pb.row_begin[static_cast<std::size_t>(k)];
         r < pb.row_begin[static_cast<std::size_t>(k + 1)]; ++r) {
      const Row& row = pb.rows[r];
      lp.add(row.p + two_d * row.r, row.r, row.w);
    }
    lp.add(two_d, 1.0, pb.x_bound(k));
  }
  lp.add(2.0 * delta, 1.0, next_high);
  lp.add(-2.0 * delta, -1.0, -next_low);
}

/// x_i and the s̈ of interval i, for the grid points.
struct Profile {
  Eigen::VectorXd x, u;
};

// The backward pass: the controllable sets [low_i, high_i], each stage's program kept in
// `stages` for the forward pass (their buffers reused from pass to pass). Returns the first stage
// (from the end) whose set is empty, or -1.
Eigen::Index controllable_sets(const Problem& pb, double cap, Eigen::VectorXd& low,
                               Eigen::VectorXd& high, std::vector<detail::StageLp>& stages) {
  const Eigen::Index N = (pb.points - 1) / 2;
  low.resize(N + 1);
  high.resize(N + 1);
  stages.resize(static_cast<std::size_t>(N));
  low(N) = 0.0;
  high(N) = 0.0;  // at rest at the end
  for (Eigen::Index i = N - 1; i >= 0; --i) {
    detail::StageLp& lp = stages[static_cast<std::size_t>(i)];
    stage_program(pb, i, 0.0, i == 0 ? 0.0 : cap, low(i + 1), high(i + 1), lp);  // rest at 0
    high(i) = lp.max_x();
    low(i) = lp.min_x();
    if (std::isnan(high(i)) || std::isnan(low(i))) return i;
  }
  return -1;
}

// The forward pass: from the largest controllable x_0, at each stage the largest u that keeps
// the next point controllable (the stage's program holds the next set's bounds).
Profile fastest_profile(const Problem& pb, const Eigen::VectorXd& high,
                        const std::vector<detail::StageLp>& stages) {
  const Eigen::Index N = (pb.points - 1) / 2;
  Profile out{Eigen::VectorXd(N + 1), Eigen::VectorXd(N)};
  out.x(0) = high(0);
  for (Eigen::Index i = 0; i < N; ++i) {
    const auto [lowest, highest] = stages[static_cast<std::size_t>(i)].u_range(out.x(i));
    double u = highest >= lowest ? highest : 0.5 * (lowest + highest);
    const double delta = pb.s(2 * i + 2) - pb.s(2 * i);
    out.x(i + 1) = std::max(0.0, out.x(i) + 2.0 * delta * u);
    // Where the path stands still the next point's controllable set is x = 0 exactly, which
    // rounding in u can miss: an x of 1e-20 there would take years to cross the interval.
    if (high(i + 1) == 0.0 && out.x(i + 1) != 0.0) {
      out.x(i + 1) = 0.0;
      u = -out.x(i) / (2.0 * delta);
    }
    out.u(i) = u;
  }
  return out;
}

// ṡ at every collocation point (grid points and midpoints) of a profile.
Eigen::VectorXd point_speeds(const Problem& pb, const Profile& pr) {
  Eigen::VectorXd y(pb.points);
  const Eigen::Index N = pr.u.size();
  for (Eigen::Index i = 0; i < N; ++i) {
    const double half = pb.s(2 * i + 1) - pb.s(2 * i);
    y(2 * i) = std::sqrt(pr.x(i));
    y(2 * i + 1) = std::sqrt(std::max(0.0, pr.x(i) + 2.0 * half * pr.u(i)));
  }
  y(2 * N) = std::sqrt(pr.x(N));
  return y;
}

// The time at every collocation point: with p̈ constant between two points, ṗ is linear in t and
// the time is the distance over the mean speed. Where the path stands still at both ends of an
// interval (a hold inside a path kept in the task's time, p = s: a repeated waypoint of a
// blended or spline path), ṗ is 0 at both and the arm is still whatever the timing: the
// interval keeps the task's own time, as a hold does.
Eigen::VectorXd point_times(const Problem& pb, const Eigen::VectorXd& y) {
  Eigen::VectorXd t(pb.points);
  t(0) = 0.0;
  for (Eigen::Index k = 1; k < pb.points; ++k) {
    const double distance = pb.s(k) - pb.s(k - 1), speed = y(k - 1) + y(k);
    t(k) = t(k - 1) + (speed > 0.0 ? 2.0 * distance / speed : distance);
  }
  return t;
}

// The joint that holds the pose at point k least well: the largest |c| / peak limit at rest.
std::string static_overload(const Problem& pb, Eigen::Index k) {
  int worst = -1;
  double ratio = 0.0;
  for (int j = 0; j < pb.joints; ++j) {
    if (pb.envelopes[static_cast<std::size_t>(j)].lines.empty()) continue;
    const double r = utilization_ratio(pb.path.c(j, k), pb.limits.peak(j, 0.0));
    if (r > ratio) ratio = r, worst = j;
  }
  const std::string where =
      "at t = " + fixed(pb.path.path.t(k / 2), 4) + " s of the task's own timing,";
  if (worst < 0 || ratio <= 1.0)
    return where + " no timing keeps every limit (velocity or acceleration limits too tight)";
  return where + " " + pb.limits.joint_label(worst) + " cannot hold the pose: it needs " +
         fixed(std::abs(pb.path.c(worst, k)), 4) + " N·m at rest, " + fixed(ratio * 100, 1) +
         " % of its limit";
}

// The smallest y ≥ 0 at which A·y² + B·y + C turns positive (0 when it already is at 0, infinite
// when it never does).
double first_crossing(double A, double B, double C) {
  if (C > 0.0) return 0.0;
  if (A == 0.0) return B > 0.0 ? -C / B : kInfinity;
  const double D = B * B - 4.0 * A * C;
  if (D < 0.0) return kInfinity;  // A < 0 and the parabola stays below zero
  // The roots without cancellation (Press et al., Numerical Recipes, §5.6).
  const double q = -0.5 * (B + std::copysign(std::sqrt(D), B));
  double r1 = q / A, r2 = q != 0.0 ? C / q : r1;
  if (r1 > r2) std::swap(r1, r2);
  if (A > 0.0) return std::max(r2, 0.0);            // positive beyond the larger root
  return r2 > 0.0 ? std::max(r1, 0.0) : kInfinity;  // positive between the roots
}

// The largest uniform ṡ (1/time scale) up to which every slower uniform ṡ keeps every limit at
// every point: at u = 0 each limit is a quadratic in ṡ, whose first crossing bounds it. Throws
// NoAnswerError where the arm cannot hold a pose of the path at all.
double best_uniform_speed(const Problem& pb) {
  const detail::PathPiece& d = pb.path;
  double best = kInfinity;
  Eigen::Index where = 0;
  for (Eigen::Index i = 0; i < d.path.t.size(); ++i) {
    const Eigen::Index k = 2 * i;
    const double dp = d.dp(i), d2p = d.d2p(i);
    for (int j = 0; j < pb.joints; ++j) {
      const std::size_t jj = static_cast<std::size_t>(j);
      // The coefficients in the task's time s, by the chain rule: q'(s) = q'(p)·p', and so on.
      const double rate = std::abs(d.dq(j, k) * dp),
                   curve = d.dq(j, k) * d2p + d.ddq(j, k) * dp * dp;
      double y = rate > 0.0 ? pb.speed_bound[jj] / rate : kInfinity;
      if (curve != 0.0) y = std::min(y, std::sqrt(pb.kinematic.acceleration[jj] / std::abs(curve)));
      for (const EnvelopeLine& line : pb.envelopes[jj].lines) {
        const double b = d.a(j, k) * d2p + d.b(j, k) * dp * dp, f = d.f(j, k) * dp;
        const double speed_term = line.slope * rate;
        y = std::min(y, first_crossing(b, f + speed_term, d.c(j, k) - line.intercept));
        y = std::min(y, first_crossing(-b, speed_term - f, -d.c(j, k) - line.intercept));
      }
      if (y < best) best = y, where = k;
    }
  }
  if (!(best > 0.0))
    throw NoAnswerError("no timing follows the path: " + static_overload(pb, where));
  return best;
}

// The limit a state uses most, given its torques.
ActiveLimit worst_limit(const Problem& pb, const JointVector& tau, const JointVector& qd,
                        const JointVector& qdd) {
  ActiveLimit worst;
  const auto consider = [&](int j, TimingLimit limit, double utilization) {
    if (utilization > worst.utilization || worst.joint < 0) worst = {j, limit, utilization};
  };
  for (int j = 0; j < pb.joints; ++j) {
    const std::size_t jj = static_cast<std::size_t>(j);
    if (!pb.envelopes[jj].lines.empty())
      consider(j, TimingLimit::Torque, utilization_ratio(tau(j), pb.limits.peak(j, qd(j))));
    if (std::isfinite(pb.kinematic.velocity[jj]))
      consider(j, TimingLimit::Velocity, std::abs(qd(j)) / pb.kinematic.velocity[jj]);
    if (std::isfinite(pb.kinematic.acceleration[jj]))
      consider(j, TimingLimit::Acceleration, std::abs(qdd(j)) / pb.kinematic.acceleration[jj]);
  }
  return worst;
}

// The largest gap between the linearized and the exact speed terms at the solution, as a
// fraction of the line's limit at rest.
double linearization_gap(const Problem& pb, const Eigen::VectorXd& ybar, const Eigen::VectorXd& y) {
  double gap = 0.0;
  for (Eigen::Index k = 0; k < pb.points; ++k)
    for (int j = 0; j < pb.joints; ++j)
      for (const EnvelopeLine& line : pb.envelopes[static_cast<std::size_t>(j)].lines) {
        const double speed_term = line.slope * std::abs(pb.path.dq(j, k));
        for (const double m : {pb.path.f(j, k) + speed_term, speed_term - pb.path.f(j, k)}) {
          const double yb = ybar(k), x = y(k) * y(k);
          const double bound = m > 0.0 ? 0.5 * yb + 0.5 * x / yb : std::min(x / yb, yb);
          if (line.intercept > 0.0)
            gap = std::max(gap, std::abs(m * (bound - y(k))) / line.intercept);
        }
      }
  return gap;
}

/// A piece's fastest timing: x and p̈ at its grid points, ṗ and t at its collocation points.
struct PieceTiming {
  Profile profile;
  Eigen::VectorXd y, t;
  int iterations = 0;
  double gap = 0.0;
};

// The reachability passes, the speed terms linearized first at `y_start` (the uniform scaling's
// ṗ, at which that timing is feasible) and then at each pass's solution, which stays feasible for
// the next, so the duration never grows.
PieceTiming fastest_piece(Problem& pb, const Eigen::VectorXd& y_start, double cap,
                          const TimingOptions& options) {
  pb.x_bound.resize(pb.points);
  const double largest_rate = pb.path.dq.cwiseAbs().maxCoeff();
  for (Eigen::Index k = 0; k < pb.points; ++k) {
    // Where the path stops (q' = 0) ṗ is 0 as well. Any ṗ would keep the arm still there, but a
    // large one makes x, linear over the next interval, change so fast that the torque between
    // grid points leaves the limits the grid points keep.
    const bool stops =
        pb.path.dq.col(k).cwiseAbs().maxCoeff() <= detail::kStillRateFraction * largest_rate;
    double bound = stops ? 0.0 : cap;
    for (int j = 0; j < pb.joints; ++j) {
      const double rate = std::abs(pb.path.dq(j, k));
      if (rate == 0.0) continue;
      const double ratio = pb.speed_bound[static_cast<std::size_t>(j)] / rate;
      bound = std::min(bound, ratio * ratio);
    }
    pb.x_bound(k) = bound;
  }
  PieceTiming out;
  Eigen::VectorXd ybar = y_start, low, high;
  std::vector<detail::StageLp> stages;
  double duration = kInfinity;
  const double floor = 1e-3 * y_start.minCoeff();
  for (int pass = 1; pass <= options.max_iterations; ++pass) {
    linearize(pb, ybar);
    const Eigen::Index failed = controllable_sets(pb, cap, low, high, stages);
    if (failed >= 0) {
      if (pass == 1)
        throw NoAnswerError("no timing follows the path: " + static_overload(pb, 2 * failed));
      break;  // rounding at a linearization point: keep the previous pass
    }
    const Profile profile = fastest_profile(pb, high, stages);
    const Eigen::VectorXd y = point_speeds(pb, profile);
    const Eigen::VectorXd t = point_times(pb, y);
    const double T = t(pb.points - 1);
    out.iterations = pass;
    if (!(T < duration)) break;  // no gain: the previous pass stands
    out.profile = profile;
    out.y = y;
    out.t = t;
    out.gap = linearization_gap(pb, ybar, y);
    // Done once the linearized limits are the exact ones at the solution (within the tolerance):
    // a further pass, linearized there, would find the same timing.
    const bool converged = duration - T <= options.tolerance * T || out.gap <= options.tolerance;
    duration = T;
    if (converged) break;
    for (Eigen::Index k = 0; k < pb.points; ++k) ybar(k) = std::max(y(k), floor);
  }
  return out;
}

// The joint whose limit is active at most of the samples [first, last], or, where none is, the
// joint closest to its limit.
int limiting_joint(const std::vector<ActiveLimit>& active, Eigen::Index first, Eigen::Index last,
                   int joints) {
  std::vector<int> active_count(static_cast<std::size_t>(joints), 0);
  int closest = 0;
  double closest_utilization = -1.0;
  for (Eigen::Index i = first; i <= last; ++i) {
    const ActiveLimit& a = active[static_cast<std::size_t>(i)];
    if (a.joint < 0) continue;
    if (a.utilization >= kActive) ++active_count[static_cast<std::size_t>(a.joint)];
    if (a.utilization > closest_utilization) closest_utilization = a.utilization, closest = a.joint;
  }
  const auto most = std::max_element(active_count.begin(), active_count.end());
  return *most > 0 ? static_cast<int>(most - active_count.begin()) : closest;
}

// The time of a piece's grid intervals in [first, last] where the path stands still at both
// ends (a hold inside a path kept in the task's time); the whole duration of a hold piece.
double still_time(const detail::PathPiece& piece, Eigen::Index first, Eigen::Index last) {
  // A hold piece is still throughout, its ends included, whatever rounding leaves in the speed
  // its neighbours end at: measured against its own largest speed, that rounding would move.
  if (piece.hold) return piece.path.t(last) - piece.path.t(first);
  const auto& qd = piece.path.qd;
  const double largest_rate = qd.cwiseAbs().maxCoeff();
  const auto still = [&](Eigen::Index i) {
    return qd.col(i).cwiseAbs().maxCoeff() <= detail::kStillRateFraction * largest_rate;
  };
  double time = 0.0;
  for (Eigen::Index i = first; i < last; ++i)
    if (still(i) && still(i + 1)) time += piece.path.t(i + 1) - piece.path.t(i);
  return time;
}

// Whether a servo's gearbox friction has terms beyond the base budget and the viscous one that
// the linear limits hold (path_dynamics): BAM's m2-m6, a Stribeck term or a load-dependent one.
bool has_budget_beyond_base(const Robot& robot) {
  for (int j = 0; j < robot.dof(); ++j)
    if (const auto& a = robot.joint(j).actuator; a && a->friction && a->friction->model >= 2)
      return true;
  return false;
}

// The limits on BAM's motor torque near the timing's own states. At every grid point the motor
// torque is taken on a line in the joint torque τ, τm ≈ σ·τ + β, through its values at the
// point's two states (the accelerations of the intervals before and after it; its tangent where
// they are one), and the linear limits' coefficients of τ (`joint`, path_dynamics') become
// those of τm (midpoints: the mean of their ends, detail::midpoints). Returns the largest
// difference between the motor torque and what the coefficients gave for it before, as a share
// of the joint's limit at rest.
struct JointTorqueTerms {
  Eigen::MatrixXd a, b, c, f;
};
double hold_motor_torque(const DynamicsModel& model, const Payload* payload, const Problem& pb,
                         const PieceTiming& timing, const JointTorqueTerms& joint,
                         detail::PathPiece& piece) {
  const int n = pb.joints;
  const Eigen::Index N = piece.path.t.size() - 1;
  DynamicsData data;
  double largest = 0.0;
  for (Eigen::Index i = 0; i <= N; ++i) {
    const Eigen::Index k = 2 * i;
    const double y = timing.y(k), x = y * y;
    const JointVector v = piece.dq.col(k) * y;
    // The two states: the acceleration after the point, and before it.
    const double u_after = timing.profile.u(std::min(i, N - 1)),
                 u_before = timing.profile.u(std::max<Eigen::Index>(i - 1, 0));
    JointVector motor[2], slope;
    double u[2] = {u_after, u_before};
    for (int side = 0; side < 2; ++side) {
      const JointVector acc = piece.dq.col(k) * u[side] + piece.ddq.col(k) * x;
      const JointVector heading = piece.dq.col(k);
      motor[side] =
          motor_torques(model, v, acc, rnea(model, data, piece.path.q.col(i), v, acc, payload),
                        side == 0 ? &slope : nullptr, &heading);
    }
    for (int j = 0; j < n; ++j) {
      if (pb.envelopes[static_cast<std::size_t>(j)].lines.empty()) continue;
      double tau[2];
      for (int side = 0; side < 2; ++side) {
        const double before =
            piece.a(j, k) * u[side] + piece.b(j, k) * x + piece.c(j, k) + piece.f(j, k) * y;
        largest = std::max(largest, std::abs(motor[side](j) - before) / pb.limits.peak(j, 0.0));
        tau[side] = joint.a(j, k) * u[side] + joint.b(j, k) * x + joint.c(j, k) + joint.f(j, k) * y;
      }
      const double sigma = std::abs(tau[0] - tau[1]) > 1e-12 * (1.0 + std::abs(tau[0]))
                               ? (motor[0](j) - motor[1](j)) / (tau[0] - tau[1])
                               : slope(j);
      piece.a(j, k) = sigma * joint.a(j, k);
      piece.b(j, k) = sigma * joint.b(j, k);
      piece.f(j, k) = sigma * joint.f(j, k);
      piece.c(j, k) = sigma * joint.c(j, k) + (motor[0](j) - sigma * tau[0]);
    }
  }
  detail::midpoints(piece);
  return largest;
}

}  // namespace

TimeOptimalTiming time_optimal_timing(const DynamicsModel& model, const TrajectorySpec& spec,
                                      const TorqueLimits& limits, const Payload* payload,
                                      const TimingOptions& options) {
  const Robot& robot = model.robot();
  // Without a torque limit the timing needs the path alone: no inverse dynamics anywhere.
  const bool dynamics = limits.any_checked();
  std::vector<detail::PathPiece> pieces =
      detail::path_pieces(model, spec, payload, options.grid_points, dynamics);
  const JointBounds bounds(robot, limits, detail::kinematic_limits(robot, spec));
  std::vector<Problem> problems;
  problems.reserve(pieces.size());
  double y_uniform = kInfinity;
  for (const detail::PathPiece& piece : pieces) {
    problems.emplace_back(bounds, piece);
    if (!piece.hold) y_uniform = std::min(y_uniform, best_uniform_speed(problems.back()));
  }
  if (!std::isfinite(y_uniform)) {
    if (std::all_of(pieces.begin(), pieces.end(), [](const auto& p) { return p.hold; }))
      y_uniform = 1.0;  // nothing moves: every segment keeps its duration
    else
      throw NoAnswerError(
          "the fastest timing is unbounded: no torque, velocity or acceleration limit depends on "
          "the timing along this path");
  }

  TimeOptimalTiming out;
  TrajectorySamples& m = out.motion;
  const int n = robot.dof();
  // Pieces meet at a waypoint, one sample for both.
  Eigen::Index samples = 1;
  for (const detail::PathPiece& piece : pieces) samples += piece.path.t.size() - 1;
  m.t.resize(samples);
  out.s.resize(samples);
  m.q.resize(n, samples);
  m.qd.resize(n, samples);
  m.qdd.resize(n, samples);
  Eigen::Index next = 0;
  DynamicsData data;
  const JointVector zero = JointVector::Zero(n);
  int moving = 0, active = 0;
  double offset = 0.0;
  const bool beyond_base = dynamics && has_budget_beyond_base(robot);
  for (std::size_t piece_index = 0; piece_index < pieces.size(); ++piece_index) {
    detail::PathPiece& piece = pieces[piece_index];
    Problem& pb = problems[piece_index];
    const Eigen::Index N = piece.path.t.size() - 1;  // grid intervals
    // The joint torque's coefficients, kept where the limits' become the motor torque's.
    JointTorqueTerms joint;
    if (beyond_base && !piece.hold) joint = {piece.a, piece.b, piece.c, piece.f};
    const Eigen::MatrixXd& joint_a = beyond_base && !piece.hold ? joint.a : piece.a;
    PieceTiming timing;
    if (!piece.hold) {
      // ṗ of the uniform scaling at the collocation points (p' interpolated at midpoints).
      const auto uniform = [&](double y_scale) {
        Eigen::VectorXd y(pb.points);
        for (Eigen::Index k = 0; k < pb.points; ++k)
          y(k) = y_scale * std::max(0.5 * (piece.dp(k / 2) + piece.dp((k + 1) / 2)), 1e-6);
        return y;
      };
      const Eigen::VectorXd y_start = uniform(y_uniform);
      const double cap = std::pow(kMaxSpeedUp * y_start.maxCoeff(), 2);
      timing = fastest_piece(pb, y_start, cap, options);
      // BAM's budget beyond its base terms: the limits held on the motor torque's tangent at the
      // timing found, and the piece timed again from a uniform scaling that keeps them, until
      // they settle: a fixed point at which the limits hold on the motor torque itself.
      for (int round = 0; beyond_base && round < kBudgetRounds; ++round) {
        if (hold_motor_torque(model, payload, pb, timing, joint, piece) <= kBudgetSettled) break;
        timing =
            fastest_piece(pb, uniform(std::min(y_uniform, best_uniform_speed(pb))), cap, options);
      }
      out.iterations = std::max(out.iterations, timing.iterations);
      out.envelope_gap = std::max(out.envelope_gap, timing.gap);
    }
    std::vector<ActiveLimit> piece_active;
    for (Eigen::Index i = 0; i <= N; ++i) {
      const Eigen::Index k = 2 * i;
      const JointVector qi = piece.path.q.col(i);
      JointVector v = JointVector::Zero(n), acc = JointVector::Zero(n);
      double time = piece.path.t(i) - piece.path.t(0);  // a hold keeps the task's own time
      double u = 0.0;
      if (!piece.hold) {
        u = timing.profile.u(std::min(i, N - 1));
        const double y = timing.y(k);
        time = timing.t(k);
        v = piece.dq.col(k) * y;
        acc = piece.dq.col(k) * u + piece.ddq.col(k) * (y * y);
      }
      // The servos' torques: through their gearbox friction, where BAM gives it.
      // A joint at rest at the sample (a waypoint) is judged by the way it arrives or leaves, as
      // the path dynamics judge it.
      const JointVector heading = piece.dq.col(k);
      const JointVector tau = dynamics ? rnea(model, data, qi, v, acc, payload) : zero;
      ActiveLimit worst = worst_limit(
          pb, dynamics ? motor_torques(model, v, acc, tau, nullptr, &heading) : tau, v, acc);
      if (!piece.hold && i > 0 && i < N) {
        // The grid point also ends the interval before, at its p̈: inverse dynamics is linear in
        // q̈, and q̈ differs by q'·Δp̈, so τ differs by exactly a·Δp̈ (a = M q', rotors included).
        const double du = timing.profile.u(i - 1) - u;
        const JointVector acc_before = acc + piece.dq.col(k) * du;
        const ActiveLimit before = worst_limit(
            pb,
            dynamics
                ? motor_torques(model, v, acc_before, tau + joint_a.col(k) * du, nullptr, &heading)
                : tau,
            v, acc_before);
        if (before.utilization > worst.utilization) worst = before;
      }
      piece_active.push_back(worst);
      if (!piece.hold && piece.path.qd.col(i).cwiseAbs().maxCoeff() > 0.0) {
        ++moving;
        if (worst.utilization >= kActive) ++active;
      }
      if (i == 0 && piece_index > 0) {
        // The piece starts where the one before ended, at rest: one sample, the worse of the two
        // limits, the acceleration leaving.
        if (out.active.back().utilization > worst.utilization) worst = out.active.back();
        out.active.back() = worst;
        m.qdd.col(next - 1) = acc;
        continue;
      }
      m.t(next) = offset + time;
      out.s(next) = piece.path.t(i);
      m.q.col(next) = qi;
      m.qd.col(next) = v;
      m.qdd.col(next) = acc;
      ++next;
      out.active.push_back(worst);
    }
    offset += piece.hold ? piece.path.duration : timing.t(pb.points - 1);
    // Each segment's duration, and the joint whose limit is active at most of its grid points.
    const Eigen::Index per = N / piece.segments;
    for (int seg = 0; seg < piece.segments; ++seg) {
      const Eigen::Index first = seg * per, last = first + per;
      const double own = piece.path.t(last) - piece.path.t(first);
      m.durations.push_back(piece.hold ? own : timing.t(2 * last) - timing.t(2 * first));
      // What stands still in the segment keeps its own time in the uniform scaling too.
      const double still = still_time(piece, first, last);
      out.uniform_segment_durations.push_back(still + (own - still) / y_uniform);
      out.segment_limiting_joint.push_back(
          piece.hold ? -1 : limiting_joint(piece_active, first, last, n));
    }
  }
  for (Eigen::Index k = 0; k < samples; ++k)
    if (out.active[static_cast<std::size_t>(k)].utilization > out.max.utilization || k == 0) {
      out.max = out.active[static_cast<std::size_t>(k)];
      out.max_sample = static_cast<std::size_t>(k);
    }
  out.duration = offset;
  out.kinematic = !dynamics;
  out.grid_points = static_cast<int>(samples);
  out.active_share = moving > 0 ? static_cast<double>(active) / moving : 1.0;
  m.duration = out.duration;
  m.rest = spec.rest;
  out.uniform_time_scale = 1.0 / y_uniform;
  out.uniform_duration = 0.0;
  for (const double T : out.uniform_segment_durations) out.uniform_duration += T;
  return out;
}

}  // namespace armcap
