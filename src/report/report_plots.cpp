// The report's plots, rendered from the Report struct.

#include <cmath>

#include "armcap/core/number_text.hpp"
#include "armcap/report/plots.hpp"
#include "armcap/report/report.hpp"
#include "armcap/sizing/requirements.hpp"

namespace armcap {

namespace {

std::vector<double> row_of(const Eigen::MatrixXd& m, int j) {
  const Eigen::VectorXd r = m.row(j).transpose();
  return {r.data(), r.data() + r.size()};
}

}  // namespace

std::map<std::string, std::string> report_plots(const Report& r) {
  const PayloadProblem& p = *r.problem;
  const std::vector<double> t(p.samples.t.data(), p.samples.t.data() + p.samples.t.size());
  const double peak_factor = p.task.peak_factor;
  std::vector<ChartPanel> torques, points;
  for (int j = 0; j < p.robot.dof(); ++j) {
    const std::string name = std::to_string(j + 1) + " " + p.robot.joint(j).name;
    const std::vector<double> tau = row_of(r.requirements.torque, j);
    const std::vector<double> lim = row_of(r.peak_limit, j);
    std::vector<double> neg(lim.size());
    for (std::size_t k = 0; k < lim.size(); ++k) neg[k] = -lim[k];
    // The RMS, a magnitude, on both sides as the limits are, beside the continuous rating it
    // heats against.
    const double rms = r.requirements.joints[static_cast<std::size_t>(j)].rms_torque;
    ChartPanel panel_t{
        "joint " + name,
        "time (s)",
        "torque (N·m)",
        {{t, tau, "torque", "#1f77b4", false, false},
         {t, lim, "limit (" + p.limits.source(j) + ")", "#d62728", true, false},
         {t, neg, "", "#d62728", true, false},
         {{t.front(), t.back()}, {rms, rms}, "±RMS over the cycle", "#9467bd", true, false},
         {{t.front(), t.back()}, {-rms, -rms}, "", "#9467bd", true, false}}};
    // A servo judged by its heat has no rating its RMS is held to: the heat is not the RMS's.
    const auto& servo = p.robot.joint(j).actuator;
    if (p.limits.has_rating(j) && !(servo && servo->thermal)) {
      const double rating = p.limits.rms(j);
      panel_t.series.push_back({{t.front(), t.back()},
                                {rating, rating},
                                "continuous rating",
                                "#ff7f0e",
                                false,
                                false,
                                true});
      panel_t.series.push_back(
          {{t.front(), t.back()}, {-rating, -rating}, "", "#ff7f0e", false, false, true});
    }
    torques.push_back(panel_t);
    std::vector<double> speed = row_of(p.samples.qd, j);
    for (auto& v : speed) v = std::abs(v);
    const auto magnitudes = [](const Eigen::VectorXd& torque) {
      std::vector<double> out(torque.data(), torque.data() + torque.size());
      for (auto& v : out) v = std::abs(v);
      return out;
    };
    ChartPanel panel{"joint " + name, "speed |q̇| (rad/s)", "torque |τ| (N·m)", {}};
    const Actuator* chosen =
        r.sizing.value
            ? r.sizing.value->result.joints[static_cast<std::size_t>(j)].chosen.actuator.get()
            : nullptr;
    const Actuator* given = servo ? &*servo : nullptr;
    // Each servo's operating points are its own torques (its armature and gearbox friction on
    // the motion), as the sizing judges it: a candidate's differ from the robot's own servo's.
    panel.series.push_back({speed, magnitudes(r.requirements.torque.row(j).transpose()),
                            given ? "given: operating points" : "operating points", "#1f77b4",
                            false, true});
    if (chosen && (!given || chosen->name != given->name))
      panel.series.push_back(
          {speed, magnitudes(servo_torques(*chosen, j, p.samples, r.requirements).torque),
           "chosen: operating points", "#2ca02c", false, true});
    for (const auto& [key, a, color] :
         {std::tuple{"chosen", chosen, "#2ca02c"}, std::tuple{"given", given, "#7f7f7f"}}) {
      if (!a) continue;
      std::vector<double> envelope_speed, envelope_torque;
      for (const TorqueSpeedPoint& e : a->envelope()) {
        envelope_speed.push_back(e.speed);
        envelope_torque.push_back(e.torque / peak_factor);
      }
      panel.series.push_back({envelope_speed, envelope_torque, std::string(key) + ": " + a->name,
                              color, std::string(key) == "given", false});
      // What it may deliver continuously, after the continuous factor, up to its no-load speed;
      // a servo judged by its heat has no such torque.
      if (a->thermal) continue;
      const double continuous = a->continuous_torque() / p.task.continuous_factor;
      panel.series.push_back({{0.0, a->no_load_speed},
                              {continuous, continuous},
                              std::string(key) + ": continuous",
                              color,
                              false,
                              false,
                              true});
    }
    points.push_back(panel);
  }
  std::map<std::string, std::string> out;
  const std::string robot = p.robot.name();
  const std::string carrying = robot + " with " + fixed(p.task.payload.body.mass, 4) + " kg";
  out["torques.svg"] = charts_svg(carrying + ": joint torques along the task", torques);
  out["operating_points.svg"] = charts_svg(carrying + ": operating points, envelopes", points);
  ChartPanel duration{"payload limit (exact method)", "move duration (s)", "payload (kg)", {}};
  if (r.optimize.value) {
    const OptimizePayload& opt = *r.optimize.value;
    ChartSeries s{{}, {}, "payload limit", "#1f77b4", false, false};
    for (const DurationPoint& d : opt.sweep)
      if (std::isfinite(d.payload_kg)) {
        s.x.push_back(d.duration);
        s.y.push_back(d.payload_kg);
      }
    duration.series.push_back(s);
    if (opt.rated && std::isfinite(opt.rated->payload_kg))
      duration.series.push_back({{s.x.empty() ? 0.0 : s.x.front(), s.x.empty() ? 1.0 : s.x.back()},
                                 {opt.rated->payload_kg, opt.rated->payload_kg},
                                 "rated (static)",
                                 "#7f7f7f",
                                 true,
                                 false});
  }
  out["payload_duration.svg"] = charts_svg(robot + ": payload against move duration", {duration});
  if (!r.cycle_times.empty()) {
    ChartPanel cycle{"minimum cycle time", "payload (kg)", "cycle time (s)", {}};
    ChartSeries fastest{{}, {}, "fastest timing", "#1f77b4", false, false};
    ChartSeries uniform{{}, {}, "best uniform scaling", "#ff7f0e", true, false};
    for (const CycleTimePoint& c : r.cycle_times)
      if (c.reason.empty()) {
        fastest.x.push_back(c.payload_kg);
        fastest.y.push_back(c.optimal_cycle);
        uniform.x.push_back(c.payload_kg);
        uniform.y.push_back(c.uniform_cycle);
      }
    cycle.series = {fastest, uniform};
    out["cycle_time.svg"] = charts_svg(robot + ": minimum cycle time against payload", {cycle});
  }
  if (r.thermal.value)
    out["winding_temperature.svg"] = thermal_svg(
        *r.thermal.value, p.robot, carrying + ": winding temperatures, the task repeated");
  if (r.power.value) {
    const PowerResult& w = *r.power.value;
    const std::vector<double> pt(w.t.data(), w.t.data() + w.t.size());
    const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"};
    ChartPanel bus{"supply current", "time (s)", "current (A)", {}};
    const Eigen::VectorXd total = w.bus_current;
    bus.series.push_back({pt, std::vector<double>(total.data(), total.data() + total.size()),
                          "total", "#000000", false, false});
    for (int j = 0; j < p.robot.dof(); ++j)
      bus.series.push_back({pt, row_of(w.current, j),
                            std::to_string(j + 1) + " " + p.robot.joint(j).name, colors[j % 6],
                            false, false});
    if (w.supply && w.supply->current_limit)
      bus.series.push_back({{pt.front(), pt.back()},
                            {*w.supply->current_limit, *w.supply->current_limit},
                            "supply limit",
                            "#d62728",
                            true,
                            false});
    out["bus_current.svg"] = charts_svg(robot + ": current drawn from the supply", {bus});
  }
  out["workspace.svg"] = workspace_projections_svg(r.workspace, robot + ": workspace", r.tool_path);
  return out;
}

}  // namespace armcap
