// armcap report ROBOT TASK [--out DIR] : the design report, report.md, report.json and plots.

#include <filesystem>
#include <iostream>
#include <memory>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/report/report.hpp"
#include "progress.hpp"
#include "sizing_text.hpp"

namespace armcap::cli {

namespace {

struct ReportOptions {
  RobotArgument robot;
  std::string task, out = "report", objective = "mass";
  TimingArgument timing;
  PayloadArgument payload;
};

int run_report(const ReportOptions& o, const GlobalOptions& g) {
  const Robot robot = o.robot.load();
  const Task task = task_carrying(load_analysed_task(g, o.task, o.robot, robot), o.payload.kg());
  const ActuatorCatalog catalog = o.robot.catalog_to_choose_from();
  ReportSettings settings;
  settings.objective = sizing_objective(o.objective);
  settings.fastest_timing = o.timing.choice().optimal;
  settings.timing = o.timing.choice().options();
  Report report;
  {
    ProgressBar bar("report");
    report = build_report(robot, task, catalog, settings, bar.callback());
  }
  const std::vector<std::string> written = write_report(report, o.out);
  if (g.json) {
    print_json({{"out", o.out}, {"files", written}});
  } else {
    std::cout << "wrote " << written.size() << " files to " << o.out << "/: ";
    for (std::size_t i = 0; i < written.size(); ++i) std::cout << (i ? ", " : "") << written[i];
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd =
      app.add_subcommand("report", "Write the design report: report.md, report.json and SVG plots");
  o->robot.add_to(*cmd);
  add_task_argument(*cmd, o->task);
  cmd->add_option("--out", o->out, "Directory to write into (created if missing)")
      ->type_name("DIR")
      ->capture_default_str();
  o->payload.add_to(*cmd);
  o->timing.add_to(*cmd, false);
  cmd->add_option("--objective", o->objective, "Actuator choice: mass, cost or margin")
      ->check(CLI::IsMember({"mass", "cost", "margin"}));
  cmd->footer(
      "The report holds the robot's DH table and masses, the task, each joint's requirements with\n"
      "the chosen and the robot's own actuators, the payload limit by every method, and plots:\n"
      "torques over time with the limits, operating points against the torque-speed envelopes,\n"
      "payload against move duration, and the workspace with the task's path.\n\n"
      "Example:\n"
      "  armcap report robots/sainsmart_s5.json robots/tasks/sainsmart_pick_place.json --out "
      "reports/sainsmart_s5");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_report(*o, global); }; });
}

}  // namespace armcap::cli
