#pragma once
// Actuators as their datasheets describe them: stall torque, no-load speed and the
// torque-speed envelope between them.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "armcap/model/gearbox_friction.hpp"
#include "armcap/model/position_controller.hpp"
#include "armcap/model/thermal_network.hpp"

namespace armcap {

struct TorqueSpeedPoint {
  double speed;   // rad/s at the output shaft
  double torque;  // N·m available at that speed
};

struct Actuator {
  std::string name;
  std::string vendor;
  std::string source;                  // datasheet the figures come from
  double voltage = 0.0;                // V, the operating point the figures belong to
  double stall_torque = 0.0;           // N·m
  double no_load_speed = 0.0;          // rad/s
  std::optional<double> rated_torque;  // N·m, continuous rating when the vendor gives one
  std::optional<double> mass;          // kg
  double gear_ratio = 1.0;
  std::optional<double> rotor_inertia;  // kg·m², at the motor side of the gear
  /// kg·m², the rotor and gears as the output sees them (BAM's and MuJoCo's `armature`): what
  /// rotor_inertia gives times gear_ratio². A catalog entry gives one or the other.
  std::optional<double> armature;
  /// The gearbox's friction as BAM identifies it, where it is known: the servo's torque τm then
  /// solves BAM's balance (gearbox_balance.hpp), and the envelope and the ratings bound τm.
  std::optional<GearboxFriction> friction;
  /// The motor's torque constant (N·m/A at the output) and winding resistance (ohm), BAM's `kt`
  /// and `R`, where they are known.
  std::optional<double> torque_constant, winding_resistance;
  /// The servo's own protection, as its control table sets it (Feetech: Protection_Current,
  /// Overload_Torque, Protection_Time; Dynamixel: Current_Limit): a current it never exceeds
  /// (A), and an overload threshold (a torque, N·m, or a current, A) that trips the protection
  /// when held for overload_time (s).
  std::optional<double> current_limit;
  std::optional<double> overload_torque, overload_current, overload_time;
  /// Its firmware's position controller, where it is known (position_controller.hpp).
  std::optional<PositionController> controller;
  /// How the servo heats and cools, where it is known (thermal.hpp simulates it).
  std::optional<ThermalNetwork> thermal;
  /// rad: the smallest step its position sensor tells (a 12-bit encoder's 2π/4096, a hobby
  /// servo's deadband), and the play of its gears at the output, where they are known.
  std::optional<double> resolution, backlash;
  /// N·m/rad: how far its output turns under a torque (the gear train's compliance), where known.
  std::optional<double> stiffness;
  std::vector<TorqueSpeedPoint> curve;  // empty: the straight line stall -> no-load
  std::optional<double> cost;           // price in the catalog's currency, for the cost objective
  /// Electrical figures at `voltage` (A), where the datasheet gives them: the motor's current at
  /// stall and with no load, and what the electronics draw standing by.
  std::optional<double> stall_current, no_load_current, idle_current;

  /// Peak torque the actuator can deliver at the given output speed (N·m), from the curve
  /// when one is given, else from the line (0, stall_torque) -> (no_load_speed, 0), and never
  /// above the torque at its current limit. Zero at and beyond the no-load speed.
  double peak_torque_at(double speed) const;
  /// The torque-speed envelope alone at the given output speed (N·m): peak_torque_at without the
  /// current limit.
  double envelope_torque_at(double speed) const;
  /// The torque the motor gives at `amps` (N·m): the electrical model's line from the no-load
  /// current (zero torque) to the stall current (stall torque), or BAM's kt·(amps − no-load
  /// current) without a stall current; nullopt when neither is known.
  std::optional<double> torque_at_current(double amps) const;
  /// The torque at the current limit, where one is given (N·m).
  std::optional<double> current_limit_torque() const;
  /// The overload threshold as a torque (N·m), where one is given.
  std::optional<double> overload_threshold() const;
  /// The inertia the rotor and gears add at the output (kg·m²): `armature`, else
  /// gear_ratio²·rotor_inertia, else 0.
  double output_inertia() const;
  /// The torque it may deliver continuously (N·m): the rated torque when the vendor gives one,
  /// else kContinuousFractionOfStall of the stall torque.
  double continuous_torque() const;
  /// The envelope's corner points, by rising speed: the curve when one is given, else the
  /// line's two ends (0, stall_torque) and (no_load_speed, 0).
  std::vector<TorqueSpeedPoint> envelope() const;
};

/// Continuous torque of an actuator whose datasheet gives only a stall torque: ROBOTIS,
/// "Torque Ratings" (robotis.us blog, 7 May 2020): "Models rated in Stall Torque can have their
/// continuous torque estimated using the formula: Continuous Torque = Stall Torque * 0.20".
/// Feetech's STS3215, which publishes both, is rated at 5 of 19.5 kgf·cm (0.26).
inline constexpr double kContinuousFractionOfStall = 0.20;

struct ActuatorCatalog {
  std::string file;  // where it was loaded from, for messages
  std::vector<Actuator> actuators;

  const Actuator* find(std::string_view name) const;
  std::vector<std::string> names() const;
};

}  // namespace armcap
