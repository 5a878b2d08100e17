// Rendering the design report: Markdown and SVG plots, from the report's JSON alone, so what a
// person reads is what a script reads.

#include <cmath>
#include <sstream>

#include "args.hpp"
#include "armcap/report/plots.hpp"
#include "report.hpp"

namespace armcap::cli {

namespace {

using Json = nlohmann::json;

std::string num(const Json& v, int digits, const std::string& unit = "") {
  if (!v.is_number()) return "—";
  return fixed(v.get<double>(), digits) + (unit.empty() ? "" : " " + unit);
}

std::string percent(const Json& v) {
  return v.is_number() ? fixed(v.get<double>() * 100.0, 1) + " %" : "—";
}

std::string text(const Json& v) {
  return v.is_string() ? v.get<std::string>() : "—";
}

// A Markdown table; cells must not hold '|'.
struct MarkdownTable {
  std::ostringstream out;
  explicit MarkdownTable(const std::vector<std::string>& header) {
    row(header);
    out << '|';
    for (std::size_t i = 0; i < header.size(); ++i) out << " --- |";
    out << '\n';
  }
  void row(const std::vector<std::string>& cells) {
    out << '|';
    for (const auto& c : cells) out << ' ' << c << " |";
    out << '\n';
  }
};

std::vector<double> row_of(const Json& matrix, std::size_t j) {
  return matrix[j].get<std::vector<double>>();
}

void robot_section(std::ostringstream& md, const Json& robot) {
  md << "## Robot\n\n"
     << text(robot["name"]) << ", " << text(robot["convention"])
     << " Denavit-Hartenberg parameters; link masses "
     << (robot["link_masses_include_actuators"].get<bool>() ? "include" : "exclude")
     << " the actuators.\n\n";
  MarkdownTable t({"joint", "type", "a", "α", "d", "offset", "range", "link mass", "actuator"});
  // The robot file's own form (SI, radians), shown in degrees for the revolute joints.
  constexpr double kDeg = 180.0 / kPi;
  std::size_t number = 0;
  for (const Json& j : robot["joints"]) {
    const bool revolute = j["type"] == "revolute";
    const auto joint_value = [&](const Json& v) {
      return revolute ? fixed(v.get<double>() * kDeg, 1) + "°" : fixed(v.get<double>(), 4) + " m";
    };
    const Json& dh = j["dh"];
    const Json& range = j["limits"]["position"];
    const Json& actuator = j.contains("actuator") ? j["actuator"] : Json();
    t.row({std::to_string(++number) + " " + text(j["name"]), text(j["type"]), num(dh["a"], 4, "m"),
           fixed(dh["alpha"].get<double>() * kDeg, 1) + "°", num(dh["d"], 4, "m"),
           joint_value(dh["offset"]), joint_value(range[0]) + " to " + joint_value(range[1]),
           num(j["link"]["mass"], 5, "kg"),
           actuator.is_object() ? text(actuator["name"]) : text(actuator)});
  }
  md << t.out.str() << '\n';
}

void task_section(std::ostringstream& md, const Json& task) {
  md << "## Task\n\n**" << text(task["name"]) << "**: " << task["waypoints"].get<int>()
     << " waypoints, " << num(task["duration_s"], 3, "s") << ", " << task["samples"].get<int>()
     << " samples; payload " << num(task["payload_kg"], 4, "kg") << "; safety factors "
     << num(task["peak_factor"], 2) << " (peak) and " << num(task["continuous_factor"], 2)
     << " (continuous).\n\n"
     << text(task["source"]) << "\n\n";
}

void sizing_section(std::ostringstream& md, const Json& sizing) {
  md << "## Requirements and actuators\n\n";
  if (sizing.contains("error")) {
    md << "No actuator selection: " << text(sizing["error"]) << "\n\n";
    return;
  }
  md << "Chosen from `" << text(sizing["catalog"]) << "` for the least "
     << text(sizing["objective"]) << "; utilisation is the largest of the peak torque against "
     << "the torque-speed envelope, the RMS torque against the continuous rating and the peak "
     << "speed against the no-load speed, after the safety factors. ";
  md << (sizing["actuator_masses_added"].get<bool>()
             ? "The chosen actuators' masses ride on the links (" +
                   std::to_string(sizing["passes"].get<int>()) + " wrist-to-base passes).\n\n"
             : "The link masses already include the actuators.\n\n");
  MarkdownTable t({"joint", "peak torque", "RMS torque", "peak speed", "peak power", "chosen",
                   "utilisation", "robot's actuator", "its utilisation"});
  for (const Json& j : sizing["joints"])
    t.row({std::to_string(j["joint"].get<int>()) + " " + text(j["name"]),
           num(j["peak_torque_Nm"], 4, "N·m"), num(j["rms_torque_Nm"], 4, "N·m"),
           num(j["peak_speed_rad_s"], 3, "rad/s"), num(j["peak_power_W"], 3, "W"),
           text(j["actuator"]), percent(j["utilization"]), text(j["given_actuator"]),
           percent(j["given_utilization"])});
  md << t.out.str() << "\nActuators chosen: " << num(sizing["total_actuator_mass_kg"], 4, "kg")
     << " in all.\n\n";
}

void payload_section(std::ostringstream& md, const Json& payload) {
  md << "## Payload limit\n\n";
  MarkdownTable t({"method", "payload", "limiting joint", "at t", "note"});
  for (const char* name : {"exact", "increment", "paper", "optimize"}) {
    const Json& m = payload[name];
    if (m.contains("error")) {
      t.row({name, "—", "—", "—", text(m["error"])});
      continue;
    }
    std::string note;
    if (m.contains("m_lim_kg"))
      note = "m_lim = " + num(m["m_lim_kg"], 4, "kg") +
             " (the paper's link 4 + payload), reading " + text(m["reading"]);
    if (m.contains("steps"))
      note += (note.empty() ? "" : "; ") + std::to_string(m["steps"].get<int>()) + " steps";
    if (m.contains("optimizer"))
      note = text(m["optimizer"]["algorithm"]) + ", " +
             std::to_string(m["optimizer"]["evaluations"].get<int>()) + " evaluations, " +
             text(m["optimizer"]["stop_reason"]);
    t.row({name, num(m["payload_kg"], 4, "kg"),
           m["limiting_joint"].is_number() ? std::to_string(m["limiting_joint"].get<int>()) : "—",
           num(m["limiting_time_s"], 4, "s"), note});
  }
  md << t.out.str() << '\n';
  const Json& opt = payload["optimize"];
  if (!opt.contains("error")) {
    const Json& rated = opt["rated"];
    md << "Rated payload, held still anywhere in the box of poses the task spans: "
       << num(rated["payload_kg"], 4, "kg") << " (" << text(rated["global"]["algorithm"])
       << " then " << text(rated["local"]["algorithm"]) << "; a grid of "
       << rated["grid"]["points"].get<long long>() << " poses gives "
       << num(rated["grid"]["payload_kg"], 4, "kg") << ").\n\n";
    MarkdownTable d({"time scale", "duration", "payload"});
    for (const Json& s : opt["duration"]["sweep"])
      d.row({num(s["time_scale"], 3), num(s["duration_s"], 3, "s"),
             s["payload_kg"].is_number() ? num(s["payload_kg"], 4, "kg") : "cannot hold zero"});
    md << "The limit against the move's duration (the task's timing stretched):\n\n"
       << d.out.str() << '\n';
    if (opt["duration"]["shortest"].is_object())
      md << "The shortest duration that still carries the task's "
         << num(opt["duration"]["shortest"]["payload_kg"], 4, "kg") << ": "
         << num(opt["duration"]["shortest"]["duration_s"], 3, "s") << ".\n\n";
  }
}

}  // namespace

std::string report_markdown(const Json& report) {
  std::ostringstream md;
  md << "# Design report: " << text(report["robot"]["name"]) << "\n\n"
     << "What the arm needs and can carry along the task \"" << text(report["task"]["name"])
     << "\". SI units; angles in degrees. Generated by `armcap report` from report.json, which "
        "holds every number below.\n\n";
  robot_section(md, report["robot"]);
  task_section(md, report["task"]);
  sizing_section(md, report["sizing"]);
  md << "![Joint torques along the task, with the limits](torques.svg)\n\n"
     << "![Operating points against the torque-speed envelopes](operating_points.svg)\n\n";
  payload_section(md, report["payload"]);
  md << "![Payload limit against the move's duration](payload_duration.svg)\n\n";
  const Json& ws = report["workspace"];
  md << "## Workspace\n\n"
     << ws["poses"].get<long long>() << " poses, " << text(ws["sampling"]) << ": reach "
     << num(ws["reach_m"], 4, "m") << ", horizontal reach " << num(ws["horizontal_reach_m"], 4, "m")
     << "; the task's tool path in red.\n\n![Workspace projections with the task's "
        "path](workspace.svg)\n";
  return md.str();
}

std::map<std::string, std::string> report_plots(const Report& report) {
  const Json& r = report.json;
  const Json& series = r["series"];
  const std::vector<double> t = series["t_s"].get<std::vector<double>>();
  const Json& joints = r["robot"]["joints"];
  const double peak_factor = r["task"]["peak_factor"].get<double>();
  std::vector<ChartPanel> torques, points;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const std::string name = std::to_string(j + 1) + " " + joints[j]["name"].get<std::string>();
    const std::vector<double> tau = row_of(series["torque_Nm"], j);
    const std::vector<double> lim = row_of(series["limit_Nm"], j);
    std::vector<double> neg(lim.size());
    for (std::size_t k = 0; k < lim.size(); ++k) neg[k] = -lim[k];
    const std::string source = series["limit_source"][j].get<std::string>();
    torques.push_back({"joint " + name,
                       "t (s)",
                       "τ (N·m)",
                       {{t, tau, "torque", "#1f77b4", false, false},
                        {t, lim, "limit (" + source + ")", "#d62728", true, false},
                        {t, neg, "", "#d62728", true, false}}});
    std::vector<double> speed = row_of(series["qd"], j), abs_tau = tau;
    for (auto& v : speed) v = std::abs(v);
    for (auto& v : abs_tau) v = std::abs(v);
    ChartPanel panel{"joint " + name,
                     "|q̇| (rad/s)",
                     "|τ| (N·m)",
                     {{speed, abs_tau, "operating points", "#1f77b4", false, true}}};
    const Json& env = r["envelopes"][j];
    for (const auto& [key, color] :
         {std::pair{"chosen", "#2ca02c"}, std::pair{"given", "#7f7f7f"}}) {
      if (!env[key].is_object()) continue;
      std::vector<double> torque = env[key]["torque_Nm"].get<std::vector<double>>();
      for (auto& v : torque) v /= peak_factor;
      panel.series.push_back({env[key]["speed_rad_s"].get<std::vector<double>>(), torque,
                              std::string(key) + ": " + env[key]["actuator"].get<std::string>(),
                              color, std::string(key) == "given", false});
    }
    points.push_back(panel);
  }
  std::map<std::string, std::string> out;
  const std::string robot = r["robot"]["name"].get<std::string>();
  out["torques.svg"] = charts_svg(robot + ": joint torques along the task", torques);
  out["operating_points.svg"] =
      charts_svg(robot + ": operating points against the envelopes", points);
  ChartPanel duration{"payload limit (exact method)", "move duration (s)", "payload (kg)", {}};
  const Json& opt = r["payload"]["optimize"];
  if (!opt.contains("error")) {
    ChartSeries s{{}, {}, "payload limit", "#1f77b4", false, false};
    for (const Json& p : opt["duration"]["sweep"])
      if (p["payload_kg"].is_number()) {
        s.x.push_back(p["duration_s"].get<double>());
        s.y.push_back(p["payload_kg"].get<double>());
      }
    duration.series.push_back(s);
    ChartSeries rated{
        {s.x.empty() ? 0.0 : s.x.front(), s.x.empty() ? 1.0 : s.x.back()},
        {opt["rated"]["payload_kg"].get<double>(), opt["rated"]["payload_kg"].get<double>()},
        "rated (static)",
        "#7f7f7f",
        true,
        false};
    duration.series.push_back(rated);
  }
  out["payload_duration.svg"] = charts_svg(robot + ": payload against move duration", {duration});
  out["workspace.svg"] =
      workspace_projections_svg(report.workspace, robot + ": workspace", report.tool_path);
  return out;
}

}  // namespace armcap::cli
