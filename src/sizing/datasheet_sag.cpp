// The datasheet's figures of the servos' sag (dynamics/servo_sag.hpp): how far the tool rests
// from where it is sent under the servos' position controllers, and the payload held within a
// tolerance of it.

#include "sizing/datasheet_sag.hpp"

#include <cmath>

#include "armcap/core/number_text.hpp"
#include "armcap/dynamics/servo_sag.hpp"
#include "armcap/kinematics/workspace.hpp"
#include "armcap/model/joint_text.hpp"

namespace armcap::detail {

namespace {

// The tool's distance from where it was sent, arriving at q as `arrival` says with `kg` (inf
// where a servo stalls).
double sag_at(const DynamicsModel& model, const JointVector& q, const Payload& unit, double kg,
              Arrival arrival = Arrival::Lifting) {
  Payload p = unit;
  p.mass = kg;
  const SagResult r = servo_sag(model, q, arrival, kg > 0.0 ? &p : nullptr);
  return r.held ? r.tool_distance : std::numeric_limits<double>::infinity();
}

// The largest payload at q whose sag, lifted into q, stays within `tolerance` (kg): -1 where the
// arm alone sags beyond it; bracketed by doubling, then bisected to a part in 10⁶.
double payload_within(const DynamicsModel& model, const JointVector& q, const Payload& unit,
                      double tolerance) {
  if (!(sag_at(model, q, unit, 0.0) <= tolerance)) return -1.0;
  double lo = 0.0, hi = 0.1;
  for (int k = 0; k < 40 && sag_at(model, q, unit, hi) <= tolerance; ++k) lo = hi, hi *= 2;
  while (hi - lo > 1e-6 * hi) {
    const double mid = 0.5 * (lo + hi);
    (sag_at(model, q, unit, mid) <= tolerance ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

void sag_figures(const Robot& robot, const DynamicsModel& model, const Payload& unit,
                 const DatasheetOptions& o, Datasheet& out) {
  SheetPayload& pay = out.payload;
  for (int i = 0; i < robot.dof(); ++i) {
    std::string why;
    if (!servo_drive(robot, i, &why)) {
      pay.held_within.reason = pay.sag.reason = "no sag: " + why;
      return;
    }
  }
  pay.held_within_tolerance_m =
      o.sag_tolerance.value_or(kSagToleranceOfReach * out.reach_from_axis_m);
  if (pay.rated_peak) {
    pay.sag.pose = pay.rated_peak->pose;
    const double d = sag_at(model, pay.sag.pose, unit, 0.0);
    if (std::isfinite(d))
      pay.sag.value = d;
    else
      pay.sag.reason = "a servo stalls at the rated payload's worst pose under the arm alone";
  } else {
    pay.sag.reason = "no rated (peak) payload, so no worst pose to take it at";
  }
  // The worst of the definitions' worst poses and a grid in the joint limits.
  std::vector<JointVector> poses;
  if (pay.rated_peak) poses.push_back(pay.rated_peak->pose);
  for (const PayloadDefinition& d : pay.definitions)
    if (d.figure.value && d.figure.pose.size() == robot.dof()) poses.push_back(d.figure.pose);
  visit_region_grid(joint_limit_region(robot), static_cast<double>(kSagSurveyPoses),
                    [&](const JointVector& q) { poses.push_back(q); });
  for (const JointVector& q : poses) {
    const double kg = payload_within(model, q, unit, pay.held_within_tolerance_m);
    if (kg < 0.0) {
      // The arm alone rests beyond the tolerance: say where, and by how much.
      pay.held_within.value.reset();
      pay.held_within.pose = q;
      pay.held_within.reason =
          "the arm alone rests " + fixed(sag_at(model, q, unit, 0.0) * 1000.0, 1) +
          " mm from where it is sent at " + pose_text(robot, q) + ", lifted into it, beyond " +
          fixed(pay.held_within_tolerance_m * 1000.0, 1) + " mm (--sag-tolerance)";
      return;
    }
    if (!pay.held_within.value || kg < *pay.held_within.value) {
      pay.held_within.value = kg;
      pay.held_within.pose = q;
    }
  }
}

}  // namespace armcap::detail
