// report.md: the design report for people, rendered from the Report struct.

#include <algorithm>
#include <cmath>
#include <sstream>

#include "armcap/core/number_text.hpp"
#include "armcap/core/units.hpp"
#include "armcap/model/joint_text.hpp"
#include "armcap/report/datasheet_tables.hpp"
#include "armcap/report/report.hpp"
#include "report/markdown_table.hpp"

namespace armcap {

namespace {

// A number with its unit, or a dash where there is none (unbounded, undefined).
std::string num(double v, int digits, const std::string& unit = "") {
  if (!std::isfinite(v)) return "—";
  return fixed(v, digits) + (unit.empty() ? "" : " " + unit);
}

std::string percent(double v) {
  return std::isfinite(v) ? fixed(v * 100.0, 1) + " %" : "—";
}

using detail::MarkdownTable;

std::string vector_text(const Eigen::Vector3d& v, int digits) {
  return "(" + fixed(v.x(), digits) + ", " + fixed(v.y(), digits) + ", " + fixed(v.z(), digits) +
         ")";
}

std::string range_text(const JointDescription& j) {
  constexpr double kDeg = 180.0 / kPi;
  if (j.limits.continuous) return "continuous";
  if (j.type == JointType::Revolute)
    return fixed(j.limits.lower * kDeg, 1) + "° to " + fixed(j.limits.upper * kDeg, 1) + "°";
  return fixed(j.limits.lower, 4) + " m to " + fixed(j.limits.upper, 4) + " m";
}

// DH chains as the DH table; chains with URDF-style joint frames by origin and axis.
void robot_section(std::ostringstream& md, const Robot& robot) {
  const RobotDescription& d = robot.description();
  const bool dh = std::none_of(d.joints.begin(), d.joints.end(),
                               [](const JointDescription& j) { return j.origin.has_value(); });
  md << "## Robot\n\n" << d.name << ", ";
  if (dh)
    md << (d.convention == DhConvention::Standard ? "standard" : "modified")
       << " Denavit-Hartenberg parameters";
  else
    md << "joint frames by origin and axis";
  md << "; link masses " << (d.link_masses_include_actuators ? "include" : "exclude")
     << " the actuators.\n\n";
  MarkdownTable t(dh ? std::vector<std::string>{"joint", "type", "a", "α", "d", "offset", "range",
                                                "link mass", "actuator"}
                     : std::vector<std::string>{"joint", "type", "origin (m)", "rpy (°)", "axis",
                                                "range", "link mass", "actuator"});
  constexpr double kDeg = 180.0 / kPi;
  int number = 0;
  for (const JointDescription& j : d.joints) {
    const bool revolute = j.type == JointType::Revolute;
    std::vector<std::string> row{std::to_string(++number) + " " + j.name,
                                 revolute ? "revolute" : "prismatic"};
    if (j.origin) {
      row.insert(row.end(), {vector_text(j.origin->xyz, 4), vector_text(j.origin->rpy * kDeg, 1),
                             vector_text(j.origin->axis, 3)});
    } else {
      row.insert(row.end(),
                 {num(j.dh.a, 4, "m"), fixed(j.dh.alpha * kDeg, 1) + "°", num(j.dh.d, 4, "m"),
                  revolute ? fixed(j.dh.offset * kDeg, 1) + "°" : fixed(j.dh.offset, 4) + " m"});
    }
    row.insert(row.end(),
               {range_text(j), num(j.link.mass, 5, "kg"), j.actuator ? j.actuator->name : "—"});
    t.row(row);
  }
  md << t.out.str() << '\n';
  // The servos' own inertia at the output, where they give it: the dynamics count it.
  std::string armatures;
  for (std::size_t i = 0; i < d.joints.size(); ++i) {
    const auto& a = d.joints[i].actuator;
    if (a && a->output_inertia() > 0.0)
      armatures += (armatures.empty() ? "" : ", ") + std::string("joint ") + std::to_string(i + 1) +
                   " " + num(a->output_inertia(), 4, "kg·m²");
  }
  if (!armatures.empty())
    md << "The servos' armature (their rotor and gears as the joint sees them), counted in every "
          "torque: "
       << armatures << ".\n\n";
  // Their gearbox friction, where BAM gives it: every servo torque is the motor torque then.
  const auto frictions = joints_by(robot, [](const Actuator& a) {
    return a.friction ? "m" + std::to_string(a.friction->model) + " (" + a.friction->source + ")"
                      : std::string();
  });
  if (!frictions.empty()) {
    md << "The servos' gearbox friction, BAM's model, in every servo torque (the motor torque of "
          "BAM's balance): ";
    std::string sep;
    for (const auto& [model, joints] : frictions) {
      md << sep << model << " on " << joints_text(joints);
      sep = "; ";
    }
    md << ".\n\n";
  }
}

void task_section(std::ostringstream& md, const Task& task, const TrajectorySamples& samples) {
  md << "## Task\n\n**" << task.name << "**: " << task.trajectory.waypoints.size() << " waypoints, "
     << num(samples.duration, 3, "s") << ", " << samples.t.size() << " samples; payload "
     << num(task.payload.body.mass, 4, "kg") << "; safety factors " << num(task.peak_factor, 2)
     << " (peak) and " << num(task.continuous_factor, 2) << " (continuous).\n\n"
     << task.source << "\n\n";
}

void sizing_section(std::ostringstream& md, const Robot& robot, const Outcome<TaskSizing>& o) {
  md << "## Requirements and actuators\n\n";
  if (!o.value) {
    md << "No actuator selection: " << o.error << "\n\n";
    return;
  }
  const TaskSizing& s = *o.value;
  md << "Chosen from `" << s.catalog_file << "` for the least "
     << sizing_objective_name(s.objective)
     << "; utilization is the largest of the peak torque against "
     << "the torque-speed envelope and the peak speed against the no-load speed"
     << (s.check_rms ? " and the RMS torque over the cycle against the continuous rating"
                     : " (the RMS against the continuous rating is not checked: the task's "
                       "check_rms is false, as in the payload limit)")
     << ", after the safety factors. ";
  md << (s.result.actuator_masses_added
             ? "The chosen actuators' masses ride on the links (" +
                   std::to_string(s.result.passes) + " wrist-to-base passes).\n\n"
             : "The link masses already include the actuators.\n\n");
  MarkdownTable t({"joint", "peak torque", "RMS torque", "peak speed", "peak power", "chosen",
                   "peak / RMS / speed", "robot's actuator", "peak / RMS / speed"});
  // Every utilization, checked or not (the text above says which count): a servo over its
  // continuous rating shows here even when the task checks peaks only.
  for (int j = 0; j < robot.dof(); ++j) {
    const JointSizing& js = s.result.joints[static_cast<std::size_t>(j)];
    const JointRequirement& q = s.result.requirements.joints[static_cast<std::size_t>(j)];
    const auto& own = s.given[static_cast<std::size_t>(j)];
    t.row({std::to_string(j + 1) + " " + robot.joint(j).name, num(q.peak_torque, 4, "N·m"),
           num(q.rms_torque, 4, "N·m"), num(q.peak_speed, 3, "rad/s"), num(q.peak_power, 3, "W"),
           js.chosen.actuator->name, js.chosen.utilizations_text(), own ? own->actuator->name : "—",
           own ? own->utilizations_text() : "—"});
  }
  md << t.out.str() << "\n";
  if (s.over_a_rating()) md << kOverRatingNote << ".\n\n";
  md << "Actuators chosen: " << num(s.total_actuator_mass_kg, 4, "kg") << " in all.\n\n";
}

void thermal_section(std::ostringstream& md, const Outcome<ThermalResult>& o, const Robot& robot) {
  md << "## Temperature\n\n";
  if (!o.value) {
    md << "No heat analysis: " << o.error << "\n\n";
    return;
  }
  const ThermalResult& r = *o.value;
  md << "The robot's own servos, the task's cycle of " << num(r.cycle, 3, "s") << " repeated "
     << r.cycles << " times from cold (" << num(r.duration, 0, "s") << ") in air at "
     << num(r.ambient, 1, "°C")
     << ", each servo with thermal data a two-node network (winding and housing) heated by its "
        "motor's losses.\n\n";
  MarkdownTable t({"joint", "servo", "mean heat", "winding peak", "steady-state peak", "limit",
                   "time to limit"});
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const JointThermal& jt = r.joints[j];
    const std::string joint = std::to_string(j + 1) + " " + robot.joint(static_cast<int>(j)).name;
    if (!jt.network) {
      t.row({joint, jt.actuator, "—", "no thermal data", "—", "—", "—"});
      continue;
    }
    const std::string runaway = runaway_reason(jt);
    t.row({joint, jt.actuator + (jt.network->estimated ? " (estimated)" : ""),
           num(jt.heat_mean, 3, "W"), runaway.empty() ? num(jt.peak, 1, "°C") : runaway,
           jt.steady_state_peak ? num(*jt.steady_state_peak, 1, "°C") : "runaway",
           num(jt.network->limit, 1, "°C"),
           jt.time_to_limit ? num(*jt.time_to_limit, 0, "s") : "never"});
  }
  md << t.out.str() << "\n";
  if (r.thermal_payload)
    md << "Thermal payload (the largest whose periodic steady state keeps every winding within "
          "its limit): "
       << (r.over_limit_unloaded ? "none, even unloaded a winding passes its limit"
                                 : num(*r.thermal_payload, 4, "kg"))
       << ".\n\n";
  md << "![Winding temperatures over the run](winding_temperature.svg)\n\n";
}

void power_section(std::ostringstream& md, const Outcome<PowerResult>& o, const Robot& robot) {
  md << "## Power\n\n";
  if (!o.value) {
    md << "No power analysis: " << o.error << "\n\n";
    return;
  }
  const PowerResult& r = *o.value;
  md << "The robot's own servos"
     << (r.supply ? " on the supply's " + num(r.supply->voltage, 2, "V") +
                        (r.supply->wired() ? " (each at the voltage its wiring leaves it)" : "")
                  : " each at its catalog entry's voltage (no supply given)")
     << ", over a cycle of " << num(r.cycle, 3, "s")
     << ". Motor current is what heats a servo; the supply current is what a PWM drive draws "
        "(the motor's power over the supply voltage).\n\n";
  MarkdownTable t({"joint", "servo", "motor current peak", "motor current RMS",
                   "supply current peak", "supply current RMS", "supply current mean",
                   "mechanical power peak", "electrical power peak", "braking"});
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const JointPower& p = r.joints[j];
    t.row({std::to_string(j + 1) + " " + robot.joint(static_cast<int>(j)).name,
           p.actuator + " at " + num(p.model.voltage, 2, "V"), num(p.motor_current_peak, 3, "A"),
           num(p.motor_current_rms, 3, "A"), num(p.current_peak, 3, "A"),
           num(p.current_rms, 3, "A"), num(p.current_mean, 3, "A"),
           num(p.mechanical_power_peak, 3, "W"), num(p.electrical_power_peak, 3, "W"),
           num(p.braking_energy, 3, "J")});
  }
  const BusPower& b = r.bus;
  md << t.out.str();
  if (r.supply && r.supply->wired()) {
    // What `armcap power` prints of the wiring: each segment of the daisy chain, the voltage
    // left at each servo, the lowest, and the current of every servo stalled through it.
    md << "\nThe wiring: the supply's output " << num(r.supply->output_resistance, 3, "ohm")
       << ", then the daisy chain, each segment carrying every servo beyond it.\n\n";
    MarkdownTable chain({"segment to", "resistance", "current peak", "current RMS", "rating",
                         "lowest voltage there", "all stalled"});
    for (std::size_t i = 0; i < b.segments.size(); ++i) {
      const SegmentPower& seg = b.segments[i];
      chain.row({std::to_string(seg.to_joint + 1) + " " + robot.joint(seg.to_joint).name,
                 num(r.supply->chain[i].resistance, 3, "ohm"), num(seg.current_peak, 3, "A"),
                 num(seg.current_rms, 3, "A"),
                 seg.rating ? num(*seg.rating, 3, "A") + (seg.over_rating() ? " BEYOND" : "")
                            : "none given",
                 num(r.joints[static_cast<std::size_t>(seg.to_joint)].voltage_min, 3, "V"),
                 seg.all_stalled ? num(*seg.all_stalled, 3, "A") : "collapses"});
    }
    const LowestVoltage lowest = lowest_servo_voltage(r);
    md << chain.out.str() << "\nThe lowest servo voltage is " << num(lowest.voltage, 3, "V")
       << ", at joint " << lowest.joint + 1 << " (" << percent(lowest.drop)
       << " below the supply); BEYOND marks a segment whose RMS is above its rating, or its peak "
          "above twice it.\n";
  }
  md << "\nBus: peak " << num(b.current_peak, 3, "A") << " at t = " << num(b.peak_time, 3, "s")
     << ", RMS " << num(b.current_rms, 3, "A") << ", mean " << num(b.current_mean, 3, "A")
     << "; energy per cycle " << num(b.energy, 2, "J") << " (" << num(b.energy / 3600.0, 4, "Wh")
     << "); all servos stalled " << num(b.all_stalled, 3, "A")
     << (b.all_stalled_wired ? " at the supply's voltage, " + num(*b.all_stalled_wired, 3, "A") +
                                   " through its wiring"
                             : std::string())
     << " (what a fuse or supply must survive).";
  if (b.within_limit)
    md << " The supply's limit of " << num(*r.supply->current_limit, 3, "A") << " is "
       << (*b.within_limit ? "not exceeded" : "exceeded") << " at the peak.";
  if (b.runtime_h)
    md << " On the battery: " << num(*b.runtime_h, 2, "h") << ", "
       << num(*b.runtime_cycles, 0, "cycles") << ".";
  if (r.supply)
    md << " Braking energy is "
       << (r.supply->regeneration ? "returned to the supply." : "burnt in the servos.");
  md << "\n";
  for (const std::string& w : r.warnings) md << "\n**Warning:** " << w << ".\n";
  md << "\n![Supply current along the task, per joint and in total](bus_current.svg)\n\n";
}

void fastest_section(std::ostringstream& md, const Report& r, const Robot& robot) {
  md << "## Fastest motion\n\n";
  if (!r.fastest.value) {
    md << "No fastest timing: " << r.fastest.error << "\n\n";
    return;
  }
  const TimeOptimalTiming& f = *r.fastest.value;
  md << "The task's path re-timed as fast as every joint's limits allow with the task's payload "
        "(`armcap timing`: reachability analysis on "
     << f.grid_points << " grid points, limits at both ends of every interval): **"
     << num(f.duration, 4, "s") << "**, against " << num(f.uniform_duration, 4, "s")
     << " for the best uniform time scaling of the task's own " << num(f.s(f.s.size() - 1), 4, "s")
     << " (every duration × " << num(f.uniform_time_scale, 4) << "), a ratio of "
     << num(f.duration / f.uniform_duration, 3) << ". Re-checked by full inverse dynamics, the "
     << "largest utilization is " << num(f.max.utilization, 6) << "; a limit is active (≥ 99 %) at "
     << percent(f.active_share) << " of the grid points where the arm moves. "
     << (r.fastest_timing ? "The report's other analyses are of this fastest timing."
                          : "The report's other analyses are of the task's own timing "
                            "(`armcap report --timing optimal` analyses this one).")
     << "\n\n";
  MarkdownTable t({"segment", "uniform", "fastest", "limiting joint"});
  for (std::size_t i = 0; i < f.motion.durations.size(); ++i) {
    const int j = f.segment_limiting_joint[i];
    t.row({std::to_string(i + 1), num(f.uniform_segment_durations[i], 4, "s"),
           num(f.motion.durations[i], 4, "s"),
           j >= 0 ? std::to_string(j + 1) + " " + robot.joint(j).name
                  : "— (a hold keeps its duration)"});
  }
  md << t.out.str() << '\n';
  if (r.cycle_times.empty()) return;
  md << "Minimum cycle time (the motion and the task's rest of "
     << num(r.problem->task.trajectory.rest, 3, "s") << ") against the payload, up to 95 % of the "
     << num(r.holding_limit_kg, 4, "kg") << " the arm holds still at every pose of the path:\n\n";
  MarkdownTable c({"payload", "fastest cycle", "uniform cycle", "ratio"});
  for (const CycleTimePoint& p : r.cycle_times)
    c.row({num(p.payload_kg, 4, "kg"),
           p.reason.empty() ? num(p.optimal_cycle, 4, "s") : "none: " + p.reason,
           p.reason.empty() ? num(p.uniform_cycle, 4, "s") : "",
           p.reason.empty() ? num(p.optimal_cycle / p.uniform_cycle, 3) : ""});
  md << c.out.str() << "\n![Minimum cycle time against the payload](cycle_time.svg)\n\n";
}

// One row of the payload table: the payload, where it binds and a note on how it was found.
struct MethodRow {
  double payload_kg;
  int joint;      // 0-based, -1: none
  double time_s;  // NaN: no instant (an RMS limit, or none)
  std::string note;
};

MethodRow limiting_row(const PayloadProblem& p, double kg, int joint, std::size_t sample, bool rms,
                       std::string note) {
  const bool instant = joint >= 0 && !rms;
  return {kg, joint, instant ? p.samples.t(static_cast<Eigen::Index>(sample)) : std::nan(""),
          std::move(note)};
}

MethodRow method_row(const PayloadProblem& p, const ExactPayload& r) {
  return limiting_row(p, r.limit.payload_kg, r.limit.joint, r.limit.sample, r.limit.rms, "");
}
MethodRow method_row(const PayloadProblem& p, const IncrementPayload& r) {
  return limiting_row(p, r.search.payload_kg, r.search.failure.joint, r.search.failure.sample,
                      r.search.failure.rms, std::to_string(r.search.steps) + " steps");
}
MethodRow method_row(const PayloadProblem& p, const PaperPayload& r) {
  return limiting_row(
      p, r.search.payload_kg, r.search.failure.joint, r.search.failure.sample, r.search.failure.rms,
      "seed 001's heuristic (Listing 1) applied to this task, the payload lumped into the last "
      "link: m_lim = " +
          num(r.search.m_lim_kg, 4, "kg") + " (last link + payload), reading " +
          (r.reading == PaperReading::AsPrinted ? "as-printed" : "cumulative") + "; " +
          std::to_string(r.search.steps) + " steps");
}
MethodRow method_row(const PayloadProblem& p, const OptimizePayload& r) {
  const OptimizerReport& o = r.motion.optimizer;
  return limiting_row(
      p, r.motion.payload_kg, r.motion.at_bound ? -1 : r.motion.at.joint, r.motion.at.sample,
      r.motion.at.rms,
      o.algorithm + ", " + std::to_string(o.evaluations) + " evaluations, " + o.stop_reason);
}

template <typename T>
void add_method(MarkdownTable& t, const char* name, const PayloadProblem& p, const Outcome<T>& o) {
  if (!o.value) {
    t.row({name, "—", "—", "—", o.error});
    return;
  }
  const MethodRow m = method_row(p, *o.value);
  t.row({name, num(m.payload_kg, 4, "kg"), m.joint >= 0 ? std::to_string(m.joint + 1) : "—",
         num(m.time_s, 4, "s"), m.note});
}

void payload_section(std::ostringstream& md, const Report& r) {
  const PayloadProblem& p = *r.problem;
  md << "## Payload limit\n\n";
  MarkdownTable t({"method", "payload", "limiting joint", "at t", "note"});
  add_method(t, "exact", p, r.exact);
  add_method(t, "increment", p, r.increment);
  add_method(t, "paper", p, r.paper);
  add_method(t, "optimize", p, r.optimize);
  md << t.out.str() << '\n';
  if (r.exact.value) {
    const PayloadLimits& l = r.exact.value->limits;
    const auto limit = [&](const PayloadLimit& x) {
      if (std::isnan(x.payload_kg)) return "none (" + x.reason + ")";
      if (!x.bounded()) return "unbounded (" + x.reason + ")";
      return num(x.payload_kg, 4, "kg") + ", joint " + std::to_string(x.joint + 1);
    };
    md << "Peak limit (the torque-speed envelope at every instant): " << limit(l.peak)
       << "; continuous limit (" << continuous_basis_text(l.continuous.thermal)
       << (p.samples.rest > 0.0 ? ", " + num(p.samples.rest, 3, "s") + " of rest included" : "")
       << "): " << limit(l.continuous) << ". The " << l.governing_name() << " limit governs"
       << (l.continuous_checked ? " (the task checks both)."
                                : " (the task checks peak torques only, check_rms false).")
       << "\n\n";
  }
  if (!r.optimize.value) return;
  const OptimizePayload& opt = *r.optimize.value;
  if (opt.rated)
    md << "Rated payload, held still anywhere in the box of poses the task spans: "
       << num(opt.rated->payload_kg, 4, "kg") << " (" << opt.rated->global.algorithm << " then "
       << opt.rated->local.algorithm << "; a grid of " << opt.rated->grid_points << " poses gives "
       << num(opt.rated->grid_payload_kg, 4, "kg") << ")";
  else
    md << "No rated payload: " << opt.rated_reason;
  md << ". Held against the continuous ratings (holding still is a continuous load): "
     << (opt.rated_continuous ? num(opt.rated_continuous->payload_kg, 4, "kg")
                              : "none, " + opt.rated_continuous_reason)
     << (opt.limits.continuous_checked ? "" : " (not checked by the task)") << ".\n\n";
  MarkdownTable d({"time scale", "duration", "payload"});
  for (const DurationPoint& s : opt.sweep)
    d.row({num(s.time_scale, 3), num(s.duration, 3, "s"),
           s.reason.empty() ? num(s.payload_kg, 4, "kg") : s.reason});
  md << "The limit against the move's duration (the task's timing stretched):\n\n"
     << d.out.str() << '\n';
  if (opt.shortest)
    md << "The shortest duration that still carries the task's " << num(opt.target_kg, 4, "kg")
       << ": " << num(opt.shortest->duration, 3, "s") << ".\n\n";
  else if (!opt.shortest_reason.empty())
    md << "No duration carries the task's " << num(opt.target_kg, 4, "kg") << ": "
       << opt.shortest_reason << ".\n\n";
}

}  // namespace

std::string report_markdown(const Report& r) {
  const PayloadProblem& p = *r.problem;
  std::ostringstream md;
  md << "# Design report: " << p.robot.name() << "\n\n"
     << "What the arm needs and can carry along the task \"" << p.task.name << "\", carrying "
     << fixed(p.task.payload.body.mass, 4)
     << " kg. SI units; angles in degrees. Generated by `armcap report` from report.json, which "
        "holds every number below.\n\n";
  if (r.datasheet.value)
    md << datasheet_markdown(*r.datasheet.value, p.robot);
  else
    md << "## Datasheet\n\nNone: " << r.datasheet.error << "\n\n";
  robot_section(md, p.robot);
  task_section(md, p.task, p.samples);
  sizing_section(md, p.robot, r.sizing);
  md << "![Joint torques along the task, with the limits](torques.svg)\n\n"
     << "![Operating points against the torque-speed envelopes](operating_points.svg)\n\n";
  payload_section(md, r);
  md << "![Payload limit against the move's duration](payload_duration.svg)\n\n";
  fastest_section(md, r, p.robot);
  power_section(md, r.power, p.robot);
  thermal_section(md, r.thermal, p.robot);
  md << "## Workspace\n\n"
     << r.workspace.poses << " poses, uniform random in the joint-limit box: reach "
     << num(r.workspace.reach_from_axis, 4, "m") << " from joint 1's axis (the datasheet's reach), "
     << num(r.workspace.reach, 4, "m") << " from the base origin, "
     << num(r.workspace.horizontal_reach, 4, "m") << " from the base's vertical axis"
     << "; the task's tool path in red.\n\n![Workspace projections with the task's "
        "path](workspace.svg)\n";
  return md.str();
}

}  // namespace armcap
