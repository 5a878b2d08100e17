#pragma once
// The sizing as the size command prints it for people (its JSON is the library's).

#include <ostream>
#include <string>

#include "armcap/sizing/sizing_report.hpp"

namespace armcap::cli {

/// Every joint's requirement along the task, marking the one no catalog actuator fits.
void print_requirements(std::ostream& out, const Robot& robot, const TaskRequirements& req,
                        int unfitted);
/// The sizing as a table, and the settings it ran with.
void print_sizing(std::ostream& out, const Robot& robot, const TaskSizing& s);

}  // namespace armcap::cli
