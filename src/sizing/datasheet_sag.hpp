#pragma once
// The datasheet's sag figures (datasheet_sag.cpp).

#include "armcap/dynamics/model.hpp"
#include "armcap/sizing/datasheet.hpp"

namespace armcap::detail {

/// out.payload.sag and held_within, after the rated payloads, the definitions and the quoted
/// figure: none, with the reason, where a joint's servo has no controller.
void sag_figures(const Robot& robot, const DynamicsModel& model, const Payload& unit,
                 const DatasheetOptions& options, Datasheet& out);

}  // namespace armcap::detail
