#pragma once
// A bench log replayed as BAM's simulator rolls it out (bam/simulate.py,
// Simulator.rollout_log(log, simulate_control=True), Rhoban/bam at commit 1b5a1ce): from the
// first logged state, the servo's firmware law toward each logged goal, its DC motor, BAM's
// friction budget clipped at the torque that would stop the pendulum within the step, and
// BAM's integration step, one per entry.

#include <optional>
#include <string>
#include <vector>

#include "armcap/io/bam_file.hpp"
#include "armcap/model/actuator.hpp"
#include "armcap/model/bench_log.hpp"
#include "armcap/model/gearbox_friction.hpp"
#include "armcap/model/position_controller.hpp"
#include "armcap/model/servo_motor.hpp"

namespace armcap {

/// The servo on the bench: what the replay needs of it.
struct BenchServo {
  PositionController controller;
  MotorConstants motor;
  GearboxFriction friction;  // model 1 with zero terms: none
  double armature = 0.0;     // kg·m² at the output
  double q_offset = 0.0;     // rad: the bench's encoder offset (the BAM file's)
};

/// The catalog's servo on the bench: its controller, motor constants (motor_constants), friction
/// (none where it has none) and armature; `model`, a BAM file, in place of its friction,
/// armature, kt, R and the controller's refinements, with the file's q_offset. ArgumentError
/// ("actuator") when the servo has no controller, or neither motor constants nor a model.
BenchServo bench_servo(const Actuator& actuator, const BamParameters* model = nullptr);

/// BAM's pendulum: a point mass at the end of a uniform rod, angle zero hanging down.
struct BenchPendulum {
  double mass = 0.0, arm_mass = 0.0, length = 0.0;
  /// N·m: gravity's torque at angle q (BAM's g = 9.80665 m/s², in its order).
  double gravity_torque(double q) const;
  /// kg·m² about the pivot.
  double inertia() const;
};

/// The goal's longest rest with the torque on (the goal moving less than kRestingGoal from one
/// entry to the next, for at least kShortestRest): the holding error (goal − position, rad) at
/// its last entry.
inline constexpr double kRestingGoal = 1e-6;  // rad
inline constexpr double kShortestRest = 0.1;  // s

struct BenchRollout {
  std::vector<double> position;  // rad, the simulated position at each entry, before its step
  double mae = 0.0;              // rad: mean |simulated − logged|, what BAM fits on
  double max_error = 0.0;        // rad: the largest |simulated − logged|
  double max_error_time = 0.0;   // s
  std::optional<double> hold_measured, hold_simulated;  // rad
  /// N·m: the largest |motor torque| the firmware law asked for, and how many entries ran at
  /// the largest duty.
  double largest_motor_torque = 0.0;
  std::size_t saturated_entries = 0;
};

/// Rolls out a processed log (`log.dt` set) with gain `kp` from a supply at `vin` (V).
BenchRollout replay_bench_log(const BenchLog& log, const BenchServo& servo, double kp, double vin);

}  // namespace armcap
