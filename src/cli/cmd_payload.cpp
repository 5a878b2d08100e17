// armcap payload ROBOT TASK : the largest payload the arm carries along the task's motion.

#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <variant>

#include "args.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/report/command_answers.hpp"
#include "payload_text.hpp"
#include "progress.hpp"

namespace armcap::cli {

namespace {

struct PayloadOptions {
  RobotArgument robot;
  std::string task, method = "exact", reading, region = "task", for_payload;
  std::optional<std::string> scales;  // none: the library's default sweep
  TimingArgument timing;
  PayloadArgument payload;
};

// The optimizer's phases, each with its own progress bar on a terminal's stderr.
PhaseProgress phase_bars(std::optional<ProgressBar>& bar, std::string& phase) {
  return [&bar, &phase](const std::string& name, double f) {
    if (name != phase) bar.emplace(name), phase = name;
    bar->update(f);
  };
}

int run_payload(const PayloadOptions& o, const GlobalOptions& g) {
  const Robot robot = o.robot.load();
  const Task task = load_analysed_task(g, o.task, o.robot, robot);
  PayloadQuery query;
  query.method = o.method;
  if (!o.reading.empty())
    query.reading = o.reading == "as-printed" ? PaperReading::AsPrinted : PaperReading::Cumulative;
  query.timing = o.timing.choice();
  query.utilization_at = o.payload.kg();
  query.optimize.region = o.region == "limits" ? PoseRegionKind::JointLimits : PoseRegionKind::Task;
  if (o.scales) {
    const Eigen::VectorXd scales = parse_number_list(*o.scales, "--scales");
    query.optimize.scales.assign(scales.data(), scales.data() + scales.size());
  }
  if (!o.for_payload.empty())
    query.optimize.for_payload =
        parse_quantity_argument(o.for_payload, Dimension::Mass, "--for-payload");
  const auto problem = payload_problem(robot, task, o.robot.catalog_if_any(), query);
  const PayloadProblem& p = *problem;
  if (!g.json) {
    std::cout << p.robot.name() << ", task \"" << p.task.name
              << "\": " << fixed(p.samples.duration, 4) << " s, " << p.samples.t.size()
              << " samples, safety factors " << fixed(p.task.peak_factor, 2) << " (peak), "
              << fixed(p.task.continuous_factor, 2) << " (continuous)\n";
    if (query.timing.optimal) std::cout << motion_text(query.timing, p.samples) << "\n";
    if (p.samples.first_violation)
      std::cout << "note: the motion leaves the robot's joint " << p.samples.first_violation->what
                << " limits (joint " << p.samples.first_violation->joint + 1
                << " at t = " << fixed(p.samples.first_violation->t, 4) << " s)\n";
    std::cout << "\n";
  }
  std::optional<ProgressBar> bar;
  std::string phase;
  const PayloadAnswer a = payload_answer(problem, query, phase_bars(bar, phase));
  bar.reset();
  if (g.json) {
    print_json(payload_document(a));
    return 0;
  }
  std::visit([&](const auto& r) { print_payload(std::cout, p, r); }, a.result);
  if (a.utilization_payload_kg)
    print_utilization(std::cout, p, a.utilization, *a.utilization_payload_kg);
  return 0;
}

}  // namespace

void add_payload_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<PayloadOptions>();
  CLI::App* cmd = app.add_subcommand(
      "payload",
      "Largest payload the arm carries along the task's motion within its torque limits");
  o->robot.add_to(*cmd);
  add_task_argument(*cmd, o->task);
  cmd->add_option("--method", o->method,
                  "exact (default): closed form from τ = τ₀ + m·τ₁; increment: step the mass; "
                  "paper: seed 001's Listing 1 as printed; optimize: NLopt (this motion, the "
                  "rated payload, duration)")
      ->check(CLI::IsMember({"exact", "increment", "paper", "optimize"}));
  cmd->add_option("--reading", o->reading,
                  "paper: how Listing 1's center-of-mass update is read (default: the task's "
                  "search.paper_reading, else as-printed)")
      ->check(CLI::IsMember({"as-printed", "cumulative"}));
  o->timing.add_to(*cmd);
  o->payload.add_to(
      *cmd,
      "Show each joint's utilization carrying this payload (\"250 g\"; a plain number "
      "is kg) in place of the limit found; the limit does not depend on it");
  cmd->add_option("--region", o->region,
                  "optimize: poses for the rated payload, the box the task spans or the joint "
                  "limits")
      ->check(CLI::IsMember({"task", "limits"}));
  std::ostringstream default_scales;
  for (const double k : OptimizeSettings().scales)
    default_scales << (default_scales.tellp() > 0 ? "," : "") << k;
  cmd->add_option("--scales", o->scales,
                  "optimize: time scales of the task's own timing for the payload-duration sweep "
                  "(default " +
                      default_scales.str() + ")")
      ->type_name("LIST");
  cmd->add_option("--for-payload", o->for_payload,
                  "optimize: the payload whose shortest feasible duration is wanted (default: the "
                  "task's payload mass, when not zero)")
      ->type_name("MASS");
  cmd->footer(
      "Limits: the task's torque_limits, else each actuator's torque-speed envelope at the "
      "joint's\n"
      "speed, divided by peak_factor (RMS limits by continuous_factor; safety_factor sets both); "
      "check_joints picks the joints that count.\n\n"
      "Examples (seed 001, Table 8 row 1):\n"
      "  armcap payload robots/sainsmart_s5.json robots/tasks/cardoso_table8_link2.json --method "
      "paper\n"
      "  armcap payload robots/sainsmart_s5.json robots/tasks/cardoso_table8_link2.json\n"
      "  armcap payload robots/sainsmart_s5.json robots/tasks/cardoso_table8_link2.json --method "
      "optimize");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_payload(*o, global); }; });
}

}  // namespace armcap::cli
