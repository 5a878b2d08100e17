#pragma once
// The datasheet's survey of the joint limits: the figures that are a worst or a best case over
// every pose (datasheet.hpp).

#include "armcap/dynamics/model.hpp"
#include "armcap/kinematics/workspace.hpp"
#include "armcap/model/torque_limits.hpp"
#include "armcap/sizing/datasheet.hpp"

namespace armcap::detail {

/// What the survey works on: the arm as it moves, its limits and the payload's shape.
struct SheetSetup {
  const Robot& robot;
  const TorqueLimits& limits;
  const DynamicsModel& model;
  Payload unit;  // per kg, in the last link frame
  bool limited;  // whether any joint has a torque limit
  long long poses;
};

/// Why a figure needing torque limits has none.
inline constexpr const char* kNoTorqueLimit =
    "no joint has a torque limit (a servo or an effort limit)";

/// The survey's first pass: the tool's speeds and accelerations, each joint's acceleration from
/// rest, the guaranteed forces, the maximum payload and the accuracy.
void survey_worst_cases(const SheetSetup& setup, Datasheet& out);

/// After the rated payloads: the dynamic payload, along the test motion through the rated (peak)
/// payload's worst pose (dynamic_test_motion), at most the rated payload.
void survey_dynamic_payload(const SheetSetup& setup, Datasheet& out);

}  // namespace armcap::detail
