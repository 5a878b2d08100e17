// armcap: what a serial robot arm can really do, from its JSON description.

#include <algorithm>
#include <iostream>
#include <new>
#include <string>

#include "armcap/core/error.hpp"
#include "armcap/version.hpp"
#include "command.hpp"

namespace {

// The command-line option a library argument came from: the library names its parameters
// ("time_scale"), the user typed an option (--time-scale).
std::string option_for(const CLI::App& app, const std::string& argument) {
  std::string flag = "--" + argument;
  std::replace(flag.begin(), flag.end(), '_', '-');
  for (const CLI::App* command : app.get_subcommands())
    if (command->get_option_no_throw(flag) != nullptr) return flag;
  return argument;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace armcap;
  CLI::App app{
      "armcap — reach, joint torques, payload limits and actuator choice for serial robot arms,\n"
      "from a JSON description of the arm (robots/*.json) and of its task (robots/tasks/*.json)."};
  app.name("armcap");
  app.set_version_flag("--version", std::string("armcap ") + kVersion);
  app.fallthrough();
  app.require_subcommand(1);
  // CLI11's own messages (an option's range, a missing value) in the form of every other error.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("error: ") + e.what() + "\nRun with --help for more information.\n";
  });
  app.footer(
      "Quantities in files are SI numbers or \"VALUE UNIT\" strings (\"15 kgf*cm\", \"90 deg\").\n"
      "Joints are numbered from 1. --json prints one JSON object in SI units and radians.\n"
      "Exit codes: 0 done, 2 bad input, 3 a well-formed question without an answer.\n"
      "Run 'armcap COMMAND --help' for a command's options and an example.");
  cli::GlobalOptions global;
  app.add_flag("--json", global.json,
               "Print one JSON object (SI units, radians) instead of tables");
  cli::Action run;
  app.add_flag("--deg", global.deg,
               "Angle lists on the command line (--q, --qd, ...) are in degrees");
  cli::add_validate_command(app, global, run);
  cli::add_fk_command(app, global, run);
  cli::add_jacobian_command(app, global, run);
  cli::add_ik_command(app, global, run);
  cli::add_accuracy_command(app, global, run);
  cli::add_workspace_command(app, global, run);
  cli::add_dynamics_command(app, global, run);
  cli::add_simulate_command(app, global, run);
  cli::add_trajectory_command(app, global, run);
  cli::add_payload_command(app, global, run);
  cli::add_size_command(app, global, run);
  cli::add_power_command(app, global, run);
  cli::add_timing_command(app, global, run);
  cli::add_sweep_command(app, global, run);
  cli::add_report_command(app, global, run);
  cli::add_convert_command(app, global, run);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    return run();
  } catch (const ArgumentError& e) {
    std::cerr << "error: " << option_for(app, e.argument()) << ": " << e.message() << '\n';
    return 2;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const NoAnswerError& e) {
    std::cerr << "no answer: " << e.what() << '\n';
    return 3;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return 2;
  } catch (const std::exception& e) {  // a library's failure, never expected from any input
    std::cerr << "error: internal failure (" << e.what() << ")\n";
    return 2;
  }
}
