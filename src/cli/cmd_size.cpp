// armcap size ROBOT TASK : which catalog actuator each joint should get for the task.

#include <iostream>
#include <memory>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/report/result_json.hpp"
#include "sizing_text.hpp"

namespace armcap::cli {

namespace {

struct SizeOptions {
  RobotArgument robot;
  std::string task, objective = "mass";
  TimingArgument timing;
};

int run_size(const SizeOptions& o, const GlobalOptions& g) {
  const Robot named = o.robot.load();
  const Task task = load_task(o.task, &named);
  const Robot robot = robot_at_task_supply(o.robot, named, task);
  const ActuatorCatalog catalog = o.robot.catalog_to_choose_from();
  const TrajectorySamples samples = o.timing.motion(robot, task);
  if (!g.json)
    std::cout << robot.name() << ", task \"" << task.name << "\": " << fixed(samples.duration, 4)
              << " s, " << samples.t.size() << " samples, payload "
              << fixed(task.payload.body.mass, 4) << " kg; candidates from " << catalog.file
              << (o.timing.optimal() ? "\n" + o.timing.describe(samples) : std::string()) << "\n\n";
  const TaskSizing sizing = [&] {
    try {
      return size_task(robot, task, samples, catalog, parse_objective(o.objective));
    } catch (const NoActuatorFits& e) {
      // What the task asks of every joint, then (from main) which one nothing fits.
      if (!g.json) print_requirements(std::cout, robot, e.requirements(), e.joint());
      throw;
    }
  }();
  if (g.json) {
    nlohmann::json out = sizing_json(sizing, robot, samples);
    out["robot"] = robot.name();
    out["task"] = task.name;
    out["time_scale"] = o.timing.time_scale;
    out["timing"] = o.timing.timing;
    print_json(out);
  } else {
    print_sizing(std::cout, robot, sizing);
  }
  return 0;
}

}  // namespace

void add_size_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<SizeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "size", "Choose each joint's actuator from a catalog for the task's motion and payload");
  o->robot.add_to(*cmd);
  add_task_argument(*cmd, o->task);
  cmd->add_option("--objective", o->objective,
                  "mass (default): the lightest that fits; cost: the cheapest (needs \"cost\" in "
                  "the catalog); margin: the one with the most headroom")
      ->check(CLI::IsMember({"mass", "cost", "margin"}));
  o->timing.add_to(*cmd);
  cmd->footer(
      "An actuator fits a joint when every sample's |τ| is within its torque-speed envelope at "
      "|q̇|\n"
      "divided by peak_factor and the peak speed within its no-load speed, and, when the task\n"
      "checks it (\"check_rms\": true, as payload does), the RMS torque over the cycle within its\n"
      "rated torque (or 20 % of stall, ROBOTIS's rule for servos rated in stall torque) divided\n"
      "by continuous_factor. The motor current (armcap power) is shown where the catalog gives\n"
      "a stall current. Exit 3 when nothing in the catalog fits a joint.\n\n"
      "Example:\n"
      "  armcap size robots/sainsmart_s5.json robots/tasks/sainsmart_pick_place.json");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_size(*o, global); }; });
}

}  // namespace armcap::cli
