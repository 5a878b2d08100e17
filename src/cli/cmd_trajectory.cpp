// armcap trajectory TASK : the task's motion, sampled: t, q, q̇, q̈.

#include <iostream>
#include <memory>
#include <sstream>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/core/units.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/report/command_answers.hpp"
#include "armcap/trajectory/trajectory.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct TrajectoryOptions {
  std::string task, robot, out;
  UrdfChain chain;  // --tip, --base for a URDF --robot
  double time_scale = 1.0;
};

int run_trajectory(const TrajectoryOptions& o, const GlobalOptions& g) {
  std::unique_ptr<Robot> robot;
  if (!o.robot.empty())
    robot = std::make_unique<Robot>(load_robot(o.robot, nullptr, nullptr, o.chain));
  const Task task = load_task(o.task, robot.get());
  if (!robot && task.robot_file) robot = std::make_unique<Robot>(load_robot(*task.robot_file));
  const TrajectoryAnswer a = trajectory_answer(task, robot.get(), o.time_scale);
  const TrajectorySamples& s = a.samples;
  const TrajectorySummary& summary = a.summary;
  const int n = static_cast<int>(s.q.rows());
  if (!o.out.empty()) write_file_atomically(o.out, trajectory_csv(s));
  if (g.json) {
    print_json(trajectory_document(a));
    return 0;
  }
  std::cout << task.name << ": " << fixed(s.duration, 4) << " s, " << s.durations.size()
            << " segment(s), " << s.t.size() << " samples"
            << (o.time_scale != 1.0 ? ", time scaled by " + fixed(o.time_scale, 3) : "") << "\n\n";
  Table table({"joint", "start", "end", "peak |q̇|", "peak |q̈|"});
  for (int j = 0; j < n; ++j) {
    const bool revolute = !robot || robot->joint(j).type == JointType::Revolute;
    const std::string name =
        robot ? std::to_string(j + 1) + " " + robot->joint(j).name : std::to_string(j + 1);
    const double scale = revolute ? 180.0 / kPi : 1000.0;
    const std::string unit = revolute ? "°" : " mm";
    table.add_row({name, fixed(s.q(j, 0) * scale, 3) + unit,
                   fixed(s.q(j, s.q.cols() - 1) * scale, 3) + unit,
                   fixed(summary.peak_speed(j) * scale, 3) + unit + "/s",
                   fixed(summary.peak_acceleration(j) * scale, 3) + unit + "/s²"});
  }
  table.print(std::cout);
  if (s.first_violation) {
    const auto& v = *s.first_violation;
    std::cout << "\nfirst limit violation: joint " << v.joint + 1 << " " << v.what
              << " at t = " << fixed(v.t, 4) << " s (sample " << v.sample
              << "): " << fixed(v.value, 6) << " beyond " << fixed(v.limit, 6) << " (SI)\n";
  } else if (robot) {
    std::cout << "\nwithin the robot's position and velocity limits\n";
  }
  if (!o.out.empty()) std::cout << "wrote " << o.out << "\n";
  return 0;
}

}  // namespace

void add_trajectory_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<TrajectoryOptions>();
  CLI::App* cmd = app.add_subcommand(
      "trajectory", "Sample a task's motion: t, q, q̇, q̈ from the profile's closed form");
  add_task_argument(*cmd, o->task);
  cmd->add_option("--robot", o->robot,
                  "Robot to check joint counts and limits against (default: the task's \"robot\")")
      ->type_name("ROBOT");
  cmd->add_option("--tip", o->chain.tip, "URDF robots: the chain's last link")->type_name("LINK");
  cmd->add_option("--base", o->chain.base, "URDF robots: the chain's first link")
      ->type_name("LINK");
  cmd->add_option("--out", o->out, "Write every sample to a CSV file")->type_name("F.csv");
  cmd->add_option("--time-scale", o->time_scale,
                  "Stretch every duration by this factor (a hold's kept)")
      ->check(CLI::Range(1e-3, 1e3));
  cmd->footer(
      "Profiles (the task's trajectory \"profile\"): cubic, quintic, trapezoidal (rest to rest at "
      "every waypoint, timed by \"durations\" or by \"max_velocity\" and \"max_acceleration\"), "
      "spline (one cubic spline through all waypoints, continuous velocity and acceleration) and "
      "mstraj (Corke's: linear segments through the via points joined by parabolic blends of "
      "\"blend_time\", continuous velocity). A repeated waypoint holds: for its segment's "
      "duration, or, timed by the limits, for \"hold_time\" (one value, or one per hold; default 1 "
      "ms). Every field: docs/file-formats.md.\n\n"
      "Example (seed 001, Table 8 row 1):\n"
      "  armcap trajectory robots/tasks/cardoso_table8_link2.json");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_trajectory(*o, global); }; });
}

}  // namespace armcap::cli
