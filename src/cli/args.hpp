#pragma once
// Turning command-line text into SI values, and the bits of output every command shares.

#include <Eigen/Core>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "armcap/core/number_text.hpp"
#include "armcap/core/units.hpp"
#include "armcap/io/argument_values.hpp"
#include "armcap/io/json_values.hpp"
#include "armcap/io/output_file.hpp"
#include "armcap/io/urdf_file.hpp"
#include "armcap/model/actuator.hpp"
#include "armcap/model/joint_text.hpp"
#include "armcap/model/robot.hpp"
#include "armcap/model/task.hpp"
#include "armcap/report/command_answers.hpp"
#include "armcap/trajectory/time_optimal.hpp"
#include "armcap/trajectory/trajectory.hpp"
#include "command.hpp"

namespace armcap::cli {

/// ROBOT, --catalog, --tip and --base, shared by every command that reads a robot.
struct RobotArgument {
  std::string file;
  std::string catalog;
  UrdfChain chain;  // --tip, --base
  void add_to(CLI::App& cmd);
  Robot load() const;
  /// The catalog (--catalog, else actuators.json beside the robot file) loaded, or an empty
  /// one when there is none (armcap::catalog_if_any).
  ActuatorCatalog catalog_if_any() const;
  /// The catalog a command chooses actuators from; exit 2 naming --catalog when there is none.
  ActuatorCatalog catalog_to_choose_from() const;
};

/// The TASK positional argument of the commands that run a task file.
void add_task_argument(CLI::App& cmd, std::string& file);

/// --payload, shared by the commands that analyse a task: a mass ("250 g", a plain number is kg)
/// carried in place of the task's payload mass, of the task's payload shape (task_carrying).
struct PayloadArgument {
  std::string mass;
  void add_to(CLI::App& cmd, const char* help =
                                 "Payload carried, in place of the task's payload mass (\"250 "
                                 "g\"; a plain number is kg; default: the task's)");
  std::optional<double> kg() const;
};

/// --time-scale, --timing and --grid, shared by the commands that analyse a task's motion: its
/// own timing stretched by a factor, or its fastest timing (armcap timing) for the task's
/// payload (MotionChoice).
struct TimingArgument {
  double time_scale = 1.0;
  std::string timing = "task";
  int grid_points = 0;  // 0: the timing's own default (TimingOptions)
  /// Adds --timing and --grid, and --time-scale unless the command has no use for it.
  void add_to(CLI::App& cmd, bool with_time_scale = true);
  MotionChoice choice() const { return {time_scale, timing == "optimal", grid_points}; }
};

/// Warns on stderr about each joint of q outside its position limits, naming the option, and
/// suggests --deg where the values look like degrees.
/// Prints on stderr the library's warning where the servos are described at different voltages
/// and no supply (the robot's, or the task's) takes them at one: every analysis of their torques
/// says so, as validate does. Under --json the document carries it instead (its "warnings").
void warn_of_mixed_voltages(const GlobalOptions& g, const RobotArgument& file, const Robot& robot,
                            const Task* task = nullptr);

/// The task an analysis of `robot` (read from `file`) runs, load_task's, after
/// warn_of_mixed_voltages.
Task load_analysed_task(const GlobalOptions& g, const std::string& task_file,
                        const RobotArgument& file, const Robot& robot);

void warn_outside_limits(const Robot& robot, const JointVector& q, bool degrees,
                         const char* option);

/// Prints one JSON document, indented, on standard output (json_text).
void print_json(const nlohmann::json& doc);

}  // namespace armcap::cli
