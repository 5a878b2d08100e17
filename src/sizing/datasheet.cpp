#include "armcap/sizing/datasheet.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "armcap/capacity/payload_exact.hpp"
#include "armcap/capacity/payload_optimize.hpp"
#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "armcap/model/actuator_masses.hpp"
#include "armcap/model/supply_voltage.hpp"
#include "armcap/sizing/operating_point.hpp"
#include "armcap/sizing/power.hpp"
#include "armcap/trajectory/trajectory.hpp"
#include "sizing/datasheet_sag.hpp"
#include "sizing/datasheet_survey.hpp"

namespace armcap {

namespace {

using detail::SheetSetup;

// The task the limits come from: the user's, else every joint with a torque limit checked at
// its peak, without safety factors.
Task limits_task(const Robot& robot, const DatasheetOptions& o) {
  if (o.task) return *o.task;
  Task t;
  t.name = "datasheet";
  for (int j = 0; j < robot.dof(); ++j)
    if (robot.joint(j).actuator || robot.joint(j).effort_limit) t.check_joints.push_back(j + 1);
  return t;
}

// Mass: the moving links, and the servos where the file's links exclude them.
void masses(const Robot& at_supply, Datasheet& out) {
  out.servos_in_links = at_supply.description().link_masses_include_actuators;
  for (int j = 0; j < at_supply.dof(); ++j) {
    const JointDescription& d = at_supply.joint(j);
    out.link_mass_kg += d.link.mass;
    if (!out.servos_in_links && d.actuator && d.actuator->mass)
      out.servo_mass_kg += *d.actuator->mass;
  }
  out.mass_kg = out.link_mass_kg + out.servo_mass_kg;
}

// Reach from joint 1's axis and from the base, and the volume of the cells the tool point
// visits, over random poses in the joint limits.
void reach_and_volume(const Robot& robot, const DatasheetOptions& o, Datasheet& out) {
  const Eigen::Vector3d base = pose_transform(robot.description().base).translation();
  const double extent = std::max(reach_bound(robot), 1e-6);
  const double cell = 2.0 * extent / o.volume_cells;
  const long long side = o.volume_cells + 1;
  std::unordered_set<long long> cells;
  WorkspaceOptions w;
  w.random = o.volume_poses;
  out.workspace = sample_workspace(robot, w, [&](const Eigen::Vector3d& p, const JointVector&) {
    out.reach_from_base_m = std::max(out.reach_from_base_m, (p - base).norm());
    const auto index = [&](double x) {
      return static_cast<long long>(std::floor((x + extent) / cell));
    };
    cells.insert((index(p.x()) * side + index(p.y())) * side + index(p.z()));
  });
  // The workspace's reach from joint 1's axis, the one every command names "reach".
  if (robot.joint(0).type == JointType::Revolute)
    out.reach_from_axis_m = out.workspace.reach_from_axis;
  out.volume_cell_m = cell;
  out.volume_m3 = static_cast<double>(cells.size()) * cell * cell * cell;
}

// Each joint's range, and its largest speed: its servo's no-load speed at the voltage it runs
// at, or the file's velocity limit, whichever is lower.
void joint_ranges_and_speeds(const Robot& robot, Datasheet& out) {
  out.joints.resize(static_cast<std::size_t>(robot.dof()));
  for (int j = 0; j < robot.dof(); ++j) {
    const JointDescription& d = robot.joint(j);
    SheetJoint& s = out.joints[static_cast<std::size_t>(j)];
    s.name = d.name;
    s.lower = d.limits.lower;
    s.upper = d.limits.upper;
    s.continuous = d.limits.continuous;
    if (d.actuator) {
      s.max_speed.value = d.actuator->no_load_speed;
      s.speed_source =
          "no-load speed of " + d.actuator->name + " at " + fixed(d.actuator->voltage, 1) + " V";
    }
    if (d.limits.velocity && (!s.max_speed.value || *d.limits.velocity < *s.max_speed.value)) {
      s.max_speed.value = *d.limits.velocity;
      s.speed_source = "the file's velocity limit";
    }
    if (!s.max_speed.value) s.max_speed.reason = "neither a servo nor a velocity limit bounds it";
  }
}

// Held still anywhere in the joint limits, against the peak limits and the continuous ratings.
void rated_payloads(const SheetSetup& s, SheetPayload& pay) {
  if (!s.limited) {
    pay.rated_peak_reason = pay.rated_continuous_reason = detail::kNoTorqueLimit;
    return;
  }
  const PoseRegion box = joint_limit_region(s.robot);
  for (const HoldRating rating : {HoldRating::Peak, HoldRating::Continuous}) {
    const bool peak = rating == HoldRating::Peak;
    try {
      (peak ? pay.rated_peak : pay.rated_continuous) =
          rated_payload(s.model, s.unit, s.limits, box, nullptr, rating);
    } catch (const NoAnswerError& e) {
      (peak ? pay.rated_peak_reason : pay.rated_continuous_reason) = e.what();
    }
  }
  // Unbounded against continuous ratings means no joint has one: no figure, not an infinite one.
  if (pay.rated_continuous && pay.rated_continuous->joint < 0) {
    pay.rated_continuous_reason = pay.rated_continuous->unbounded_reason;
    pay.rated_continuous.reset();
  }
}

// The figure to quote: the rated payload against the peak limits, which is what makers print
// as "payload" (held anywhere in reach); the others say how much of it survives.
void quote_payload(SheetPayload& pay, const std::string& definition) {
  if (definition != "anywhere") {
    const auto d = std::find_if(pay.definitions.begin(), pay.definitions.end(),
                                [&](const PayloadDefinition& x) { return x.name == definition; });
    if (d == pay.definitions.end())
      throw ArgumentError("payload-definition", quoted_value(definition) +
                                                    " is not one of anywhere, "
                                                    "within_reach_fraction, full_reach, near_base");
    pay.quoted_definition = d->name;
    pay.quoted = d->figure;
    return;
  }
  pay.quoted_definition = "rated (peak)";
  pay.quoted.value = rated_figure(pay.rated_peak);
  if (pay.quoted.value) {
    pay.quoted.pose = pay.rated_peak->pose;
    pay.quoted.joint = pay.rated_peak->joint;
  } else {
    pay.quoted.reason = pay.rated_peak ? pay.rated_peak->unbounded_reason : pay.rated_peak_reason;
  }
}

// The force along each axis at the force pose: given, or where the rated payload is hardest to
// hold. That pose is in the joint limits too, so the guaranteed force is no more than its force.
void force_table(const SheetSetup& s, const DatasheetOptions& o, Datasheet& out) {
  if (o.force_pose) {
    s.robot.check_joint_vector(*o.force_pose, "--q");
    out.force_pose = *o.force_pose;
  } else {
    const SheetPayload& pay = out.payload;
    out.force_pose = pay.rated_peak ? pay.rated_peak->pose : joint_limit_region(s.robot).lower;
  }
  if (!s.limited) {
    out.force_reason = detail::kNoTorqueLimit;
    return;
  }
  DynamicsData data;
  const Jacobian J = jacob0(s.robot, out.force_pose);
  const JointVector g = gravity_torque(s.model, data, out.force_pose);
  const Eigen::MatrixXd Jv = J.topRows<3>();
  const double largest = Jv.jacobiSvd().singularValues()(0);
  for (std::size_t k = 0; k < 6; ++k) {
    const Eigen::Vector3d d = axis_direction(static_cast<int>(k));
    out.force_felt_share[k] = largest > 0.0 ? (Jv.transpose() * d).norm() / largest : 0.0;
    out.force_max[k] = tool_force_along(J, g, s.limits, d, &s.model);
    if (out.force_max[k].newtons < out.force_guaranteed[k].newtons) {
      out.force_guaranteed[k] = out.force_max[k];
      out.force_guaranteed_pose[k] = out.force_pose;
    }
  }
}

// The current standing by, holding `pose` still for a second (two equal waypoints), every servo
// stalled, and, `along_task`, the mean and peak along the task.
SheetPower power_sheet(const Robot& robot, const ActuatorCatalog& catalog, const Task& task,
                       const JointVector& pose, bool along_task) {
  const Task hold = holding_task(task, pose, Payload{}, 0.0);
  const PowerResult held =
      power_analysis(robot, hold, sample_trajectory(hold.trajectory, &robot), catalog);
  SheetPower s;
  if (held.supply) s.voltage = held.supply->voltage;
  for (const JointPower& j : held.joints) s.idle_A += j.model.idle_current;
  for (int j = 0; j < robot.dof(); ++j)
    s.idle_given =
        s.idle_given || (robot.joint(j).actuator && robot.joint(j).actuator->idle_current);
  s.hold_A = held.hold_current.sum();
  s.all_stalled_A = held.bus.all_stalled_wired.value_or(held.bus.all_stalled);
  if (held.bus.all_stalled_wired) s.all_stalled_supply_A = held.bus.all_stalled;
  s.warnings = held.warnings;
  if (along_task) {
    const PowerResult moving =
        power_analysis(robot, task, sample_trajectory(task.trajectory, &robot), catalog);
    s.typical_A = moving.bus.current_mean;
    s.peak_A = moving.bus.current_peak;
  }
  return s;
}

// The servos on the wiring while the arm holds `kg` (of `unit`'s shape) still at `pose`: each
// at the voltage the hold's current leaves it.
Robot robot_holding(const Robot& robot_in, const Robot& at_supply, const Task& task,
                    const ActuatorCatalog& catalog, const JointVector& pose, const Payload& unit,
                    double kg) {
  const Task hold = holding_task(task, pose, unit, kg);
  return robot_on_wiring(robot_in, hold, catalog, sample_trajectory(hold.trajectory, &at_supply),
                         kg);
}

// On a wired supply the servos hold at the voltages that holding the rated payload at its worst
// pose leaves them: the rated payload is that fixed point (payload_fixed_point), and every figure
// of the sheet is taken at those voltages. The supply's own voltages where the arm cannot hold
// itself (the sheet then says why).
Robot robot_holding_rated_payload(const Robot& robot_in, const Robot& at_supply, const Task& task,
                                  const ActuatorCatalog& catalog, const Payload& unit) {
  if (!supply_is_wired(robot_in, task) || !TorqueLimits::any_given(at_supply, task))
    return at_supply;
  const PoseRegion box = joint_limit_region(at_supply);
  JointVector pose = 0.5 * (box.lower + box.upper);  // each round's worst pose, for the next
  Robot last = at_supply;
  int rounds = 0;
  try {
    payload_fixed_point(
        0.0,
        [&](double m) {
          last = robot_holding(robot_in, at_supply, task, catalog, pose, unit, m);
          const Robot moving = with_own_actuator_masses(last);
          const RatedPayload r =
              rated_payload(DynamicsModel(moving), unit, TorqueLimits(moving, task), box);
          if (r.joint >= 0) pose = r.pose;
          return r.payload_kg;
        },
        rounds);
  } catch (const NoAnswerError&) {
    return at_supply;
  }
  return last;
}

// On a wired supply, each maker's definition at its own operating point: the payload a hold at
// its worst pose carries at the voltages holding it leaves the servos (payload_fixed_point), what
// `payload` gives for that hold, where the survey took the voltages of the rated payload's.
void hold_definitions_at_their_voltages(const Robot& robot_in, const Robot& at_supply,
                                        const Task& task, const ActuatorCatalog& catalog,
                                        const Payload& unit, SheetPayload& pay) {
  if (!supply_is_wired(robot_in, task)) return;
  for (PayloadDefinition& d : pay.definitions) {
    if (d.name == "anywhere" || !d.figure.value) continue;
    const JointVector pose = d.figure.pose;
    int rounds = 0;
    try {
      d.figure.value = payload_fixed_point(
          *d.figure.value,
          [&](double m) {
            const Robot on = with_own_actuator_masses(
                robot_holding(robot_in, at_supply, task, catalog, pose, unit, m));
            DynamicsData data;
            return static_payload_limit(DynamicsModel(on), data, pose, unit, TorqueLimits(on, task),
                                        &d.figure.joint);
          },
          rounds);
    } catch (const NoAnswerError& e) {
      d.figure.value.reset();
      d.figure.reason = e.what();
    }
  }
}

}  // namespace

std::optional<double> rated_figure(const std::optional<RatedPayload>& rated) {
  if (rated && rated->joint >= 0) return rated->payload_kg;
  return std::nullopt;
}

Datasheet datasheet(const Robot& robot_in, const ActuatorCatalog& catalog,
                    const DatasheetOptions& o) {
  Datasheet out;
  const Task task = limits_task(robot_in, o);
  const Robot at_supply = robot_at_supply(robot_in, task, catalog);
  // The task's payload shape, else a point mass at the tool point.
  Payload unit;
  if (o.task) {
    unit = unit_payload(o.task->payload.body);
  } else {
    unit.mass = 1.0;
    unit.com = at_supply.tool_point_in_payload_frame();
  }
  const Robot robot = with_own_actuator_masses(
      robot_holding_rated_payload(robot_in, at_supply, task, catalog, unit));
  out.robot = robot.name();
  out.dof = robot.dof();
  masses(at_supply, out);
  reach_and_volume(robot, o, out);
  out.dh_standard = dh_form(robot, DhConvention::Standard);
  out.dh_modified = dh_form(robot, DhConvention::Modified);
  joint_ranges_and_speeds(robot, out);
  for (int j = 0; j < robot.dof(); ++j) {
    const auto& a = robot.joint(j).actuator;
    if (joint_armature(a ? &*a : nullptr,
                       robot.description().joints[static_cast<std::size_t>(j)].armature) <= 0.0)
      out.joints_without_armature.push_back(j);
  }

  const bool limited = TorqueLimits::any_given(robot, task);
  const TorqueLimits limits = limited ? TorqueLimits(robot, task) : TorqueLimits::none(robot);
  const DynamicsModel model(robot);
  out.payload.com = unit.com;
  const SheetSetup setup{robot, limits, model, unit, limited, o.survey_poses};
  out.payload.peak_factor = task.peak_factor;
  out.payload.continuous_factor = task.continuous_factor;
  rated_payloads(setup, out.payload);
  detail::survey_worst_cases(setup, out);
  hold_definitions_at_their_voltages(robot_in, at_supply, task, catalog, unit, out.payload);
  detail::survey_dynamic_payload(setup, out);
  quote_payload(out.payload, o.quoted_definition);
  // Each sag on the servos at the voltages its own hold leaves them (as accuracy's), not the arm
  // holding the rated payload on its wiring.
  detail::sag_figures(robot_in, catalog, unit, o, out);
  force_table(setup, o, out);
  try {
    out.power = power_sheet(at_supply, catalog, task, out.force_pose, o.task != nullptr);
  } catch (const InputError& e) {
    out.power_reason = e.message();
  }
  out.claims = check_claims(out, robot.description().claims);
  if (!out.servos_in_links)
    out.notes.push_back(
        "the servos' masses are added at their joints (the file's links exclude them)");
  out.notes.push_back(
      "held still, a servo with BAM's gearbox friction gives the least torque that holds (the "
      "friction helping); from rest (the accelerations) its friction is not counted");
  return out;
}

}  // namespace armcap
