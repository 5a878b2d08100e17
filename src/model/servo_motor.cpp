#include "armcap/model/servo_motor.hpp"

namespace armcap {

std::optional<MotorConstants> motor_constants(const Actuator& a) {
  if (a.torque_constant && a.winding_resistance)
    return MotorConstants{*a.torque_constant, *a.torque_constant, *a.winding_resistance,
                          "BAM's identified kt and R"};
  if (!a.stall_current) return std::nullopt;
  return MotorConstants{a.stall_torque / *a.stall_current, a.voltage / a.no_load_speed,
                        a.voltage / *a.stall_current,
                        "the datasheet's stall torque, stall current and no-load speed"};
}

}  // namespace armcap
