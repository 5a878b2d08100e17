// BAM's friction budget (bam/model.py, Model.compute_frictions): budget() term by term as BAM
// writes it, and piece by piece (budget_piece, in the header) so the balance solvers can work on
// one piece at a time.

#include "armcap/model/gearbox_friction.hpp"

#include <cmath>

namespace armcap {

double GearboxFriction::budget(double motor_torque, double external_torque, double stribeck) const {
  const double tm = motor_torque, te = external_torque, c = stribeck;
  // The torque on the gears (bam/model.py, Model.compute_frictions).
  double gearbox = 0.0, gearbox_stribeck = 0.0;
  if (directional()) {
    gearbox = std::abs(te * load_friction_external - tm * load_friction_motor);
    gearbox_stribeck =
        std::abs(te * load_friction_external_stribeck - tm * load_friction_motor_stribeck);
  } else {
    gearbox = std::abs(te - tm);
  }
  double loss = friction_base;
  if (load_dependent()) loss += directional() ? gearbox : load_friction_base * gearbox;
  if (!this->stribeck()) return loss;
  loss += c * friction_stribeck;
  if (!load_dependent()) return loss;
  loss += directional() ? gearbox_stribeck * c : load_friction_stribeck * gearbox * c;
  if (quadratic()) {
    const auto sign = [](double x) { return (x > 0.0) - (x < 0.0); };
    const double enable = sign(te) != sign(tm) ? 1.0 : 0.0;
    const double toward_motor = std::abs(te) < std::abs(tm) ? 1.0 : 0.0;
    const double toward_external = std::abs(te) > std::abs(tm) ? 1.0 : 0.0;
    const double square_motor = load_friction_external_quad * (std::abs(te) * std::abs(te));
    const double square_external = load_friction_motor_quad * (std::abs(tm) * std::abs(tm));
    loss += c * (toward_motor * square_motor + toward_external * square_external) * enable;
  }
  return loss;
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
