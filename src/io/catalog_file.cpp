// Loading the actuator catalog: {"schema": "armcap.catalog/1", "actuators": [...]} or a bare
// list of actuators.

#include "armcap/io/catalog_file.hpp"

#include <set>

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

}  // namespace armcap
