// Actuator selection along a task, with the chosen actuators' masses fed back into the arm.

#include "armcap/sizing/sizing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/model/electrical.hpp"
#include "armcap/model/joint_text.hpp"
#include "armcap/model/supply_voltage.hpp"
#include "armcap/model/thermal_cycle.hpp"
#include "armcap/model/torque_limits.hpp"

namespace armcap {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The objective's key, smaller is better; ties go to the lower utilization.
double objective_key(const ActuatorFit& fit, SizingObjective objective) {
  switch (objective) {
    case SizingObjective::Mass:
      return fit.actuator->mass.value_or(kInf);
    case SizingObjective::Cost:
      return fit.actuator->cost.value_or(kInf);
    case SizingObjective::Margin:
      break;
  }
  return fit.utilization();
}

std::string requirement_text(const JointRequirement& r) {
  std::ostringstream s;
  s.precision(4);
  s << "peak " << r.peak_torque << " N·m, RMS " << r.rms_torque << " N·m, speed up to "
    << r.peak_speed << " rad/s";
  return s.str();
}

// The catalog's entries, shared by the fits that name them.
using CatalogEntries = std::vector<std::shared_ptr<const Actuator>>;

JointSizing choose(const Robot& robot, int j, const TrajectorySamples& samples,
                   const TaskRequirements& req, const ActuatorCatalog& catalog,
                   const CatalogEntries& entries, const Task& task, SizingObjective objective) {
  JointSizing out;
  out.requirement = req.joints[static_cast<std::size_t>(j)];
  const ActuatorFit* best = nullptr;
  const ActuatorFit* closest = nullptr;
  const double ambient = ambient_temperature(task, robot.description().ambient_temperature);
  for (const auto& a : entries)
    out.candidates.push_back(fit_actuator(a, j, samples, req, task, ambient));
  for (const ActuatorFit& fit : out.candidates) {
    if (!closest || fit.utilization() < closest->utilization()) closest = &fit;
    if (!fit.feasible()) continue;
    if (!best) {
      best = &fit;
      continue;
    }
    const double key = objective_key(fit, objective), best_key = objective_key(*best, objective);
    if (key < best_key || (key == best_key && fit.utilization() < best->utilization())) best = &fit;
  }
  const std::string who = joint_label(robot, j);
  if (!best) {
    std::ostringstream msg;
    msg << who << ": no actuator in " << catalog.file << " meets "
        << requirement_text(out.requirement) << " with the factors " << task.peak_factor
        << " (peak) and " << task.continuous_factor << " (continuous)";
    if (closest)
      msg << "; the closest, " << closest->actuator->name << ", would run at "
          << closest->utilization() * 100.0 << " % of what it allows";
    throw NoAnswerError(msg.str());
  }
  if (objective == SizingObjective::Cost && !best->actuator->cost)
    throw InputError(catalog.file, "/actuators",
                     "the cost objective needs prices (\"cost\"), and no actuator that fits " +
                         who + " has one");
  out.chosen = *best;
  return out;
}

// The candidates: every catalog entry as described, or, where the task's supply (else the
// robot's) sets one voltage for the arm, each servo family once at that voltage, its entry
// there or linear between two (actuator_at_voltage), a family the catalog does not describe
// around it left out, as the sweep leaves it out: no servo is judged at a voltage it does not
// run at.
CatalogEntries candidates_at_supply(const Robot& robot, const Task& task,
                                    const ActuatorCatalog& catalog) {
  CatalogEntries entries;
  const std::optional<Supply>& supply = task_supply(robot, task);
  std::vector<std::string> families;
  for (const Actuator& a : catalog.actuators) {
    if (!supply) {
      entries.push_back(std::make_shared<const Actuator>(a));
      continue;
    }
    const std::string family = a.name.substr(0, a.name.rfind('@'));
    if (std::find(families.begin(), families.end(), family) != families.end()) continue;
    families.push_back(family);
    try {
      entries.push_back(
          std::make_shared<const Actuator>(actuator_at_voltage(a, supply->voltage, catalog, "")));
    } catch (const InputError&) {  // not described around the supply's voltage
    }
  }
  if (entries.empty())
    throw InputError(
        catalog.file, "/actuators",
        "no servo of the catalog is described at the supply's " + fixed(supply->voltage, 2) + " V");
  return entries;
}

}  // namespace

SizingObjective sizing_objective(const std::string& name) {
  if (name == "mass") return SizingObjective::Mass;
  if (name == "cost") return SizingObjective::Cost;
  if (name == "margin") return SizingObjective::Margin;
  throw ArgumentError("objective", "must be mass, cost or margin, got " + quoted_value(name));
}

double ActuatorFit::utilization() const {
  return std::max({peak_utilization, rms_checked ? rms_utilization : 0.0, speed_utilization});
}

bool ActuatorFit::over_a_rating() const {
  return std::max({peak_utilization, rms_utilization, speed_utilization}) > 1.0;
}

std::string ActuatorFit::utilizations_text(const std::string& unchecked) const {
  return utilization_text(peak_utilization) + " / " +
         utilization_text(rms_utilization, rms_checked ? "" : unchecked) +
         (thermal ? " heat" : "") + " / " + utilization_text(speed_utilization);
}

ActuatorFit fit_actuator(std::shared_ptr<const Actuator> candidate, int joint,
                         const TrajectorySamples& samples, const TaskRequirements& requirements,
                         const Task& task, double ambient) {
  const double peak_factor = task.peak_factor, continuous_factor = task.continuous_factor;
  ActuatorFit fit;
  fit.actuator = std::move(candidate);
  fit.rms_checked = task.check_rms;
  const Actuator& actuator = *fit.actuator;
  const JointRequirement& r = requirements.joints[static_cast<std::size_t>(joint)];
  // The candidate's own torques: its armature and gearbox friction, not the robot's servo's.
  const ServoTorques tau = servo_torques(actuator, joint, samples, requirements);
  for (Eigen::Index k = 0; k < samples.t.size(); ++k) {
    const double u = utilization_ratio(tau.torque(k),
                                       actuator.peak_torque_at(samples.qd(joint, k)) / peak_factor);
    if (u > fit.peak_utilization) {
      fit.peak_utilization = u;
      fit.peak_sample = static_cast<std::size_t>(k);
    }
  }
  fit.rms_utilization = requirements.weights.rms(tau.torque, tau.hold) /
                        (actuator.continuous_torque() / continuous_factor);
  fit.speed_utilization = r.peak_speed / actuator.no_load_speed;
  if (ElectricalModel::known(actuator)) {
    const ElectricalModel m = ElectricalModel::of(actuator);
    const Eigen::VectorXd current = m.motor_currents(tau.torque);
    const double hold = m.motor_current(tau.hold);
    fit.motor_current_peak = requirements.weights.peak(current, hold);
    fit.motor_current_rms = requirements.weights.rms(current, hold);
    if (actuator.thermal) {
      // The heat judges it: the cycle repeated without end, the torques times the factor.
      fit.thermal = true;
      const double peak = repeated_cycle_peak(*actuator.thermal, ambient, m, samples.t,
                                              samples.qd.row(joint).transpose(), tau.torque,
                                              samples.rest, tau.hold, continuous_factor);
      if (std::isfinite(peak)) fit.steady_state_peak = peak;
      fit.rms_utilization = heat_utilization(*actuator.thermal, ambient, peak);
    }
  }
  return fit;
}

SizingResult size_actuators(const Robot& robot, const TrajectorySamples& samples,
                            const Payload* payload, const ActuatorCatalog& catalog,
                            const Task& task, SizingObjective objective) {
  const int n = robot.dof();
  for (int j = 0; j < n; ++j)
    if (robot.joint(j).type == JointType::Prismatic)
      throw InputError(task.file, "",
                       joint_label(robot, j) + " is prismatic; the catalog's actuators are rotary");
  if (catalog.actuators.empty()) throw InputError(catalog.file, "", "the catalog is empty");
  SizingResult out;
  out.actuator_masses_added = !robot.description().link_masses_include_actuators;
  out.joints.resize(static_cast<std::size_t>(n));
  const CatalogEntries entries = candidates_at_supply(robot, task, catalog);
  std::vector<const Actuator*> chosen(static_cast<std::size_t>(n), nullptr);
  // The requirements of the arm as it is now: recomputed only when a chosen actuator's mass has
  // changed the arm (never when the link masses already include the actuators).
  std::vector<const Actuator*> computed_for;
  const auto update_requirements = [&] {
    if (!out.requirements.joints.empty() && (!out.actuator_masses_added || computed_for == chosen))
      return;
    const Robot arm = out.actuator_masses_added ? with_actuator_masses(robot, chosen) : robot;
    out.requirements = task_requirements(DynamicsModel(arm), samples, payload);
    computed_for = chosen;
  };
  // A joint's torque depends on the actuators outboard of it only, so one wrist-to-base pass
  // settles every choice and a second confirms it; the bound guards against a bug, not physics.
  for (out.passes = 1; out.passes <= n + 2; ++out.passes) {
    bool changed = false;
    for (int j = n - 1; j >= 0; --j) {
      update_requirements();
      JointSizing s;
      try {
        s = choose(robot, j, samples, out.requirements, catalog, entries, task, objective);
      } catch (const NoAnswerError& e) {
        throw NoActuatorFits(e.what(), j, out.requirements);
      }
      changed = changed || s.chosen.actuator.get() != chosen[static_cast<std::size_t>(j)];
      chosen[static_cast<std::size_t>(j)] = s.chosen.actuator.get();
      out.joints[static_cast<std::size_t>(j)] = std::move(s);
    }
    if (!out.actuator_masses_added || !changed) break;
  }
  update_requirements();  // with the final choice's masses
  return out;
}

}  // namespace armcap
