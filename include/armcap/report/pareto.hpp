#pragma once
// The front of a sweep's designs (armcap pareto): the designs no other beats in every objective,
// among those the filters keep, in one front or one per value of an axis, as rows a person reads
// and as the JSON a script reads.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace armcap {

/// An objective of the front: the design line's key, whether more is better, and its axis in a
/// plot (in the unit the table prints it in).
struct ParetoObjective {
  std::string name, key;
  bool maximize = true;
  std::string label;
  double plot_scale = 1.0;  // the line's SI value times this is the axis's unit
};

/// "payload,mass": two or more of payload, continuous (up), mass, cost, duration (down).
/// Throws ArgumentError ("objectives").
std::vector<ParetoObjective> parse_pareto_objectives(const std::string& text);

/// One design axis fixed to a value, or held within a range: `time_scale=1`, `payload=100 g`,
/// `payload=50g..150g`, `links.shoulder=1`, `actuators.2=AX-12A` (joint 2, from 1), with units as
/// the sweep spec takes them.
struct DesignFilter {
  std::string text;                 // as given
  std::string axis;                 // "time_scale", "payload", "links.JOINT", "actuators.N"
  std::optional<double> low, high;  // a number's range (equal for a value), SI
  std::string name;                 // an actuator's name
  /// The design's value on this axis (nullptr where it has no such axis).
  static const nlohmann::json* value(const nlohmann::json& design, const std::string& axis);
  bool keeps(const nlohmann::json& design) const;
};

/// An axis's value as a person reads it: "0.1000 kg", "×1.20", "1.500", a servo's name.
std::string axis_value_text(const std::string& axis, const nlohmann::json& value);

/// The comma-separated filters of `pareto --where`. Throws ArgumentError ("where") naming the
/// filter that is not one.
std::vector<DesignFilter> parse_design_filters(const std::string& text);

struct ParetoOptions {
  std::vector<ParetoObjective> objectives;
  bool all = false;  // infeasible designs too
  std::vector<DesignFilter> where;
  std::string group_by;  // an axis, as a filter names it; empty: one front
};

/// A design on a front, and the others tied with it (equal in every objective).
struct ParetoRow {
  nlohmann::json design;        // its line
  std::vector<long long> tied;  // the indices of the others
};

struct ParetoGroup {
  std::string axis;              // empty: the one front
  nlohmann::json value;          // the axis's value for the group
  std::vector<long long> front;  // every index on it, ties included
  std::vector<ParetoRow> rows;   // one per set of ties
  std::size_t considered = 0;    // the designs it was chosen from
};

/// The front of every design whose point has every objective: plotted points as the first
/// objective (y) against the second (x), in the plot's units.
struct ParetoResult {
  std::vector<ParetoObjective> objectives;
  bool feasible_only = true;
  std::size_t read = 0;  // design lines read
  /// Each filter and the designs it removed (of those the filters before it kept).
  std::vector<std::pair<std::string, std::size_t>> removed;
  std::size_t infeasible_left_out = 0;  // without --all
  std::size_t considered = 0;           // what the fronts were chosen from
  std::vector<ParetoGroup> groups;
  // For the plot: the designs left out as infeasible, those considered, and each group's front.
  std::vector<std::pair<double, double>> infeasible_points, considered_points;
  /// Infeasible designs with no figure for an objective (a motion too fast for any payload has
  /// no payload limit), plotted at 0 of it: they carry nothing.
  std::size_t infeasible_at_zero = 0;
  std::vector<std::vector<std::pair<double, double>>> front_points;
  std::vector<std::vector<long long>> front_indices;  // beside front_points
};

/// Reads the design lines of `files` (read_sweep_designs) and finds the fronts.
ParetoResult pareto_of_designs(const std::vector<std::string>& files, const ParetoOptions& options);

/// `pareto --json`: front, ties, designs, considered, feasible_only, objectives, filters
/// ([{where, removed}]), and with a grouping `group_by` and groups ([{value, front, ties,
/// considered}]).
nlohmann::json pareto_json(const ParetoResult& r, const std::string& objectives_text);

/// The plot: every design considered (grey), those left out as infeasible (red crosses' colour),
/// and each front (a colour a group), its points labelled by design index.
std::string pareto_svg(const ParetoResult& r);

}  // namespace armcap
