#pragma once
// An actuator's `friction`: a BAM parameter object (bam/params/*/m*.json, Rhoban/bam) pasted as
// it is, or {"bam": "file.json"} naming one, resolved against the file that names it.

#include "armcap/io/bam_file.hpp"
#include "armcap/model/actuator.hpp"
#include "io/json_reader.hpp"

namespace armcap::detail {

/// The BAM object at `node`, or the file it names.
BamParameters read_bam_parameters(const JsonNode& node);

/// Reads `node` into a.friction. The BAM object's `armature`, `kt` and `R` become a's armature,
/// torque constant and winding resistance where a has none of its own; each is checked either way.
/// Its `error_gain_ratio` and `max_velocity` refine a.controller, which is read first.
void read_gearbox_friction(const JsonNode& node, Actuator& a);

/// The most BAM's budget may take, as a multiple of the servo's stall torque, with the stall
/// torque on the gears from the motor and from the load (at rest, in every direction): BAM's own
/// fits take 0.03 (the STS3215's m1) to 0.53 (the MX-64's m6). More, and the motor torque a hold
/// needs would be many times what the servo has before anything is carried.
inline constexpr double kMostBudgetPerStall = 2.0;

/// Throws InputError at `node` (the actuator's `friction`) when a.friction's budget passes
/// kMostBudgetPerStall times a's stall torque.
void check_friction_budget(const JsonNode& node, const Actuator& a);

/// a.friction as the BAM object read_gearbox_friction reads back (with a's torque constant and
/// winding resistance as BAM's `kt` and `R`).
nlohmann::json gearbox_friction_json(const Actuator& a);

}  // namespace armcap::detail
