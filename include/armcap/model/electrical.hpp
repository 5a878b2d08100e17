#pragma once
// A servo's motor as an electrical load, from its datasheet figures, in a form that holds for a
// PWM drive: the DC motor model I_m = I₀ + |τ|/k_t, V_m = R·I_m + k_e·q̇, with the winding
// resistance and the back-EMF constant chosen so that the datasheet's torque-speed line is
// exactly where the drive's duty reaches 100 % (stall at V/R, no-load speed at (V − I₀R)/k_e).
// A PWM drive at duty d draws d·I_m from the supply for V_m = d·V, so the supply current is the
// motor's electrical power over the supply voltage: holding still, I_m²/I_stall, not I_m.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "armcap/model/actuator.hpp"
#include "armcap/model/robot.hpp"

namespace armcap {

struct ElectricalModel {
  double voltage = 0.0;            // V, the supply the figures belong to
  double stall_current = 0.0;      // A
  double no_load_current = 0.0;    // A, I₀ (0 where the datasheet gives none)
  double idle_current = 0.0;       // A, the electronics standing by (0 where none is given)
  double torque_constant = 0.0;    // k_t = stall torque / (I_stall − I₀), N·m/A at the output
  double resistance = 0.0;         // R = V / I_stall, Ω
  double back_emf_constant = 0.0;  // k_e = (V − I₀·R) / ω₀, V·s/rad at the output

  /// The model of `actuator` at its own voltage. Throws InputError naming the actuator when its
  /// datasheet figures lack the stall current.
  /// Whether `a` has what the model needs: a stall current, or BAM's kt and R.
  static bool known(const Actuator& a) {
    return a.stall_current || (a.torque_constant && a.winding_resistance);
  }
  static ElectricalModel of(const Actuator& actuator);

  /// The motor's current at output torque τ: I₀ + |τ|/k_t (A); what heats the servo.
  double motor_current(double tau) const;
  /// The electrical power the motor takes at torque τ and speed q̇ (W):
  /// R·I_m² + k_e·(τ·q̇/k_t + I₀·|q̇|), negative when it brakes harder than its losses.
  double motor_power(double tau, double qd) const;
  /// The power the servo draws from its supply (W): the motor's, braking power returned only
  /// with `regeneration` (else burnt in the servo), the idle current's left out.
  double drawn_power(double tau, double qd, bool regeneration) const;
  /// The current the servo takes from a supply at `volts` while it draws `power` (W): the
  /// power over the voltage, plus the idle current.
  double current_drawing(double power, double volts) const { return power / volts + idle_current; }
  /// The current drawn from a supply at the model's voltage (A): drawn_power over it, plus the
  /// idle current.
  double supply_current(double tau, double qd, bool regeneration) const {
    return current_drawing(drawn_power(tau, qd, regeneration), voltage);
  }
  /// motor_current at each of `tau`'s values.
  Eigen::VectorXd motor_currents(const Eigen::VectorXd& tau) const;
};

/// ElectricalModel::of joint j's actuator, an InputError naming the joint and where its entry is
/// written: the robot file and the entry's JSON Pointer for an inline one, else `catalog_file`
/// (the robot's name where no catalog was read).
ElectricalModel joint_electrical_model(const Robot& robot, int j, const std::string& catalog_file);

/// Where joint j's actuator entry is written, for messages: {file, JSON Pointer}.
std::pair<std::string, std::string> actuator_entry_place(const Robot& robot, int j,
                                                         const std::string& catalog_file);

}  // namespace armcap
