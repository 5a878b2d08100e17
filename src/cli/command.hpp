#pragma once
// The command-line program: one file per command. Each add_*_command registers its
// subcommand and sets `run` to the action to perform once the arguments are parsed.

#include <CLI/CLI.hpp>
#include <functional>

namespace armcap::cli {

struct GlobalOptions {
  bool json = false;  // one JSON object on stdout, SI units, radians
  bool deg = false;   // angle lists on the command line are degrees
};

using Action = std::function<int()>;

void add_validate_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_fk_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_jacobian_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_ik_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_accuracy_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_workspace_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_dynamics_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_simulate_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_trajectory_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_report_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_size_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_payload_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_convert_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_replay_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_power_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_timing_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_sweep_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_thermal_command(CLI::App& app, const GlobalOptions& global, Action& run);
void add_spec_command(CLI::App& app, const GlobalOptions& global, Action& run);

}  // namespace armcap::cli
