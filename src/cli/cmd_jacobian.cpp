// armcap jacobian ROBOT --q LIST : the geometric Jacobian and what it says about the pose.

#include <iostream>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct JacobianOptions {
  RobotArgument robot;
  std::string q, qd, twist;
  std::string frame = "base";
};

const char* const kRowNames[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
const char* const kRowUnits[] = {"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"};

int run_jacobian(const JacobianOptions& o, const GlobalOptions& g) {
  const Robot robot = o.robot.load();
  const JointVector q = parse_joint_list(o.q, robot, g.deg, "--q");
  warn_outside_limits(robot, q, g.deg, "--q");
  std::optional<JointVector> qd;
  if (!o.qd.empty()) qd = parse_joint_list(o.qd, robot, g.deg, "--qd", JointQuantity::Rate);
  std::optional<Eigen::VectorXd> twist;
  if (!o.twist.empty()) twist = parse_twist_argument(o.twist, g.deg, "--twist");
  const JacobianAnswer answer = jacobian_answer(robot, q, o.frame, qd, twist);
  const Jacobian& J = answer.jacobian;
  const JacobianAnalysis& a = answer.analysis;
  const std::optional<Eigen::VectorXd>& twist_out = answer.twist;
  const std::optional<TwistSolution>& rates = answer.rates;
  if (g.json) {
    print_json(jacobian_document(robot, answer));
    return 0;
  }
  std::cout << "Geometric Jacobian of " << robot.name() << " (" << o.frame
            << " frame), rows v in m/s and ω in rad/s per unit joint rate\n";
  std::vector<std::string> header = {""};
  for (int i = 0; i < robot.dof(); ++i)
    header.push_back("J" + std::to_string(i + 1) + " " + robot.joint(i).name);
  Table table(header);
  for (int r = 0; r < 6; ++r) {
    std::vector<std::string> row = {kRowNames[r]};
    for (int c = 0; c < robot.dof(); ++c) row.push_back(fixed(J(r, c), 6));
    table.add_row(row);
  }
  table.print(std::cout);
  std::cout << "\n"
            << (a.position_only ? "position part (3 x n, fewer than 6 joints)" : "full Jacobian")
            << ": rank " << a.rank << ", singular values";
  for (int k = 0; k < a.singular_values.size(); ++k)
    std::cout << ' ' << fixed(a.singular_values(k), 6);
  std::cout << "\nmanipulability (Yoshikawa) " << fixed(a.manipulability, 8)
            << ", condition number "
            << (std::isfinite(a.condition_number) ? fixed(a.condition_number, 3) : "infinite")
            << "\n"
            << (a.singular ? "SINGULAR: a singular value is below 1e-6 of the largest; the tool "
                             "loses a direction of motion\n"
                           : "not singular\n");
  if (twist_out) {
    std::cout << "\ntool twist for the given joint rates:\n";
    for (int r = 0; r < 6; ++r)
      std::cout << "  " << kRowNames[r] << " = " << fixed((*twist_out)(r), 6) << ' ' << kRowUnits[r]
                << '\n';
  }
  if (rates) {
    std::cout << "\njoint rates for the requested twist (damped pseudo-inverse, λ = "
              << fixed(rates->damping, 6) << "):\n";
    for (int i = 0; i < robot.dof(); ++i)
      std::cout << "  " << robot.joint(i).name << " = " << fixed(rates->qd(i), 6)
                << (robot.joint(i).type == JointType::Revolute ? " rad/s" : " m/s") << '\n';
    std::cout << "twist components the arm cannot produce (requested - achieved):\n";
    for (int r = 0; r < rates->residual.size(); ++r)
      std::cout << "  " << kRowNames[r] << " = " << fixed(rates->residual(r), 6) << ' '
                << kRowUnits[r] << '\n';
  }
  return 0;
}

}  // namespace

void add_jacobian_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<JacobianOptions>();
  CLI::App* cmd = app.add_subcommand(
      "jacobian", "Geometric Jacobian, its rank and singular values, velocity kinematics");
  o->robot.add_to(*cmd);
  cmd->add_option("--q", o->q, "Joint values (rad, or degrees with --deg)")
      ->required()
      ->type_name("LIST");
  cmd->add_option("--frame", o->frame, "Frame of the Jacobian's rows")
      ->check(CLI::IsMember({"base", "tool"}));
  cmd->add_option("--qd", o->qd,
                  "Joint rates: print the tool twist J·q̇ (rad/s, or deg/s with --deg)")
      ->type_name("LIST");
  cmd->add_option("--twist", o->twist,
                  "Tool twist vx,vy,vz[,wx,wy,wz] (m/s, rad/s; deg/s with --deg; or with units: "
                  "\"5 cm/s\"): print q̇ = J⁺ẋ and what the arm cannot produce")
      ->type_name("LIST");
  cmd->footer(
      "A pose is singular when the smallest singular value of the part that counts (the 3 x n "
      "position\n"
      "part for arms with fewer than 6 joints) is below 1e-6 of the largest.\n\n"
      "Example (seed 001, eq. 44: singular at θ3 = 90°, the stretched arm):\n"
      "  armcap jacobian robots/sainsmart_s5.json --deg --q 0,30,90,0");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_jacobian(*o, global); }; });
}

}  // namespace armcap::cli
