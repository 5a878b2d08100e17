#pragma once
// Servos at a supply's voltage: a catalog describes a servo at one or more voltages, and the
// supply an arm runs from picks the figures every analysis uses.

#include <optional>
#include <string>

#include "armcap/model/actuator.hpp"
#include "armcap/model/robot.hpp"
#include "armcap/model/task.hpp"

namespace armcap {

/// The catalog's entry of `actuator` at `voltage`: entries of one servo at several voltages are
/// named "NAME" and "NAME@VOLTAGEV" ("MG996R", "MG996R@4.8V"); the one at the voltage, or every
/// figure linear between the two around it. Throws InputError (`where` names what asked) when
/// the voltage is outside the voltages the catalog describes the servo at.
Actuator actuator_at_voltage(const Actuator& actuator, double voltage,
                             const ActuatorCatalog& catalog, const std::string& where);

/// The supply every analysis of the task runs from: the task's, else the robot's; none when
/// neither gives one.
inline const std::optional<Supply>& task_supply(const Robot& robot, const Task& task) {
  return task.supply ? task.supply : robot.description().supply;
}

/// The robot with each joint's actuator taken at the supply's voltage (actuator_at_voltage): the
/// task's supply, else the robot's; the robot unchanged when neither gives one. What every
/// analysis of the task runs on, so payload, size and power see the same servos.
Robot robot_at_supply(const Robot& robot, const Task& task, const ActuatorCatalog& catalog);

/// Where the robot gives no supply and its servos are described at different voltages (an
/// XM430 at 12 V among 7.4 V STS3215s): each is then analysed at its own voltage, a bus no arm
/// has; the warning says which joints run at which voltage and what to give. None otherwise (a
/// supply takes every servo at its voltage, or refuses one the catalog does not describe there).
/// With `task`, its supply counts too (task_supply).
std::optional<std::string> mixed_voltages_warning(const Robot& robot, const Task* task = nullptr);

/// The servo `at_supply` (its figures at `supply_voltage`) at the lower `voltage` its wiring
/// leaves it: the same motor (electrical.hpp: k_t, R, k_e, I₀) with I_stall = V/R, τ_stall =
/// k_t·(I_stall − I₀) and ω₀ = (V − I₀·R)/k_e, or, without electrical figures, stall torque and
/// no-load speed in proportion to the voltage; its rating, mass and friction unchanged; a
/// torque-speed curve, which belongs to one voltage, gives way to the line between the new ends.
Actuator actuator_at_lower_voltage(const Actuator& at_supply, double supply_voltage,
                                   double voltage);

}  // namespace armcap
