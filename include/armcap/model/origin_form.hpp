#pragma once
// Any robot with its joints given by origin and axis (URDF's form), the same arm.

#include "armcap/model/robot.hpp"

namespace armcap {

/// The robot with every joint given by origin and axis, and no base: what URDF can express. A
/// robot whose joints all have that form already is returned with its base moved into the first
/// joint's origin (unchanged where it has none). Otherwise the link frames become the
/// joints' own frames (a DH link frame sits at the next joint, where URDF cannot put it), with
/// each link's center of mass and inertia, the tool point and the payload frame moved into
/// them, the joint offsets into the origins and the base into the first joint's origin; torques,
/// mass matrix and tool pose are the original robot's.
Robot origin_form(const Robot& robot);

}  // namespace armcap
