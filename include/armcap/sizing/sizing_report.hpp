#pragma once
// Actuator sizing for a task as a whole answer: the choice per joint, and beside it how the
// robot's own actuators fare on the same motion.

#include <optional>
#include <string>
#include <vector>

#include "armcap/sizing/sizing.hpp"

namespace armcap {

const char* sizing_objective_name(SizingObjective objective);  // "mass", "cost", "margin"

struct TaskSizing {
  SizingObjective objective = SizingObjective::Mass;
  std::string catalog_file;
  double peak_factor = 1.0, continuous_factor = 1.0;
  bool check_rms = false;  // the task's: whether the RMS counts in each fit's verdict
  double payload_kg = 0.0;
  SizingResult result;
  /// The robot's own actuator on each joint, judged on the same motion (nullopt: the joint has
  /// none); its masses are added to the links as the sizing adds the chosen ones.
  std::vector<std::optional<ActuatorFit>> given;
  double total_actuator_mass_kg = 0.0;  // of the chosen actuators

  /// Whether a chosen or a given actuator is beyond any of its ratings, checked or not.
  bool over_a_rating() const;
};

/// How the robot's own actuators fare on the task's motion with its payload, their masses added
/// to the links when the links exclude them (nullopt: a joint without an actuator). With the
/// payload `payload` reports, the largest utilization is exactly 1.
std::vector<std::optional<ActuatorFit>> given_actuator_fits(const Robot& robot, const Task& task,
                                                            const TrajectorySamples& samples);

/// Sizes the task's joints from `catalog`. Throws NoAnswerError when a joint has no fitting
/// actuator.
TaskSizing size_task(const Robot& robot, const Task& task, const TrajectorySamples& samples,
                     const ActuatorCatalog& catalog, SizingObjective objective);

}  // namespace armcap
