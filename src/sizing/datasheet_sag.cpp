// The datasheet's figures of the servos' sag (dynamics/servo_sag.hpp): how far the tool rests
// from where it is sent under the servos' position controllers, and the payload held within a
// tolerance of it, each on the servos at the voltages holding that pose leaves them (the
// supply's, or on a wired supply its wiring's: robot_holding_pose).

#include "sizing/datasheet_sag.hpp"

#include <cmath>
#include <memory>

#include "armcap/core/number_text.hpp"
#include "armcap/dynamics/servo_sag.hpp"
#include "armcap/kinematics/workspace.hpp"
#include "armcap/model/joint_text.hpp"
#include "armcap/sizing/operating_point.hpp"

namespace armcap::detail {

namespace {

// The arm sagging: without wiring one robot for every pose and payload, else the robot on its
// wiring for each hold.
class SaggingArm {
 public:
  SaggingArm(const Robot& robot, const ActuatorCatalog& catalog, const Payload& unit)
      : robot_(robot),
        catalog_(catalog),
        unit_(unit),
        wired_(supply_is_wired(robot,
                               holding_task(Task{}, JointVector::Zero(robot.dof()), unit, 0.0))) {
    if (!wired_)
      fixed_ = std::make_unique<Arm>(
          robot_holding_pose(robot, catalog, JointVector::Zero(robot.dof()), unit, 0.0));
  }
  // The tool's distance from where it is sent, arriving at q as `arrival` says with `kg` (inf
  // where a servo stalls or the arm does not settle).
  double sag(const JointVector& q, double kg, Arrival arrival = Arrival::Lifting) const {
    std::unique_ptr<Arm> own;
    if (wired_) own = std::make_unique<Arm>(robot_holding_pose(robot_, catalog_, q, unit_, kg));
    const Arm& arm = wired_ ? *own : *fixed_;
    Payload p = unit_;
    p.mass = kg;
    const SagResult r = servo_sag(arm.model, q, arrival, kg > 0.0 ? &p : nullptr);
    return r.held ? r.tool_distance : std::numeric_limits<double>::infinity();
  }

 private:
  struct Arm {
    explicit Arm(Robot r) : robot(std::move(r)), model(robot) {}
    Robot robot;
    DynamicsModel model;
  };
  const Robot& robot_;
  const ActuatorCatalog& catalog_;
  Payload unit_;
  bool wired_;
  std::unique_ptr<Arm> fixed_;
};

// The largest payload at q whose sag, lifted into q, stays within `tolerance` (kg): -1 where the
// arm alone sags beyond it; bracketed by doubling, then bisected to a part in 10⁶.
double payload_within(const SaggingArm& arm, const JointVector& q, double tolerance) {
  if (!(arm.sag(q, 0.0) <= tolerance)) return -1.0;
  double lo = 0.0, hi = 0.1;
  for (int k = 0; k < 40 && arm.sag(q, hi) <= tolerance; ++k) lo = hi, hi *= 2;
  while (hi - lo > 1e-6 * hi) {
    const double mid = 0.5 * (lo + hi);
    (arm.sag(q, mid) <= tolerance ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

void sag_figures(const Robot& robot, const ActuatorCatalog& catalog, const Payload& unit,
                 const DatasheetOptions& o, Datasheet& out) {
  SheetPayload& pay = out.payload;
  pay.held_within_tolerance_m =
      o.sag_tolerance.value_or(kSagToleranceOfReach * out.reach_from_axis_m);
  for (int i = 0; i < robot.dof(); ++i) {
    std::string why;
    if (!servo_drive(robot, i, &why)) {
      pay.held_within.reason = pay.sag.reason = "no sag: " + why;
      return;
    }
  }
  const SaggingArm arm(robot, catalog, unit);
  if (pay.rated_peak) {
    pay.sag.pose = pay.rated_peak->pose;
    const double d = arm.sag(pay.sag.pose, 0.0);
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
    const double kg = payload_within(arm, q, pay.held_within_tolerance_m);
    if (kg < 0.0) {
      // The arm alone rests beyond the tolerance: say where, and by how much.
      pay.held_within.value.reset();
      pay.held_within.pose = q;
      pay.held_within.reason =
          "the arm alone rests " + fixed(arm.sag(q, 0.0) * 1000.0, 1) +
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
