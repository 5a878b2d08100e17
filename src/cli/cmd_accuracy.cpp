// armcap accuracy ROBOT --q LIST [--resolution Q] [--payload KG] : tool error from joint
// resolution, and the sag the servos' controllers leave at the pose.

#include <iostream>

#include "args.hpp"
#include "armcap/kinematics/accuracy.hpp"
#include "armcap/report/command_answers.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct AccuracyOptions {
  RobotArgument robot;
  std::string q, resolution, payload;
  std::optional<double> kp;
};

// `robot` with every joint's firmware gain set to `kp`.
Robot with_firmware_gain(const Robot& robot, double kp) {
  RobotDescription d = robot.description();
  for (auto& j : d.joints) j.kp = kp;
  return Robot(d);
}

// The sag table: each joint's error and the tool's displacement, lifting and lowering.
void print_sag(const Robot& robot, const AccuracyAnswer& a) {
  if (!a.lifting) {
    std::cout << "\n" << a.sag_reason << "\n";
    return;
  }
  std::cout << "\nsag under the servos' position controllers, holding "
            << (a.payload_kg > 0.0 ? fixed(a.payload_kg, 3) + " kg at the payload frame"
                                   : std::string("no payload"))
            << " (each joint's error, goal − q):\n\n";
  Table table({"", "kp", "stiffness (N·m/rad)", "lifting into it", "lowering into it"});
  for (int i = 0; i < robot.dof(); ++i) {
    const auto cell = [&](const SagResult& r) {
      return r.held ? joint_value_text(robot, i, r.error(i)) : std::string("-");
    };
    table.add_row(
        {joint_label(robot, i),
         fixed(a.kp(i), 0) + (a.kp_from_robot[static_cast<std::size_t>(i)] ? "" : " (factory)"),
         fixed(a.stiffness(i), 2), cell(*a.lifting), cell(*a.lowering)});
  }
  const auto tool = [](const SagResult& r) {
    return r.held ? fixed(r.tool_distance * 1000.0, 3) + " mm" : std::string("stalls");
  };
  table.add_row({"tool point", "", "", tool(*a.lifting), tool(*a.lowering)});
  table.print(std::cout);
  for (const SagResult* r : {&*a.lifting, &*a.lowering})
    if (!r->held) std::cout << (r == &*a.lifting ? "lifting: " : "lowering: ") << r->reason << "\n";
}

int run_accuracy(const AccuracyOptions& o, const GlobalOptions& g) {
  const Robot robot = o.kp ? with_firmware_gain(o.robot.load(), *o.kp) : o.robot.load();
  const JointVector q = parse_joint_list(o.q, robot, g.deg, "--q");
  const JointVector resolution = parse_joint_resolution(o.resolution, robot, g.deg, "--resolution");
  const double payload = o.payload.empty() ? 0.0 : parse_payload_argument(o.payload, "--payload");
  const AccuracyAnswer a = accuracy_answer(robot, q, resolution, payload, o.robot.catalog_if_any());
  const AccuracyResult& r = a.accuracy;
  if (g.json) {
    print_json(accuracy_document(robot, a));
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
  print_sag(robot, a);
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
                  "--deg) or one per joint (default: the servos' own, from the catalog)")
      ->type_name("Q");
  cmd->add_option("--payload", o->payload,
                  "A payload at the payload frame for the sag (\"200 g\", kg; default none)")
      ->type_name("KG");
  cmd->add_option("--kp", o->kp,
                  "The firmware gain of every joint's servo for the sag, in place of the robot's "
                  "(default: the robot's kp, else the controller's factory gain)")
      ->check(CLI::Range(1e-6, 1e5))
      ->type_name("KP");
  cmd->footer(
      "The sag: at rest each servo's firmware gives a torque in proportion to its joint's error, "
      "k·(goal − q) with k = (kt·V/R)·kp·error_gain (the catalog's controller, the joint's kp or "
      "the factory's), which must balance the arm's and the payload's weight within the gearbox "
      "friction's band: lifting into the pose the friction opposes the servo (the larger sag), "
      "lowering into it the friction helps (the smaller).\n\n"
      "Example (seed 001, Table 5: q = (60°, 30°, 45°) in Table 2's convention, ±1° servo "
      "deadband):\n"
      "  armcap accuracy robots/sainsmart_s5.json --deg --q 60,30,135,0 --resolution \"1 deg\"\n"
      "Example (the SO-101 stretched out with 200 g, at the kp 16 LeRobot writes; --kp 32 for the "
      "factory's):\n"
      "  armcap accuracy robots/so101.json --deg --q 0,0,0,0,0 --payload \"200 g\"");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_accuracy(*o, global); }; });
}

}  // namespace armcap::cli
