#pragma once
// Shared internals of the dynamics algorithms.

#include "armcap/dynamics.hpp"

namespace armcap::detail {

/// Fills each joint's sin, cos, translation and rotation matrix (parent body frame -> body
/// frame) for q.
void joint_kinematics(const DynamicsModel& model, DynamicsData& data, const JointVector& q);

/// Checks vector lengths and finiteness; throws InputError naming the bad argument.
void check_state(const DynamicsModel& model, const JointVector& q, const JointVector& qd,
                 const JointVector& qdd);

struct PayloadInBody {
  double mass;
  Eigen::Vector3d com;      // in the last body frame
  Eigen::Matrix3d inertia;  // about the centre of mass, last body frame axes
  OriginInertia at_origin;  // the same, about the last body frame's origin
};
PayloadInBody payload_in_body(const DynamicsModel& model, const Payload& payload);

/// payload_torque with the payload already in the last body frame (a loop over samples moves it
/// there once).
JointVector payload_torque(const DynamicsModel& model, const DynamicsData& data,
                           const PayloadInBody& payload);

}  // namespace armcap::detail
