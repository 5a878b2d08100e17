// armcap timing ROBOT TASK : the fastest timing of the task's path within the servos' limits.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "args.hpp"
#include "armcap/capacity/fastest_motion.hpp"
#include "armcap/core/error.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/model/joint_text.hpp"
#include "armcap/report/command_answers.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct TimingCommandOptions {
  RobotArgument robot;
  std::string task, out;
  PayloadArgument payload;
  int grid_points = TimingOptions{}.grid_points;
  bool kinematic = false;
};

void print_timing(std::ostream& out, const Robot& robot, const TimeOptimalTiming& r) {
  out << "fastest timing: " << fixed(r.duration, 4)
      << " s; best uniform time scaling: " << fixed(r.uniform_duration, 4)
      << " s (every duration × " << fixed(r.uniform_time_scale, 4) << "); ratio "
      << fixed(r.duration / r.uniform_duration, 3) << "\n\n";
  Table table({"segment", "uniform", "fastest", "limiting joint"});
  for (std::size_t i = 0; i < r.motion.durations.size(); ++i) {
    const int j = r.segment_limiting_joint[i];
    table.add_row({std::to_string(i + 1), fixed(r.uniform_segment_durations[i], 4) + " s",
                   fixed(r.motion.durations[i], 4) + " s",
                   j >= 0 ? std::to_string(j + 1) + " " + robot.joint(j).name
                          : "none: a hold keeps its duration"});
  }
  table.print(out);
  // Which limit is active (within 1 %) along the path, by share of the samples where it moves.
  std::vector<std::vector<int>> count(static_cast<std::size_t>(robot.dof()),
                                      std::vector<int>(3, 0));
  for (const ActiveLimit& a : r.active)
    if (a.joint >= 0 && a.utilization >= 0.99)
      ++count[static_cast<std::size_t>(a.joint)][static_cast<std::size_t>(a.limit)];
  const double samples = static_cast<double>(r.active.size());
  out << "\na limit is active (≥ 99 %) at " << fixed(100.0 * r.active_share, 1)
      << " % of the grid points where the arm moves; of all " << r.active.size() << " samples:";
  for (int j = 0; j < robot.dof(); ++j)
    for (const TimingLimit l :
         {TimingLimit::Torque, TimingLimit::Velocity, TimingLimit::Acceleration}) {
      const int c = count[static_cast<std::size_t>(j)][static_cast<std::size_t>(l)];
      if (c > 0)
        out << "\n  joint " << j + 1 << " (" << robot.joint(j).name << ") " << timing_limit_name(l)
            << ": " << fixed(100.0 * c / samples, 1) << " %";
    }
  const Eigen::Index k = static_cast<Eigen::Index>(r.max_sample);
  out << "\nlargest utilization "
      << (r.kinematic ? "of the velocity and acceleration limits" : "by full inverse dynamics")
      << " at every sample: " << fixed(r.max.utilization, 6) << " (joint " << r.max.joint + 1 << " "
      << timing_limit_name(r.max.limit) << ", t = " << fixed(r.motion.t(k), 4) << " s)\n"
      << r.grid_points << " grid points, limits held at both ends of every interval; ";
  if (r.kinematic)
    out << "kinematic: velocity and acceleration limits only, torques neither limited nor "
           "computed\n";
  else
    out << "speed-dependent limits linearized in " << r.iterations << " pass(es), within "
        << scientific(r.envelope_gap, 1) << " of the exact envelope at the solution\n";
  for (int j = 0; j < robot.dof(); ++j)
    if (const auto& a = robot.joint(j).actuator; a && a->friction && a->friction->model > 1) {
      out << "BAM's m" << a->friction->model << " on " << joint_label(robot, j)
          << ": the timing holds its base friction only (friction_base, friction_viscous); the "
             "largest utilization above is on its full motor torque\n";
      break;
    }
}

int run_timing(const TimingCommandOptions& o, const GlobalOptions& g) {
  const Robot named = o.robot.load();
  const Task task = load_analysed_task(g, o.task, o.robot, named);
  TimingOptions options;
  options.grid_points = o.grid_points;
  options.kinematic = o.kinematic;
  const TimingAnswer a =
      timing_answer(named, task, o.robot.catalog_if_any(), o.payload.kg(), options);
  const TimeOptimalTiming& r = a.result;
  if (!o.out.empty()) write_file_atomically(o.out, timing_csv(r));
  if (g.json) {
    print_json(timing_document(a));
    return 0;
  }
  std::cout << a.robot.name() << ", task \"" << task.name << "\", payload "
            << fixed(a.payload_kg, 4) << " kg\n";
  print_timing(std::cout, a.robot, r);
  if (std::isfinite(a.grid_error))
    std::cout << "the grid's own error: about " << fixed(100.0 * a.grid_error, 3)
              << " % of the duration (the same timing on half the points is that much slower; "
                 "the error falls as the spacing or faster: --grid "
              << std::min(4 * r.grid_points, kMaxGridPoints) << " for "
              << (4 * r.grid_points <= kMaxGridPoints ? "a quarter of it or less" : "less")
              << ")\n";
  if (!o.out.empty()) std::cout << "wrote " << o.out << "\n";
  return 0;
}

}  // namespace

void add_timing_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<TimingCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "timing",
      "The fastest timing of the task's path within every joint's torque-speed envelope, velocity "
      "and acceleration limits (TOPP-RA)");
  o->robot.add_to(*cmd);
  add_task_argument(*cmd, o->task);
  o->payload.add_to(*cmd);
  cmd->add_option("--grid", o->grid_points,
                  "Grid points along the path (default 1000, or 20 a segment on a path of more "
                  "than 49 segments, within 20000; at least 3 a segment)")
      ->check(CLI::Range(3, kMaxGridPoints));
  cmd->add_option("--out", o->out,
                  "Write the re-timed motion to a CSV file: t, s, q, q̇, q̈ and the active limit")
      ->type_name("F.csv");
  cmd->add_flag("--kinematic", o->kinematic,
                "Velocity and acceleration limits only, torques left free (and not computed), as "
                "a kinematic planner times an arm; the default where no joint has a torque limit");
  cmd->footer(
      "The path is the task's own; only its timing changes. Along it, with p its parameter (a\n"
      "straight segment's length, else the task's time), τ = a(p)·p̈ + b(p)·ṗ² + c(p) + f(p)·ṗ,\n"
      "and the fastest p(t) within the limits is found by reachability analysis (Pham and Pham\n"
      "2018), the limits held at both ends of every grid interval and the envelope's speed\n"
      "dependence linearized from the safe side and iterated. Rest-to-rest segments are timed one\n"
      "by one; a segment that does not move keeps its duration. The timing is re-checked by full\n"
      "inverse dynamics at every sample. Exit 3 when the arm cannot hold a pose of the path.\n"
      "An arm with no torque limit (no actuator, effort or task torque_limits: an industrial\n"
      "URDF's velocity limits and the task's max_acceleration) is timed kinematically.\n\n"
      "Example:\n"
      "  armcap timing robots/sainsmart_s5.json robots/tasks/sainsmart_pick_place.json");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_timing(*o, global); }; });
}

}  // namespace armcap::cli
