#pragma once
// Actuator sizing: for each joint, the catalog actuator that meets the task's peak torque along
// its torque-speed envelope, its peak speed and, when the task checks it, its RMS torque over the
// cycle against the continuous rating, with the task's safety factors, chosen to minimize an
// objective. When the robot's link masses
// do not include the actuators, each chosen actuator rides on the link before its joint and
// changes the torques of the joints inside it, so the choice is iterated from the wrist to the
// base until it no longer changes.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "armcap/core/error.hpp"
#include "armcap/model/actuator.hpp"
#include "armcap/model/actuator_masses.hpp"
#include "armcap/model/task.hpp"
#include "armcap/sizing/requirements.hpp"

namespace armcap {

enum class SizingObjective { Mass, Cost, Margin };
/// The objective by its name, "mass", "cost" or "margin"; ArgumentError ("objective") for another.
SizingObjective sizing_objective(const std::string& name);

/// How one actuator fares on one joint. Utilizations are fractions of what the factors allow.
struct ActuatorFit {
  std::shared_ptr<const Actuator> actuator;  // the candidate, kept alive by the fit
  double peak_utilization = 0.0;  // max over samples |τ| / (envelope(|q̇|) / peak_factor)
  /// RMS τ / (continuous torque / continuous_factor); for a servo with thermal data
  /// (`thermal`), its heat instead: the periodic steady state's rise over the air against its
  /// limit's, (T − T_a)/(T_limit − T_a), with its torques times continuous_factor.
  double rms_utilization = 0.0;
  bool thermal = false;
  std::optional<double> steady_state_peak;  // °C, the winding's, where `thermal`
  double speed_utilization = 0.0;           // peak |q̇| / no-load speed
  std::size_t peak_sample = 0;              // where peak_utilization occurs
  /// Whether the RMS counts in the verdict: the task's check_rms, the same check `payload`
  /// makes, so that the payload `payload` finds is the one at which the actuators just fit.
  bool rms_checked = false;
  /// The motor's current along the task (A), peak and RMS over the cycle, where the datasheet
  /// gives a stall current (electrical.hpp).
  std::optional<double> motor_current_peak, motor_current_rms;
  /// The largest of the utilizations the task checks (peak and speed always, RMS with
  /// check_rms).
  double utilization() const;
  bool feasible() const { return utilization() <= 1.0; }
  /// Whether any utilization is above 1, checked or not (the servo beyond one of its ratings).
  bool over_a_rating() const;
  /// "peak / RMS / speed" utilizations for people (utilization_text), `unchecked` after the RMS
  /// where the task does not check it, "heat" after it where the heat judges it.
  std::string utilizations_text(const std::string& unchecked = "") const;
};

/// How `candidate` fits joint `joint` on the task's motion, in air at `ambient` °C.
ActuatorFit fit_actuator(std::shared_ptr<const Actuator> candidate, int joint,
                         const TrajectorySamples& samples, const TaskRequirements& requirements,
                         const Task& task, double ambient);

struct JointSizing {
  JointRequirement requirement;
  ActuatorFit chosen;
  std::vector<ActuatorFit> candidates;  // every catalog entry, in catalog order
};

struct SizingResult {
  std::vector<JointSizing> joints;
  int passes = 0;  // wrist-to-base passes until the choice no longer changed
  bool actuator_masses_added = false;
  TaskRequirements requirements;  // with the chosen actuators' masses, when they are added
};

/// No actuator of the catalog fits `joint` (0-based): the message names it, its requirement and
/// the closest candidate; `requirements` are every joint's (with the actuators chosen so far where
/// their masses ride on the links), so that what the task asks can be shown whole.
class NoActuatorFits : public NoAnswerError {
 public:
  NoActuatorFits(const std::string& what, int joint, TaskRequirements requirements)
      : NoAnswerError(what), joint_(joint), requirements_(std::move(requirements)) {}
  int joint() const { return joint_; }
  const TaskRequirements& requirements() const { return requirements_; }

 private:
  int joint_;
  TaskRequirements requirements_;
};

/// Throws NoActuatorFits when no actuator fits a joint; InputError for a prismatic joint (the
/// catalog's actuators are rotary) or, with the cost objective, a catalog without prices.
SizingResult size_actuators(const Robot& robot, const TrajectorySamples& samples,
                            const Payload* payload, const ActuatorCatalog& catalog,
                            const Task& task, SizingObjective objective);

}  // namespace armcap
