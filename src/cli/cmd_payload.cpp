// armcap payload ROBOT TASK : the largest payload the arm carries along the task's motion.

#include <iostream>
#include <memory>

#include "args.hpp"
#include "armcap/io/task_file.hpp"
#include "payload_methods.hpp"

namespace armcap::cli {

namespace {

struct PayloadOptions {
  RobotArgument robot;
  std::string task, method = "exact", reading;
  OptimizeOptions optimize;
};

int run_payload(const PayloadOptions& o, const GlobalOptions& g) {
  const Robot robot = o.robot.load();
  Task task = load_task(o.task, &robot);
  if (!o.reading.empty())
    task.search.paper_reading =
        o.reading == "as-printed" ? PaperReading::AsPrinted : PaperReading::Cumulative;
  const TrajectorySamples samples =
      sample_trajectory(task.trajectory, &robot, o.optimize.time_scale);
  const TorqueLimits limits(robot, task);
  const DynamicsModel model(robot);
  const Payload unit = unit_payload(task.payload.body);
  DynamicsData data;
  PayloadTorques torques;
  payload_torques(model, data, samples, unit, torques);
  const PayloadProblem p{robot, task, samples, limits, model, unit, torques};
  const bool print = !g.json;
  nlohmann::json checked = nlohmann::json::array();
  for (int j = 0; j < robot.dof(); ++j)
    if (limits.checked(j)) checked.push_back(j + 1);
  nlohmann::json out = {{"robot", robot.name()},
                        {"task", task.name},
                        {"method", o.method},
                        {"time_scale", o.optimize.time_scale},
                        {"duration_s", samples.duration},
                        {"samples", samples.t.size()},
                        {"check_joints", checked},
                        {"peak_factor", task.peak_factor},
                        {"continuous_factor", task.continuous_factor},
                        {"payload_com", vector_json(task.payload.body.com)}};
  if (print)
    std::cout << robot.name() << ", task \"" << task.name << "\": " << fixed(samples.duration, 4)
              << " s, " << samples.t.size() << " samples, safety factors "
              << fixed(task.peak_factor, 2) << " (peak), " << fixed(task.continuous_factor, 2)
              << " (continuous)\n";
  if (print && samples.first_violation)
    std::cout << "note: the motion leaves the robot's joint " << samples.first_violation->what
              << " limits (joint " << samples.first_violation->joint + 1
              << " at t = " << fixed(samples.first_violation->t, 4) << " s)\n";
  if (print) std::cout << "\n";
  if (o.method == "paper") {
    run_paper(out, p, task.search.paper_reading, print);
  } else if (o.method == "increment") {
    run_increment(out, p, print);
  } else if (o.method == "exact") {
    const PayloadLimit limit = run_exact(out, p, print);
    add_utilization(out, p, limit.payload_kg, print);
  } else {
    run_optimize(out, p, o.optimize, print);
    add_utilization(out, p, out["payload_kg"].get<double>(), print);
  }
  if (g.json) std::cout << out.dump(2) << '\n';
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
                  "paper: how Listing 1's centre-of-mass update is read (default: the task's "
                  "search.paper_reading, else as-printed)")
      ->check(CLI::IsMember({"as-printed", "cumulative"}));
  cmd->add_option("--time-scale", o->optimize.time_scale,
                  "Stretch the task's timing by this factor")
      ->check(CLI::Range(1e-3, 1e3));
  cmd->add_option("--region", o->optimize.region,
                  "optimize: poses for the rated payload, the box the task spans or the joint "
                  "limits")
      ->check(CLI::IsMember({"task", "limits"}));
  cmd->add_option("--scales", o->optimize.scales,
                  "optimize: time scales of the task's own timing for the payload-duration sweep")
      ->type_name("LIST");
  cmd->add_option("--for-payload", o->optimize.for_payload,
                  "optimize: the payload whose shortest feasible duration is wanted (default: the "
                  "task's payload mass, when not zero)")
      ->type_name("KG");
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
