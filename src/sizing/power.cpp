// Currents, powers and energy along a task, per joint and for the supply's bus.

#include "armcap/sizing/power.hpp"

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/dynamics/model.hpp"
#include "armcap/model/actuator_masses.hpp"
#include "armcap/model/joint_text.hpp"
#include "armcap/model/supply_wiring.hpp"
#include "armcap/sizing/requirements.hpp"

namespace armcap {

PowerResult power_analysis(const Robot& robot_as_named, const Task& task,
                           const TrajectorySamples& samples, const ActuatorCatalog& catalog) {
  PowerResult out;
  const Robot robot =
      in_file(task.file, [&] { return robot_at_supply(robot_as_named, task, catalog); });
  const int n = robot.dof();
  out.supply = task_supply(robot, task);
  const std::optional<Supply>& supply = out.supply;
  std::map<std::string, std::vector<int>> without_no_load;  // actuator -> joints (from 1)
  for (int j = 0; j < n; ++j) {
    const std::string who = joint_label(robot, j);
    if (!robot.joint(j).actuator)
      throw InputError(task.file, "", who + " has no actuator, whose current the analysis needs");
    const Actuator& a = *robot.joint(j).actuator;
    JointPower p;
    p.actuator = a.name;
    p.model = joint_electrical_model(robot, j, catalog.file);
    out.joints.push_back(p);
    if (!a.no_load_current) without_no_load[a.name].push_back(j + 1);
  }
  for (const auto& [name, joints] : without_no_load) {
    std::string list;
    for (const int j : joints) list += (list.empty() ? "" : ", ") + std::to_string(j);
    out.warnings.push_back(name + " (joint" + (joints.size() > 1 ? "s " : " ") + list +
                           ") gives no no-load current; taken as 0 A, so its currents are a "
                           "lower bound");
  }
  const Payload* payload = task.payload.carried();
  const TaskRequirements req =
      task_requirements(DynamicsModel(with_own_actuator_masses(robot)), samples, payload);
  const bool regen = supply && supply->regeneration;
  const Eigen::Index count = samples.t.size();
  const CycleWeights& w = req.weights;
  out.cycle = samples.duration + samples.rest;
  out.t = samples.t;
  out.current.resize(n, count);
  out.hold_current.resize(n);
  // What each servo draws (W) at every instant, and holding the last pose during the rest.
  Eigen::MatrixXd drawn(n, count);
  Eigen::VectorXd drawn_hold(n), idle(n);
  for (int j = 0; j < n; ++j) {
    JointPower& p = out.joints[static_cast<std::size_t>(j)];
    const ElectricalModel& m = p.model;
    const Eigen::VectorXd tau = req.torque.row(j).transpose();
    const Eigen::VectorXd qd = samples.qd.row(j).transpose();
    for (Eigen::Index k = 0; k < count; ++k) {
      drawn(j, k) = m.drawn_power(tau(k), qd(k), regen);
      const double pm = m.motor_power(tau(k), qd(k));
      p.electrical_power_peak = std::max(p.electrical_power_peak, pm);
      if (pm < 0.0) p.braking_energy -= w.samples(k) * out.cycle * pm;
    }
    drawn_hold(j) = m.drawn_power(req.hold(j), 0.0, regen);
    idle(j) = m.idle_current;
    p.mechanical_power_peak = tau.cwiseProduct(qd).cwiseAbs().maxCoeff();
    const Eigen::VectorXd motor = m.motor_currents(tau);
    const double motor_hold = m.motor_current(req.hold(j));
    p.motor_current_peak = w.peak(motor, motor_hold);
    p.motor_current_rms = w.rms(motor, motor_hold);
    out.bus.all_stalled += m.stall_current + m.idle_current;
  }
  // The supply currents: each servo's power over its voltage, the supply's own (or each
  // servo's entry's, without a supply), or the voltage its wiring leaves it.
  Eigen::MatrixXd voltage(n, count);  // at each servo, V
  Eigen::VectorXd hold_voltage(n);
  if (supply && supply->wired()) {
    const std::vector<int> chain = in_file(task.file, [&] { return chain_joints(robot, *supply); });
    Eigen::MatrixXd segment(static_cast<Eigen::Index>(chain.size()), count);
    ServoLoads loads{drawn_hold, idle, Eigen::VectorXd::Zero(n)};
    for (Eigen::Index k = 0; k < count; ++k) {
      loads.power = drawn.col(k);
      const BusState bus = solve_bus(*supply, chain, loads);
      voltage.col(k) = bus.voltage;
      out.current.col(k) = bus.current;
      segment.col(k) = bus.segment;
    }
    loads.power = drawn_hold;
    const BusState hold = solve_bus(*supply, chain, loads);
    // Every servo stalled at once: each drive at 100 %, its motor the resistance R = V/I_stall.
    ServoLoads stalled{Eigen::VectorXd::Zero(n), idle, Eigen::VectorXd(n)};
    for (int j = 0; j < n; ++j) {
      const ElectricalModel& m = out.joints[static_cast<std::size_t>(j)].model;
      stalled.conductance(j) = m.stall_current / m.voltage;
    }
    // A wiring that cannot carry them all stalled leaves that figure out, not the analysis.
    std::optional<BusState> jammed;
    try {
      jammed = solve_bus(*supply, chain, stalled);
      out.bus.all_stalled_wired = jammed->total;
    } catch (const NoAnswerError& e) {
      out.warnings.push_back(std::string("with every servo stalled at once, ") + e.what());
    }
    hold_voltage = hold.voltage;
    out.hold_current = hold.current;
    for (std::size_t i = 0; i < chain.size(); ++i) {
      const Eigen::VectorXd through = segment.row(static_cast<Eigen::Index>(i)).transpose();
      const double at_rest = hold.segment(static_cast<Eigen::Index>(i));
      out.bus.segments.push_back(
          {chain[i], w.peak(through, at_rest), w.rms(through, at_rest), supply->chain[i].rating,
           jammed ? std::optional(jammed->segment(static_cast<Eigen::Index>(i))) : std::nullopt});
    }
  } else {
    for (int j = 0; j < n; ++j) {
      const ElectricalModel& m = out.joints[static_cast<std::size_t>(j)].model;
      voltage.row(j).setConstant(m.voltage);
      hold_voltage(j) = m.voltage;
      for (Eigen::Index k = 0; k < count; ++k)
        out.current(j, k) = m.current_drawing(drawn(j, k), m.voltage);
      out.hold_current(j) = m.current_drawing(drawn_hold(j), m.voltage);
    }
  }
  for (int j = 0; j < n; ++j) {
    JointPower& p = out.joints[static_cast<std::size_t>(j)];
    const Eigen::VectorXd current = out.current.row(j).transpose();
    p.current_peak = w.peak(current, out.hold_current(j));
    p.current_rms = w.rms(current, out.hold_current(j));
    p.current_mean = w.mean(current, out.hold_current(j));
    const double lowest = voltage.row(j).minCoeff();
    p.voltage_min = w.rest > 0.0 ? std::min(lowest, hold_voltage(j)) : lowest;
  }
  // The bus: every joint's supply current summed at each instant.
  out.bus_current = out.current.colwise().sum().transpose();
  Eigen::Index peak = 0;
  out.bus.current_peak = out.bus_current.maxCoeff(&peak);
  out.bus.peak_time = samples.t(peak);
  const double hold_total = out.hold_current.sum();
  if (w.rest > 0.0 && hold_total > out.bus.current_peak) {
    out.bus.current_peak = hold_total;
    out.bus.peak_time = samples.duration;
  }
  out.bus.current_rms = w.rms(out.bus_current, hold_total);
  out.bus.current_mean = w.mean(out.bus_current, hold_total);
  // Each servo at its own voltage when no supply is given: the energy sums V·I per joint.
  double energy = 0.0;
  for (int j = 0; j < n; ++j)
    energy += out.joints[static_cast<std::size_t>(j)].model.voltage *
              out.joints[static_cast<std::size_t>(j)].current_mean * out.cycle;
  out.bus.energy = energy;
  if (supply && supply->current_limit) {
    out.bus.within_limit = out.bus.current_peak <= *supply->current_limit;
    if (out.bus.all_stalled > *supply->current_limit)
      out.warnings.push_back("every servo stalled at once draws " + fixed(out.bus.all_stalled, 3) +
                             " A, beyond the supply's limit of " +
                             fixed(*supply->current_limit, 3) +
                             " A: joints stalled together (a collision, a payload too heavy) "
                             "trip the supply or brown out the bus");
  }
  if (supply && supply->capacity && out.bus.current_mean > 0.0) {
    const double seconds = *supply->capacity / out.bus.current_mean;
    out.bus.runtime_h = seconds / 3600.0;
    out.bus.runtime_cycles = out.cycle > 0.0 ? seconds / out.cycle : 0.0;
  }
  return out;
}

LowestVoltage lowest_servo_voltage(const PowerResult& r) {
  LowestVoltage out;
  if (!r.supply) return out;
  out.voltage = r.supply->voltage;
  for (std::size_t j = 0; j < r.joints.size(); ++j)
    if (r.joints[j].voltage_min < out.voltage) out.voltage = r.joints[(out.joint = j)].voltage_min;
  out.drop = 1.0 - out.voltage / r.supply->voltage;
  return out;
}

}  // namespace armcap
