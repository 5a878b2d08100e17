// armcap thermal ROBOT TASK : how hot each servo gets when the task is repeated, and the payload
// heat allows; armcap thermal --fit LOG.csv --actuator NAME : a servo's network from a log.

#include <algorithm>
#include <iostream>
#include <memory>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/io/output_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/report/command_answers.hpp"
#include "armcap/report/plots.hpp"
#include "armcap/sizing/thermal.hpp"
#include "armcap/sizing/thermal_fit.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

/// The catalog --fit reads without --catalog.
constexpr const char* kDefaultFitCatalog = "robots/actuators.json";

struct ThermalCommandOptions {
  RobotArgument robot;
  std::string task;
  TimingArgument timing;
  std::string duration, out, svg, fit, actuator;
  PayloadArgument payload;
  long long cycles = 0;
};

std::string degrees(double c) {
  return fixed(c, 1) + " °C";
}

std::string span(double seconds) {
  if (seconds < 120.0) return fixed(seconds, 1) + " s";
  if (seconds < 7200.0) return fixed(seconds / 60.0, 1) + " min";
  return fixed(seconds / 3600.0, 2) + " h";
}

void print_thermal(std::ostream& out, const Robot& robot, const ThermalResult& r) {
  Table table({"joint", "servo", "mean heat", "winding peak", "steady-state peak", "limit",
               "time to limit"});
  std::vector<std::string> estimated;
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const JointThermal& t = r.joints[j];
    const std::string joint = std::to_string(j + 1) + " " + robot.joint(static_cast<int>(j)).name;
    if (!t.network) {
      table.add_row({joint, t.actuator, "", "no thermal data", "", "", ""});
      continue;
    }
    if (t.network->estimated) estimated.push_back(t.actuator);
    const std::string runaway = runaway_reason(t);
    table.add_row({joint, t.actuator, fixed(t.heat_mean, 3) + " W",
                   runaway.empty() ? degrees(t.peak) : runaway,
                   t.steady_state_peak ? degrees(*t.steady_state_peak) : "runaway",
                   degrees(t.network->limit), t.time_to_limit ? span(*t.time_to_limit) : "never"});
  }
  table.print(out);
  if (r.thermal_payload) {
    out << "\nthermal payload (the largest whose periodic steady state keeps every winding "
           "within its limit): ";
    if (r.over_limit_unloaded)
      out << "none: even without a payload a winding passes its limit\n";
    else
      out << fixed(*r.thermal_payload, 4) << " kg\n";
    out << "peak limit of the same motion (the torque-speed envelopes, armcap payload): "
        << (r.peak_payload ? fixed(*r.peak_payload, 4) + " kg" : "none: " + r.peak_reason) << "\n";
    const std::string lower = lower_limit(r);
    if (lower == "peak")
      out << "the lower: the peak limit (the servos' torque stops the arm before their heat "
             "does)\n";
    else if (lower == "heat")
      out << "the lower: the heat (repeated, the arm carries less than it lifts for an instant; "
             "payload holds a task to it where the task says \"check_rms\": true)\n";
  }
  if (!estimated.empty()) {
    std::sort(estimated.begin(), estimated.end());
    estimated.erase(std::unique(estimated.begin(), estimated.end()), estimated.end());
    out << "estimated thermal data (no maker publishes it; its \"source\" says how):";
    for (const std::string& e : estimated) out << " " << e;
    out << "\n";
  }
  for (const std::string& w : r.warnings) out << "warning: " << w << "\n";
}

int run_fit(const ThermalCommandOptions& o, const GlobalOptions& g) {
  if (o.actuator.empty())
    throw ArgumentError("--actuator", "--fit needs the servo whose electrical data give the heat");
  const ThermalFitAnswer answer = thermal_fit_answer(
      o.fit, o.actuator, o.robot.catalog.empty() ? kDefaultFitCatalog : o.robot.catalog);
  const ThermalFit& fit = answer.fit;
  const ElectricalModel& motor = answer.motor;
  const Actuator* a = &answer.actuator;
  if (g.json) {
    print_json(thermal_fit_document(answer));
    return 0;
  }
  const ThermalNetwork& n = fit.network;
  const ThermalNetwork& u = fit.uncertainty;
  std::cout << "thermal network of " << a->name << " fitted to " << o.fit << " (" << fit.rows
            << " rows"
            << (fit.fitted_rows < fit.rows
                    ? " in " + std::to_string(fit.fitted_rows - 1) + " stretches of their mean heat"
                    : std::string())
            << ", the heat I²·R at R = " << fixed(motor.resistance, 3) << " ohm); residual "
            << fixed(fit.rms_residual, 3) << " °C RMS; ± " << fixed(kThermalFitSigmas, 0)
            << " standard errors\n\n";
  Table table({"parameter", "value", "uncertainty"});
  table.add_row({"r_winding_housing", fixed(n.r_winding_housing, 4) + " K/W",
                 "± " + fixed(u.r_winding_housing, 4) + " K/W"});
  table.add_row({"r_housing_ambient", fixed(n.r_housing_ambient, 4) + " K/W",
                 "± " + fixed(u.r_housing_ambient, 4) + " K/W"});
  table.add_row(
      {"tau_winding", fixed(n.tau_winding, 2) + " s", "± " + fixed(u.tau_winding, 2) + " s"});
  table.add_row(
      {"tau_housing", fixed(n.tau_housing, 1) + " s", "± " + fixed(u.tau_housing, 1) + " s"});
  table.add_row({"ambient (fitted, not kept)", degrees(fit.ambient),
                 "± " + fixed(fit.ambient_uncertainty, 2) + " °C"});
  table.print(std::cout);
  nlohmann::json entry = {{"r_winding_housing", fixed(n.r_winding_housing, 4) + " K/W"},
                          {"r_housing_ambient", fixed(n.r_housing_ambient, 4) + " K/W"},
                          {"tau_winding", fixed(n.tau_winding, 2) + " s"},
                          {"tau_housing", fixed(n.tau_housing, 1) + " s"},
                          {"source", "fitted by armcap thermal --fit to " + o.fit}};
  if (a->thermal) entry["limit"] = fixed(a->thermal->limit, 1) + " degC";
  std::cout << "\nas the catalog entry's \"thermal\"" << (a->thermal ? "" : " (add its \"limit\"")
            << (a->thermal ? ":\n" : ": the servo's shutdown temperature)\n") << entry.dump(2)
            << "\n";
  return 0;
}

int run_thermal(const ThermalCommandOptions& o, const GlobalOptions& g) {
  if (!o.fit.empty()) {
    if (!o.robot.file.empty() || !o.task.empty())
      throw ArgumentError("--fit", "fits a servo from a log: give no ROBOT or TASK with it");
    return run_fit(o, g);
  }
  if (o.robot.file.empty() || o.task.empty())
    throw ArgumentError("robot", "give ROBOT and TASK, or --fit LOG.csv --actuator NAME");
  if (!o.actuator.empty()) throw ArgumentError("--actuator", "belongs to --fit");
  const Robot robot = o.robot.load();
  const Task task = load_analysed_task(g, o.task, o.robot, robot);
  ThermalOptions options;
  if (o.cycles > 0) options.run.cycles = o.cycles;
  if (!o.duration.empty()) options.run.duration = parse_duration_argument(o.duration, "--duration");
  options.trace = !o.out.empty() || !o.svg.empty();
  const ThermalAnswer a = thermal_answer(robot, task, o.robot.catalog_if_any(), options,
                                         o.timing.choice(), o.payload.kg());
  const ThermalResult& r = a.result;
  const TrajectorySamples& samples = a.samples;
  std::vector<std::pair<std::string, std::string>> files;
  if (!o.out.empty()) files.emplace_back(o.out, thermal_trace_csv(r));
  if (!o.svg.empty()) files.emplace_back(o.svg, thermal_answer_svg(a));
  write_files_atomically(files);
  if (g.json) {
    print_json(thermal_document(a));
    return 0;
  }
  std::cout << robot.name() << ", task \"" << task.name << "\", payload " << fixed(r.payload, 4)
            << " kg: a cycle of " << fixed(r.cycle, 3) << " s repeated " << r.cycles << " times ("
            << span(r.duration) << ") from cold, in air at " << degrees(r.ambient)
            << (a.timing.optimal ? "\n" + motion_text(a.timing, samples) : std::string()) << "\n\n";
  print_thermal(std::cout, robot, r);
  for (const auto& [path, text] : files) std::cout << "wrote " << path << "\n";
  return 0;
}

}  // namespace

void add_thermal_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<ThermalCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "thermal",
      "How hot each servo gets when the task is repeated, when it reaches its limit, and the "
      "payload heat allows; or (--fit) a servo's thermal data from a logged test");
  o->robot.add_to(*cmd);
  add_task_argument(*cmd, o->task);
  cmd->get_option("robot")->required(false);
  cmd->get_option("task")->required(false);
  o->timing.add_to(*cmd);
  CLI::Option* cycles = cmd->add_option("--cycles", o->cycles, "Repeat the task this many times")
                            ->check(CLI::Range(1LL, kMaxThermalCycles));
  cmd->add_option("--duration", o->duration,
                  "Repeat the task for this long, a last cycle cut short (default 1 h)")
      ->type_name("T")
      ->excludes(cycles);
  o->payload.add_to(*cmd);
  cmd->add_option("--out", o->out,
                  "Write each cycle's winding temperature at its start and its highest, and the "
                  "housing's, to a CSV file (at most 10000 cycles, evenly spaced)")
      ->type_name("F.csv");
  cmd->add_option("--svg", o->svg, "Plot the winding temperatures over the run")
      ->type_name("F.svg");
  cmd->add_option("--fit", o->fit,
                  "Fit a servo's r_winding_housing, r_housing_ambient, tau_winding and "
                  "tau_housing to a logged test: a CSV with the columns t (s), temperature (°C) "
                  "and current (A) or torque (N·m)")
      ->type_name("LOG.csv");
  cmd->add_option("--actuator", o->actuator,
                  "With --fit: the catalog entry whose electrical data give the heat (the "
                  "catalog: --catalog, default robots/actuators.json)")
      ->type_name("NAME");
  cmd->footer(
      "Each servo with \"thermal\" data in its catalog entry is a two-node network: the winding\n"
      "(C_w = tau_winding/r_winding_housing) takes the motor's losses, I_m²·R·(1 + 0.0039·(T_w - "
      "25 °C))\n"
      "and the no-load current's k_e·I0·|q̇| (the electrical model of armcap power), and passes "
      "them\n"
      "through r_winding_housing to the housing (C_h = tau_housing/r_housing_ambient), which "
      "passes\n"
      "them through r_housing_ambient to the air (\"ambient_temperature\" of the task or the "
      "robot,\n"
      "default 25 °C). The cycle (the motion and its \"cycle\": {\"rest\"}) is stepped exactly "
      "from cold;\n"
      "the steady-state peak is the hottest of the periodic steady state, the thermal payload the\n"
      "largest that keeps every winding within its limit there (a bisection per joint on its\n"
      "servo's torques).\n"
      "--fit takes the log's first row as the air's temperature (fitted too) and the logged\n"
      "temperature as the winding's, and prints the uncertainty as 3 standard errors.\n\n"
      "Examples:\n"
      "  armcap thermal robots/so101_12v.json robots/tasks/so101_12v_lift_hold_lower.json\n"
      "  armcap thermal --fit tests/data/thermal/sts3215_hold.csv --actuator STS3215-C018");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_thermal(*o, global); }; });
}

}  // namespace armcap::cli
