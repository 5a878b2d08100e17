#pragma once
// An actuator's `friction`: a BAM parameter object (bam/params/*/m*.json, Rhoban/bam) pasted as
// it is, or {"bam": "file.json"} naming one, resolved against the file that names it.

#include "armcap/model/actuator.hpp"
#include "io/json_reader.hpp"

namespace armcap::detail {

/// Reads `node` into a.friction. The BAM object's `armature`, `kt` and `R` become a's armature,
/// torque constant and winding resistance where a has none of its own.
void read_gearbox_friction(const JsonNode& node, Actuator& a);

/// a.friction as the BAM object read_gearbox_friction reads back (with a's torque constant and
/// winding resistance as BAM's `kt` and `R`).
nlohmann::json gearbox_friction_json(const Actuator& a);

}  // namespace armcap::detail
