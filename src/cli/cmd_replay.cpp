// armcap replay LOG.json... --actuator NAME : bench logs in BAM's format replayed through a
// catalog servo's controller, motor and friction, against the positions they logged.

#include <filesystem>
#include <iostream>

#include "args.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/output_file.hpp"
#include "armcap/report/replay_answer.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct ReplayOptions {
  ReplayQuery query;
  std::string catalog, arm_mass, dt = "5 ms", out;
};

// --catalog, else the nearest actuators.json in the first log's directory or above it.
std::string catalog_file(const ReplayOptions& o) {
  if (!o.catalog.empty()) return o.catalog;
  std::filesystem::path dir =
      std::filesystem::absolute(o.query.logs.front()).lexically_normal().parent_path();
  for (;; dir = dir.parent_path()) {
    if (std::filesystem::is_regular_file(dir / "actuators.json"))
      return (dir / "actuators.json").string();
    if (dir == dir.parent_path())
      throw ArgumentError("catalog", "no actuators.json in " + o.query.logs.front() +
                                         "'s directory or above it: name the catalog");
  }
}

std::string mrad(double rad) {
  return fixed(rad * 1000.0, 3);
}

int run_replay(ReplayOptions o, const GlobalOptions& g) {
  if (!o.arm_mass.empty())
    o.query.arm_mass = parse_quantity_argument(o.arm_mass, Dimension::Mass, "arm-mass");
  o.query.dt = parse_quantity_argument(o.dt, Dimension::Time, "dt");
  const ActuatorCatalog catalog = load_catalog(catalog_file(o));
  const ReplayAnswer a = replay_answer(o.query, catalog);
  if (!o.out.empty()) write_file_atomically(o.out, replay_csv(a));
  if (g.json) {
    print_json(replay_document(a));
    return 0;
  }
  const PositionController& c = a.servo.controller;
  std::cout << a.actuator << " on BAM's pendulum bench, " << a.logs.size()
            << (a.logs.size() == 1 ? " log" : " logs") << " replayed through its firmware law\n"
            << "  controller: duty = kp · " << scientific(c.error_gain, 4) << " /rad"
            << (c.fit.error_gain_ratio != 1.0 ? " · " + fixed(c.fit.error_gain_ratio, 4) : "")
            << " · (goal − q), at most " << fixed(c.max_duty, 4)
            << (c.rate_limit() ? ", the goal moved at most " + fixed(*c.rate_limit(), 3) + " rad/s"
                               : std::string())
            << "\n  motor: kt " << fixed(a.servo.motor.kt, 4) << " N·m/A, R "
            << fixed(a.servo.motor.R, 4) << " ohm (" << a.servo.motor.source << "), armature "
            << fixed(a.servo.armature, 6) << " kg·m²\n  friction: " << a.model << "\n";
  if (a.servo.q_offset != 0.0)
    std::cout << "  bench encoder offset (q_offset): " << mrad(a.servo.q_offset) << " mrad\n";
  std::cout << '\n';
  Table table({"log", "trajectory", "kp", "mass (kg)", "length (m)", "vin (V)", "entries",
               "MAE (mrad)", "max error (mrad)", "at t (s)", "hold measured (mrad)",
               "hold simulated (mrad)"});
  for (const ReplayedLog& r : a.logs) {
    const BenchRollout& ro = r.rollout;
    table.add_row({std::filesystem::path(r.log.file).filename().string(), r.log.trajectory,
                   fixed(r.log.kp, 0), fixed(r.log.mass, 3), fixed(r.log.length, 3),
                   fixed(r.vin, 2), std::to_string(r.log.entries.size()), mrad(ro.mae),
                   mrad(ro.max_error), fixed(ro.max_error_time, 3),
                   ro.hold_measured ? mrad(*ro.hold_measured) : "-",
                   ro.hold_simulated ? mrad(*ro.hold_simulated) : "-"});
  }
  table.print(std::cout);
  std::cout << "\nmean absolute error over " << a.logs.size()
            << (a.logs.size() == 1 ? " log: " : " logs: ") << mrad(a.mae) << " mrad ("
            << fixed(a.mae * 180.0 / M_PI, 3) << " deg)\n";
  for (const ReplayedLog& r : a.logs) {
    if (r.resampled)
      std::cout << "note: " << r.log.file << " is raw: resampled every " << fixed(*r.log.dt, 4)
                << " s as BAM's process.py does\n";
    if (r.rollout.largest_motor_torque > r.datasheet_stall)
      std::cout << "note: " << r.log.file << ": the firmware law asked up to "
                << fixed(r.rollout.largest_motor_torque, 3)
                << " N·m, above the datasheet's stall torque in proportion to " << fixed(r.vin, 2)
                << " V (" << fixed(r.datasheet_stall, 3)
                << " N·m): as BAM's rollout, the replay leaves the motor uncapped, its fitted kt "
                   "and R its envelope on the bench\n";
    if (r.vin_source != "the log's vin")
      std::cout << "note: " << r.log.file << ": supply " << fixed(r.vin, 3) << " V from "
                << r.vin_source << "\n";
  }
  if (!o.out.empty()) std::cout << "wrote " << o.out << "\n";
  return 0;
}

}  // namespace

void add_replay_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "Replay servo bench logs (BAM's format) through the servo's controller and motor");
  cmd->add_option("logs", o->query.logs, "Bench logs, raw or processed (BAM's JSON format)")
      ->required()
      ->type_name("LOG.json...");
  cmd->add_option("--actuator", o->query.actuator, "The catalog servo the logs were recorded on")
      ->required()
      ->type_name("NAME");
  cmd->add_option("--catalog", o->catalog,
                  "Actuator catalog (default: the nearest actuators.json at or above the first "
                  "log)")
      ->type_name("F");
  cmd->add_option("--model", o->query.model,
                  "A BAM parameter file (m1-m6) in place of the servo's friction, armature, kt "
                  "and R")
      ->type_name("BAM_FILE");
  cmd->add_option("--vin", o->query.vin,
                  "Supply voltage, or \"logged\" for the mean of the entries' input_volts "
                  "(default: each log's vin)")
      ->type_name("V|logged");
  cmd->add_option("--arm-mass", o->arm_mass, "The pendulum arm's own mass, in place of the logs'")
      ->type_name("KG");
  cmd->add_option("--dt", o->dt, "Interval a raw log is resampled at (BAM's process.py default)")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Write every entry, logged and simulated, to a CSV file")
      ->type_name("F.csv");
  cmd->footer(
      "As BAM's Simulator.rollout_log(log, simulate_control=True) (Rhoban/bam, commit 1b5a1ce): "
      "from the first logged position, each step takes the firmware's duty toward the logged "
      "goal, the motor's torque kt·(V·duty − kt·q̇)/R, gravity on the pendulum (mass at length, "
      "a uniform arm), BAM's friction budget clipped at the torque that would stop it within the "
      "step, and BAM's integration step. MAE is the mean |simulated − logged| position, what BAM "
      "fits on; the hold is the holding error at the end of the goal's longest rest with the "
      "torque on.\n\n"
      "Example (an XL330 with 0.49 kg on 0.1 m, under BAM's m6):\n"
      "  armcap replay robots/bench_logs/xl330/*.json --actuator XL330-M288 --catalog "
      "robots/actuators.json --model robots/bam/xl330/m6.json");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_replay(*o, global); }; });
}

}  // namespace armcap::cli
