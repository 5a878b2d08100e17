#pragma once
// Every analysis result as JSON, in one place: the payload methods, the sizing and the design
// report write their keys here (docs/commands.md), SI units and radians throughout.

#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "armcap/capacity/fastest_motion.hpp"
#include "armcap/capacity/payload_methods.hpp"
#include "armcap/io/json_values.hpp"
#include "armcap/kinematics/workspace.hpp"
#include "armcap/sizing/power.hpp"
#include "armcap/sizing/sizing_report.hpp"
#include "armcap/sizing/sweep.hpp"
#include "armcap/sizing/thermal.hpp"
#include "armcap/sizing/thermal_fit.hpp"

namespace armcap {

nlohmann::json payload_json(const PayloadProblem& p, const PaperPayload& r);
nlohmann::json payload_json(const PayloadProblem& p, const IncrementPayload& r);
/// With each joint's utilization curve (`joints`); the sample times are the problem's.
nlohmann::json payload_json(const PayloadProblem& p, const ExactPayload& r);
nlohmann::json payload_json(const PayloadProblem& p, const OptimizePayload& r);

/// `joints` of a payload result: each joint's limit source, peak torque and utilization curve.
nlohmann::json utilization_json(const PayloadProblem& p, const std::vector<JointUtilization>& u);

/// The sizing's `joints` (the contract's keys) and its settings.
nlohmann::json sizing_json(const TaskSizing& s, const Robot& robot,
                           const TrajectorySamples& samples);

/// The time-optimal timing: `duration_s`, `uniform_duration_s`, `segments`, `max_utilization` and
/// the re-timed motion `t`, `q`, `qd`, `qdd` (the contract's keys), with each sample's active
/// limit and how the envelope was linearized.
nlohmann::json timing_json(const TimeOptimalTiming& r, const Robot& robot);
/// The same without the per-sample arrays (t, s, q, qd, qdd, active).
nlohmann::json timing_summary_json(const TimeOptimalTiming& r, const Robot& robot);

/// One design of a sweep, a line of its JSONL output: `index`, `design: {actuators, time_scale,
/// payload_kg, links}` (links: the spec's link factors, when it has link axes), `duration_s`,
/// `payload_kg`, `continuous_payload_kg`, `actuator_mass_kg`, `cost`, `feasible`, `utilization`
/// (null where there is no answer, with `reason`).
nlohmann::json design_json(const DesignResult& r, const SweepSpec& spec);

/// The power analysis: `supply`, `joints` and `bus` (the contract's keys, A, W, J, h).
nlohmann::json power_json(const PowerResult& r, const Robot& robot);

/// The heat analysis: `ambient_C`, `cycle_s`, `cycles`, `duration_s`, `joints` (the contract's
/// `temperature_peak_C`, `steady_state_peak_C`, `time_to_limit_s` (null: never), `limit_C`; null
/// for a servo without thermal data) and `thermal_payload_kg`.
nlohmann::json thermal_json(const ThermalResult& r, const Robot& robot);
/// A fitted network: `thermal` and `uncertainty` {r_winding_housing, r_housing_ambient,
/// tau_winding, tau_housing} in SI numbers, and the fit's ambient, residual and rows.
nlohmann::json thermal_fit_json(const ThermalFit& fit);

/// The sampled workspace: `poses`, `bounds` {min, max}, `reach`, `horizontal_reach` (m) and the
/// kept `points`.
nlohmann::json workspace_json(const WorkspaceResult& ws);

}  // namespace armcap
