#include "armcap/sizing/sizing_report.hpp"

namespace armcap {

namespace {

// How the robot's own actuators fare on the motion, their masses added when the links exclude
// them, as in the sizing.
std::vector<std::optional<ActuatorFit>> given_fits(const Robot& robot, const Task& task,
                                                   const TrajectorySamples& samples,
                                                   const Payload* payload) {
  std::vector<const Actuator*> given;
  for (int j = 0; j < robot.dof(); ++j)
    given.push_back(robot.joint(j).actuator ? &*robot.joint(j).actuator : nullptr);
  const Robot arm = robot.description().link_masses_include_actuators
                        ? robot
                        : with_actuator_masses(robot, given);
  const TaskRequirements req = task_requirements(DynamicsModel(arm), samples, payload);
  std::vector<std::optional<ActuatorFit>> out;
  for (int j = 0; j < robot.dof(); ++j)
    out.push_back(given[static_cast<std::size_t>(j)]
                      ? std::optional(fit_actuator(
                            std::make_shared<const Actuator>(*given[static_cast<std::size_t>(j)]),
                            j, samples, req, task.peak_factor, task.continuous_factor))
                      : std::nullopt);
  return out;
}

}  // namespace

const char* sizing_objective_name(SizingObjective objective) {
  return objective == SizingObjective::Cost     ? "cost"
         : objective == SizingObjective::Margin ? "margin"
                                                : "mass";
}

TaskSizing size_task(const Robot& robot, const Task& task, const TrajectorySamples& samples,
                     const ActuatorCatalog& catalog, SizingObjective objective) {
  const Payload* payload = task.payload.body.mass > 0.0 ? &task.payload.body : nullptr;
  TaskSizing out;
  out.objective = objective;
  out.catalog_file = catalog.file;
  out.peak_factor = task.peak_factor;
  out.continuous_factor = task.continuous_factor;
  out.payload_kg = task.payload.body.mass;
  out.result = size_actuators(robot, samples, payload, catalog, task, objective);
  out.given = given_fits(robot, task, samples, payload);
  for (const JointSizing& s : out.result.joints)
    out.total_actuator_mass_kg += s.chosen.actuator->mass.value_or(0.0);
  return out;
}

}  // namespace armcap
