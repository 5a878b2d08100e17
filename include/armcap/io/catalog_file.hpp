#pragma once
// Reading actuator-catalog files (format: README, "File formats"). Every error is an InputError
// naming the file and the JSON Pointer of the value.

#include <string>

#include "armcap/model/actuator.hpp"

namespace armcap {

inline constexpr const char* kCatalogSchema = "armcap.catalog/1";

ActuatorCatalog load_catalog(const std::string& path);

}  // namespace armcap
