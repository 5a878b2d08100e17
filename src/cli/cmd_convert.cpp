// armcap convert ROBOT --to urdf|mjcf|json : any robot out as URDF, MJCF or an armcap robot file.

#include <iostream>
#include <nlohmann/json.hpp>

#include "args.hpp"
#include "armcap/io/mjcf_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/urdf_file.hpp"

namespace armcap::cli {

namespace {

struct ConvertOptions {
  RobotArgument robot;
  std::string to, out;
};

int run_convert(const ConvertOptions& o) {
  const Robot robot = o.robot.load();
  std::vector<std::string> notes;
  const std::string text = o.to == "urdf"   ? robot_to_urdf(robot)
                           : o.to == "mjcf" ? robot_to_mjcf(robot, &notes)
                                            : json_text(robot_to_json(robot), 2) + "\n";
  for (const std::string& note : notes) std::cerr << "note: " << note << "\n";
  if (o.out.empty())
    std::cout << text;
  else
    write_file_atomically(o.out, text);
  return 0;
}

}  // namespace

void add_convert_command(CLI::App& app, const GlobalOptions&, Action& run) {
  auto o = std::make_shared<ConvertOptions>();
  CLI::App* cmd =
      app.add_subcommand("convert", "Write a robot as URDF, MJCF or an armcap robot file");
  cmd->footer(
      "--to urdf writes links base_link, link1..linkN and tool_link (the tool point), joints by\n"
      "origin and axis, inertials, limits (effort: the actuator's stall torque), damping and\n"
      "friction: the arm opens in RViz, MoveIt, Gazebo, DART or Pinocchio. A DH robot's link\n"
      "frames become its joints' frames (URDF puts a link's frame on its joint); torques, mass\n"
      "matrix and tool pose are unchanged. What URDF has no place for (the actuators in full,\n"
      "gravity, the supply, the tip tool_link, where a payload goes) is in an <armcap> element\n"
      "that other readers skip: armcap reads the file back as the same robot, answers equal.\n"
      "A task's supply at another voltage than the servos' needs --catalog with their entries.\n"
      "--to mjcf writes a MuJoCo model: bodies link1..linkN with their inertials, hinge and\n"
      "slide joints with ranges, armature (the servo's output inertia), damping and\n"
      "frictionloss, a site \"tool\" at the tool point, gravity, and a motor actuator per servo\n"
      "whose forcerange is its stall torque; each value's source in a comment, and what MJCF\n"
      "has no place for (the servos in full, the supply, the tip) in an armcap overlay comment.\n"
      "MuJoCo compiles and simulates it; armcap reads it back as the same robot.\n"
      "--to json writes an armcap robot file, SI units: a URDF or MJCF robot (or overlay) in the\n"
      "origin-and-axis form, with its actuators, held joints folded in.\n\n"
      "Examples:\n"
      "  armcap convert robots/sainsmart_s5.json --to urdf --out s5.urdf\n"
      "  armcap convert robots/sainsmart_s5.json --to mjcf --out s5.xml\n"
      "  armcap convert robots/open_manipulator_x.json --to json");
  o->robot.add_to(*cmd);
  cmd->add_option("--to", o->to, "Output format")
      ->required()
      ->check(CLI::IsMember({"urdf", "mjcf", "json"}))
      ->type_name("urdf|mjcf|json");
  cmd->add_option("--out", o->out, "Output file (default: standard output)")->type_name("FILE");
  cmd->callback([&run, o] { run = [o] { return run_convert(*o); }; });
}

}  // namespace armcap::cli
