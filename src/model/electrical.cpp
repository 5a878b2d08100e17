// The servo's motor as an electrical load, and a servo taken at a supply's voltage.

#include "armcap/model/electrical.hpp"

#include <algorithm>
#include <cmath>

#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/model/joint_text.hpp"

namespace armcap {

ElectricalModel ElectricalModel::of(const Actuator& a) {
  // Without a stall current, BAM's identified kt and R stand in: the stall current is V / R.
  const bool identified = !a.stall_current && known(a);
  if (!known(a))
    throw InputError("", "/actuators",
                     "actuator " + quoted_value(a.name) +
                         " has no stall_current, which the electrical model needs; add the "
                         "datasheet's figure to its catalog entry, or BAM's kt and R in its "
                         "friction");
  ElectricalModel m;
  m.voltage = a.voltage;
  m.no_load_current = a.no_load_current.value_or(0.0);
  m.idle_current = a.idle_current.value_or(0.0);
  if (identified) {
    m.resistance = *a.winding_resistance;
    m.stall_current = m.voltage / m.resistance;
    m.torque_constant = *a.torque_constant;
  } else {
    m.stall_current = *a.stall_current;
    m.torque_constant = a.stall_torque / (m.stall_current - m.no_load_current);
    m.resistance = m.voltage / m.stall_current;
  }
  m.back_emf_constant = (m.voltage - m.no_load_current * m.resistance) / a.no_load_speed;
  return m;
}

std::pair<std::string, std::string> actuator_entry_place(const Robot& robot, int j,
                                                         const std::string& catalog_file) {
  const JointDescription& joint = robot.joint(j);
  if (joint.actuator_inline && !joint.actuator_file.empty())
    return {joint.actuator_file, joint.actuator_pointer};
  return {catalog_file.empty() ? robot.name() : catalog_file, "/actuators"};
}

ElectricalModel joint_electrical_model(const Robot& robot, int j, const std::string& catalog_file) {
  try {
    return ElectricalModel::of(*robot.joint(j).actuator);
  } catch (const InputError& e) {
    const auto [file, pointer] = actuator_entry_place(robot, j, catalog_file);
    throw InputError(file, pointer, joint_label(robot, j) + ": " + e.message());
  }
}

double ElectricalModel::motor_current(double tau) const {
  return no_load_current + std::abs(tau) / torque_constant;
}

Eigen::VectorXd ElectricalModel::motor_currents(const Eigen::VectorXd& tau) const {
  return (no_load_current + tau.array().abs() / torque_constant).matrix();
}

double ElectricalModel::motor_power(double tau, double qd) const {
  const double i = motor_current(tau);
  return resistance * i * i +
         back_emf_constant * (tau * qd / torque_constant + no_load_current * std::abs(qd));
}

double ElectricalModel::drawn_power(double tau, double qd, bool regeneration) const {
  const double p = motor_power(tau, qd);
  return regeneration ? p : std::max(p, 0.0);
}

}  // namespace armcap
