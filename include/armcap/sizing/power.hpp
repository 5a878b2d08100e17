#pragma once
// What the servos draw along a task: each joint's motor current (what heats it) and supply
// current, mechanical and electrical power, and for the bus the total current over the cycle,
// the energy per cycle, the all-stalled worst case a fuse must survive, whether the supply's
// limit holds and how long a battery lasts.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "armcap/model/actuator.hpp"
#include "armcap/model/electrical.hpp"
#include "armcap/model/robot.hpp"
#include "armcap/model/supply.hpp"
#include "armcap/model/supply_voltage.hpp"
#include "armcap/model/task.hpp"
#include "armcap/trajectory/trajectory.hpp"

namespace armcap {

struct JointPower {
  std::string actuator;  // the catalog entry at the supply's voltage
  ElectricalModel model;
  double current_peak = 0.0, current_rms = 0.0, current_mean = 0.0;  // from the supply, A
  double motor_current_peak = 0.0, motor_current_rms = 0.0;          // in the motor, A
  double mechanical_power_peak = 0.0;                                // max |τ·q̇|, W
  double electrical_power_peak = 0.0;                                // max motor power, W
  double braking_energy = 0.0;  // J per cycle the motor returns (burnt without regeneration)
  double voltage_min = 0.0;     // V, the lowest the servo gets (below the supply's by its wiring)
};

/// One segment of the supply's daisy chain over the cycle.
struct SegmentPower {
  int to_joint = 0;                              // 0-based: the servo it reaches
  double current_peak = 0.0, current_rms = 0.0;  // A
  std::optional<double> rating;                  // A
  /// A, with every servo stalled at once (BusPower::all_stalled_wired), where the wiring holds
  std::optional<double> all_stalled;
  /// The RMS above the rating (a connector's rating is a continuous current), or the peak above
  /// twice it.
  bool over_rating() const {
    return rating && (current_rms > *rating || current_peak > 2.0 * *rating);
  }
};

struct BusPower {
  double current_peak = 0.0, current_rms = 0.0, current_mean = 0.0;  // A, over the cycle
  double peak_time = 0.0;                                            // s
  double energy = 0.0;                                               // J per cycle
  double all_stalled = 0.0;  // A: every servo at its stall current, plus idle currents
  /// The same through the supply's wiring, where it gives some: each stalled motor the
  /// resistance V/I_stall at the voltage the wiring leaves it (below all_stalled).
  std::optional<double> all_stalled_wired;
  std::optional<bool> within_limit;                 // the peak within the supply's current limit
  std::optional<double> runtime_h, runtime_cycles;  // on the battery's capacity
  std::vector<SegmentPower> segments;               // the daisy chain's, when the supply gives one
};

struct PowerResult {
  /// The task's, else the robot's; none: each actuator at its own voltage, no limit or battery.
  std::optional<Supply> supply;
  double cycle = 0.0;  // s, the motion and its rest
  std::vector<JointPower> joints;
  BusPower bus;
  Eigen::VectorXd t;             // s, the motion's samples
  Eigen::MatrixXd current;       // joints x samples, from the supply, A
  Eigen::VectorXd bus_current;   // the sum, A
  Eigen::VectorXd hold_current;  // per joint during the rest, A
  /// What a person should read beside the numbers: every servo stalled beyond the supply's
  /// limit, a no-load current the datasheet does not give (taken as 0 A).
  std::vector<std::string> warnings;
};

/// The lowest voltage a servo gets along the run and which joint (0-based) gets it; the supply's
/// own voltage at joint 0 where nothing falls below it (no wiring).
struct LowestVoltage {
  double voltage = 0.0;  // V
  std::size_t joint = 0;
  double drop = 0.0;  // below the supply, as a fraction of its voltage
};
LowestVoltage lowest_servo_voltage(const PowerResult& r);

/// The electrical side of the task with its payload: torques by inverse dynamics along the
/// samples (the actuators' masses added where the links exclude them) and, during the cycle's
/// rest, holding the last pose. Each actuator is taken at the supply's voltage from `catalog`
/// (actuator_at_voltage). Throws InputError when an actuator lacks a stall current, or the
/// supply's voltage is outside what the catalog describes it at.
PowerResult power_analysis(const Robot& robot, const Task& task, const TrajectorySamples& samples,
                           const ActuatorCatalog& catalog);

}  // namespace armcap
