#pragma once
// A BAM parameter file (Rhoban/bam, bam/params/*/m*.json): what BAM identified of one servo on
// its pendulum bench.

#include <optional>
#include <string>

#include "armcap/model/gearbox_friction.hpp"
#include "armcap/model/position_controller.hpp"

namespace armcap {

struct BamParameters {
  GearboxFriction friction;
  std::optional<double> armature;  // kg·m² at the output
  std::optional<double> kt, R;     // N·m/A and Ω, BAM's motor
  /// rad: the bench's encoder offset, which BAM's pendulum adds to the angle gravity acts on.
  std::optional<double> q_offset;
  std::optional<double> error_gain_ratio, max_velocity;  // the controller's, BAM's STS3215 fits
};

/// Reads the file. Throws InputError naming the file and the field: a model other than m1–m6, a
/// parameter the model lacks or misses, a value out of what a servo has.
BamParameters read_bam_file(const std::string& path);

/// The controller refined by the file's error_gain_ratio and max_velocity (none: BAM's 1 and
/// the firmware's own rate limit).
void apply_bam_controller(const BamParameters& p, PositionController& c);

}  // namespace armcap
