#pragma once
// Every number armcap takes from an MJCF file, checked as robot JSON and URDF numbers are: MuJoCo
// compiles masses of 1e308 kg, negative damping and NaN without a word.

#include <mujoco/mujoco.h>

#include <string>

#include "io/mjcf_text.hpp"

namespace armcap::detail {

/// Throws InputError naming the file and the element ("line L, column C, <joint name="j">") and
/// what of it, for a value of the compiled model `m` that is not finite, negative where it
/// cannot be (a mass, an inertia, damping, frictionloss, armature) or outside its quantity's
/// accepted range (docs/file-formats.md, "Accepted ranges"): the bodies' positions, masses and
/// inertias, the joints' anchors, ranges, reference positions, stiffness, damping, frictionloss and
/// armature, the sites' positions, the actuators' gears and force ranges, and gravity; and for a
/// name of a body, joint, site or actuator that name_problem refuses (too long, control
/// characters). The compiled value may come from the element itself or from its default class: the
/// message says so. An element without a name is named by its kind and MuJoCo's number of it.
void check_mjcf_numbers(const std::string& path, const MjcfSources& sources, const mjModel& m);

}  // namespace armcap::detail
