// NLopt payload searches: the fixed-trajectory limit by COBYLA, the rated payload by DIRECT-L
// and BOBYQA; the limit against the move's duration by re-timing and bisection.

#include "armcap/capacity/payload_optimize.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <random>
#include <sstream>

#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/dynamics/gearbox_balance.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/model/joint_text.hpp"
#include "dynamics/detail.hpp"

namespace armcap {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Stands in for "unbounded" inside the optimizers, which need finite values.
constexpr double kUnboundedKg = 1e9;

// Runs `opt` from x and says what it did. Round-off and forced stops keep the best point found;
// NLopt's other failures mean a bug in how the problem was posed.
OptimizerReport run_optimizer(nlopt::opt& opt, std::vector<double>& x, const std::string& tol) {
  OptimizerReport report;
  report.algorithm = opt.get_algorithm_name();
  report.tolerance = tol;
  double f = 0.0;
  nlopt::result result = nlopt::FAILURE;
  try {
    result = opt.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    result = nlopt::ROUNDOFF_LIMITED;
  } catch (const std::runtime_error&) {  // NLopt's "nlopt failure", which names nothing
    throw NoAnswerError(report.algorithm + " failed to run (NLopt gave no result) on this problem");
  }
  report.evaluations = opt.get_numevals();
  report.stop_reason = nlopt_result_to_string(static_cast<nlopt_result>(result));
  return report;
}

std::string tolerance_text(const char* what, double value, const char* unit) {
  std::ostringstream s;
  s << what << " " << value << " " << unit;
  return s.str();
}

struct FixedTrajectoryProblem {
  const DynamicsModel& model;
  const TrajectorySamples& samples;
  const Payload& unit;
  const TorqueLimits& limits;
  DynamicsData data;
  Payload payload;

  PeakUtilization evaluate(double mass) {
    payload = scaled_payload(unit, mass);
    return peak_utilization(model, data, samples, &payload, limits);
  }
};

double payload_mass_objective(const std::vector<double>& x, std::vector<double>&, void*) {
  return x[0];
}

double utilization_constraint(const std::vector<double>& x, std::vector<double>&, void* p) {
  return static_cast<FixedTrajectoryProblem*>(p)->evaluate(x[0]).ratio - 1.0;
}

// static_payload_limit with the payload already in the last body frame.
double static_limit_in_body(const DynamicsModel& model, DynamicsData& data, const JointVector& q,
                            const detail::PayloadInBody& unit, const TorqueLimits& limits,
                            int* joint, HoldRating rating) {
  const JointVector g0 = gravity_torque(model, data, q);
  const JointVector g1 = detail::payload_torque(model, data, unit);
  const auto& gearbox = detail::constants(model).gearbox;
  double best = kInf;
  for (int j = 0; j < model.dof(); ++j) {
    if (!limits.checked(j) || (rating == HoldRating::Continuous && !limits.has_rating(j))) continue;
    const double limit =
        rating == HoldRating::Peak ? limits.peak(j, 0.0) : limits.continuous_hold(j);
    if (!payload_felt(g1(j), limit)) continue;
    double bound = payload_bound(g0(j), g1(j), limit);
    if (const auto& f = gearbox[static_cast<std::size_t>(j)]) {
      // Held still, a servo with BAM's gearbox friction gives the smallest |τm| that holds (its
      // friction helping), as in every command: the payload at which that reaches the limit.
      const GearboxMotion rest = gearbox_motion(*f, 0.0, 0.0, 0.0);
      const double unloaded = std::abs(motor_torque(*f, rest, g0(j)).torque);
      bound = unloaded > limit ? -(unloaded - limit) / std::abs(g1(j))
                               : payload_at_motor_limit(*f, rest, g0(j), g1(j), limit);
    }
    if (bound < best) {
      best = bound;
      if (joint) *joint = j;
    }
  }
  return best;
}

struct StaticProblem {
  const DynamicsModel& model;
  detail::PayloadInBody unit;  // moved into the last body frame once, not at every pose
  const TorqueLimits& limits;
  HoldRating rating;
  std::vector<int> free;  // joints the region lets move
  DynamicsData data;
  JointVector q;

  double at(const double* x, int* joint = nullptr) {
    for (std::size_t i = 0; i < free.size(); ++i) q(free[i]) = x[i];
    return at_pose(q, joint);
  }
  double at_pose(const JointVector& pose, int* joint = nullptr) {
    return std::min(static_limit_in_body(model, data, pose, unit, limits, joint, rating),
                    kUnboundedKg);
  }
};

double static_limit_objective(const std::vector<double>& x, std::vector<double>&, void* p) {
  return static_cast<StaticProblem*>(p)->at(x.data());
}

// Exact limit of the task re-timed by `scale`, or NaN and the reason there is none: even zero
// payload exceeds a limit, or the stretched motion has more samples than a motion may have.
struct ScaledLimit {
  double payload_kg = std::numeric_limits<double>::quiet_NaN();
  double duration = 0.0;       // s
  std::string reason;          // empty when payload_kg is an answer
  std::string sampling_error;  // why the stretched motion was not sampled; empty when it was
};
ScaledLimit exact_limit_at_scale(const DynamicsModel& model, const TrajectorySpec& spec,
                                 const Payload& unit, const TorqueLimits& limits, double scale,
                                 TrajectorySamples& samples, PayloadTorques& torques) {
  ScaledLimit out;
  out.duration = sampling_plan(spec, scale).duration;
  try {
    sample_trajectory(spec, &model.robot(), scale, samples);
  } catch (const ArgumentError& e) {
    out.reason = "more samples than a motion may have";
    out.sampling_error = "the motion " + e.message();
    return out;
  } catch (const NoAnswerError&) {  // speeds past the accepted range
    out.reason = "too fast for any servo";
    return out;
  }
  DynamicsData data;
  payload_torques(model, data, samples, unit, torques);
  try {
    out.payload_kg = exact_payload_limit(torques, samples, limits).payload_kg;
  } catch (const NoAnswerError& e) {
    // Say what fails: the speed (the envelope at the motion's speed) or the holding.
    out.reason = std::string(e.what()).rfind("the motion is too fast", 0) == 0
                     ? "too fast even with zero payload"
                     : "cannot hold zero payload";
  }
  return out;
}

}  // namespace

OptimizedPayload optimize_payload(const DynamicsModel& model, const TrajectorySamples& samples,
                                  const Payload& unit, const TorqueLimits& limits,
                                  double upper_kg) {
  FixedTrajectoryProblem problem{model, samples, unit, limits, {}, {}};
  nlopt::opt opt(nlopt::LN_COBYLA, 1);
  opt.set_lower_bounds(std::vector<double>{0.0});
  opt.set_upper_bounds(std::vector<double>{upper_kg});
  opt.set_max_objective(payload_mass_objective, nullptr);
  opt.add_inequality_constraint(utilization_constraint, &problem, 0.0);
  constexpr double xtol = 1e-10;
  opt.set_xtol_abs(xtol);
  opt.set_initial_step(upper_kg / 4.0);
  opt.set_maxeval(2000);
  std::vector<double> x{0.0};
  OptimizedPayload out;
  out.optimizer = run_optimizer(opt, x, tolerance_text("xtol_abs", xtol, "kg"));
  out.payload_kg = x[0];
  out.at = problem.evaluate(x[0]);
  // From zero payload beyond a limit, COBYLA walks to the payloads that hold where a heavier one
  // brings the motion back (its weight helping a motion timed for it); where it ends outside
  // every limit, no payload holds, which the unloaded arm says.
  if (out.at.ratio > 1.0 + kPayloadAtLimit) {
    require_unloaded_arm_holds(model, problem.data, samples, limits);
    throw NoAnswerError("COBYLA ended at " + fixed(x[0], 6) + " kg, beyond a limit (" +
                        fixed(100.0 * out.at.ratio, 4) + " %): no payload found within them");
  }
  out.at_bound = x[0] >= upper_kg * (1.0 - 1e-12) && out.at.ratio < 1.0 - 1e-9;
  return out;
}

PoseRegion task_region(const TrajectorySamples& samples) {
  return {samples.q.rowwise().minCoeff(), samples.q.rowwise().maxCoeff()};
}

PoseRegion joint_limit_region(const Robot& robot) {
  PoseRegion region{JointVector(robot.dof()), JointVector(robot.dof())};
  for (int j = 0; j < robot.dof(); ++j) {
    region.lower(j) = robot.joint(j).limits.lower;
    region.upper(j) = robot.joint(j).limits.upper;
  }
  return region;
}

namespace {

// The joints a region lets move.
std::vector<int> free_joints(const PoseRegion& region) {
  std::vector<int> free;
  for (int j = 0; j < static_cast<int>(region.lower.size()); ++j)
    if (region.upper(j) > region.lower(j)) free.push_back(j);
  return free;
}

}  // namespace

RegionGrid region_grid(const PoseRegion& region, double budget) {
  const double d = static_cast<double>(free_joints(region).size());
  if (d == 0.0) return {1, 1.0};
  const int per_joint = std::max(2, static_cast<int>(std::floor(std::pow(budget, 1.0 / d) + 1e-9)));
  const double poses = std::pow(per_joint, d);
  if (poses > budget) return {0, std::floor(budget)};
  return {per_joint, poses};
}

RegionGrid visit_region_grid(const PoseRegion& region, double budget,
                             const std::function<void(const JointVector&)>& visit) {
  const std::vector<int> free = free_joints(region);
  const RegionGrid grid = region_grid(region, budget);
  JointVector q = region.lower;
  if (grid.per_joint == 0) {
    std::mt19937_64 random(1);
    for (double k = 0; k < grid.poses; ++k) {
      for (const int j : free)
        q(j) = std::uniform_real_distribution<double>(region.lower(j), region.upper(j))(random);
      visit(q);
    }
    return grid;
  }
  std::vector<int> index(free.size(), 0);
  for (;;) {
    for (std::size_t i = 0; i < free.size(); ++i) {
      const int j = free[i];
      q(j) = region.lower(j) +
             (region.upper(j) - region.lower(j)) * index[i] / std::max(grid.per_joint - 1, 1);
    }
    visit(q);
    std::size_t i = 0;
    while (i < index.size() && ++index[i] == grid.per_joint) index[i++] = 0;
    if (i == index.size()) return grid;
  }
}

double static_payload_limit(const DynamicsModel& model, DynamicsData& data, const JointVector& q,
                            const Payload& unit, const TorqueLimits& limits, int* joint,
                            HoldRating rating) {
  return static_limit_in_body(model, data, q, detail::payload_in_body(model, unit), limits, joint,
                              rating);
}

RatedPayload rated_payload(const DynamicsModel& model, const Payload& unit,
                           const TorqueLimits& limits, const PoseRegion& region,
                           const std::function<void(double)>& progress, HoldRating rating) {
  StaticProblem problem{model,       detail::payload_in_body(model, unit), limits, rating, {}, {},
                        region.lower};
  problem.free = free_joints(region);
  std::vector<double> lower, upper;
  for (const int j : problem.free) {
    lower.push_back(region.lower(j));
    upper.push_back(region.upper(j));
  }
  RatedPayload out;
  const std::size_t d = problem.free.size();
  std::vector<double> x(d);
  if (d > 0) {
    for (std::size_t i = 0; i < d; ++i) x[i] = 0.5 * (lower[i] + upper[i]);
    nlopt::opt global(nlopt::GN_DIRECT_L, static_cast<unsigned>(d));
    global.set_lower_bounds(lower);
    global.set_upper_bounds(upper);
    global.set_min_objective(static_limit_objective, &problem);
    // DIRECT's own tolerances stop it after a few dozen boxes; a budget of boxes is what
    // makes it global: 3,000 a free joint, at most 60,000 (20 joints; a 64-joint chain's 192,000
    // took 1.8 s of each rated payload for no better answer than the grid check finds).
    const int budget = static_cast<int>(std::min<std::size_t>(3000 * d, 60000));
    global.set_maxeval(budget);
    out.global = run_optimizer(global, x, "maxeval " + std::to_string(budget));
    // DIRECT can return a point a rounding error outside the box, which BOBYQA refuses.
    for (std::size_t i = 0; i < d; ++i) x[i] = std::clamp(x[i], lower[i], upper[i]);
    nlopt::opt local(nlopt::LN_BOBYQA, static_cast<unsigned>(d));
    local.set_lower_bounds(lower);
    local.set_upper_bounds(upper);
    local.set_min_objective(static_limit_objective, &problem);
    local.set_maxeval(2000);
    constexpr double xtol = 1e-10;
    local.set_xtol_abs(xtol);
    out.local = run_optimizer(local, x, tolerance_text("xtol_abs", xtol, "rad (m)"));
  }
  out.payload_kg = problem.at(x.data(), &out.joint);
  out.pose = problem.q;
  // The check: a grid of at most kRatedGridPoses poses, so edges and corners are visited (beyond
  // 17 free joints even 2 values a joint would be more, 2^18, and the check is that many poses
  // drawn uniformly in the box).
  out.grid_payload_kg = kInf;
  int grid_joint = -1;
  const double total = region_grid(region, kRatedGridPoses).poses;
  out.grid_per_joint = visit_region_grid(region, kRatedGridPoses, [&](const JointVector& q) {
                         int joint = -1;
                         const double m = problem.at_pose(q, &joint);
                         ++out.grid_points;
                         if (progress && (out.grid_points & 0xFFF) == 0)
                           progress(static_cast<double>(out.grid_points) / total);
                         if (m < out.grid_payload_kg) {
                           out.grid_payload_kg = m;
                           out.grid_pose = q;
                           grid_joint = joint;
                         }
                       }).per_joint;
  // A grid pose below the optimizer's answer means the optimizer missed the basin: take it.
  if (out.grid_payload_kg < out.payload_kg) {
    out.payload_kg = out.grid_payload_kg;
    out.pose = out.grid_pose;
    out.joint = grid_joint;
  }
  // The stand-in for "unbounded" is no answer: no checked joint feels the payload anywhere, or
  // (held against the continuous ratings) none has a rating.
  if (out.payload_kg >= kUnboundedKg) {
    out.payload_kg = kInf;
    out.joint = -1;
    bool rated = false;
    for (int j = 0; j < model.dof(); ++j)
      rated = rated || (limits.checked(j) && limits.has_rating(j));
    out.unbounded_reason =
        rating == HoldRating::Continuous && !rated ? kUnratedReason : kUnfeltReason;
  }
  if (out.grid_payload_kg >= kUnboundedKg) out.grid_payload_kg = kInf;
  if (out.payload_kg < 0.0) {
    std::ostringstream msg;
    msg << "the arm cannot hold even zero payload at the pose "
        << pose_text(model.robot(), out.pose) << ": " << limits.joint_label(out.joint)
        << " exceeds its " << (rating == HoldRating::Peak ? "stall limit" : "continuous rating");
    throw NoAnswerError(msg.str());
  }
  return out;
}

std::vector<DurationPoint> payload_vs_time_scale(const DynamicsModel& model,
                                                 const TrajectorySpec& spec, const Payload& unit,
                                                 const TorqueLimits& limits,
                                                 const std::vector<double>& scales,
                                                 const std::function<void(double)>& progress) {
  std::vector<DurationPoint> out;
  TrajectorySamples samples;
  PayloadTorques torques;
  for (const double k : scales) {
    const ScaledLimit m = exact_limit_at_scale(model, spec, unit, limits, k, samples, torques);
    out.push_back({k, m.duration, m.payload_kg, m.reason});
    if (progress) progress(static_cast<double>(out.size()) / static_cast<double>(scales.size()));
  }
  return out;
}

ShortestDuration shortest_duration(const DynamicsModel& model, const TrajectorySpec& spec,
                                   const Payload& unit, const TorqueLimits& limits,
                                   double payload_kg) {
  TrajectorySamples samples;
  PayloadTorques torques;
  ShortestDuration out;
  const auto holds = [&](double k) {
    ++out.evaluations;
    const ScaledLimit m = exact_limit_at_scale(model, spec, unit, limits, k, samples, torques);
    if (!m.sampling_error.empty())
      throw NoAnswerError("slowed down " + fixed(k, 3) + " times, " + m.sampling_error);
    return m.payload_kg >= payload_kg;  // false for NaN
  };
  // Bracket [slow, fast]: slow holds, fast does not (or is the 10^-3 floor).
  double slow = 1.0;
  while (!holds(slow)) {
    if (slow >= 1e3)
      throw NoAnswerError("even a thousand times slower, the motion cannot carry " +
                          std::to_string(payload_kg) + " kg: the static limit is below it");
    slow *= 2.0;
  }
  double fast = slow / 2.0;
  while (fast > 1e-3 && holds(fast)) {
    slow = fast;
    fast = std::max(1e-3, fast / 2.0);
  }
  out.tolerance = 1e-9;
  if (fast <= 1e-3 && holds(fast)) {
    slow = fast;
  } else {
    while (slow - fast > out.tolerance * slow) {
      const double mid = 0.5 * (slow + fast);
      (holds(mid) ? slow : fast) = mid;
    }
  }
  sample_trajectory(spec, &model.robot(), slow, samples);
  out.time_scale = slow;
  out.duration = samples.duration;
  return out;
}

}  // namespace armcap
