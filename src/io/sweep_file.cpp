// Loading sweep files.

#include "armcap/io/sweep_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

#include "io/input_file.hpp"
#include "io/json_reader.hpp"
#include "io/load_helpers.hpp"

namespace armcap {

SweepSpec load_sweep(const std::string& path) {
  const nlohmann::json doc = detail::read_json_file(path);
  const detail::JsonNode root(doc, path);
  detail::expect_schema(root, kSweepSchema);
  root.expect_object(
      {"schema", "name", "source", "robot", "task", "catalog", "axes", "allow_mixed_voltages"});
  SweepSpec spec;
  spec.file = path;
  if (const auto n = root.find("name")) spec.name = n->name();
  if (const auto m = root.find("allow_mixed_voltages")) spec.allow_mixed_voltages = m->boolean();
  const auto resolve = [&](const char* key) {
    const detail::JsonNode node = root.at(key);
    const std::string file = detail::sibling_path(path, node.string());
    if (!detail::path_exists(file)) node.fail("no such file: " + file);
    // A device or a folder is named here, before anything beside it (the catalog) is looked for.
    try {
      detail::require_regular_file(file);
    } catch (const InputError&) {
      node.fail("names " + quoted_value(file) + ", which is not a regular file");
    }
    return file;
  };
  spec.robot_file = resolve("robot");
  spec.task_file = resolve("task");
  spec.catalog_file = root.has("catalog") ? resolve("catalog")
                                          : detail::sibling_path(spec.robot_file, "actuators.json");
  const detail::JsonNode axes = root.at("axes");
  axes.expect_object({"actuators", "time_scale", "payload", "links"});
  const detail::JsonNode actuators = axes.at("actuators");
  const std::size_t joints = actuators.expect_array(1, kMaxJoints);
  for (std::size_t j = 0; j < joints; ++j) {
    const detail::JsonNode list = actuators.at(j);
    const std::size_t count = list.expect_array(1, 1000);
    std::vector<std::string> names;
    for (std::size_t k = 0; k < count; ++k) names.push_back(list.at(k).string());
    spec.actuators.push_back(names);
  }
  if (const auto scales = axes.find("time_scale")) {
    const std::size_t count = scales->expect_array(1, 1000);
    for (std::size_t k = 0; k < count; ++k) {
      const detail::JsonNode s = scales->at(k);
      const double v = s.number();
      if (!(v >= 1e-3 && v <= 1e3))
        s.fail("must be a time scale between 0.001 and 1000, got " + s.shown());
      spec.time_scales.push_back(v);
    }
  } else {
    spec.time_scales = {1.0};
  }
  if (const auto payloads = axes.find("payload")) {
    const std::size_t count = payloads->expect_array(1, 1000);
    for (std::size_t k = 0; k < count; ++k) spec.payloads.push_back(detail::mass(payloads->at(k)));
  }
  if (const auto links = axes.find("links")) {
    if (!links->json().is_object()) links->fail("must be an object: joint name to scale factors");
    for (auto it = links->json().begin(); it != links->json().end(); ++it) {
      const detail::JsonNode list = links->at(it.key());
      const std::size_t count = list.expect_array(1, 1000);
      LinkAxis axis{it.key(), {}};
      for (std::size_t k = 0; k < count; ++k) {
        const detail::JsonNode f = list.at(k);
        const double v = f.number();
        if (!(v >= 0.1 && v <= 10.0))
          f.fail("must be a length factor between 0.1 and 10, got " + f.shown());
        axis.factors.push_back(v);
      }
      spec.links.push_back(axis);
    }
  }
  double designs = static_cast<double>(spec.time_scales.size()) *
                   static_cast<double>(std::max<std::size_t>(1, spec.payloads.size()));
  for (const auto& c : spec.actuators) designs *= static_cast<double>(c.size());
  for (const auto& l : spec.links) designs *= static_cast<double>(l.factors.size());
  if (designs > kMaxSweepDesigns)
    axes.fail("spans " + std::to_string(designs) + " designs, beyond the 10^9 a sweep may have");
  return spec;
}

namespace {

// One line of armcap sweep's output, checked as it writes it (design_json).
void check_design_line(const detail::JsonNode& d) {
  d.expect_object({"index", "design", "duration_s", "payload_kg", "continuous_payload_kg",
                   "actuator_mass_kg", "cost", "feasible", "utilization", "reason"});
  d.at("index").integer(0, static_cast<long long>(kMaxSweepDesigns));
  const detail::JsonNode design = d.at("design");
  design.expect_object({"actuators", "time_scale", "payload_kg", "links"});
  for (const char* key : {"payload_kg", "continuous_payload_kg"})
    if (const auto m = d.find(key); m && !m->json().is_null())
      detail::non_negative(*m, Dimension::Mass);
  detail::non_negative(d.at("actuator_mass_kg"), Dimension::Mass);
  if (const auto c = d.find("cost"); c && !c->json().is_null())
    detail::non_negative(*c, Dimension::Dimensionless);
  if (const auto t = d.find("duration_s")) detail::positive(*t, Dimension::Time);
  d.at("feasible").boolean();
}

}  // namespace

void read_design_lines(
    const std::string& path,
    const std::function<void(const nlohmann::json&, const std::string&, std::size_t)>& design) {
  detail::require_regular_file(path);
  detail::note_input_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file");
  std::string line;
  std::size_t number = 1;
  const auto place = [&] { return "line " + std::to_string(number); };
  const auto take = [&] {  // the line read so far, then the next one
    if (!line.empty()) {
      nlohmann::json d;
      try {
        d = detail::parse_json_text(line, path);
      } catch (const InputError& e) {
        throw InputError(path, place(), e.message());
      }
      if (!d.is_object() || !d.contains("index") || !d.contains("design"))
        throw InputError(path, place(),
                         "is not a design of armcap sweep (a JSON object with index, design, ...)");
      try {
        check_design_line(detail::JsonNode(d, path));
      } catch (const InputError& e) {
        throw InputError(path, place() + ": " + e.path(), e.message());
      }
      design(d, line, number);
    }
    line.clear();
    ++number;
  };
  for (char c; in.get(c);) {
    if (c == '\n') {
      take();
    } else if (line.size() == kMaxDesignLineBytes) {
      throw InputError(path, place(),
                       "is longer than the " + std::to_string(kMaxDesignLineBytes) +
                           " bytes a design's line may have");
    } else {
      line.push_back(c);
    }
  }
  if (in.bad()) throw InputError(path, "", "cannot read file");
  take();
}

void read_sweep_designs(
    const std::vector<std::string>& files,
    const std::function<void(const nlohmann::json&, const std::string&, std::size_t)>& design) {
  std::uintmax_t bytes = 0;
  for (const std::string& f : files) {
    detail::require_regular_file(f);
    std::error_code ec;
    bytes += std::filesystem::file_size(f, ec);
    if (bytes > kMaxDesignBytes)
      throw InputError(f, "",
                       "brings the design files to more than the " +
                           std::to_string(kMaxDesignBytes / (1024 * 1024)) +
                           " MiB armcap pareto reads; take a --budget sample of the sweep");
  }
  struct Place {
    std::string file;
    std::size_t line;
  };
  std::map<long long, Place> seen;      // index -> where it was read
  std::optional<nlohmann::json> shape;  // the first design's servo count and scaled links
  std::size_t count = 0;
  for (const std::string& f : files) {
    read_design_lines(f, [&](const nlohmann::json& d, const std::string& text, std::size_t number) {
      if (++count > kMaxDesignLines)
        throw InputError(f, "",
                         "brings the designs to more than the " + std::to_string(kMaxDesignLines) +
                             " armcap pareto reads; take a --budget sample of the sweep");
      const long long index = d["index"].get<long long>();
      const auto [at, fresh] = seen.emplace(index, Place{f, number});
      if (!fresh)
        throw InputError(f, "line " + std::to_string(number),
                         "index " + std::to_string(index) + " was read already, at line " +
                             std::to_string(at->second.line) + " of " + at->second.file +
                             ": the same file given twice, shards that overlap, or the lines of "
                             "two sweeps");
      nlohmann::json links = nlohmann::json::array();
      if (d["design"].contains("links"))
        for (const auto& item : d["design"]["links"].items()) links.push_back(item.key());
      const nlohmann::json this_shape = {
          {"servos", d["design"].value("actuators", nlohmann::json::array()).size()},
          {"links", links}};
      if (!shape) shape = this_shape;
      if (this_shape != *shape)
        throw InputError(f, "line " + std::to_string(number),
                         "is a design of another sweep: " + this_shape.dump() + " against " +
                             shape->dump() + " of the first design read");
      design(d, text, number);
    });
  }
}

}  // namespace armcap
