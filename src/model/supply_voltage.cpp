// A servo taken at a supply's voltage: its catalog entry there, or linear between two.

#include "armcap/model/supply_voltage.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/model/electrical.hpp"

namespace armcap {

namespace {

// The servo's name without a voltage suffix: "MG996R@4.8V" -> "MG996R".
std::string family(const std::string& name) {
  const auto at = name.rfind('@');
  return at == std::string::npos ? name : name.substr(0, at);
}

double lerp(double a, double b, double u) {
  return a + (b - a) * u;
}

std::optional<double> lerp(const std::optional<double>& a, const std::optional<double>& b,
                           double u) {
  if (!a || !b) return std::nullopt;
  return lerp(*a, *b, u);
}

}  // namespace

Actuator actuator_at_voltage(const Actuator& actuator, double voltage,
                             const ActuatorCatalog& catalog, const std::string& where) {
  std::vector<const Actuator*> entries;
  for (const Actuator& a : catalog.actuators)
    if (family(a.name) == family(actuator.name)) entries.push_back(&a);
  if (entries.empty()) entries.push_back(&actuator);  // an inline actuator: its own figures
  std::sort(entries.begin(), entries.end(),
            [](const Actuator* x, const Actuator* y) { return x->voltage < y->voltage; });
  const auto same = [&](double v) { return std::abs(v - voltage) <= 1e-9 * voltage; };
  for (const Actuator* a : entries)
    if (same(a->voltage)) return *a;
  for (std::size_t i = 0; i + 1 < entries.size(); ++i) {
    const Actuator &lo = *entries[i], &hi = *entries[i + 1];
    if (voltage < lo.voltage || voltage > hi.voltage) continue;
    const double u = (voltage - lo.voltage) / (hi.voltage - lo.voltage);
    Actuator out = lo;
    out.name = family(actuator.name) + "@" + fixed(voltage, 2) + "V";
    out.voltage = voltage;
    out.stall_torque = lerp(lo.stall_torque, hi.stall_torque, u);
    out.no_load_speed = lerp(lo.no_load_speed, hi.no_load_speed, u);
    out.rated_torque = lerp(lo.rated_torque, hi.rated_torque, u);
    out.stall_current = lerp(lo.stall_current, hi.stall_current, u);
    out.no_load_current = lerp(lo.no_load_current, hi.no_load_current, u);
    out.idle_current = lerp(lo.idle_current, hi.idle_current, u);
    out.curve.clear();  // a curve belongs to one voltage: the line between the ends stands in
    out.source = "linear between " + lo.name + " and " + hi.name + ": " + lo.source;
    return out;
  }
  std::string known;
  for (const Actuator* a : entries)
    known += (known.empty() ? "" : ", ") + fixed(a->voltage, 2) + " V";
  throw InputError(
      "", where,
      "a " + fixed(voltage, 2) + " V supply is outside the voltages " +
          quoted_value(family(actuator.name)) + " is described at in " +
          (catalog.file.empty() ? "its robot file" : catalog.file) + " (" + known + ")" +
          (catalog.file.empty() ? "; a catalog that describes it at more voltages goes in --catalog"
                                : ""));
}

std::optional<std::string> mixed_voltages_warning(const Robot& robot, const Task* task) {
  if (task ? task_supply(robot, *task).has_value() : robot.description().supply.has_value())
    return std::nullopt;
  std::vector<std::pair<double, std::string>> groups;  // voltage, its joints (from 1)
  for (int j = 0; j < robot.dof(); ++j) {
    const auto& a = robot.joint(j).actuator;
    if (!a) continue;
    const auto same = [&](const auto& g) {
      return std::abs(g.first - a->voltage) <= 1e-9 * g.first;
    };
    auto g = std::find_if(groups.begin(), groups.end(), same);
    if (g == groups.end()) g = groups.insert(groups.end(), {a->voltage, ""});
    g->second += (g->second.empty() ? "" : ", ") + std::to_string(j + 1);
  }
  if (groups.size() < 2) return std::nullopt;
  std::sort(groups.begin(), groups.end());
  std::string list;
  for (const auto& [v, joints] : groups)
    list += (list.empty() ? "" : "; ") + fixed(v, 2) + " V: joint" +
            (joints.find(',') == std::string::npos ? " " : "s ") + joints;
  return "the servos are described at different voltages (" + list + ") and " +
         (task ? "neither the robot nor the task gives a" : "the robot gives no") +
         " supply, so each is analysed at its own voltage, a bus no arm has: give a \"supply\" "
         "(which takes every servo at its voltage, or says which the catalog does not describe "
         "there)";
}

Robot robot_at_supply(const Robot& robot, const Task& task, const ActuatorCatalog& catalog) {
  const std::optional<Supply>& supply = task_supply(robot, task);
  if (!supply) return robot;
  const std::string where = task.supply ? "/supply" : "supply";
  RobotDescription d = robot.description();
  for (JointDescription& j : d.joints)
    if (j.actuator) j.actuator = actuator_at_voltage(*j.actuator, supply->voltage, catalog, where);
  try {
    return Robot(d);
  } catch (const InputError& e) {
    throw InputError(task.supply ? task.file : "", e.path(), e.message());
  }
}

Actuator actuator_at_lower_voltage(const Actuator& at_supply, double supply_voltage,
                                   double voltage) {
  const double u = voltage / supply_voltage;
  Actuator out = at_supply;
  out.voltage = voltage;
  out.curve.clear();
  if (!ElectricalModel::known(at_supply)) {  // the DC motor's proportions alone
    out.stall_torque *= u;
    out.no_load_speed *= u;
    return out;
  }
  // The same motor (k_t, R, k_e and I₀ unchanged) at the lower voltage: I_stall = V/R,
  // τ_stall = k_t·(I_stall − I₀), ω₀ = (V − I₀·R)/k_e.
  const ElectricalModel m = ElectricalModel::of(at_supply);
  const double stall_current = voltage / m.resistance;
  out.stall_torque = m.torque_constant * (stall_current - m.no_load_current);
  out.no_load_speed = (voltage - m.no_load_current * m.resistance) / m.back_emf_constant;
  if (out.stall_current) out.stall_current = stall_current;
  return out;
}

}  // namespace armcap
