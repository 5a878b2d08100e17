#pragma once
// Actuators as their datasheets describe them: stall torque, no-load speed and the
// torque-speed envelope between them.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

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
  std::vector<TorqueSpeedPoint> curve;  // empty: the straight line stall -> no-load

  /// Peak torque the actuator can deliver at the given output speed (N·m), from the curve
  /// when one is given, else from the line (0, stall_torque) -> (no_load_speed, 0).
  /// Zero at and beyond the no-load speed.
  double peak_torque_at(double speed) const;
};

struct ActuatorCatalog {
  std::string file;  // where it was loaded from, for messages
  std::vector<Actuator> actuators;

  const Actuator* find(std::string_view name) const;
  std::vector<std::string> names() const;
};

}  // namespace armcap
