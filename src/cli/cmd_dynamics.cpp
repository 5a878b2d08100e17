// armcap dynamics ROBOT --q L --qd L --qdd L : inverse dynamics and, with --terms, its parts.

#include <iostream>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/report/command_answers.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct DynamicsOptions {
  RobotArgument robot;
  std::string q, qd, qdd, payload_mass = "0 kg", payload_com;
  bool terms = false;
};

std::string torque_unit(const Robot& robot, int i) {
  return robot.joint(i).type == JointType::Revolute ? "N·m" : "N";
}

int run_dynamics(const DynamicsOptions& o, const GlobalOptions& g) {
  const Robot robot = o.robot.load();
  const int n = robot.dof();
  const JointVector q = parse_joint_list(o.q, robot, g.deg, "--q");
  warn_outside_limits(robot, q, g.deg, "--q");
  const JointVector qd = o.qd.empty()
                             ? JointVector::Zero(n)
                             : parse_joint_list(o.qd, robot, g.deg, "--qd", JointQuantity::Rate);
  const JointVector qdd =
      o.qdd.empty() ? JointVector::Zero(n)
                    : parse_joint_list(o.qdd, robot, g.deg, "--qdd", JointQuantity::Acceleration);
  Payload payload;
  payload.mass = parse_payload_argument(o.payload_mass, "--payload");
  if (!o.payload_com.empty())
    payload.com = parse_quantity_list(o.payload_com, Dimension::Length, 3, "--payload-com");
  const Payload* p = payload.mass > 0.0 ? &payload : nullptr;
  const DynamicsAnswer a = dynamics_answer(robot, q, qd, qdd, payload);
  const JointVector &tau = a.tau, &gravity = a.gravity, &friction = a.friction, &rotor = a.rotor,
                    &motor = a.motor;
  const JointMatrix &M = a.mass_matrix, &C = a.coriolis;
  bool gearbox = false;
  for (int i = 0; i < n; ++i)
    gearbox = gearbox || (robot.joint(i).actuator && robot.joint(i).actuator->friction);
  if (g.json) {
    print_json(dynamics_document(robot, a));
    return 0;
  }
  std::cout << robot.name() << ": inverse dynamics (recursive Newton-Euler)";
  if (p) std::cout << " with a " << fixed(payload.mass, 4) << " kg payload";
  std::cout << "\n\n";
  std::vector<std::string> header = {"joint", "τ"};
  if (gearbox) header.insert(header.end(), {"servo τm", "gearbox friction"});
  if (o.terms) header.insert(header.end(), {"M q̈", "C q̇", "g", "friction", "rotor"});
  Table table(header);
  const JointVector inertial = M * qdd, coriolis = C * qd;
  for (int i = 0; i < n; ++i) {
    const std::string u = " " + torque_unit(robot, i);
    std::vector<std::string> row = {std::to_string(i + 1) + " " + robot.joint(i).name,
                                    fixed(tau(i), 6) + u};
    if (gearbox) row.insert(row.end(), {fixed(motor(i), 6) + u, fixed(motor(i) - tau(i), 6) + u});
    if (o.terms)
      for (const double v :
           {inertial(i) - rotor(i), coriolis(i), gravity(i), friction(i), rotor(i)})
        row.push_back(fixed(v, 6) + u);
    table.add_row(row);
  }
  table.print(std::cout);
  if (gearbox)
    std::cout
        << "\nservo τm: the motor torque of BAM's balance, armature·q̈ = τm + τe − s·(F + d·|q̇|) "
           "with τe = armature·q̈ − τ; gearbox friction: τm − τ\n";
  if (o.terms) {
    const auto print_matrix = [n](const char* title, const JointMatrix& A) {
      std::cout << title;
      for (int r = 0; r < n; ++r) {
        std::cout << "  [";
        for (int c = 0; c < n; ++c) std::cout << (c ? "  " : "") << fixed(A(r, c), 8);
        std::cout << "]\n";
      }
    };
    print_matrix("\nmass matrix M(q) (kg·m², kg·m, kg by joint types):\n", M);
    print_matrix("Coriolis matrix C(q, q̇) (Christoffel symbols; N·m·s/rad):\n", C);
  }
  return 0;
}

}  // namespace

void add_dynamics_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<DynamicsOptions>();
  CLI::App* cmd =
      app.add_subcommand("dynamics", "Inverse dynamics: joint torques for a state, and its terms");
  o->robot.add_to(*cmd);
  cmd->add_option("--q", o->q, "Joint positions (rad, or degrees with --deg)")
      ->required()
      ->type_name("LIST");
  cmd->add_option(
         "--qd", o->qd,
         "Joint rates (rad/s, or deg/s with --deg; or with units: \"30 deg/s\"); default 0")
      ->type_name("LIST");
  cmd->add_option(
         "--qdd", o->qdd,
         "Joint accelerations (rad/s², or deg/s² with --deg; or \"10 deg/s^2\"); default 0")
      ->type_name("LIST");
  cmd->add_option("--payload", o->payload_mass,
                  "Payload mass (kg, or \"500 g\"), a point mass fixed to the last link frame")
      ->type_name("MASS");
  cmd->add_option("--payload-com", o->payload_com,
                  "Payload center of mass in the last link frame (m, or \"126 mm,0,0\")")
      ->type_name("X,Y,Z");
  cmd->add_flag("--terms", o->terms,
                "Also print M q̈, C q̇, g, friction and rotor inertia, and the matrices M and C");
  cmd->footer(
      "τ = M(q) q̈ + C(q, q̇) q̇ + g(q) + B q̇ + Tc sign(q̇) + N² J_m q̈.\n"
      "Where a servo gives BAM gearbox friction (\"friction\" in its actuator entry), its motor\n"
      "torque τm solves BAM's balance armature·q̈ = τm + τe − s·(F(τm, τe, q̇) + d·|q̇|) with\n"
      "τe = armature·q̈ − τ; the JSON gives motor_torque and gearbox_friction (τm − τ) for every "
      "joint.\n\n"
      "Example (seed 001, the arm horizontal, forearm straight out, holding 0.2 kg at the tool):\n"
      "  armcap dynamics robots/sainsmart_s5.json --deg --q 0,0,90,0 --payload 0.2 --terms");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_dynamics(*o, global); }; });
}

}  // namespace armcap::cli
