// Each servo's winding temperature over a repeated task, and the payload heat allows.

#include "armcap/sizing/thermal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "armcap/capacity/payload_exact.hpp"
#include "armcap/capacity/payload_problem.hpp"
#include "armcap/capacity/payload_thermal.hpp"
#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/model/joint_text.hpp"
#include "armcap/model/supply_voltage.hpp"
#include "armcap/sizing/operating_point.hpp"

namespace armcap {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// The run's whole cycles and what is left of a last one (s).
struct RunLength {
  long long whole = 0;
  double remainder = 0.0;
};

RunLength run_length(const ThermalRun& run, double period) {
  if (run.cycles) return {*run.cycles, 0.0};
  const double duration = run.duration.value_or(kDefaultThermalRunSeconds);
  const double whole = std::floor(duration / period);
  if (whole > static_cast<double>(kMaxThermalCycles))
    throw ArgumentError("duration", "repeats the cycle of " + std::to_string(period) +
                                        " s more than " + std::to_string(kMaxThermalCycles) +
                                        " times");
  RunLength out{static_cast<long long>(whole), duration - whole * period};
  if (out.remainder < 1e-9 * period) out.remainder = 0.0;
  return out;
}

/// Each servo's heat at the supply's voltage (nullopt for a servo without thermal data): its
/// network and its motor.
std::vector<std::optional<TorqueLimits::Heat>> servo_heat(const Robot& at_supply,
                                                          const ActuatorCatalog& catalog) {
  std::vector<std::optional<TorqueLimits::Heat>> out;
  for (int j = 0; j < at_supply.dof(); ++j) {
    out.emplace_back();
    const auto& a = at_supply.joint(j).actuator;
    if (!a || !a->thermal) continue;
    out.back() =
        TorqueLimits::Heat{*a->thermal, joint_electrical_model(at_supply, j, catalog.file)};
  }
  if (std::none_of(out.begin(), out.end(), [](const auto& h) { return h.has_value(); }))
    throw InputError(
        catalog.file.empty() ? at_supply.name() : catalog.file, "/actuators",
        "no servo of " + at_supply.name() +
            " gives \"thermal\" data (r_winding_housing, r_housing_ambient, "
            "tau_winding, tau_housing, limit), which the heat analysis needs: fit one to a logged "
            "heat test with `armcap thermal --fit LOG --actuator NAME`, or give the entry "
            "an estimated one (\"estimated\": true, its \"source\" saying how it was made)");
  return out;
}

/// The largest payload whose periodic steady state keeps every modelled winding within its
/// limit (capacity's bound per joint); NaN when even none does.
double thermal_payload(const PayloadProblem& problem,
                       const std::vector<std::optional<TorqueLimits::Heat>>& heat, double ambient) {
  double best = kInfinity;
  for (std::size_t j = 0; j < heat.size(); ++j) {
    if (!heat[j]) continue;
    const double bound = thermal_payload_bound(problem.torques, problem.samples,
                                               static_cast<int>(j), *heat[j], ambient, 1.0);
    if (std::isnan(bound)) return bound;
    best = std::min(best, bound);
  }
  return best;
}

}  // namespace

std::string runaway_reason(const JointThermal& t) {
  if (!t.network || t.steady_state_peak || !t.time_to_limit) return "";
  return "runs away: passes " + fixed(t.network->limit, 1) + " °C " + fixed(*t.time_to_limit, 1) +
         " s from cold";
}

ThermalResult thermal_analysis(const Robot& robot, const Task& task,
                               const TrajectorySamples& samples, const ActuatorCatalog& catalog,
                               const ThermalOptions& options) {
  ThermalResult out;
  const Robot at_supply = in_file(task.file, [&] { return robot_at_supply(robot, task, catalog); });
  const std::vector<std::optional<TorqueLimits::Heat>> heats = servo_heat(at_supply, catalog);
  out.ambient = ambient_temperature(task, robot.description().ambient_temperature);
  out.payload = task.payload.body.mass;
  // The servos' torques τ₀ + m·τ₁ along the motion: the run's heat at the task's payload, and
  // the thermal payload's bound, from the same decomposition payload's continuous limit uses;
  // with the payload limits, the problem at the arm's operating point, whose peak limit is
  // `payload`'s (its torques are the supply's: a voltage changes the limits, not the torques).
  std::optional<OperatingPayload> op;
  if (options.payload_limit) op = payload_problem_at_operating_point(robot, task, catalog, samples);
  std::optional<PayloadProblem> at_full_voltage;
  if (!op) at_full_voltage.emplace(at_supply, task, samples);
  const PayloadProblem& problem = op ? *op->problem : *at_full_voltage;
  out.cycle = samples.duration + samples.rest;
  const RunLength run = run_length(options.run, out.cycle);
  out.cycles = run.whole + (run.remainder > 0.0 ? 1 : 0);
  out.duration = static_cast<double>(run.whole) * out.cycle + run.remainder;
  if (out.cycles == 0) throw ArgumentError("cycles", "must repeat the task at least once");
  std::vector<std::optional<ThermalCycle>> cycles;
  for (std::size_t j = 0; j < heats.size(); ++j) {
    JointThermal jt;
    const auto& actuator = at_supply.joint(static_cast<int>(j)).actuator;
    jt.actuator = actuator ? actuator->name : "none";
    cycles.emplace_back();
    if (heats[j]) {
      jt.network = heats[j]->network;
      std::vector<HeatInterval> heat = payload_cycle_heat(
          problem.torques, problem.samples, static_cast<int>(j), heats[j]->motor, out.payload, 1.0);
      for (const HeatInterval& h : heat)
        jt.heat_mean += h.duration * (h.copper_loss + h.other_loss) / out.cycle;
      const ThermalCycle& c = cycles.back().emplace(*jt.network, out.ambient, std::move(heat));
      // The hottest instant of a run from cold is in its last cycle (thermal_cycle.hpp); a cut
      // last cycle may not reach the whole one before it.
      const Eigen::Vector2d last = c.start_of_cycle(run.whole);
      jt.peak = run.remainder > 0.0 ? c.winding_peak(last, run.remainder) : -kInfinity;
      if (run.whole > 0)
        jt.peak = std::max(jt.peak, c.winding_peak(c.start_of_cycle(run.whole - 1)));
      const Eigen::Vector2d end = run.remainder > 0.0 ? c.rise_at(last, run.remainder) : last;
      jt.end_winding = out.ambient + end(0);
      jt.end_housing = out.ambient + end(1);
      const double steady = c.steady_state_peak();
      if (std::isfinite(steady)) jt.steady_state_peak = steady;
      jt.time_to_limit = c.time_to_reach(jt.network->limit);
      if (!jt.steady_state_peak)
        out.warnings.push_back("joint " + std::to_string(j + 1) + " (" + jt.actuator +
                               ") runs away: its copper's resistance rises faster with its "
                               "temperature than the servo sheds the heat");
    }
    out.joints.push_back(jt);
  }
  if (options.trace) {
    // At most kMaxThermalTraceRows cycles, evenly spaced, the last one always.
    const long long step =
        std::max(1LL, (out.cycles + kMaxThermalTraceRows - 2) / (kMaxThermalTraceRows - 1));
    std::vector<long long> traced;
    for (long long n = 0; n < out.cycles; n += step) traced.push_back(n);
    if (traced.back() != out.cycles - 1) traced.push_back(out.cycles - 1);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const long long n : traced) {
      ThermalTraceRow row;
      row.cycle = n;
      row.t = static_cast<double>(n) * out.cycle;
      const bool cut = n == run.whole;  // the run's last cycle, cut short
      for (std::size_t j = 0; j < cycles.size(); ++j) {
        const auto& c = cycles[j];
        // A winding that ran away past its limit before this cycle has no temperature to trace
        // (runaway_reason): the model's would grow without bound.
        const JointThermal& jt = out.joints[j];
        const bool gone = !runaway_reason(jt).empty() && *jt.time_to_limit < row.t;
        const Eigen::Vector2d start =
            c && !gone ? c->start_of_cycle(n) : Eigen::Vector2d::Constant(nan);
        row.winding_start.push_back(out.ambient + start(0));
        row.housing_start.push_back(out.ambient + start(1));
        row.winding_peak.push_back(!c || gone ? nan
                                   : cut      ? c->winding_peak(start, run.remainder)
                                              : c->winding_peak(start));
      }
      out.trace.push_back(std::move(row));
    }
  }
  if (options.payload_limit) {
    const double kg = thermal_payload(problem, heats, out.ambient);
    out.over_limit_unloaded = std::isnan(kg);
    out.thermal_payload = out.over_limit_unloaded ? 0.0 : kg;
    // The peak limit `payload` gives for the same motion, from the arm at its operating point.
    try {
      out.peak_payload =
          exact_peak_limit(problem.torques, problem.samples, problem.limits).payload_kg;
    } catch (const NoAnswerError& e) {
      out.peak_reason = e.what();
    }
  }
  return out;
}

std::string lower_limit(const ThermalResult& r) {
  if (!r.thermal_payload || !r.peak_payload) return "";
  return *r.peak_payload <= *r.thermal_payload ? "peak" : "heat";
}

}  // namespace armcap
