// armcap accuracy ROBOT --q LIST --resolution Q : tool error from joint resolution.

#include <iostream>

#include "args.hpp"
#include "armcap/kinematics/accuracy.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct AccuracyOptions {
  RobotArgument robot;
  std::string q, resolution;
};

int run_accuracy(const AccuracyOptions& o, const GlobalOptions& g) {
  const Robot robot = o.robot.load();
  const JointVector q = parse_joint_list(o.q, robot, g.deg, "--q");
  const JointVector resolution = parse_joint_resolution(o.resolution, robot, g.deg, "--resolution");
  const AccuracyResult r = position_accuracy(robot, q, resolution);
  if (g.json) {
    print_json(accuracy_document(robot, q, resolution, r));
    return 0;
  }
  std::cout << robot.name() << ": tool point (" << fixed(r.nominal.x(), 6) << ", "
            << fixed(r.nominal.y(), 6) << ", " << fixed(r.nominal.z(), 6)
            << ") m; every joint off by up to ±";
  for (int i = 0; i < robot.dof(); ++i)
    std::cout << (i ? ", " : "") << joint_value_text(robot, i, resolution(i));
  std::cout << "\nover the " << r.corners << " corners of the joint-error box:\n\n";
  Table table({"tool error (mm)", "x", "y", "z", "|e|"});
  const auto mm = [](double v) { return fixed(v * 1000, 3); };
  table.add_row({"worst case", mm(r.worst_axis.x()), mm(r.worst_axis.y()), mm(r.worst_axis.z()),
                 mm(r.worst_norm)});
  table.add_row({"RMS over corners", mm(r.rms_axis.x()), mm(r.rms_axis.y()), mm(r.rms_axis.z()),
                 mm(r.rms_norm)});
  table.add_row({"first order (Jacobian)", mm(r.linear_axis.x()), mm(r.linear_axis.y()),
                 mm(r.linear_axis.z()), mm(r.linear_norm)});
  table.print(std::cout);
  std::cout << "\nworst corner: (";
  for (int i = 0; i < robot.dof(); ++i)
    std::cout << (i ? ", " : "") << (r.worst_corner(i) >= 0 ? "+" : "")
              << joint_value_text(robot, i, r.worst_corner(i));
  std::cout << ")\n";
  return 0;
}

}  // namespace

void add_accuracy_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<AccuracyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "accuracy", "How far the tool can land from its target given the joints' resolution");
  o->robot.add_to(*cmd);
  cmd->add_option("--q", o->q, "Joint values (rad, or degrees with --deg)")
      ->required()
      ->type_name("LIST");
  cmd->add_option("--resolution", o->resolution,
                  "Joint resolution: one value for all joints (\"1 deg\", rad, or degrees with "
                  "--deg) or one per joint")
      ->required()
      ->type_name("Q");
  cmd->footer(
      "Example (seed 001, Table 5: q = (60°, 30°, 45°) in Table 2's convention, ±1° servo "
      "deadband):\n"
      "  armcap accuracy robots/sainsmart_s5.json --deg --q 60,30,135,0 --resolution \"1 deg\"");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_accuracy(*o, global); }; });
}

}  // namespace armcap::cli
