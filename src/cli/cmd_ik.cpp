// armcap ik ROBOT --xyz LIST : every joint solution that reaches a point.

#include <iostream>

#include <sstream>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/kinematics/inverse_kinematics.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct IkCommandOptions {
  RobotArgument robot;
  IkText text;
};

int run_ik(const IkCommandOptions& o, const GlobalOptions& g) {
  const Robot robot = o.robot.load();
  const IkQuestion question = ik_question(robot, o.text, g.deg, "--");
  const Eigen::Vector3d& target = question.target;
  const IkOptions& options = question.options;
  const IkResult result = inverse_kinematics(robot, target, options);
  if (g.json) {
    print_json(ik_document(robot, target, options, result));
    return 0;
  }
  std::cout << robot.name() << ": tool point at (" << fixed(target.x(), 6) << ", "
            << fixed(target.y(), 6) << ", " << fixed(target.z(), 6)
            << ") m\nmethod: " << result.method << "\n";
  for (const auto& n : result.notes) std::cout << "note: " << n << "\n";
  if (result.closed_form_needs_pitch)
    std::cout << "note: --pitch gives the wrist pitch and the closed-form solutions\n";
  std::vector<std::string> header = {"#", "branch"};
  for (int i = 0; i < robot.dof(); ++i) header.push_back(robot.joint(i).name);
  header.push_back("residual");
  const bool angles = options.orientation || result.method.find("gripper") != std::string::npos;
  if (angles) header.push_back("rotation residual");
  header.push_back("limits");
  Table table(header);
  for (std::size_t k = 0; k < result.solutions.size(); ++k) {
    const auto& s = result.solutions[k];
    std::vector<std::string> row = {std::to_string(k + 1), s.branch};
    for (int i = 0; i < robot.dof(); ++i) row.push_back(joint_value_text(robot, i, s.q(i)));
    std::ostringstream res;
    res.precision(2);
    res << std::scientific << s.residual << " m";
    row.push_back(res.str());
    if (angles) {
      std::ostringstream turned;
      turned.precision(2);
      turned << std::scientific << s.orientation_residual << " rad";
      row.push_back(turned.str());
    }
    row.push_back(s.within_limits ? "inside" : "OUTSIDE");
    table.add_row(row);
  }
  std::cout << '\n';
  table.print(std::cout);
  return 0;
}

}  // namespace

void add_ik_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<IkCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "ik", "Inverse kinematics: every joint solution that puts the tool point at a target");
  o->robot.add_to(*cmd);
  cmd->add_option("--xyz", o->text.xyz,
                  "Target tool point x,y,z in the base frame (m, or --units; or with units: "
                  "\"10 cm,10 cm,15 cm\")")
      ->required()
      ->type_name("LIST");
  cmd->add_option("--units", o->text.units, "Unit of --xyz's plain numbers")
      ->check(CLI::IsMember({"m", "cm", "mm"}));
  cmd->add_option("--pitch", o->text.pitch,
                  "For 4-joint arms whose wrist pitches the tool point: the last link's angle "
                  "above the horizontal in the arm's plane; for 5-joint arms whose last joint "
                  "rolls the gripper (the SO-101): the roll axis's (rad, \"30 deg\", or degrees "
                  "with --deg); refused for any other arm")
      ->type_name("ANGLE");
  cmd->add_option("--roll", o->text.roll,
                  "With --pitch on a 5-joint arm: the wrist roll joint's angle (default: --q0's, "
                  "or 0)")
      ->type_name("ANGLE");
  cmd->add_option("--rpy", o->text.rpy,
                  "Full pose, for arms of six or more joints: the tool's roll, pitch, yaw in the "
                  "base frame (R = Rz(yaw)·Ry(pitch)·Rx(roll), as a robot's \"tool\"; rad, or "
                  "degrees with --deg)")
      ->type_name("R,P,Y");
  cmd->add_option("--q0", o->text.q0,
                  "Current joint values, kept for joints the target leaves free")
      ->type_name("LIST");
  cmd->footer(
      "The closed form is chosen from the joint axes: a vertical waist, shoulder and elbow in\n"
      "the vertical plane through it, and a wrist that rolls about the forearm or pitches in\n"
      "that plane (--pitch). Other arms are solved numerically from several seeds; every\n"
      "solution is checked by forward kinematics.\n"
      "Exit code 3 when the point is out of reach, with the distance by which it misses.\n\n"
      "Example (seed 001, Example 2):\n"
      "  armcap ik robots/sainsmart_s5.json --xyz 10,10,15 --units cm\n"
      "  armcap ik robots/open_manipulator_x.json --xyz 0.2,0.05,0.1 --deg --pitch -30\n"
      "  armcap ik robots/so101.json --xyz 0.25,0,0.1 --deg --pitch -45 --roll 90\n"
      "  armcap ik robots/puma560.json --xyz 0.5,0.2,0.3 --deg --rpy 0,90,0");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_ik(*o, global); }; });
}

}  // namespace armcap::cli
