#include "armcap/report/result_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "armcap/core/number_text.hpp"

namespace armcap {

namespace {

using nlohmann::json;

json pose_json(const JointVector& q) {
  return vector_json(Eigen::VectorXd(q));
}

// The keys every method reports about where its limit binds. An RMS limit binds over the whole
// motion, so it has no instant and no pose.
void add_limiting_point(json& out, const PayloadProblem& p, int joint, std::size_t sample,
                        bool rms) {
  if (joint < 0) {
    out["limiting_joint"] = nullptr;
    out["limiting_time_s"] = nullptr;
    out["limiting_pose"] = nullptr;
    return;
  }
  const Eigen::Index k = static_cast<Eigen::Index>(sample);
  out["limiting_joint"] = joint + 1;
  out["limiting_joint_name"] = p.robot.joint(joint).name;
  out["limit_kind"] = rms ? "rms" : "peak";
  out["limiting_time_s"] = rms ? json(nullptr) : json(p.samples.t(k));
  out["limiting_pose"] = rms ? json(nullptr) : vector_json(p.samples.q.col(k));
}

json optimizer_json(const OptimizerReport& r) {
  return {{"algorithm", r.algorithm},
          {"evaluations", r.evaluations},
          {"tolerance", r.tolerance},
          {"stop_reason", r.stop_reason}};
}

json limit_json(const PayloadProblem& p, const PayloadLimit& l) {
  json out = {{"payload_kg", optional_number(l.payload_kg)}};
  add_limiting_point(out, p, l.joint, l.sample, l.rms);
  if (l.overload && l.joint >= 0) out["limit_kind"] = "overload";
  if (!l.reason.empty()) out["reason"] = l.reason;
  return out;
}

// The exact peak and continuous limits every method reports beside its own answer.
void add_limits(json& out, const PayloadProblem& p, const PayloadLimits& l) {
  out["peak"] = limit_json(p, l.peak);
  // The least payload the peak limit holds with: above 0 where a lighter one is beyond a limit.
  out["peak"]["least_kg"] = l.peak.least.kg;
  if (l.peak.least.joint >= 0) {
    out["peak"]["least_joint"] = l.peak.least.joint + 1;
    out["peak"]["least_time_s"] = l.peak.least.time;
  }
  out["continuous"] = limit_json(p, l.continuous);
  out["continuous"]["checked"] = l.continuous_checked;
  out["continuous"]["basis"] = l.continuous.thermal ? "thermal" : "rms_rating";
  if (l.overload_checked) out["overload"] = limit_json(p, l.overload);
  if (l.peak.joint >= 0)
    out["peak"]["governed_by"] = peak_at_current_limit(p, l.peak)          ? "current_limit"
                                 : p.limits.source(l.peak.joint) == "task" ? "task"
                                                                           : "envelope";
  out["governs"] = l.governing_name();
}

json stepping_json(const PayloadProblem& p, const SteppingResult& r, const PayloadLimits& l) {
  json out = {{"payload_kg", r.payload_kg},
              {"least_kg", r.least_kg},
              {"increment_kg", p.task.search.increment},
              {"steps", r.steps},
              {"reached_max", r.reached_max}};
  add_limiting_point(out, p, r.failure.joint, r.failure.sample, r.failure.rms);
  add_limits(out, p, l);
  return out;
}

}  // namespace

json payload_json(const PayloadProblem& p, const PaperPayload& r) {
  json out = stepping_json(p, r.search, r.limits);
  out["m_lim_kg"] = r.search.m_lim_kg;
  out["link_mass_kg"] = r.link_mass_kg;
  out["reading"] = r.reading == PaperReading::AsPrinted ? "as-printed" : "cumulative";
  out["reproduces"] =
      "seed 001 (Cardoso et al.), Listing 1 and Table 8: the payload lumped into the last link";
  return out;
}

json payload_json(const PayloadProblem& p, const IncrementPayload& r) {
  return stepping_json(p, r.search, r.limits);
}

json payload_json(const PayloadProblem& p, const ExactPayload& r) {
  json out = {{"payload_kg", optional_number(r.limit.payload_kg)}};
  add_limiting_point(out, p, r.limit.joint, r.limit.sample, r.limit.rms);
  if (r.limit.overload && r.limit.joint >= 0) out["limit_kind"] = "overload";
  if (!r.limit.bounded()) out["unbounded_reason"] = r.limit.reason;
  add_limits(out, p, r.limits);
  out["joints"] = utilization_json(p, r.joints);
  return out;
}

json payload_json(const PayloadProblem& p, const OptimizePayload& r) {
  json out = {{"payload_kg", r.motion.payload_kg},
              {"exact_payload_kg", optional_number(r.exact_payload_kg)},
              {"at_search_max", r.motion.at_bound},
              {"optimizer", optimizer_json(r.motion.optimizer)}};
  add_limiting_point(out, p, r.motion.at_bound ? -1 : r.motion.at.joint, r.motion.at.sample,
                     r.motion.at.rms);
  add_limits(out, p, r.limits);
  // A rated payload held still: where it binds, or null and the reason there is none.
  const auto rated_json = [&](const std::optional<RatedPayload>& held, const std::string& reason) {
    if (!held) return json{{"payload_kg", nullptr}, {"reason", reason}};
    json o = {{"payload_kg", optional_number(held->payload_kg)},
              {"pose", pose_json(held->pose)},
              {"limiting_joint", held->joint >= 0 ? json(held->joint + 1) : nullptr}};
    if (held->joint < 0) o["unbounded_reason"] = held->unbounded_reason;
    return o;
  };
  out["rated"] = rated_json(r.rated, r.rated_reason);
  out["rated"]["region"] = pose_region_name(r.region_kind);
  out["rated"]["region_lower"] = pose_json(r.region.lower);
  out["rated"]["region_upper"] = pose_json(r.region.upper);
  if (r.rated) {
    out["rated"]["global"] = optimizer_json(r.rated->global);
    out["rated"]["local"] = optimizer_json(r.rated->local);
    out["rated"]["grid"] = {{"points", r.rated->grid_points},
                            {"per_joint", r.rated->grid_per_joint},
                            {"payload_kg", optional_number(r.rated->grid_payload_kg)},
                            {"pose", pose_json(r.rated->grid_pose)}};
  }
  out["rated"]["peak"] = rated_json(r.rated_peak, r.rated_peak_reason);
  out["rated"]["continuous"] = rated_json(r.rated_continuous, r.rated_continuous_reason);
  out["rated"]["continuous"]["checked"] = p.limits.checks_rms();
  json sweep = json::array();
  for (const DurationPoint& d : r.sweep) {
    sweep.push_back({{"time_scale", d.time_scale},
                     {"duration_s", d.duration},
                     {"payload_kg", optional_number(d.payload_kg)}});
    if (!d.reason.empty()) sweep.back()["reason"] = d.reason;
  }
  out["duration"] = {{"sweep", sweep}, {"shortest", nullptr}};
  if (!r.shortest_reason.empty()) out["duration"]["shortest_reason"] = r.shortest_reason;
  if (r.shortest)
    out["duration"]["shortest"] = {
        {"payload_kg", r.target_kg},
        {"time_scale", r.shortest->time_scale},
        {"duration_s", r.shortest->duration},
        {"algorithm", "bisection on the time scale"},
        {"evaluations", r.shortest->evaluations},
        {"stop_reason", "bracket narrower than the tolerance"},
        {"tolerance",
         "relative " + fixed(r.shortest->tolerance * 1e9, 0) + "e-9 on the time scale"}};
  return out;
}

json utilization_json(const PayloadProblem& p, const std::vector<JointUtilization>& u) {
  json joints = json::array();
  for (const JointUtilization& j : u)
    joints.push_back(
        {{"joint", j.joint + 1},
         {"name", p.robot.joint(j.joint).name},
         {"limit_source", p.limits.source(j.joint)},
         {"checked", p.limits.checked(j.joint)},
         {"peak_torque_Nm", j.peak_torque},
         {"peak_torque_time_s", p.samples.t(static_cast<Eigen::Index>(j.peak_torque_sample))},
         {"peak_utilization", optional_number(j.peak_utilization)},
         {"peak_time_s", p.samples.t(static_cast<Eigen::Index>(j.peak_sample))},
         {"torque_at_peak_utilization_Nm", j.torque_at_peak_utilization},
         {"rms_torque_Nm", j.rms_torque},
         {"rms_utilization", optional_number(j.rms_utilization)},
         {"continuous_basis", j.thermal ? "thermal" : "rms_rating"},
         {"utilization", vector_json(j.utilization)}});
  return joints;
}

json sizing_json(const TaskSizing& s, const Robot& robot, const TrajectorySamples& samples) {
  json joints = json::array();
  for (int j = 0; j < robot.dof(); ++j) {
    const JointSizing& js = s.result.joints[static_cast<std::size_t>(j)];
    const JointRequirement& q = s.result.requirements.joints[static_cast<std::size_t>(j)];
    const Actuator& a = *js.chosen.actuator;
    json candidates = json::array();
    for (const ActuatorFit& c : js.candidates)
      candidates.push_back({{"actuator", c.actuator->name},
                            {"utilization", optional_number(c.utilization())},
                            {"feasible", c.feasible()}});
    const auto& own = s.given[static_cast<std::size_t>(j)];
    joints.push_back(
        {{"joint", j + 1},
         {"name", robot.joint(j).name},
         {"peak_torque_Nm", q.peak_torque},
         {"rms_torque_Nm", q.rms_torque},
         {"peak_speed_rad_s", q.peak_speed},
         {"peak_power_W", q.peak_power},
         {"actuator", a.name},
         {"actuator_mass_kg", a.mass ? json(*a.mass) : nullptr},
         {"utilization", js.chosen.utilization()},
         {"peak_utilization", js.chosen.peak_utilization},
         {"rms_utilization", js.chosen.rms_utilization},
         {"speed_utilization", js.chosen.speed_utilization},
         {"rms_checked", js.chosen.rms_checked},
         {"continuous",
          {{"basis", js.chosen.thermal ? "thermal" : "rms_rating"},
           {"steady_state_peak_C",
            js.chosen.steady_state_peak ? json(*js.chosen.steady_state_peak) : nullptr}}},
         {"motor_current_peak_A",
          js.chosen.motor_current_peak ? json(*js.chosen.motor_current_peak) : nullptr},
         {"motor_current_rms_A",
          js.chosen.motor_current_rms ? json(*js.chosen.motor_current_rms) : nullptr},
         {"peak_time_s", samples.t(static_cast<Eigen::Index>(js.chosen.peak_sample))},
         {"given_actuator", own ? json(own->actuator->name) : nullptr},
         {"given_utilization", own ? optional_number(own->utilization()) : json(nullptr)},
         {"given_peak_utilization", own ? optional_number(own->peak_utilization) : json(nullptr)},
         {"given_rms_utilization", own ? optional_number(own->rms_utilization) : json(nullptr)},
         {"given_speed_utilization", own ? optional_number(own->speed_utilization) : json(nullptr)},
         {"over_a_rating", js.chosen.over_a_rating()},
         {"given_over_a_rating", own ? json(own->over_a_rating()) : json(nullptr)},
         {"candidates", candidates}});
  }
  return {{"objective", sizing_objective_name(s.objective)},
          {"catalog", s.catalog_file},
          {"peak_factor", s.peak_factor},
          {"continuous_factor", s.continuous_factor},
          {"payload_kg", s.payload_kg},
          {"passes", s.result.passes},
          {"actuator_masses_added", s.result.actuator_masses_added},
          {"total_actuator_mass_kg", s.total_actuator_mass_kg},
          {"joints", joints}};
}

json workspace_json(const WorkspaceResult& ws) {
  json out = {{"poses", ws.poses},
              {"bounds", {{"min", vector_json(ws.min)}, {"max", vector_json(ws.max)}}},
              {"reach", ws.reach},
              {"horizontal_reach", ws.horizontal_reach},
              {"reach_from_axis", ws.reach_from_axis}};
  out["points"] = json::array();
  for (const auto& p : ws.points) out["points"].push_back(vector_json(p));
  return out;
}

json power_json(const PowerResult& r, const Robot& robot) {
  json joints = json::array();
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const JointPower& p = r.joints[j];
    joints.push_back({{"name", robot.joint(static_cast<int>(j)).name},
                      {"actuator", p.actuator},
                      {"voltage_V", p.model.voltage},
                      {"current_peak_A", p.current_peak},
                      {"current_rms_A", p.current_rms},
                      {"current_mean_A", p.current_mean},
                      {"motor_current_peak_A", p.motor_current_peak},
                      {"motor_current_rms_A", p.motor_current_rms},
                      {"mechanical_power_peak_W", p.mechanical_power_peak},
                      {"electrical_power_peak_W", p.electrical_power_peak},
                      {"braking_energy_J", p.braking_energy},
                      {"voltage_min_V", p.voltage_min},
                      {"stall_current_A", p.model.stall_current},
                      {"torque_constant_Nm_per_A", p.model.torque_constant},
                      {"resistance_ohm", p.model.resistance},
                      {"back_emf_constant_V_s_per_rad", p.model.back_emf_constant}});
  }
  const BusPower& b = r.bus;
  json segments = json::array();
  for (const SegmentPower& s : b.segments)
    segments.push_back({{"to_joint", s.to_joint + 1},
                        {"to_joint_name", robot.joint(s.to_joint).name},
                        {"current_peak_A", s.current_peak},
                        {"current_rms_A", s.current_rms},
                        {"rating_A", s.rating ? json(*s.rating) : nullptr},
                        {"over_rating", s.over_rating()},
                        {"all_stalled_A", s.all_stalled ? json(*s.all_stalled) : nullptr}});
  json supply = nullptr;
  if (r.supply)
    supply = {
        {"voltage_V", r.supply->voltage},
        {"current_limit_A", r.supply->current_limit ? json(*r.supply->current_limit) : nullptr},
        {"capacity_C", r.supply->capacity ? json(*r.supply->capacity) : nullptr},
        {"regeneration", r.supply->regeneration},
        {"output_resistance_ohm", r.supply->output_resistance}};
  return {{"supply", supply},
          {"cycle_s", r.cycle},
          {"warnings", r.warnings},
          {"joints", joints},
          {"bus",
           {{"current_peak_A", b.current_peak},
            {"current_rms_A", b.current_rms},
            {"current_mean_A", b.current_mean},
            {"peak_time_s", b.peak_time},
            {"energy_J", b.energy},
            {"energy_Wh", b.energy / 3600.0},
            {"all_stalled_A", b.all_stalled},
            {"all_stalled_wired_A", b.all_stalled_wired ? json(*b.all_stalled_wired) : nullptr},
            {"within_limit", b.within_limit ? json(*b.within_limit) : nullptr},
            {"runtime_h", b.runtime_h ? json(*b.runtime_h) : nullptr},
            {"runtime_cycles", b.runtime_cycles ? json(*b.runtime_cycles) : nullptr},
            {"segments", segments}}}};
}

json thermal_json(const ThermalResult& r, const Robot& robot) {
  json joints = json::array();
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const JointThermal& t = r.joints[j];
    json entry = {{"name", robot.joint(static_cast<int>(j)).name}, {"actuator", t.actuator}};
    const bool known = t.network.has_value();
    entry["modelled"] = known;
    // Past the limit in a runaway the model's temperatures mean nothing (runaway_reason).
    const std::string runaway = runaway_reason(t);
    const bool meaningful = known && runaway.empty();
    entry["temperature_peak_C"] = meaningful ? json(t.peak) : nullptr;
    if (!runaway.empty()) entry["temperature_peak_reason"] = runaway;
    entry["steady_state_peak_C"] =
        known && t.steady_state_peak ? json(*t.steady_state_peak) : nullptr;
    entry["runaway"] = known && !t.steady_state_peak;
    entry["time_to_limit_s"] = known && t.time_to_limit ? json(*t.time_to_limit) : nullptr;
    entry["limit_C"] = known ? json(t.network->limit) : nullptr;
    entry["end_winding_C"] = meaningful ? json(t.end_winding) : nullptr;
    entry["end_housing_C"] = meaningful ? json(t.end_housing) : nullptr;
    entry["heat_mean_W"] = known ? json(t.heat_mean) : nullptr;
    entry["estimated"] = known && t.network->estimated;
    joints.push_back(entry);
  }
  return {{"ambient_C", r.ambient},
          {"cycle_s", r.cycle},
          {"cycles", r.cycles},
          {"duration_s", r.duration},
          {"payload_kg", r.payload},
          {"joints", joints},
          {"thermal_payload_kg", r.thermal_payload ? json(*r.thermal_payload) : nullptr},
          {"peak_payload_kg", r.peak_payload ? json(*r.peak_payload) : nullptr},
          {"lower_limit", lower_limit(r).empty() ? json(nullptr) : json(lower_limit(r))},
          {"over_limit_unloaded", r.over_limit_unloaded},
          {"warnings", r.warnings}};
}

json thermal_fit_json(const ThermalFit& fit) {
  const auto parameters = [](const ThermalNetwork& n) {
    return json{{"r_winding_housing", n.r_winding_housing},
                {"r_housing_ambient", n.r_housing_ambient},
                {"tau_winding", n.tau_winding},
                {"tau_housing", n.tau_housing}};
  };
  return {{"thermal", parameters(fit.network)},
          {"uncertainty", parameters(fit.uncertainty)},
          {"uncertainty_sigmas", kThermalFitSigmas},
          {"ambient_C", fit.ambient},
          {"ambient_uncertainty_C", fit.ambient_uncertainty},
          {"rms_residual_C", fit.rms_residual},
          {"rows", fit.rows},
          {"fitted_rows", fit.fitted_rows}};
}

json timing_summary_json(const TimeOptimalTiming& r, const Robot& robot) {
  json segments = json::array();
  for (std::size_t i = 0; i < r.motion.durations.size(); ++i) {
    const int j = r.segment_limiting_joint[i];
    segments.push_back({{"duration_s", r.motion.durations[i]},
                        {"uniform_duration_s", r.uniform_segment_durations[i]},
                        {"limiting_joint", j >= 0 ? json(j + 1) : json()},
                        {"limiting_joint_name", j >= 0 ? json(robot.joint(j).name) : json()},
                        {"hold", j < 0}});
  }
  return {{"duration_s", r.duration},
          {"uniform_duration_s", r.uniform_duration},
          {"uniform_time_scale", r.uniform_time_scale},
          {"ratio", r.duration / r.uniform_duration},
          {"segments", segments},
          {"max_utilization", r.max.utilization},
          {"max_utilization_at",
           {{"joint", r.max.joint + 1},
            {"limit", timing_limit_name(r.max.limit)},
            {"t_s", r.motion.t(static_cast<Eigen::Index>(r.max_sample))}}},
          {"grid_points", r.grid_points},
          {"samples", r.motion.t.size()},
          {"active_share", r.active_share},
          {"iterations", r.iterations},
          {"envelope_gap", r.envelope_gap},
          {"kinematic", r.kinematic}};
}

json timing_json(const TimeOptimalTiming& r, const Robot& robot) {
  json joint = json::array(), limit = json::array(), utilization = json::array();
  for (const ActiveLimit& a : r.active) {
    joint.push_back(a.joint + 1);
    limit.push_back(timing_limit_name(a.limit));
    utilization.push_back(a.utilization);
  }
  json out = timing_summary_json(r, robot);
  out["t"] = vector_json(r.motion.t);
  out["s"] = vector_json(r.s);
  out["q"] = matrix_json(r.motion.q.transpose());
  out["qd"] = matrix_json(r.motion.qd.transpose());
  out["qdd"] = matrix_json(r.motion.qdd.transpose());
  out["active"] = {{"joint", joint}, {"limit", limit}, {"utilization", utilization}};
  return out;
}

json design_json(const DesignResult& r, const SweepSpec& spec) {
  const auto optional = [](const std::optional<double>& v) { return v ? json(*v) : json(); };
  json design = {{"actuators", r.actuators},
                 {"time_scale", r.time_scale},
                 {"payload_kg", r.design_payload_kg}};
  if (!spec.links.empty()) {
    json links = json::object();
    for (std::size_t a = 0; a < spec.links.size(); ++a)
      links[spec.links[a].joint] = r.link_factors[a];
    design["links"] = links;
  }
  json out = {{"index", r.index},
              {"design", design},
              {"duration_s", r.duration},
              {"payload_kg", optional(r.payload_kg)},
              {"continuous_payload_kg", optional(r.continuous_payload_kg)},
              {"actuator_mass_kg", optional(r.actuator_mass_kg)},
              {"cost", optional(r.cost)},
              {"feasible", r.feasible},
              {"utilization", r.utilization}};
  if (!r.reason.empty()) out["reason"] = r.reason;
  return out;
}

}  // namespace armcap
