#include "sizing/datasheet_survey.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <Eigen/SVD>

#include "armcap/capacity/dynamic_payload.hpp"
#include "armcap/capacity/payload_exact.hpp"
#include "armcap/capacity/payload_optimize.hpp"
#include "armcap/capacity/tool_capability.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/dynamics/crba.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/kinematics/accuracy.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "armcap/kinematics/zonotope.hpp"
#include "armcap/model/joint_text.hpp"

namespace armcap::detail {

namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// The poses accuracy visits at most (each costs 2^n forward kinematics).
constexpr long long kAccuracyPoses = 2000;

// Keeps the largest (or, `lowest`, the least) value a figure takes, and where; a figure that
// has a reason to have none is left alone.
void keep_extreme(SheetFigure& f, double v, const JointVector& q, bool lowest) {
  if (!f.reason.empty()) return;
  if (!f.value || (lowest ? v < *f.value : v > *f.value)) {
    f.value = v;
    f.pose = q;
  }
}

// The joints' errors the accuracy counts: each servo's resolution and half its backlash, either
// way; zero where the servo gives no resolution (named in `basis`).
struct JointErrors {
  JointVector error;
  JointVector resolution;  // the part that varies on every return to a pose: the encoder's step
  JointVector compliance;  // rad per N·m: 1/stiffness, 0 for a rigid gear train
  bool any = false, compliant = false;
  std::string basis;
};
JointErrors joint_errors(const Robot& robot) {
  JointErrors e;
  e.error.resize(robot.dof());
  e.error.setZero();
  e.resolution = e.error;
  e.compliance.resize(robot.dof());
  e.compliance.setZero();
  std::string exact;
  for (int j = 0; j < robot.dof(); ++j) {
    const auto& a = robot.joint(j).actuator;
    if (a && a->stiffness && robot.joint(j).type == JointType::Revolute) {
      e.compliance(j) = 1.0 / *a->stiffness;
      e.compliant = true;
    }
    if (a && a->resolution) {
      e.error(j) = *a->resolution + 0.5 * a->backlash.value_or(0.0);
      e.resolution(j) = *a->resolution;
      e.any = true;
    } else {
      exact += (exact.empty() ? "" : ", ") + std::to_string(j + 1);
    }
  }
  e.basis = "each servo's resolution and half its backlash, either way";
  if (!exact.empty()) e.basis += " (joints " + exact + " give none: counted exact)";
  if (e.compliant)
    e.basis +=
        ", about the pose its gear trains' stiffness lets the arm sag to under the rated "
        "payload";
  return e;
}

}  // namespace

void survey_worst_cases(const SheetSetup& s, Datasheet& out) {
  const Robot& robot = s.robot;
  const int n = robot.dof();
  JointVector speed_box(n);
  bool speeds_known = true;
  for (int j = 0; j < n; ++j) {
    const auto& v = out.joints[static_cast<std::size_t>(j)].max_speed.value;
    speeds_known = speeds_known && v.has_value();
    speed_box(j) = v.value_or(0.0);
  }
  const bool enumerable = n <= kMaxZonotopeCorners;
  const char* too_many = "too many joints to enumerate the polytope's vertices";
  for (auto* f : {&out.tool_max_speed, &out.tool_guaranteed_speed})
    if (!speeds_known || !enumerable)
      f->reason = speeds_known ? too_many : "a joint's speed is not bounded";
  for (auto* f : {&out.tool_max_acceleration, &out.tool_guaranteed_acceleration})
    if (!s.limited || !enumerable) f->reason = s.limited ? too_many : kNoTorqueLimit;
  for (DirectionalForce& f : out.force_guaranteed) f.newtons = kUnbounded;
  for (SheetJoint& j : out.joints) {
    if (s.limited)
      j.max_acceleration.value = kUnbounded;
    else
      j.max_acceleration.reason = kNoTorqueLimit;
  }
  const JointErrors errors = joint_errors(robot);
  const bool accuracy_known = (errors.any || errors.compliant) && n <= kMaxAccuracyJoints;
  // The rated payload hanging, for the sag: none where the arm has no rated payload.
  Payload hanging = s.unit;
  hanging.mass = rated_figure(out.payload.rated_peak).value_or(0.0);
  hanging.inertia = s.unit.inertia * hanging.mass;
  double accuracy_sum = 0.0;
  long long accuracy_count = 0, visited = 0;
  const long long accuracy_stride = std::max<long long>(1, s.poses / kAccuracyPoses);
  double maximum = -kUnbounded;
  // The makers' definitions held to a share of the reach, each the least over its poses.
  struct Within {
    Within(const char* n, double low, double high, std::string s)
        : name(n), lo(low), hi(high), sentence(std::move(s)) {}
    const char* name;
    double lo, hi;  // the tool's distance from joint 1's axis, as shares of the reach
    std::string sentence;
    SheetFigure least;
    bool seen = false;
  };
  const auto percent = [](double f) { return fixed(100.0 * f, 0) + " %"; };
  std::vector<Within> within = {
      {"within_reach_fraction", 0.0, kWorkingReachFraction,
       "held still anywhere with the tool within " + percent(kWorkingReachFraction) +
           " of the reach from joint 1's axis, at its worst pose there (Trossen's working "
           "payload)"},
      {"full_reach", kFullReachFraction, kUnbounded,
       "held still with the tool at full reach (" + percent(kFullReachFraction) +
           " of it out from joint 1's axis, or more), at its worst pose there"},
      {"near_base", 0.0, kNearBaseFraction,
       "held still with the tool within " + percent(kNearBaseFraction) +
           " of the reach from joint 1's axis, at its worst pose there (near the base)"}};
  const AxisLine axis = first_joint_axis(robot);
  // The guaranteed figures over the well-conditioned poses; over every pose too, for an arm
  // that has none (a planar arm never moves its tool out of its plane).
  SheetFigure any_speed = out.tool_guaranteed_speed,
              any_acceleration = out.tool_guaranteed_acceleration;
  long long ill_conditioned = 0;
  JointMatrix M;
  DynamicsData data;
  const PoseRegion box = joint_limit_region(robot);
  out.survey_per_joint =
      visit_region_grid(box, static_cast<double>(s.poses), [&](const JointVector& q) {
        const Jacobian J = jacob0(robot, q);
        const Eigen::Vector3d tip = fkine(robot, q).translation();
        // An arm of fewer than three joints spans no volume: never well conditioned.
        const Eigen::VectorXd sigma =
            Eigen::JacobiSVD<Eigen::MatrixXd>(J.topRows(3)).singularValues();
        const bool conditioned =
            sigma.size() == 3 && sigma(0) > 0.0 && sigma(2) >= kWellConditioned * sigma(0);
        ill_conditioned += conditioned ? 0 : 1;
        if (speeds_known && enumerable) {
          const ToolRates r = tool_speed(J, speed_box);
          keep_extreme(out.tool_max_speed, r.largest, q, false);
          keep_extreme(any_speed, r.guaranteed, q, true);
          if (conditioned) keep_extreme(out.tool_guaranteed_speed, r.guaranteed, q, true);
        }
        if (s.limited) {
          const JointVector g = gravity_torque(s.model, data, q);
          crba(s.model, data, q, M);
          const JointVector a = rest_joint_accelerations(M, g, s.limits);
          for (int j = 0; j < n; ++j)
            keep_extreme(out.joints[static_cast<std::size_t>(j)].max_acceleration, a(j), q, true);
          if (enumerable) {
            const ToolRates r = tool_acceleration_at_rest(J, M, g, s.limits);
            keep_extreme(out.tool_max_acceleration, r.largest, q, false);
            keep_extreme(any_acceleration, r.guaranteed, q, true);
            if (conditioned) keep_extreme(out.tool_guaranteed_acceleration, r.guaranteed, q, true);
          }
          for (std::size_t k = 0; k < 6; ++k) {
            const DirectionalForce f =
                tool_force_along(J, g, s.limits, axis_direction(static_cast<int>(k)), &s.model);
            if (f.newtons < out.force_guaranteed[k].newtons || visited == 0) {
              out.force_guaranteed[k] = f;
              out.force_guaranteed_pose[k] = q;
            }
          }
          // The maximum payload: held still at the best pose at least half the reach out; the
          // makers' definitions: at the worst pose of their share of the reach.
          const double share = axis.distance(tip) / out.reach_from_axis_m;
          const bool any =
              share >= 0.5 || std::any_of(within.begin(), within.end(), [&](const Within& w) {
                return share >= w.lo && share <= w.hi;
              });
          if (any) {
            int joint = -1;
            const double m = static_payload_limit(s.model, data, q, s.unit, s.limits, &joint);
            if (share >= 0.5 && m > maximum) {
              maximum = m;
              out.payload.maximum.pose = q;
              out.payload.maximum.joint = joint;
            }
            for (Within& w : within)
              if (share >= w.lo && share <= w.hi && (!w.seen || m < *w.least.value)) {
                w.seen = true;
                w.least.value = m;
                w.least.pose = q;
                w.least.joint = joint;
              }
          }
        }
        if (accuracy_known && visited % accuracy_stride == 0) {
          // The servos hold the weight through their gear trains, which give by τ/k: the error box
          // sits about that sagged pose, and its distance from the nominal tool point adds to every
          // corner's error (a bound, by the triangle inequality; the RMS adds in quadrature, the
          // corners' errors averaging out).
          JointVector sagged = q;
          if (errors.compliant)
            sagged -= errors.compliance.cwiseProduct(gravity_torque(s.model, data, q, &hanging));
          const AccuracyResult r = position_accuracy(robot, sagged, errors.error);
          const double sag = (r.nominal - tip).norm();
          keep_extreme(out.accuracy_max_m, sag + r.worst_norm, q, false);
          // Returning to the pose the same way under the same load, the backlash and the sag
          // come back alike: what varies is where each servo stops, within half an encoder step
          // of its goal (ISO 9283's repeatability: the spread about the returns' mean).
          keep_extreme(out.repeatability_m,
                       position_accuracy(robot, q, 0.5 * errors.resolution).worst_norm, q, false);
          accuracy_sum += sag * sag + r.rms_norm * r.rms_norm;
          ++accuracy_count;
        }
        ++visited;
      }).per_joint;
  out.survey_poses = visited;
  if (ill_conditioned == visited) {  // no pose keeps every direction: the survey's least
    out.tool_guaranteed_speed = any_speed;
    out.tool_guaranteed_acceleration = any_acceleration;
    out.guaranteed_near_singular = true;
  } else {
    out.ill_conditioned_poses = ill_conditioned;
  }
  if (accuracy_known) {
    out.accuracy_rms_m.value = std::sqrt(accuracy_sum / static_cast<double>(accuracy_count));
    out.accuracy_basis = errors.basis;
  } else {
    out.accuracy_max_m.reason = out.accuracy_rms_m.reason = out.repeatability_m.reason =
        n > kMaxAccuracyJoints ? "too many joints to enumerate the error box's corners"
                               : "no servo gives its resolution or its stiffness";
  }
  PayloadDefinition anywhere;
  anywhere.name = "anywhere";
  anywhere.definition =
      "held still anywhere in reach, at its worst pose (the rated (peak) payload)";
  anywhere.figure.value = rated_figure(out.payload.rated_peak);
  if (out.payload.rated_peak) {
    anywhere.figure.pose = out.payload.rated_peak->pose;
    anywhere.figure.joint = out.payload.rated_peak->joint;
  }
  if (!anywhere.figure.value)
    anywhere.figure.reason = out.payload.rated_peak ? out.payload.rated_peak->unbounded_reason
                                                    : out.payload.rated_peak_reason;
  out.payload.definitions = {anywhere};
  for (Within& w : within) {
    PayloadDefinition d;
    d.name = w.name;
    d.definition = w.sentence;
    d.figure = w.least;
    if (d.name == "within_reach_fraction") d.fraction = kWorkingReachFraction;
    const auto none = [&](const char* why) {
      d.figure.value.reset();
      d.figure.reason = why;
    };
    if (!s.limited)
      none(kNoTorqueLimit);
    else if (!w.seen)
      none("no pose of the survey puts the tool there");
    else if (*d.figure.value == kUnbounded)
      none(kUnfeltReason);
    else if (*d.figure.value < 0.0)
      none("the arm cannot hold itself at every such pose");
    out.payload.definitions.push_back(d);
  }
  SheetFigure& best = out.payload.maximum;
  if (!s.limited)
    best.reason = kNoTorqueLimit;
  else if (maximum == kUnbounded)
    best.reason = kUnfeltReason;
  else if (maximum < 0.0)
    best.reason = "the arm cannot hold itself anywhere half its reach out";
  else
    best.value = maximum;
}

void survey_dynamic_payload(const SheetSetup& s, Datasheet& out) {
  SheetFigure& dynamic = out.payload.dynamic;
  if (!s.limited) {
    dynamic.reason = kNoTorqueLimit;
    return;
  }
  const std::optional<RatedPayload>& rated = out.payload.rated_peak;
  if (!rated || !std::isfinite(rated->payload_kg)) {
    dynamic.reason =
        rated ? kUnfeltReason : "no rated (peak) payload, whose pose it passes through";
    return;
  }
  const int n = s.robot.dof();
  JointVector speed(n);
  for (int j = 0; j < n; ++j)
    speed(j) = out.joints[static_cast<std::size_t>(j)].max_speed.value.value_or(kUnbounded);
  const DynamicTestMotion motion = dynamic_test_motion(s.model, s.limits, rated->pose, speed);
  dynamic.pose = rated->pose;
  if (!motion.reason.empty()) {
    dynamic.reason = motion.reason;
    return;
  }
  DynamicsData data;
  PayloadTorques torques;
  payload_torques(s.model, data, motion.samples, s.unit, torques);
  try {
    const PayloadLimit limit = exact_peak_limit(torques, motion.samples, s.limits);
    // At most the rated payload: the test motion stands where it is worst, at speed.
    const bool rated_binds = limit.payload_kg >= rated->payload_kg;
    dynamic.value = rated_binds ? rated->payload_kg : limit.payload_kg;
    dynamic.joint = rated_binds ? rated->joint : limit.joint;
    if (!rated_binds) dynamic.pose = motion.samples.q.col(static_cast<Eigen::Index>(limit.sample));
  } catch (const NoAnswerError& e) {
    dynamic.reason = std::string("along the test motion: ") + e.what();
  }
}

}  // namespace armcap::detail
