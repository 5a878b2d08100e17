// armcap workspace ROBOT : the reachable set of the tool point, by sampling.

#include <iostream>
#include <memory>
#include <vector>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/kinematics/workspace.hpp"
#include "armcap/report/command_answers.hpp"
#include "progress.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct WorkspaceCommandOptions {
  RobotArgument robot;
  int samples = 50;
  long long random = 0;
  unsigned seed = 1;
  std::vector<std::string> out;
  bool samples_given = false;  // --samples on the command line, not its default
};

int run_workspace(const WorkspaceCommandOptions& o, const GlobalOptions& g) {
  const Robot robot = o.robot.load();
  WorkspaceOptions options;
  options.grid = o.samples;
  options.random = o.random;
  options.seed = o.seed;
  WorkspaceAnswer a;
  {
    ProgressBar bar("workspace");
    options.progress = bar.callback();
    a = workspace_answer(robot, options, o.samples_given, o.out);
  }
  const WorkspaceResult& ws = a.result;
  const double seconds = a.seconds;
  if (!a.note.empty() && !g.json) std::cerr << "note: " << a.note << '\n';
  if (g.json) {
    print_json(workspace_document(robot, a));
    return 0;
  }
  std::cout << robot.name() << ": " << ws.poses << " poses ("
            << (a.random ? "uniform random in the joint-limit box"
                         : std::to_string(o.samples) + " values per joint over its limits")
            << ") in " << fixed(seconds * 1000, 1) << " ms\n\n";
  Table table({"axis", "min (m)", "max (m)"});
  const char* names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) table.add_row({names[k], fixed(ws.min(k), 4), fixed(ws.max(k), 4)});
  table.print(std::cout);
  std::cout << "\nreach: " << fixed(ws.reach_from_axis, 4)
            << " m from joint 1's axis (the datasheet's reach), " << fixed(ws.reach, 4)
            << " m from the base origin, " << fixed(ws.horizontal_reach, 4)
            << " m from the base's vertical axis\n";
  for (const std::string& f : o.out) std::cout << "wrote " << f << "\n";
  return 0;
}

}  // namespace

void add_workspace_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<WorkspaceCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "workspace", "Reachable set of the tool point by sampling the joint limits");
  o->robot.add_to(*cmd);
  CLI::Option* samples =
      cmd->add_option("--samples", o->samples,
                      "Grid values per joint, limits included (by default, a random sample where "
                      "the grid has more than 10^7 poses)")
          ->capture_default_str()
          ->check(CLI::Range(2, 100000));
  cmd->add_option("--random", o->random, "Sample this many random poses instead of a grid")
      ->check(CLI::Range(1LL, kMaxWorkspacePoses));
  cmd->add_option("--seed", o->seed, "Seed of the random sampling")->capture_default_str();
  cmd->add_option("--out", o->out,
                  "Write the points (.csv) and/or the xy, xz, yz projections (.svg); repeatable")
      ->type_name("FILE");
  cmd->footer(
      "JSON \"points\" holds an evenly spread subset (about 2000); --out F.csv writes every "
      "pose.\n\n"
      "Example (seed 000 samples 50 values per joint):\n"
      "  armcap workspace robots/ipn_anthropomorphic_4dof.json --samples 50 --out "
      "ipn_workspace.svg");
  cmd->callback([&run, &global, o, samples] {
    o->samples_given = samples->count() > 0;
    run = [&global, o] { return run_workspace(*o, global); };
  });
}

}  // namespace armcap::cli
