// Per-joint torque limits from a task and the robot's actuators.

#include "armcap/model/torque_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "armcap/core/error.hpp"
#include "armcap/model/joint_text.hpp"

namespace armcap {

TorqueLimits::TorqueLimits(const Robot& robot, const Task& task)
    : peak_factor_(task.peak_factor),
      continuous_factor_(task.continuous_factor),
      ambient_(ambient_temperature(task, robot.description().ambient_temperature)),
      check_rms_(task.check_rms) {
  const int n = robot.dof();
  if (!task.torque_limits.empty() && static_cast<int>(task.torque_limits.size()) != n)
    throw InputError(task.file, "/torque_limits",
                     "has " + std::to_string(task.torque_limits.size()) + " values, but robot \"" +
                         robot.name() + "\" has " + std::to_string(n) + " joints");
  for (const int j : task.check_joints)
    if (j < 1 || j > n)
      throw InputError(task.file, "/check_joints",
                       "joint " + std::to_string(j) + " does not exist: robot \"" + robot.name() +
                           "\" has " + std::to_string(n) + " joints");
  for (int j = 0; j < n; ++j) {
    const JointDescription& joint = robot.joint(j);
    const Actuator* actuator = joint.actuator ? &*joint.actuator : nullptr;
    bool checked = task.check_joints.empty();
    for (const int c : task.check_joints) checked = checked || c == j + 1;
    const std::string who = armcap::joint_label(robot, j);
    double constant = std::numeric_limits<double>::quiet_NaN();
    std::string source = actuator ? actuator->name : "none";
    if (!task.torque_limits.empty()) {
      constant = task.torque_limits[static_cast<std::size_t>(j)];
      source = "task";
    } else if (!actuator && joint.effort_limit) {
      constant = *joint.effort_limit;
      source = joint.effort_source;
    } else if (checked && !actuator) {
      throw InputError(task.file, "/torque_limits",
                       who + " has no actuator and no effort limit in robot \"" + robot.name() +
                           "\", so the task must give torque_limits");
    }
    if (task.check_rms && checked && !actuator)
      throw InputError(task.file, "/check_rms",
                       who + " has no actuator, whose continuous rating the RMS check needs");
    const double rms = actuator ? actuator->continuous_torque() / task.continuous_factor : 0.0;
    constant_.push_back(constant);
    actuators_.push_back(joint.actuator);
    rms_.push_back(rms);
    heat_.emplace_back();
    if (checked && actuator && actuator->thermal && ElectricalModel::known(*actuator))
      heat_.back() = Heat{*actuator->thermal, ElectricalModel::of(*actuator)};
    checked_.push_back(checked ? 1 : 0);
    sources_.push_back(source);
    labels_.push_back(who);
  }
}

TorqueLimits TorqueLimits::none(const Robot& robot) {
  TorqueLimits out;
  for (int j = 0; j < robot.dof(); ++j) {
    out.constant_.push_back(std::numeric_limits<double>::quiet_NaN());
    out.actuators_.push_back(std::nullopt);
    out.rms_.push_back(0.0);
    out.heat_.emplace_back();
    out.checked_.push_back(0);
    out.sources_.push_back("none");
    out.labels_.push_back(armcap::joint_label(robot, j));
  }
  return out;
}

bool TorqueLimits::any_given(const Robot& robot, const Task& task) {
  if (!task.torque_limits.empty()) return true;
  for (int j = 0; j < robot.dof(); ++j)
    if (robot.joint(j).actuator || robot.joint(j).effort_limit) return true;
  return false;
}

bool TorqueLimits::any_checked() const {
  return std::any_of(checked_.begin(), checked_.end(), [](char c) { return c != 0; });
}

double TorqueLimits::peak(int j, double speed) const {
  const std::size_t i = static_cast<std::size_t>(j);
  const double raw = std::isnan(constant_[i])
                         ? (actuators_[i] ? actuators_[i]->peak_torque_at(std::abs(speed)) : 0.0)
                         : constant_[i];
  return raw / peak_factor_;
}

const Actuator* TorqueLimits::limiting_actuator(int j) const {
  const auto& a = actuators_[static_cast<std::size_t>(j)];
  return std::isnan(constant_[static_cast<std::size_t>(j)]) && a ? &*a : nullptr;
}

bool TorqueLimits::current_limited(int j, double speed) const {
  const Actuator* a = limiting_actuator(j);
  const auto cap = a ? a->current_limit_torque() : std::nullopt;
  return cap && *cap < a->envelope_torque_at(speed);
}

std::optional<double> TorqueLimits::current_limit(int j) const {
  const Actuator* a = limiting_actuator(j);
  return a ? a->current_limit : std::nullopt;
}

std::optional<TorqueLimits::Overload> TorqueLimits::overload(int j) const {
  const auto& a = actuators_[static_cast<std::size_t>(j)];
  const auto threshold = a ? a->overload_threshold() : std::nullopt;
  if (!checked(j) || !threshold || !a->overload_time) return std::nullopt;
  return Overload{*threshold / peak_factor_, *a->overload_time};
}

PeakEnvelope TorqueLimits::peak_envelope(int j) const {
  const std::size_t i = static_cast<std::size_t>(j);
  PeakEnvelope out;
  if (!std::isnan(constant_[i]) || !actuators_[i]) {
    out.lines.push_back({(std::isnan(constant_[i]) ? 0.0 : constant_[i]) / peak_factor_, 0.0});
    return out;
  }
  // The current limit caps every speed: one more line, flat.
  if (const auto cap = actuators_[i]->current_limit_torque())
    out.lines.push_back({*cap / peak_factor_, 0.0});
  const std::vector<TorqueSpeedPoint> corners = actuators_[i]->envelope();
  // peak_torque_at holds the first corner's torque at lower speeds and nothing beyond the last.
  if (corners.front().speed > 0.0)
    out.lines.push_back({corners.front().torque / peak_factor_, 0.0});
  for (std::size_t k = 1; k < corners.size(); ++k) {
    const TorqueSpeedPoint &p = corners[k - 1], &q = corners[k];
    const double slope = (p.torque - q.torque) / (q.speed - p.speed);
    out.lines.push_back({(p.torque + slope * p.speed) / peak_factor_, slope / peak_factor_});
  }
  out.max_speed = corners.back().speed;
  return out;
}

double TorqueLimits::Heat::holding_torque(double ambient) const {
  const double rise = network.limit - ambient;
  const double r =
      (network.r_winding_housing + network.r_housing_ambient) * motor.resistance *
      (1.0 + kCopperTemperatureCoefficient * (network.limit - kResistanceReferenceCelsius));
  if (!(rise > 0.0) || !(r > 0.0))
    return rise > 0.0 ? std::numeric_limits<double>::infinity() : -1.0;
  return motor.torque_constant * (std::sqrt(rise / r) - motor.no_load_current);
}

double TorqueLimits::continuous_hold(int j) const {
  const auto& h = heat(j);
  return h ? h->holding_torque(ambient_) / continuous_factor_ : rms(j);
}

}  // namespace armcap
