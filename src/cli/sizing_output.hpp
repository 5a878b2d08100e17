#pragma once
// Actuator sizing as the size and report commands present it: one JSON result, printed from
// the same values for people.

#include <nlohmann/json.hpp>

#include "armcap/sizing/sizing.hpp"

namespace armcap::cli {

SizingObjective parse_objective(const std::string& name);

/// Sizes the task's joints from `catalog` and returns the result as JSON (`joints` with the
/// contract's keys), printing it as a table when asked. Each joint also shows how the robot's own
/// actuator fares on the same motion.
nlohmann::json run_sizing(const Robot& robot, const Task& task, const TrajectorySamples& samples,
                          const ActuatorCatalog& catalog, SizingObjective objective, bool print);

}  // namespace armcap::cli
