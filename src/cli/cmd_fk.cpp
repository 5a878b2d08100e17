// armcap fk ROBOT --q LIST : tool pose, and every link frame with --frames.

#include <iostream>

#include "args.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct FkOptions {
  RobotArgument robot;
  std::string q;
  bool frames = false;
};

int run_fk(const FkOptions& o, const GlobalOptions& g) {
  const Robot robot = o.robot.load();
  const JointVector q = parse_joint_list(o.q, robot, g.deg, "--q");
  warn_outside_limits(robot, q, g.deg, "--q");
  const FkAnswer a = fk_answer(robot, q, o.frames);
  if (g.json) {
    print_json(fk_document(robot, a));
    return 0;
  }
  const Eigen::Isometry3d& tool = a.tool;
  const std::vector<Eigen::Isometry3d>& frames = a.frames;
  const Eigen::Vector3d rpy = rotation_to_rpy(tool.linear());
  std::cout << robot.name() << ", q = (";
  for (int i = 0; i < robot.dof(); ++i)
    std::cout << (i ? ", " : "") << joint_value_text(robot, i, q(i));
  std::cout << ")\n\n";
  Table position({"tool point", "x", "y", "z"});
  position.add_row({"m", fixed(tool.translation().x(), 6), fixed(tool.translation().y(), 6),
                    fixed(tool.translation().z(), 6)});
  position.add_row({"cm", fixed(100 * tool.translation().x(), 4),
                    fixed(100 * tool.translation().y(), 4),
                    fixed(100 * tool.translation().z(), 4)});
  position.print(std::cout);
  std::cout << "\nrotation (tool axes in the base frame):\n";
  for (int r = 0; r < 3; ++r)
    std::cout << "  [" << fixed(tool.linear()(r, 0), 6) << "  " << fixed(tool.linear()(r, 1), 6)
              << "  " << fixed(tool.linear()(r, 2), 6) << "]\n";
  std::cout << "roll, pitch, yaw: " << fixed(rpy.x() * 180 / kPi, 4) << "°, "
            << fixed(rpy.y() * 180 / kPi, 4) << "°, " << fixed(rpy.z() * 180 / kPi, 4) << "°\n";
  if (o.frames) {
    std::cout << '\n';
    Table table({"frame", "x (m)", "y (m)", "z (m)", "z axis"});
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const std::string name =
          i == 0 ? "base"
          : i == frames.size() - 1
              ? "tool"
              : std::to_string(i) + " " + robot.joint(static_cast<int>(i) - 1).name;
      const Eigen::Vector3d p = frames[i].translation(), z = frames[i].linear().col(2);
      table.add_row(
          {name, fixed(p.x(), 6), fixed(p.y(), 6), fixed(p.z(), 6),
           "(" + fixed(z.x(), 3) + ", " + fixed(z.y(), 3) + ", " + fixed(z.z(), 3) + ")"});
    }
    table.print(std::cout);
  }
  return 0;
}

}  // namespace

void add_fk_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<FkOptions>();
  CLI::App* cmd =
      app.add_subcommand("fk", "Forward kinematics: the tool pose for given joint values");
  o->robot.add_to(*cmd);
  cmd->add_option("--q", o->q,
                  "Joint values, comma-separated (rad, or degrees with --deg; m for prismatic)")
      ->required()
      ->type_name("LIST");
  cmd->add_flag("--frames", o->frames, "Also print every link frame");
  cmd->footer(
      "Example (seed 001, Example 1, in the Table 1 convention: joint 3 is Table 2's + 90°):\n"
      "  armcap fk robots/sainsmart_s5.json --deg --q 30,45,150,0");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_fk(*o, global); }; });
}

}  // namespace armcap::cli
