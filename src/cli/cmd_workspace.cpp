// armcap workspace ROBOT : the reachable set of the tool point, by sampling.

#include <chrono>
#include <iostream>
#include <memory>
#include <vector>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/io/output_file.hpp"
#include "armcap/kinematics/workspace.hpp"
#include "armcap/report/command_answers.hpp"
#include "armcap/report/plots.hpp"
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
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int run_workspace(const WorkspaceCommandOptions& o, const GlobalOptions& g) {
  const Robot robot = o.robot.load();
  std::string csv_path, svg_path;
  for (const auto& f : o.out) {
    if (ends_with(f, ".csv"))
      csv_path = f;
    else if (ends_with(f, ".svg"))
      svg_path = f;
    else
      throw InputError("", "--out",
                       quoted_value(f) + ": the file type comes from the extension, .csv or .svg");
  }
  WorkspaceOptions options;
  options.grid = o.samples;
  options.random = o.random;
  options.seed = o.seed;
  // Points stream into a temporary file renamed at the end, so an error leaves no partial file.
  std::unique_ptr<OutputFile> csv;
  PoseVisitor visit;
  if (!csv_path.empty()) {
    csv = std::make_unique<OutputFile>(csv_path);
    std::ostream& out = csv->stream();
    out.precision(9);
    out << "x_m,y_m,z_m";
    for (int i = 0; i < robot.dof(); ++i)
      out << ",q" << i + 1 << (robot.joint(i).type == JointType::Revolute ? "_rad" : "_m");
    out << '\n';
    visit = [&out](const Eigen::Vector3d& p, const JointVector& q) {
      out << p.x() << ',' << p.y() << ',' << p.z();
      for (int i = 0; i < q.size(); ++i) out << ',' << q(i);
      out << '\n';
    };
  }
  const auto start = std::chrono::steady_clock::now();
  WorkspaceResult ws;
  {
    ProgressBar bar("workspace");
    options.progress = bar.callback();
    ws = sample_workspace(robot, options, visit);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Both files or neither.
  std::unique_ptr<OutputFile> svg;
  if (!svg_path.empty()) {
    svg = std::make_unique<OutputFile>(svg_path);
    svg->stream() << workspace_projections_svg(ws, robot.name());
  }
  std::vector<OutputFile*> outputs;
  for (OutputFile* f : {csv.get(), svg.get()})
    if (f) outputs.push_back(f);
  commit_all(outputs);

  if (g.json) {
    print_json(workspace_document(robot, ws, o.random > 0, seconds));
    return 0;
  }
  std::cout << robot.name() << ": " << ws.poses << " poses ("
            << (o.random > 0 ? "uniform random in the joint-limit box"
                             : std::to_string(o.samples) + " values per joint over its limits")
            << ") in " << fixed(seconds * 1000, 1) << " ms\n\n";
  Table table({"axis", "min (m)", "max (m)"});
  const char* names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) table.add_row({names[k], fixed(ws.min(k), 4), fixed(ws.max(k), 4)});
  table.print(std::cout);
  std::cout << "\nreach: " << fixed(ws.reach, 4) << " m from the base origin, "
            << fixed(ws.horizontal_reach, 4) << " m from the base axis\n";
  if (!csv_path.empty()) std::cout << "wrote " << csv_path << "\n";
  if (!svg_path.empty()) std::cout << "wrote " << svg_path << "\n";
  return 0;
}

}  // namespace

void add_workspace_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<WorkspaceCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "workspace", "Reachable set of the tool point by sampling the joint limits");
  o->robot.add_to(*cmd);
  cmd->add_option("--samples", o->samples, "Grid values per joint, limits included")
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
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_workspace(*o, global); }; });
}

}  // namespace armcap::cli
