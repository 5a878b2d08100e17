#pragma once
// The sizing as the size command prints it for people (its JSON is the library's).

#include <ostream>
#include <string>

#include "armcap/sizing/sizing_report.hpp"

namespace armcap::cli {

/// "mass", "cost" or "margin" (the option's allowed values).
SizingObjective parse_objective(const std::string& name);

/// The sizing as a table, and the settings it ran with.
void print_sizing(std::ostream& out, const Robot& robot, const TaskSizing& s);

}  // namespace armcap::cli
