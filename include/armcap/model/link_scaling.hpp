#pragma once
// A link made longer or shorter, of the same cross-section and material.

#include "armcap/model/robot.hpp"

namespace armcap {

/// The robot with joint `joint`'s link (0-based) scaled by `factor`: its lengths times the factor
/// (for standard DH its a and d; for a joint given by origin and axis, the next joint's origin,
/// or the tool's for the last joint), its mass and center of mass times the factor, and its
/// inertia about the center times the factor cubed (a body of the same cross-section: m·L²).
/// Throws InputError for a modified-DH robot, whose link lengths sit in the next joint's row.
Robot with_link_scaled(const Robot& robot, int joint, double factor);

}  // namespace armcap
