// armcap simulate ROBOT --torque L --duration S : forward dynamics under constant torque.
// armcap simulate ROBOT --goal TASK : the arm following the task's motion through its servos'
// position controllers.

#include <iostream>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/dynamics/servo_tracking.hpp"
#include "armcap/dynamics/simulate.hpp"
#include "armcap/io/output_file.hpp"
#include "armcap/model/supply_voltage.hpp"
#include "armcap/sizing/operating_point.hpp"
#include "armcap/trajectory/trajectory.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct SimulateCommandOptions {
  RobotArgument robot;
  SimulateText text;
  std::string out, goal, payload;
  bool duration_given = false;
};

nlohmann::json tracking_json(const Robot& robot, const TrackingResult& r) {
  nlohmann::json joints = nlohmann::json::array();
  for (int i = 0; i < robot.dof(); ++i)
    joints.push_back({{"name", robot.joint(i).name},
                      {"max_error_rad", r.max_error(i)},
                      {"at_s", r.max_error_time[static_cast<std::size_t>(i)]},
                      {"torque_capped", static_cast<bool>(r.capped[static_cast<std::size_t>(i)])}});
  return {{"joints", joints}, {"tool", {{"max_m", r.tool_max}, {"at_s", r.tool_max_time}}}};
}

// simulate --goal: the task's motion followed through every servo's firmware law.
int run_tracking(const SimulateCommandOptions& o, const GlobalOptions& g) {
  const Robot named = o.robot.load();
  const Task task = load_analysed_task(g, o.goal, o.robot, named);
  const ActuatorCatalog catalog = o.robot.catalog_if_any();
  const Robot at_supply = robot_at_supply(named, task, catalog);
  const TrajectorySamples samples = sample_trajectory(task.trajectory, &at_supply);
  RigidBody payload = task.payload.body;
  if (!o.payload.empty()) payload.mass = parse_payload_argument(o.payload, "--payload");
  // The servos at the lowest voltage the wiring leaves them along the motion, as every analysis
  // of a task takes them (the supply's, where it is not wired).
  const Robot robot = robot_on_wiring(named, task, catalog, samples, payload.mass);
  SimulationOptions options;
  options.duration = o.duration_given ? parse_duration_argument(o.text.duration, "--duration")
                                      : samples.t(samples.t.size() - 1);
  options.output_interval = parse_quantity_argument(o.text.dt, Dimension::Time, "--dt");
  options.relative_tolerance = options.absolute_tolerance = 1e-8;
  const TrackingResult r = track_goal(DynamicsModel(robot), GoalPath{samples.t, samples.q}, options,
                                      payload.mass > 0.0 ? &payload : nullptr);
  if (!o.out.empty()) write_file_atomically(o.out, simulation_csv(r.run));
  if (g.json) {
    nlohmann::json doc = simulate_document(robot, "dopri5", r.run);
    doc["payload_kg"] = payload.mass;
    doc["tracking"] = tracking_json(robot, r);
    print_json(doc);
    return 0;
  }
  std::cout << robot.name() << ": task \"" << task.name << "\" followed for "
            << fixed(r.run.t.back(), 3) << " s through its servos' position controllers, holding "
            << fixed(payload.mass, 3) << " kg (Dormand-Prince 5(4), " << r.run.steps
            << " steps)\n\n";
  Table table({"joint", "kp", "largest error", "at t (s)", "torque capped"});
  for (int i = 0; i < robot.dof(); ++i) {
    const auto d = servo_drive(robot, i);
    table.add_row({joint_label(robot, i), fixed(d->kp, 0) + (d->kp_from_robot ? "" : " (factory)"),
                   joint_value_text(robot, i, r.max_error(i)),
                   fixed(r.max_error_time[static_cast<std::size_t>(i)], 3),
                   r.capped[static_cast<std::size_t>(i)] ? "yes (envelope or stall)" : "no"});
  }
  table.print(std::cout);
  std::cout << "\ntool point: at most " << fixed(r.tool_max * 1000.0, 3)
            << " mm from where the motion sends it, at t = " << fixed(r.tool_max_time, 3) << " s\n";
  if (!o.out.empty()) std::cout << "wrote " << o.out << "\n";
  return 0;
}

int run_simulate(const SimulateCommandOptions& o, const GlobalOptions& g) {
  if (o.goal.empty() == o.text.torque.empty())
    throw ArgumentError("torque",
                        "give --torque (constant joint torques) or --goal TASK (the "
                        "task's motion through the servos' controllers), one of them");
  if (!o.goal.empty()) return run_tracking(o, g);
  const Robot robot = o.robot.load();
  const SimulateQuestion question = simulate_question(robot, o.text, g.deg, "--");
  warn_outside_limits(robot, question.q0, g.deg, "--q0");
  const SimulationResult r = simulate_answer(robot, question);
  const int n = robot.dof();
  if (!o.out.empty()) write_file_atomically(o.out, simulation_csv(r));
  if (g.json) {
    print_json(simulate_document(robot, o.text.integrator, r));
    return 0;
  }
  std::cout << robot.name() << ": " << fixed(r.t.back(), 3) << " s under constant torque ("
            << (o.text.integrator == "rk4" ? "RK4, fixed step" : "Dormand-Prince 5(4), adaptive")
            << ", " << r.steps << " steps)\n";
  if (r.stopped_at_limit) std::cout << "stopped: " << r.stop_reason << "\n";
  std::cout << '\n';
  std::vector<std::string> header = {"t (s)"};
  for (int i = 0; i < n; ++i)
    header.push_back("q" + std::to_string(i + 1) + " " + robot.joint(i).name);
  Table table(header);
  // At most about 11 rows for people: every k-th sample and the last.
  const std::size_t stride = std::max<std::size_t>(1, (r.t.size() - 1) / 10);
  for (std::size_t k = 0; k < r.t.size(); k += stride) {
    std::vector<std::string> row = {fixed(r.t[k], 3)};
    for (int i = 0; i < n; ++i) row.push_back(joint_value_text(robot, i, r.q[k](i)));
    table.add_row(row);
    if (k + stride >= r.t.size() && k + 1 != r.t.size()) k = r.t.size() - 1 - stride;
  }
  table.print(std::cout);
  if (!o.out.empty()) std::cout << "wrote " << o.out << "\n";
  return 0;
}

}  // namespace

void add_simulate_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<SimulateCommandOptions>();
  CLI::App* cmd = app.add_subcommand("simulate",
                                     "Forward dynamics: the motion under constant joint torques, "
                                     "or a task followed through the servos' controllers (--goal)");
  o->robot.add_to(*cmd);
  cmd->add_option("--torque", o->text.torque,
                  "Constant joint torques (N·m, N for prismatic joints; or \"15 kgf*cm\")")
      ->type_name("LIST");
  cmd->add_option("--goal", o->goal,
                  "In place of --torque: follow TASK's motion through every servo's position "
                  "controller (the duration defaults to the task's)")
      ->type_name("TASK");
  cmd->add_option("--payload", o->payload,
                  "With --goal: the payload's mass in place of the task's (\"200 g\", kg)")
      ->type_name("KG");
  cmd->add_option("--duration", o->text.duration, "Simulated time (\"5 s\" or seconds)")
      ->capture_default_str()
      ->each([o](const std::string&) { o->duration_given = true; });
  cmd->add_option("--q0", o->text.q0,
                  "Initial joint positions (rad, or degrees with --deg; default 0)")
      ->type_name("LIST");
  cmd->add_option("--qd0", o->text.qd0,
                  "Initial joint rates (rad/s, or deg/s with --deg; default 0)")
      ->type_name("LIST");
  cmd->add_option("--dt", o->text.dt, "Output sample interval")->capture_default_str();
  cmd->add_option("--integrator", o->text.integrator,
                  "dopri5 (adaptive, error-controlled) or rk4 (fixed step)")
      ->check(CLI::IsMember({"dopri5", "rk4"}))
      ->capture_default_str();
  cmd->add_option("--step", o->text.step, "RK4 step")->capture_default_str();
  cmd->add_option("--rtol", o->text.rtol, "dopri5 relative tolerance")->capture_default_str();
  cmd->add_option("--atol", o->text.atol, "dopri5 absolute tolerance")->capture_default_str();
  cmd->add_flag("--stop-at-limits", o->text.stop_at_limits,
                "End the run when a joint reaches a position limit");
  cmd->add_option("--out", o->out, "Write every sample to a CSV file")->type_name("F.csv");
  cmd->footer(
      "--torque is each servo's motor torque. Coulomb friction is smoothed as Tc·tanh(q̇ / 1e-3 "
      "rad/s) so the integrator sees a continuous force; a servo with BAM's gearbox friction "
      "applies d·q̇ + F(τm, τe, q̇)·tanh(q̇ / 1e-3 rad/s), τe the arm's gravity, Coriolis and "
      "centrifugal torque on its shaft.\n\n"
      "--goal TASK: from rest at the task's first pose, every joint's servo steers toward the "
      "task's position at each instant through its firmware law (the catalog's controller, the "
      "joint's kp), its motor's torque capped by its envelope, under the same dynamics and "
      "friction; the tracking error is the distance between where the joints (and the tool "
      "point) are sent and where they are.\n\n"
      "Example (seed 000: τ0 = [0.1, 0.3, 0.1, 0.2] N·m from rest for 5 s):\n"
      "  armcap simulate robots/ipn_anthropomorphic_4dof.json --torque 0.1,0.3,0.1,0.2 --duration "
      "5 --dt 1\n"
      "Example (the SO-101's pick and place through its controllers):\n"
      "  armcap simulate robots/so101.json --goal robots/tasks/so101_pick_place.json");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_simulate(*o, global); }; });
}

}  // namespace armcap::cli
