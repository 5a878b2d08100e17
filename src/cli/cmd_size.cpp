// armcap size ROBOT TASK : which catalog actuator each joint should get for the task.

#include <iostream>
#include <memory>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/report/command_answers.hpp"
#include "sizing_text.hpp"

namespace armcap::cli {

namespace {

struct SizeOptions {
  RobotArgument robot;
  std::string task, objective = "mass";
  TimingArgument timing;
  PayloadArgument payload;
};

int run_size(const SizeOptions& o, const GlobalOptions& g) {
  const Robot named = o.robot.load();
  const Task task = task_carrying(load_analysed_task(g, o.task, o.robot, named), o.payload.kg());
  const ActuatorCatalog catalog = o.robot.catalog_to_choose_from();
  const MotionChoice timing = o.timing.choice();
  try {
    const SizeAnswer a = size_answer(named, task, catalog, sizing_objective(o.objective), timing);
    if (g.json) {
      print_json(size_document(a));
      return 0;
    }
    std::cout << a.robot.name() << ", task \"" << task.name
              << "\": " << fixed(a.samples.duration, 4) << " s, " << a.samples.t.size()
              << " samples, payload " << fixed(task.payload.body.mass, 4) << " kg; candidates from "
              << catalog.file
              << (timing.optimal ? "\n" + motion_text(timing, a.samples) : std::string()) << "\n\n";
    print_sizing(std::cout, a.robot, a.sizing);
  } catch (const NoActuatorFits& e) {
    // What the task asks of every joint, then (from main) which one nothing fits.
    if (!g.json) print_requirements(std::cout, named, e.requirements(), e.joint());
    throw;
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
  o->payload.add_to(*cmd);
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
