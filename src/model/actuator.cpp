#include "armcap/model/actuator.hpp"

#include <algorithm>
#include <cmath>

namespace armcap {

double Actuator::envelope_torque_at(double speed) const {
  const double w = std::abs(speed);
  if (curve.empty()) {
    if (w >= no_load_speed) return 0.0;
    return stall_torque * (1.0 - w / no_load_speed);
  }
  // Piecewise-linear through the catalog points (sorted by speed at load time).
  if (w <= curve.front().speed) return curve.front().torque;
  for (std::size_t i = 1; i < curve.size(); ++i) {
    if (w <= curve[i].speed) {
      const auto& p = curve[i - 1];
      const auto& q = curve[i];
      const double t = (w - p.speed) / (q.speed - p.speed);
      return p.torque + t * (q.torque - p.torque);
    }
  }
  return 0.0;
}

double Actuator::peak_torque_at(double speed) const {
  const double envelope = envelope_torque_at(speed);
  const auto cap = current_limit_torque();
  return cap ? std::min(envelope, *cap) : envelope;
}

std::optional<double> Actuator::torque_at_current(double amps) const {
  const double idle = no_load_current.value_or(0.0);
  if (stall_current) return std::max(0.0, stall_torque * (amps - idle) / (*stall_current - idle));
  if (torque_constant) return std::max(0.0, *torque_constant * (amps - idle));
  return std::nullopt;
}

std::optional<double> Actuator::current_limit_torque() const {
  return current_limit ? torque_at_current(*current_limit) : std::nullopt;
}

std::optional<double> Actuator::overload_threshold() const {
  if (overload_torque) return overload_torque;
  return overload_current ? torque_at_current(*overload_current) : std::nullopt;
}

double Actuator::output_inertia() const {
  if (armature) return *armature;
  return rotor_inertia ? gear_ratio * gear_ratio * *rotor_inertia : 0.0;
}

double Actuator::continuous_torque() const {
  return rated_torque ? *rated_torque : kContinuousFractionOfStall * stall_torque;
}

std::vector<TorqueSpeedPoint> Actuator::envelope() const {
  if (!curve.empty()) return curve;
  return {{0.0, stall_torque}, {no_load_speed, 0.0}};
}

const Actuator* ActuatorCatalog::find(std::string_view name) const {
  const auto it = std::find_if(actuators.begin(), actuators.end(),
                               [&](const Actuator& a) { return a.name == name; });
  return it == actuators.end() ? nullptr : &*it;
}

std::vector<std::string> ActuatorCatalog::names() const {
  std::vector<std::string> out;
  out.reserve(actuators.size());
  for (const auto& a : actuators) out.push_back(a.name);
  return out;
}

}  // namespace armcap
