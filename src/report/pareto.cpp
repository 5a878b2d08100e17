// The fronts of a sweep's designs.

#include "armcap/report/pareto.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/core/units.hpp"
#include "armcap/io/sweep_file.hpp"
#include "armcap/report/plots.hpp"
#include "armcap/sizing/sweep.hpp"

namespace armcap {

namespace {

double objective_of(const ParetoObjective& o, const nlohmann::json& design) {
  return design.contains(o.key) && design[o.key].is_number()
             ? design[o.key].get<double>()
             : std::numeric_limits<double>::quiet_NaN();
}

std::string trimmed(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// A number of the axis, in SI: plain, or with a unit of the axis's dimension (a payload's mass).
double axis_number(const std::string& axis, const std::string& text, const std::string& filter) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec == std::errc{} && end == text.data() + text.size() && std::isfinite(v)) return v;
  if (axis != "payload")
    throw ArgumentError("where", quoted_value(filter) + ": " + axis +
                                     " takes a plain number, got " + quoted_value(text));
  try {
    return parse_quantity_text(text, {Dimension::Mass}).si_value;
  } catch (const std::invalid_argument& e) {
    throw ArgumentError("where", quoted_value(filter) + ": " + e.what());
  }
}

bool close(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::max(std::abs(a), std::abs(b)));
}

// An axis's name as filters and groups give it.
void check_axis(const std::string& axis, const char* argument, const std::string& filter) {
  const bool known = axis == "time_scale" || axis == "payload" ||
                     (axis.rfind("links.", 0) == 0 && axis.size() > 6) ||
                     (axis.rfind("actuators.", 0) == 0 && axis.size() > 10);
  if (!known)
    throw ArgumentError(argument, quoted_value(filter) +
                                      " names no axis: time_scale, payload, links.JOINT "
                                      "or actuators.N (joint N from 1)");
}

}  // namespace

std::vector<ParetoObjective> parse_pareto_objectives(const std::string& text) {
  const std::vector<ParetoObjective> known = {
      {"payload", "payload_kg", true, "payload limit (kg)"},
      {"continuous", "continuous_payload_kg", true, "continuous payload limit (kg)"},
      {"mass", "actuator_mass_kg", false, "servo mass (g)", 1000.0},
      {"cost", "cost", false, "cost"},
      {"duration", "duration_s", false, "motion duration (s)"}};
  std::vector<ParetoObjective> out;
  std::stringstream in(text);
  for (std::string name; std::getline(in, name, ',');) {
    const auto it = std::find_if(known.begin(), known.end(),
                                 [&](const ParetoObjective& o) { return o.name == name; });
    if (it == known.end())
      throw ArgumentError("objectives", quoted_value(name) +
                                            " is not one of payload, continuous, mass, cost, "
                                            "duration");
    out.push_back(*it);
  }
  if (out.size() < 2) throw ArgumentError("objectives", "needs two objectives or more");
  return out;
}

const nlohmann::json* DesignFilter::value(const nlohmann::json& design, const std::string& axis) {
  const nlohmann::json& d = design["design"];
  if (axis == "time_scale" || axis == "payload") {
    const char* key = axis == "payload" ? "payload_kg" : "time_scale";
    return d.contains(key) ? &d[key] : nullptr;
  }
  if (axis.rfind("links.", 0) == 0) {
    const std::string joint = axis.substr(6);
    return d.contains("links") && d["links"].contains(joint) ? &d["links"][joint] : nullptr;
  }
  // actuators.N, joint N from 1.
  std::size_t n = 0;
  const std::string number = axis.substr(10);
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), n);
  if (ec != std::errc{} || end != number.data() + number.size() || n == 0) return nullptr;
  return d.contains("actuators") && n <= d["actuators"].size() ? &d["actuators"][n - 1] : nullptr;
}

bool DesignFilter::keeps(const nlohmann::json& design) const {
  const nlohmann::json* v = value(design, axis);
  if (!v) return false;
  if (!name.empty()) return v->is_string() && v->get<std::string>() == name;
  if (!v->is_number()) return false;
  const double x = v->get<double>();
  return (x >= *low || close(x, *low)) && (x <= *high || close(x, *high));
}

std::string axis_value_text(const std::string& axis, const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (!value.is_number()) return value.dump();
  const double v = value.get<double>();
  if (axis == "payload") return fixed(v, 4) + " kg";
  if (axis.rfind("links.", 0) == 0) return "×" + fixed(v, 2);
  return fixed(v, 3);
}

std::vector<DesignFilter> parse_design_filters(const std::string& text) {
  std::vector<DesignFilter> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    DesignFilter f;
    f.text = trimmed(item);
    const std::size_t eq = f.text.find('=');
    if (eq == std::string::npos)
      throw ArgumentError("where", quoted_value(f.text) +
                                       " is not AXIS=VALUE or AXIS=LOW..HIGH (time_scale=1, "
                                       "payload=50g..150g, links.shoulder=1, actuators.2=AX-12A)");
    f.axis = trimmed(f.text.substr(0, eq));
    const std::string value = trimmed(f.text.substr(eq + 1));
    check_axis(f.axis, "where", f.text);
    if (f.axis.rfind("actuators.", 0) == 0) {
      if (value.empty()) throw ArgumentError("where", quoted_value(f.text) + ": no actuator named");
      f.name = value;
    } else {
      const std::size_t dots = value.find("..");
      f.low = axis_number(f.axis, trimmed(value.substr(0, dots)), f.text);
      f.high = dots == std::string::npos
                   ? f.low
                   : axis_number(f.axis, trimmed(value.substr(dots + 2)), f.text);
      if (*f.high < *f.low)
        throw ArgumentError("where",
                            quoted_value(f.text) + ": the range's low end is above its high end");
    }
    out.push_back(f);
  }
  if (out.empty()) throw ArgumentError("where", "needs a filter, AXIS=VALUE");
  return out;
}

ParetoResult pareto_of_designs(const std::vector<std::string>& files,
                               const ParetoOptions& options) {
  if (!options.group_by.empty()) check_axis(options.group_by, "group_by", options.group_by);
  ParetoResult r;
  r.objectives = options.objectives;
  r.feasible_only = !options.all;
  for (const DesignFilter& f : options.where) r.removed.emplace_back(f.text, 0);
  // Each considered design's line (parsed again only for the fronts' rows: a million parsed
  // objects would take gigabytes), its index and its objectives (each maximized), by group.
  struct Members {
    nlohmann::json value;
    std::vector<std::string> lines;
    std::vector<long long> indices;
    std::vector<std::vector<double>> points;
  };
  std::map<std::string, Members> groups;
  const auto plotted = [&](const nlohmann::json& d, std::size_t k) {
    return objective_of(r.objectives[k], d) * r.objectives[k].plot_scale;
  };
  read_sweep_designs(files, [&](const nlohmann::json& d, const std::string& line, std::size_t) {
    ++r.read;
    for (std::size_t k = 0; k < options.where.size(); ++k)
      if (!options.where[k].keeps(d)) {
        ++r.removed[k].second;
        return;
      }
    const std::pair<double, double> point{plotted(d, 1), plotted(d, 0)};
    if (!options.all && !d["feasible"].get<bool>()) {
      ++r.infeasible_left_out;
      const bool none = std::isnan(point.first) || std::isnan(point.second);
      r.infeasible_at_zero += none ? 1 : 0;
      r.infeasible_points.emplace_back(std::isnan(point.first) ? 0.0 : point.first,
                                       std::isnan(point.second) ? 0.0 : point.second);
      return;
    }
    ++r.considered;
    r.considered_points.push_back(point);
    nlohmann::json value;
    if (!options.group_by.empty()) {
      const nlohmann::json* v = DesignFilter::value(d, options.group_by);
      if (!v)
        throw ArgumentError("group_by", "design " + std::to_string(d["index"].get<long long>()) +
                                            " has no axis " + quoted_value(options.group_by));
      value = *v;
    }
    Members& m = groups[value.dump()];
    m.value = value;
    std::vector<double> objectives;
    for (const ParetoObjective& o : r.objectives)
      objectives.push_back(o.maximize ? objective_of(o, d) : -objective_of(o, d));
    m.points.push_back(objectives);
    m.lines.push_back(line);
    m.indices.push_back(d["index"].get<long long>());
  });
  // Groups by their value: numbers in order, names alphabetically (a JSON comparison).
  std::vector<const Members*> order;
  for (const auto& [key, m] : groups) order.push_back(&m);
  std::sort(order.begin(), order.end(),
            [](const Members* a, const Members* b) { return a->value < b->value; });
  for (const Members* m : order) {
    ParetoGroup g;
    g.axis = options.group_by;
    g.value = m->value;
    g.considered = m->points.size();
    // In design order, whatever order the files were read in.
    std::vector<std::size_t> front = pareto_front(m->points);
    std::sort(front.begin(), front.end(),
              [&](std::size_t a, std::size_t b) { return m->indices[a] < m->indices[b]; });
    // Designs of the front with the same objectives (the same servos and timing at different
    // design payloads, for one) are ties: one row each, the first index standing for the others.
    std::vector<std::vector<std::size_t>> ties;
    for (const std::size_t i : front) {
      g.front.push_back(m->indices[i]);
      const auto same = std::find_if(ties.begin(), ties.end(), [&](const auto& group) {
        return m->points[group.front()] == m->points[i];
      });
      if (same == ties.end())
        ties.push_back({i});
      else
        same->push_back(i);
    }
    std::vector<std::pair<double, double>> points;
    std::vector<long long> labels;
    for (const auto& tie : ties) {
      ParetoRow row{nlohmann::json::parse(m->lines[tie.front()]), {}};
      for (std::size_t k = 1; k < tie.size(); ++k) row.tied.push_back(m->indices[tie[k]]);
      points.emplace_back(plotted(row.design, 1), plotted(row.design, 0));
      labels.push_back(m->indices[tie.front()]);
      g.rows.push_back(std::move(row));
    }
    r.front_points.push_back(points);
    r.front_indices.push_back(labels);
    r.groups.push_back(std::move(g));
  }
  return r;
}

nlohmann::json pareto_json(const ParetoResult& r, const std::string& objectives_text) {
  nlohmann::json front = nlohmann::json::array(), ties = nlohmann::json::array(),
                 groups = nlohmann::json::array(), filters = nlohmann::json::array();
  for (const ParetoGroup& g : r.groups) {
    nlohmann::json group_ties = nlohmann::json::array();
    for (const ParetoRow& row : g.rows)
      if (!row.tied.empty()) {
        nlohmann::json members = nlohmann::json::array();
        members.push_back(row.design["index"]);
        for (const long long i : row.tied) members.push_back(i);
        group_ties.push_back(members);
      }
    for (const long long i : g.front) front.push_back(i);
    for (const auto& t : group_ties) ties.push_back(t);
    groups.push_back({{"value", g.value},
                      {"front", g.front},
                      {"ties", group_ties},
                      {"considered", g.considered}});
  }
  for (const auto& [text, removed] : r.removed)
    filters.push_back({{"where", text}, {"removed", removed}});
  nlohmann::json out = {{"front", front},
                        {"ties", ties},
                        {"designs", r.read},
                        {"considered", r.considered},
                        {"feasible_only", r.feasible_only},
                        {"infeasible_left_out", r.infeasible_left_out},
                        {"filters", filters},
                        {"objectives", objectives_text}};
  if (!r.groups.empty() && !r.groups.front().axis.empty()) {
    out["group_by"] = r.groups.front().axis;
    out["groups"] = groups;
  }
  return out;
}

std::string pareto_svg(const ParetoResult& r) {
  const std::vector<std::string> palette = {"#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e",
                                            "#8c564b", "#17becf", "#bcbd22", "#e377c2"};
  ChartPanel panel{"designs and their front", r.objectives[1].label, r.objectives[0].label, {}};
  const auto series = [](const std::vector<std::pair<double, double>>& points, std::string label,
                         std::string color, double radius) {
    ChartSeries s{{}, {}, std::move(label), std::move(color), false, true};
    s.radius = radius;
    for (const auto& [x, y] : points) {
      s.x.push_back(x);
      s.y.push_back(y);
    }
    return s;
  };
  panel.series.push_back(
      series(r.considered_points,
             (r.feasible_only ? "feasible (" : "designs (") + std::to_string(r.considered) + ")",
             "#b0b0b0", 1.6));
  // Rings over the feasible dots: a design that fails its checks may share a place with one
  // that passes, and both stay visible.
  if (!r.infeasible_points.empty()) {
    ChartSeries infeasible =
        series(r.infeasible_points,
               "infeasible (" + std::to_string(r.infeasible_left_out) +
                   (r.infeasible_at_zero > 0
                        ? ", " + std::to_string(r.infeasible_at_zero) + " with no figure at 0)"
                        : ")"),
               "#d62728", 2.6);
    infeasible.hollow = true;
    panel.series.push_back(std::move(infeasible));
  }
  for (std::size_t g = 0; g < r.groups.size(); ++g) {
    const ParetoGroup& group = r.groups[g];
    std::string label = "front";
    if (!group.axis.empty())
      label += ", " + group.axis + " " + axis_value_text(group.axis, group.value);
    ChartSeries s = series(r.front_points[g], label, palette[g % palette.size()], 3.2);
    for (const long long i : r.front_indices[g]) s.point_labels.push_back(std::to_string(i));
    panel.series.push_back(s);
  }
  std::size_t on_fronts = 0;
  for (const ParetoGroup& g : r.groups) on_fronts += g.front.size();
  const std::string title = "Pareto front" + std::string(r.groups.size() > 1 ? "s" : "") + ": " +
                            std::to_string(on_fronts) + " of " + std::to_string(r.considered) +
                            (r.feasible_only ? " feasible designs" : " designs") + " (" +
                            std::to_string(r.read) + " read)";
  return charts_svg(title, {panel});
}

}  // namespace armcap
