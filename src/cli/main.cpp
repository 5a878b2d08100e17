// armcap: what a serial robot arm can really do, from its JSON description.

#include <algorithm>
#include <iostream>
#include <new>
#include <string>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/core/text_distance.hpp"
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

// CLI11's message for an error of the command line, in the form of armcap's own errors, with a
// did-you-mean for a misspelt command ("payloud") or option ("--paylod").
std::string command_line_error(const CLI::App& app, const CLI::Error& e) {
  std::string text = std::string("error: ") + e.what();
  const std::vector<CLI::App*> chosen = app.get_subcommands();
  if (chosen.empty()) {
    std::vector<std::string> commands;
    for (const CLI::App* c : app.get_subcommands({})) commands.push_back(c->get_name());
    for (const std::string& word : app.remaining())
      if (!word.empty() && word[0] != '-') {
        text = "error: unknown command " + armcap::quoted_value(word) +
               armcap::did_you_mean(word, commands) + "; the commands are listed by --help";
        break;
      }
  }
  for (const CLI::App* command : chosen) {
    std::vector<std::string> options;
    for (const CLI::App* a : {&app, command})
      for (const CLI::Option* o : a->get_options())
        for (const std::string& name : o->get_lnames()) options.push_back("--" + name);
    // Unknown options fall through to the top level (app.fallthrough()).
    std::vector<std::string> extra = command->remaining();
    for (const std::string& word : app.remaining()) extra.push_back(word);
    for (const std::string& word : extra)
      if (word.rfind("--", 0) == 0) {
        const std::string flag = word.substr(0, word.find('='));
        text += "; " + armcap::quoted_value(flag) + " is not an option of " + command->get_name() +
                armcap::did_you_mean(flag, options);
      }
  }
  return text + "\nRun with --help for more information.\n";
}

// Prints the error on stderr and, under --json, as the one JSON object every --json command
// prints on stdout whatever its exit code ({"error", "exit_code"}); returns the exit code.
int report_failure(const armcap::cli::GlobalOptions& global, const std::string& text, int code) {
  std::cerr << text << '\n';
  if (global.json) armcap::cli::print_json({{"error", text}, {"exit_code", code}});
  return code;
}

// An output named by an empty string (--out '', a variable left unset) is a mistake, never a
// request for the standard output, which is what no --out at all gives.
void reject_empty_file_names(const CLI::App& app) {
  for (const CLI::App* command : app.get_subcommands())
    for (const std::string flag : {"--out", "--svg"}) {
      const CLI::Option* o = command->get_option_no_throw(flag);
      if (o == nullptr) continue;
      for (const std::string& value : o->results())
        if (value.empty())
          throw armcap::ArgumentError(flag.substr(2), "an empty file name; give the file's path");
    }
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
  app.failure_message(
      [&app](const CLI::App*, const CLI::Error& e) { return command_line_error(app, e); });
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
  cli::add_thermal_command(app, global, run);
  cli::add_spec_command(app, global, run);
  cli::add_timing_command(app, global, run);
  cli::add_sweep_command(app, global, run);
  cli::add_report_command(app, global, run);
  cli::add_convert_command(app, global, run);
  cli::add_replay_command(app, global, run);
  // `armcap --help` lists the commands by the question they answer.
  const std::vector<std::pair<const char*, std::vector<const char*>>> groups = {
      {"Check the files", {"validate", "convert"}},
      {"Where it reaches", {"fk", "ik", "jacobian", "workspace", "accuracy"}},
      {"What it can carry, and what it needs", {"spec", "payload", "dynamics", "trajectory"}},
      {"Its servos: choice, current, heat and speed", {"size", "power", "thermal", "timing"}},
      {"How it moves, and its servos against the bench", {"simulate", "replay"}},
      {"Many designs", {"sweep", "pareto"}},
      {"The report", {"report"}}};
  for (const auto& [group, names] : groups)
    for (const char* name : names) app.get_subcommand(name)->group(group);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::string text = command_line_error(app, e);
    text.erase(text.find('\n'));  // the JSON keeps the error, not the advice after it
    if (global.json) cli::print_json({{"error", text}, {"exit_code", 2}});
    app.exit(e);
    return 2;
  }
  try {
    reject_empty_file_names(app);
    return run();
  } catch (const ArgumentError& e) {
    return report_failure(global, "error: " + option_for(app, e.argument()) + ": " + e.message(),
                          2);
  } catch (const InputError& e) {
    return report_failure(global, std::string("error: ") + e.what(), 2);
  } catch (const NoAnswerError& e) {
    return report_failure(global, std::string("no answer: ") + e.what(), 3);
  } catch (const std::bad_alloc&) {
    return report_failure(global, "error: out of memory", 2);
  } catch (const std::exception& e) {  // a library's failure, never expected from any input
    return report_failure(global, std::string("error: internal failure (") + e.what() + ")", 2);
  }
}
