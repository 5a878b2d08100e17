// BAM's friction budget (bam/model.py, Model.compute_frictions), written piece by piece so the
// balance solvers can work on one piece at a time; budget() is the piece at the point itself.

#include "armcap/model/gearbox_friction.hpp"

#include <cmath>

namespace armcap {

double GearboxFriction::stribeck_coefficient(double speed) const {
  if (!stribeck()) return 0.0;
  return std::exp(-std::pow(std::abs(speed / dtheta_stribeck), alpha));
}

double GearboxFriction::budget(double motor_torque, double external_torque, double stribeck) const {
  return budget_piece(*this, stribeck, motor_torque, external_torque)
      .at(motor_torque, external_torque);
}

LocalBudget budget_piece(const GearboxFriction& f, double c, double tm, double te) {
  LocalBudget b;
  b.k0 = f.friction_base + c * f.friction_stribeck;
  // w·|external·τe − motor·τm|, on the side (tm, te) is on.
  const auto add_absolute = [&](double w, double external, double motor) {
    const double side = external * te - motor * tm >= 0.0 ? w : -w;
    b.ke += side * external;
    b.km -= side * motor;
  };
  if (!f.load_dependent()) return b;
  if (!f.directional()) {
    // BAM: (load_friction_base + c·load_friction_stribeck)·|τe − τm|
    add_absolute(f.load_friction_base + c * f.load_friction_stribeck, 1.0, 1.0);
    return b;
  }
  add_absolute(1.0, f.load_friction_external, f.load_friction_motor);
  add_absolute(c, f.load_friction_external_stribeck, f.load_friction_motor_stribeck);
  if (f.quadratic()) {
    // Only when the torques oppose (np.sign differs, zero counting as its own sign): the
    // external torque squared while the motor's is the larger, the motor's while the load's is.
    const bool oppose = (tm > 0.0) - (tm < 0.0) != (te > 0.0) - (te < 0.0);
    if (oppose && std::abs(te) < std::abs(tm)) b.qe = c * f.load_friction_external_quad;
    if (oppose && std::abs(te) > std::abs(tm)) b.qm = c * f.load_friction_motor_quad;
  }
  return b;
}

BudgetSwitches budget_switches(const GearboxFriction& f) {
  BudgetSwitches s;
  const auto add = [&](double motor, double external) {
    if (motor != 0.0 || external != 0.0)
      s.lines[static_cast<std::size_t>(s.count++)] = {motor, external};
  };
  if (!f.load_dependent()) return s;
  if (!f.directional()) {
    add(-1.0, 1.0);
    return s;
  }
  add(-f.load_friction_motor, f.load_friction_external);
  add(-f.load_friction_motor_stribeck, f.load_friction_external_stribeck);
  if (f.quadratic()) {
    add(1.0, 0.0);
    add(0.0, 1.0);
    add(1.0, 1.0);
    add(-1.0, 1.0);
  }
  return s;
}

}  // namespace armcap
