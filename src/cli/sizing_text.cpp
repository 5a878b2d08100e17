#include "sizing_text.hpp"

#include <cmath>

#include "args.hpp"
#include "table.hpp"

namespace armcap::cli {

void print_requirements(std::ostream& out, const Robot& robot, const TaskRequirements& req,
                        int unfitted) {
  Table table({"joint", "peak |τ|", "RMS τ", "peak |q̇|", "peak power", "actuator"});
  for (int j = 0; j < robot.dof(); ++j) {
    const JointRequirement& q = req.joints[static_cast<std::size_t>(j)];
    table.add_row({std::to_string(j + 1) + " " + robot.joint(j).name,
                   fixed(q.peak_torque, 4) + " N·m", fixed(q.rms_torque, 4) + " N·m",
                   fixed(q.peak_speed, 3) + " rad/s", fixed(q.peak_power, 3) + " W",
                   j == unfitted ? "NONE FITS" : ""});
  }
  out << "what the task asks of each joint:\n";
  table.print(out);
  out << "\n";
  out.flush();  // before the reason, which goes to stderr
}

void print_sizing(std::ostream& out, const Robot& robot, const TaskSizing& s) {
  Table table({"joint", "peak |τ|", "RMS τ", "peak |q̇|", "peak power", "actuator",
               "peak / RMS / speed", "motor I peak / RMS", "robot's own: peak / RMS / speed"});
  for (int j = 0; j < robot.dof(); ++j) {
    const JointSizing& js = s.result.joints[static_cast<std::size_t>(j)];
    const JointRequirement& q = s.result.requirements.joints[static_cast<std::size_t>(j)];
    const auto& own = s.given[static_cast<std::size_t>(j)];
    table.add_row({std::to_string(j + 1) + " " + robot.joint(j).name,
                   fixed(q.peak_torque, 4) + " N·m", fixed(q.rms_torque, 4) + " N·m",
                   fixed(q.peak_speed, 3) + " rad/s", fixed(q.peak_power, 3) + " W",
                   js.chosen.actuator->name, js.chosen.utilizations_text("*"),
                   js.chosen.motor_current_peak ? fixed(*js.chosen.motor_current_peak, 3) + " / " +
                                                      fixed(*js.chosen.motor_current_rms, 3) + " A"
                                                : "no stall current",
                   own ? own->actuator->name + " " + own->utilizations_text("*") : "none"});
  }
  table.print(out);
  out << "\nchosen for the least " << sizing_objective_name(s.objective) << ", with factors "
      << fixed(s.peak_factor, 2) << " (peak, on the torque-speed envelope) and "
      << fixed(s.continuous_factor, 2)
      << " (continuous, on the rated torque or 20 % of stall, or the heat where a servo gives "
         "thermal data)"
      << "; actuators " << fixed(s.total_actuator_mass_kg * 1000.0, 1) << " g in all\n"
      << (s.result.actuator_masses_added
              ? "each actuator's mass rides on the link before its joint: " +
                    std::to_string(s.result.passes) +
                    " wrist-to-base passes until the choice held\n"
              : "the robot's link masses already include the actuators: nothing added\n");
  if (!s.check_rms)
    out << "* the RMS is not checked (the task's check_rms is false): a fit needs the peak and "
           "the speed only, as payload does\n";
  if (s.over_a_rating()) out << kOverRatingNote << "\n";
}

}  // namespace armcap::cli
