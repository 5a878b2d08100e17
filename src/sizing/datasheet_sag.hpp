#pragma once
// The datasheet's sag figures (datasheet_sag.cpp).

#include "armcap/dynamics/model.hpp"
#include "armcap/model/actuator.hpp"
#include "armcap/sizing/datasheet.hpp"

namespace armcap::detail {

/// out.payload.sag and held_within of `robot` (as loaded, unloaded: each hold takes its own
/// servos' voltages and masses), after the rated payloads, the definitions and the quoted
/// figure: none, with the reason, where a joint's servo has no controller.
void sag_figures(const Robot& robot, const ActuatorCatalog& catalog, const Payload& unit,
                 const DatasheetOptions& options, Datasheet& out);

}  // namespace armcap::detail
