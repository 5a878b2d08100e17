#pragma once
// The mass matrix by the composite-rigid-body algorithm.

#include "armcap/dynamics/model.hpp"

namespace armcap {

/// Mass (joint-space inertia) matrix by the composite-rigid-body algorithm (Walker and Orin
/// 1982; Featherstone ch. 6), including the reflected rotor inertias when `terms` asks for them.
void crba(const DynamicsModel& model, DynamicsData& data, const JointVector& q, JointMatrix& M,
          const Payload* payload = nullptr, const DynamicsTerms& terms = {});

}  // namespace armcap
