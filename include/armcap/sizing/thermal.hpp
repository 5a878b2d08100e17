#pragma once
// How hot each servo gets when a task is repeated: the motor's losses along the cycle (the
// electrical model of electrical.hpp: I_m²·R(T_w) and the no-load loss k_e·I₀·|q̇|) drive each
// servo's two-node network (thermal_cycle.hpp) from cold, at the ambient temperature of the
// task, else of the robot, else 25 °C.

#include <optional>
#include <string>
#include <vector>

#include "armcap/model/actuator.hpp"
#include "armcap/model/robot.hpp"
#include "armcap/model/task.hpp"
#include "armcap/model/thermal_cycle.hpp"
#include "armcap/trajectory/trajectory.hpp"

namespace armcap {

/// How long the task is repeated: `cycles` whole cycles, or `duration` seconds (a last cycle
/// may be cut short).
struct ThermalRun {
  std::optional<long long> cycles;
  std::optional<double> duration;
};
/// One hour of repetition where neither is asked.
inline constexpr double kDefaultThermalRunSeconds = 3600.0;
/// The most cycles a run may repeat, and the most rows of a temperature trace.
inline constexpr long long kMaxThermalCycles = 1'000'000'000'000LL;
inline constexpr long long kMaxThermalTraceRows = 10'000;

struct JointThermal {
  std::string actuator;
  /// The servo's network, when its catalog entry gives one; without it nothing below is known.
  std::optional<ThermalNetwork> network;
  double peak = 0.0;         // °C, the winding's highest over the run
  double end_winding = 0.0;  // °C at the run's end
  double end_housing = 0.0;  // °C at the run's end
  double heat_mean = 0.0;    // W over a cycle at 25 °C copper (the losses the network takes)
  /// °C, the highest of the periodic steady state; nullopt: there is none (thermal runaway).
  std::optional<double> steady_state_peak;
  /// s from cold until the winding reaches the limit; nullopt: never.
  std::optional<double> time_to_limit;
};

/// The winding's temperature at the start of each traced cycle and its highest within it (°C),
/// per joint (rows of joints without a network are NaN).
struct ThermalTraceRow {
  long long cycle = 0;
  double t = 0.0;  // s, the cycle's start
  std::vector<double> winding_start, winding_peak, housing_start;
};

struct ThermalResult {
  double ambient = kDefaultAmbientCelsius;  // °C
  double cycle = 0.0;                       // s, the motion and its rest
  long long cycles = 0;                     // whole or begun cycles of the run
  double duration = 0.0;                    // s, the run
  double payload = 0.0;                     // kg, the payload the run carries
  std::vector<JointThermal> joints;
  /// The largest payload whose periodic steady state keeps every modelled winding within its
  /// limit (kg), capacity's bound per joint (payload_thermal.hpp); nullopt when not asked.
  std::optional<double> thermal_payload;
  /// The peak limit of the same motion at its operating point, as `payload` finds it (kg), and
  /// why there is none (no payload keeps the torque-speed envelopes); asked with the thermal
  /// payload, so the two say which governs.
  std::optional<double> peak_payload;
  std::string peak_reason;
  /// Whether even without a payload some winding passes its limit in the steady state.
  bool over_limit_unloaded = false;
  std::vector<ThermalTraceRow> trace;  // when asked; at most kMaxThermalTraceRows rows
  std::vector<std::string> warnings;
};

struct ThermalOptions {
  ThermalRun run;
  bool payload_limit = true;  // also find thermal_payload
  bool trace = false;         // fill `trace`
};

/// Why a joint's temperatures are not numbers to print: its winding runs away and passes its
/// limit during the run ("runs away: passes 300.0 °C 800.5 s from cold"), past which the model
/// grows without bound while the servo's protection would have stopped it (or it burns); "" where
/// its peak and end temperatures are what the servo reaches.
std::string runaway_reason(const JointThermal& t);

/// The lower of the run's two limits on the payload of its motion: "peak" where its torque-speed
/// envelopes stop the servos before their heat does, "heat" where the heat does, "" where either
/// is not known. (Which of them the task holds the payload to is `payload`'s "governs": the heat
/// only where the task checks its continuous limit.)
std::string lower_limit(const ThermalResult& r);

/// The task (with its payload) repeated from cold. Throws InputError when no servo gives
/// thermal data, when one of them lacks the electrical figures its heat needs, and as
/// robot_at_supply and PayloadProblem do.
ThermalResult thermal_analysis(const Robot& robot, const Task& task,
                               const TrajectorySamples& samples, const ActuatorCatalog& catalog,
                               const ThermalOptions& options);

}  // namespace armcap
