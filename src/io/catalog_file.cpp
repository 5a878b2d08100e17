// Loading the actuator catalog: {"schema": "armcap.catalog/1", "actuators": [...]} or a bare
// list of actuators.

#include "armcap/io/catalog_file.hpp"

#include <filesystem>
#include <set>

#include "armcap/core/error.hpp"

#include "io/load_helpers.hpp"

namespace armcap {

ActuatorCatalog load_catalog(const std::string& path) {
  const nlohmann::json doc = detail::read_json_file(path);
  const detail::JsonNode root(doc, path);
  ActuatorCatalog catalog;
  catalog.file = path;
  std::optional<detail::JsonNode> list;
  if (doc.is_array()) {
    list = root;
  } else {
    detail::expect_schema(root, kCatalogSchema);
    root.expect_object({"schema", "name", "source", "actuators"});
    if (const auto n = root.find("name")) n->name();
    if (const auto n = root.find("source")) n->string();
    list = root.at("actuators");
  }
  const std::size_t count = list->expect_array(1, 10000);
  std::set<std::string> seen;
  for (std::size_t i = 0; i < count; ++i) {
    Actuator a = detail::actuator(list->at(i));
    if (!seen.insert(a.name).second)
      list->at(i).at("name").fail("actuator \"" + a.name + "\" appears twice in the catalog");
    catalog.actuators.push_back(std::move(a));
  }
  return catalog;
}

std::string catalog_path_for(const std::string& robot_file, const std::string& catalog) {
  if (!catalog.empty()) return catalog;
  return (std::filesystem::path(robot_file).parent_path() / "actuators.json").string();
}

namespace {

bool has_catalog(const std::string& robot_file, const std::string& catalog) {
  std::error_code ec;  // a path the system cannot look up is a missing catalog, not an error
  return !catalog.empty() || std::filesystem::exists(catalog_path_for(robot_file, catalog), ec);
}

}  // namespace

ActuatorCatalog catalog_if_any(const std::string& robot_file, const std::string& catalog) {
  return has_catalog(robot_file, catalog) ? load_catalog(catalog_path_for(robot_file, catalog))
                                          : ActuatorCatalog{};
}

ActuatorCatalog catalog_to_choose_from(const std::string& robot_file, const std::string& catalog) {
  if (!has_catalog(robot_file, catalog))
    throw ArgumentError(
        "catalog", "actuators are chosen from a catalog, and there is none beside the robot (" +
                       catalog_path_for(robot_file, catalog) +
                       "): give one (robots/actuators.json is bundled)");
  return load_catalog(catalog_path_for(robot_file, catalog));
}

}  // namespace armcap
