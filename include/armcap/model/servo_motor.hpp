#pragma once
// A servo's DC motor as its position controller drives it: the output torque at PWM duty d and
// output speed q̇ from a supply at V, τm = k_t·(V·d − k_e·q̇)/R (BAM, bam/actuator.py,
// VoltageControlledActuator.compute_torque, where k_e = k_t).

#include <optional>
#include <string>

#include "armcap/model/actuator.hpp"

namespace armcap {

struct MotorConstants {
  double kt = 0.0;  // N·m/A at the output
  double ke = 0.0;  // V·s/rad at the output: the back-EMF constant
  double R = 0.0;   // Ω
  /// Where they come from, for the output: "BAM's kt and R" or "the datasheet's stall torque,
  /// stall current and no-load speed".
  std::string source;
};

/// The motor's constants: BAM's identified kt and R (k_e = k_t, as BAM's motor law has it), else
/// from the datasheet at the servo's voltage V: k_t = τ_stall/I_stall, R = V/I_stall and
/// k_e = V/ω₀, so that at full duty the torque is the datasheet's line from stall to no load.
/// Nullopt without either.
std::optional<MotorConstants> motor_constants(const Actuator& a);

/// The output torque at duty `duty` and output speed `speed` from a supply at `volts` (N·m),
/// computed in BAM's order (k_t·V·d/R − k_t·k_e·q̇/R) so that a replay is BAM's to the last bit.
inline double dc_motor_torque(const MotorConstants& m, double volts, double duty, double speed) {
  double torque = m.kt * (volts * duty) / m.R;
  torque -= m.kt * m.ke * speed / m.R;
  return torque;
}

}  // namespace armcap
