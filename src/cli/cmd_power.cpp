// armcap power ROBOT TASK : what the servos draw along the task, per joint and for the supply.

#include <iostream>
#include <memory>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/report/command_answers.hpp"
#include "armcap/sizing/power.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct PowerOptions {
  RobotArgument robot;
  std::string task;
  TimingArgument timing;
  PayloadArgument payload;
};

std::string amps(double a) {
  return fixed(a, 3) + " A";
}

void print_power(std::ostream& out, const Robot& robot, const PowerResult& r) {
  Table table({"joint", "servo", "motor I peak / RMS", "supply I peak / RMS / mean", "mech. P peak",
               "elec. P peak", "braking"});
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const JointPower& p = r.joints[j];
    table.add_row(
        {std::to_string(j + 1) + " " + robot.joint(static_cast<int>(j)).name,
         p.actuator + " at " + fixed(p.model.voltage, 1) + " V",
         amps(p.motor_current_peak) + " / " + amps(p.motor_current_rms),
         amps(p.current_peak) + " / " + amps(p.current_rms) + " / " + amps(p.current_mean),
         fixed(p.mechanical_power_peak, 2) + " W", fixed(p.electrical_power_peak, 2) + " W",
         fixed(p.braking_energy, 3) + " J"});
  }
  table.print(out);
  const BusPower& b = r.bus;
  if (r.supply && r.supply->wired()) {
    out << "\nthe wiring (supply output " << fixed(r.supply->output_resistance, 3)
        << " ohm, then the daisy chain):\n";
    Table chain({"segment to", "resistance", "current peak / RMS", "rating", "lowest voltage there",
                 "all stalled"});
    for (std::size_t i = 0; i < b.segments.size(); ++i) {
      const SegmentPower& s = b.segments[i];
      const ChainSegment& c = r.supply->chain[i];
      chain.add_row({std::to_string(s.to_joint + 1) + " " + robot.joint(s.to_joint).name,
                     fixed(c.resistance, 3) + " ohm",
                     amps(s.current_peak) + " / " + amps(s.current_rms),
                     s.rating ? amps(*s.rating) + (s.over_rating() ? " BEYOND" : "") : "none given",
                     fixed(r.joints[static_cast<std::size_t>(s.to_joint)].voltage_min, 3) + " V",
                     s.all_stalled ? amps(*s.all_stalled) : "collapses"});
    }
    chain.print(out);
    const LowestVoltage lowest = lowest_servo_voltage(r);
    out << "lowest servo voltage: " << fixed(lowest.voltage, 3) << " V at joint "
        << lowest.joint + 1 << " (" << fixed(100.0 * lowest.drop, 1)
        << " % below the supply); BEYOND: a segment's RMS above its rating, or its peak above "
           "twice it\n";
  }
  out << "\nbus, over a cycle of " << fixed(r.cycle, 3) << " s: peak " << amps(b.current_peak)
      << " at t = " << fixed(b.peak_time, 3) << " s, RMS " << amps(b.current_rms) << ", mean "
      << amps(b.current_mean) << "\nenergy per cycle: " << fixed(b.energy, 2) << " J ("
      << fixed(b.energy / 3600.0, 4) << " Wh)"
      << "\nall servos stalled (what a fuse or supply must survive): " << amps(b.all_stalled)
      << (b.all_stalled_wired
              ? " at the supply's voltage, " + amps(*b.all_stalled_wired) + " through its wiring"
              : std::string())
      << "\n";
  if (!r.supply) {
    out << "no supply given: each servo at its catalog entry's voltage; add \"supply\" to the "
           "robot or the task for its limit and battery\n";
    for (const std::string& w : r.warnings) out << "warning: " << w << "\n";
    return;
  }
  out << "supply: " << fixed(r.supply->voltage, 2) << " V";
  if (r.supply->current_limit)
    out << ", limit " << amps(*r.supply->current_limit) << ": the peak is "
        << (*b.within_limit ? "within it" : "BEYOND it");
  if (b.runtime_h)
    out << "\nbattery of " << fixed(*r.supply->capacity / 3.6, 0)
        << " mAh: " << fixed(*b.runtime_h, 2) << " h, " << fixed(*b.runtime_cycles, 0) << " cycles";
  out << "\nbraking energy is "
      << (r.supply->regeneration ? "returned to the supply" : "burnt in the servos") << "\n";
  for (const std::string& w : r.warnings) out << "warning: " << w << "\n";
}

int run_power(const PowerOptions& o, const GlobalOptions& g) {
  const Robot robot = o.robot.load();
  const Task task = task_carrying(load_analysed_task(g, o.task, o.robot, robot), o.payload.kg());
  const PowerAnswer a = power_answer(robot, task, o.robot.catalog_if_any(), o.timing.choice());
  if (g.json) {
    print_json(power_document(a));
    return 0;
  }
  std::cout << robot.name() << ", task \"" << task.name << "\": " << fixed(a.samples.duration, 3)
            << " s of motion and " << fixed(a.samples.rest, 3) << " s of rest, payload "
            << fixed(task.payload.body.mass, 4) << " kg"
            << (a.timing.optimal ? "\n" + motion_text(a.timing, a.samples) : std::string())
            << "\n\n";
  print_power(std::cout, robot, a.result);
  return 0;
}

}  // namespace

void add_power_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<PowerOptions>();
  CLI::App* cmd = app.add_subcommand(
      "power", "What the servos draw along a task: currents, powers, energy, supply and battery");
  o->robot.add_to(*cmd);
  add_task_argument(*cmd, o->task);
  o->payload.add_to(*cmd);
  o->timing.add_to(*cmd);
  cmd->footer(
      "Each servo's motor: I_m = I0 + |τ|/k_t, k_t = stall torque / (I_stall - I0), R = "
      "V/I_stall,\n"
      "k_e = (V - I0·R)/ω0, so the torque-speed line is where the PWM duty reaches 100 %. The\n"
      "motor takes P = R·I_m² + k_e·(τ·q̇/k_t + I0·|q̇|); the supply gives P/V (holding still,\n"
      "I_m²/I_stall), braking power returned only with \"regeneration\": true, plus idle "
      "currents.\n"
      "The supply (\"supply\": {voltage, current_limit, capacity, regeneration} on the task or "
      "the\n"
      "robot) sets each servo's voltage: its catalog entry there, or linear between two.\n"
      "The cycle is the motion and the task's \"cycle\": {\"rest\": ...}, the last pose held.\n"
      "With the supply's \"output_resistance\" and \"chain\" (each servo's segment from the one "
      "before:\n"
      "{\"joint\", \"resistance\", \"rating\"}), each servo draws its power over the voltage "
      "the wiring\n"
      "leaves it, each segment carries what hangs beyond it.\n\n"
      "Example:\n"
      "  armcap power robots/open_manipulator_x.json "
      "robots/tasks/open_manipulator_x_pick_place.json");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_power(*o, global); }; });
}

}  // namespace armcap::cli
