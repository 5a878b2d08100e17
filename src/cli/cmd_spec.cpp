// armcap spec ROBOT : the arm's datasheet, every figure with its definition.

#include <iostream>
#include <memory>

#include "args.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/report/datasheet_tables.hpp"
#include "armcap/sizing/datasheet.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct SpecOptions {
  RobotArgument robot;
  std::string q, task, markdown, payload_definition = "anywhere", sag_tolerance;
  long long poses = DatasheetOptions{}.survey_poses;
};

int run_spec(const SpecOptions& o, const GlobalOptions& g) {
  const Robot robot = o.robot.load();
  DatasheetOptions options;
  options.survey_poses = o.poses;
  options.quoted_definition = o.payload_definition;
  if (!o.sag_tolerance.empty())
    options.sag_tolerance = sag_tolerance_argument(o.sag_tolerance, "--sag-tolerance");
  if (!o.q.empty()) {
    options.force_pose = parse_joint_list(o.q, robot, g.deg, "--q");
    warn_outside_limits(robot, *options.force_pose, g.deg, "--q");
  }
  std::optional<Task> task;
  if (!o.task.empty()) {
    task = load_analysed_task(g, o.task, o.robot, robot);
    options.task = &*task;
  } else {
    warn_of_mixed_voltages(g, o.robot, robot);
  }
  const Datasheet sheet = spec_answer(robot, o.robot.catalog_if_any(), options,
                                      o.task.empty() ? o.robot.file : o.task, o.markdown);
  if (g.json) {
    print_json(datasheet_json(sheet));
    return 0;
  }
  std::cout << robot.name() << ": datasheet\n";
  for (const SheetTable& t : datasheet_tables(sheet, robot)) {
    std::cout << "\n" << t.title << "\n";
    if (!t.rows.empty()) {
      Table table(t.header);
      for (const auto& row : t.rows) table.add_row(row);
      table.print(std::cout);
    }
    for (const std::string& n : t.notes) std::cout << "  " << n << "\n";
  }
  if (!o.markdown.empty())
    std::cout << "\nwrote " << o.markdown << " and " << spec_plot_path(o.markdown) << "\n";
  return 0;
}

}  // namespace

void add_spec_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<SpecOptions>();
  CLI::App* cmd = app.add_subcommand(
      "spec",
      "The arm's datasheet: mass, reach, DH tables, joint and tool speeds, payload by named "
      "definitions, force at the tool, accuracy, current, and the maker's claims beside them");
  o->robot.add_to(*cmd);
  cmd->add_option("--q", o->q,
                  "The pose of the force table (rad, or degrees with --deg; default: the rated "
                  "payload's worst pose)")
      ->type_name("LIST");
  cmd->add_option("--task", o->task,
                  "A task: its payload's shape and safety factors, and the current along it")
      ->type_name("TASK");
  cmd->add_option("--markdown", o->markdown,
                  "Also write the datasheet as Markdown, with the workspace plot beside it "
                  "(FILE_workspace.svg)")
      ->type_name("FILE");
  cmd->add_option("--payload-definition", o->payload_definition,
                  "The makers' payload definition to quote: anywhere (default), "
                  "within_reach_fraction, full_reach or near_base")
      ->check(CLI::IsMember({"anywhere", "within_reach_fraction", "full_reach", "near_base"}))
      ->type_name("NAME");
  cmd->add_option("--sag-tolerance", o->sag_tolerance,
                  "How far from where it is sent the tool may rest under the servos' sag for the "
                  "held_within payload (\"5 mm\", m; default 1 % of the reach)")
      ->type_name("LENGTH");
  cmd->add_option("--poses", o->poses,
                  "Poses of the survey grid in the joint limits that the worst and best cases "
                  "come from (default 20000, at most 200000)")
      ->check(CLI::Range(1LL, 200'000LL))
      ->type_name("N");
  cmd->footer(
      "Payload, by definition:\n"
      "  rated (peak)        held still anywhere in the joint limits against the stall torques\n"
      "                      (or effort limits): the figure quoted, what makers print\n"
      "  rated (continuous)  the same against the continuous ratings, or the heat where a servo\n"
      "                      gives thermal data (holding for good)\n"
      "  maximum             held still at the best pose at least half the reach out\n"
      "  dynamic             carried along a test motion through the rated payload's worst\n"
      "                      pose at half speed (ISO 9283's 50 %)\n"
      "The makers' definitions (--payload-definition quotes one): anywhere (the rated peak),\n"
      "within_reach_fraction (the tool within half the reach), full_reach (95 % of it or more\n"
      "out), near_base (within a quarter of it), each at its worst pose.\n"
      "Without --task the payload is a point mass at the tool point and no safety factor applies.\n"
      "A robot file's \"claims\" ({\"payload\": {\"value\": \"500 g\", \"source\": \"...\"}, "
      "...;\n"
      "payload, reach, repeatability, max_speed, mass) are set beside armcap's figures.\n\n"
      "Examples:\n"
      "  armcap spec robots/so101.json\n"
      "  armcap spec robots/open_manipulator_x.json --json");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_spec(*o, global); }; });
}

}  // namespace armcap::cli
