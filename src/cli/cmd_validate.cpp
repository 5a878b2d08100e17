// armcap validate FILE... : is each robot / task / catalog file well formed.

#include <algorithm>
#include <iostream>
#include <memory>

#include "args.hpp"
#include "armcap/io/validate.hpp"
#include "command.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct ValidateOptions {
  std::vector<std::string> files;
  std::string catalog;
  std::string robot;
  UrdfChain chain;
  bool strict = false;
};

int run_validate(const ValidateOptions& options, const GlobalOptions& global) {
  const std::vector<ValidationResult> results = validate_answer(
      {options.files, options.catalog, options.robot, options.chain, options.strict});
  const bool all_ok =
      std::all_of(results.begin(), results.end(), [](const auto& r) { return r.ok; });

  if (global.json) {
    print_json(validate_document(results));
  } else {
    Table table({"file", "kind", "result"});
    for (const auto& r : results) {
      const std::string result = !r.ok ? "error"
                                 : r.warnings.empty()
                                     ? "ok"
                                     : "ok, " + std::to_string(r.warnings.size()) + " warning(s)";
      table.add_row({r.file, file_kind_name(r.kind), result});
    }
    table.print(std::cout);
  }
  for (const auto& r : results) {
    if (!global.json)
      for (const auto& l : r.lumped) std::cout << r.file << ": " << l << '\n';
    if (!global.json)
      for (const auto& l : r.notes) std::cout << r.file << ": note: " << l << '\n';
    for (const auto& e : r.errors) std::cerr << "error: " << e << '\n';
    for (const auto& w : r.warnings) std::cerr << "warning: " << w << '\n';
  }
  return all_ok ? 0 : 2;
}

}  // namespace

void add_validate_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand("validate", "Check robot, task and actuator-catalog files");
  cmd->footer(
      "Each file's kind comes from its \"schema\" (armcap.robot/1, armcap.task/1, "
      "armcap.catalog/1); a *.urdf file is a robot.\n"
      "For a URDF robot (or an overlay) it lists what it lumped: links merged into one body,\n"
      "joints off the chain held still.\n"
      "Robots are linted: placeholder effort limits (one value on every joint, or more than 3\n"
      "times the actuator's stall torque), velocity limits above the actuator's no-load speed,\n"
      "near-massless links, an arm its limits cannot hold up at its zero pose, a center of mass\n"
      "more than 1 m from its joint, inertias no rigid body has. --strict makes them errors.\n"
      "Robots that name catalog actuators use actuators.json beside them unless --catalog is "
      "given.\n"
      "Tasks are checked against --robot, or against the robot they name in \"robot\".\n"
      "Exit code 0 when every file is well formed, 2 otherwise; errors name the file and the\n"
      "JSON Pointer of the bad value.\n\n"
      "Example:\n  armcap validate robots/*.json robots/tasks/*.json");
  cmd->add_option("files", options->files, "Files to check")->required()->type_name("FILE...");
  cmd->add_option("--catalog", options->catalog, "Actuator catalog for robot files")
      ->type_name("FILE");
  cmd->add_option("--robot", options->robot, "Robot to check task files against")
      ->type_name("FILE");
  cmd->add_flag("--strict", options->strict, "Warnings are errors (exit code 2)");
  cmd->add_option("--tip", options->chain.tip, "URDF robots: the chain's last link")
      ->type_name("LINK");
  cmd->add_option("--base", options->chain.base, "URDF robots: the chain's first link")
      ->type_name("LINK");
  cmd->callback([&run, &global, options] {
    run = [&global, options] { return run_validate(*options, global); };
  });
}

}  // namespace armcap::cli
