// armcap simulate ROBOT --torque L --duration S : forward dynamics under constant torque.

#include <iostream>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/dynamics/simulate.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct SimulateCommandOptions {
  RobotArgument robot;
  SimulateText text;
  std::string out;
};

int run_simulate(const SimulateCommandOptions& o, const GlobalOptions& g) {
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
  CLI::App* cmd =
      app.add_subcommand("simulate", "Forward dynamics: the motion under constant joint torques");
  o->robot.add_to(*cmd);
  cmd->add_option("--torque", o->text.torque,
                  "Constant joint torques (N·m, N for prismatic joints; or \"15 kgf*cm\")")
      ->required()
      ->type_name("LIST");
  cmd->add_option("--duration", o->text.duration, "Simulated time (\"5 s\" or seconds)")
      ->capture_default_str();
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
      "Example (seed 000: τ0 = [0.1, 0.3, 0.1, 0.2] N·m from rest for 5 s):\n"
      "  armcap simulate robots/ipn_anthropomorphic_4dof.json --torque 0.1,0.3,0.1,0.2 --duration "
      "5 --dt 1");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_simulate(*o, global); }; });
}

}  // namespace armcap::cli
