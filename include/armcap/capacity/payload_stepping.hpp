#pragma once
// Payload capacity by mass stepping: seed 001's Listing 1 as printed (the payload lumped into the
// last link) and the same stepping with the payload as a separate body.

#include "armcap/capacity/payload_exact.hpp"

namespace armcap {

/// Result of a mass-stepping search.
struct SteppingResult {
  double payload_kg = 0.0;  // the last payload that held
  /// The first payload that held: above 0 where zero payload is beyond a limit that a heavier
  /// one brings back (a motion timed to its limits for a payload), as exact's `least`.
  double least_kg = 0.0;
  double m_lim_kg = 0.0;     // paper: last link plus payload, as the paper defines m_lim
  int steps = 0;             // masses evaluated
  bool reached_max = false;  // nothing reached a limit up to the search maximum
  PeakUtilization failure;   // where the first mass that did not hold failed
};

/// Seed 001's Listing 1: m4 starts at the last link's mass; each pass evaluates the last link
/// as a body of mass m4 + dm with its center of mass moved to l_eq = (m4·l4 + dm·lc)/(m4 + dm)
/// (as printed: l4 stays the link's own center and only one increment sits at the payload's
/// lc; Cumulative: the whole added mass m4 − m4₀ sits at lc), its inertia unchanged; the loop
/// runs while every checked torque stays within its limit (kPayloadAtLimit, as every method
/// judges it), and m_lim = m4 after it is the last lumped mass that held. payload_kg = m_lim − m4₀.
SteppingResult paper_payload_search(const Robot& robot, const TrajectorySamples& samples,
                                    const RigidBody& task_payload, const TorqueLimits& limits,
                                    const SearchSpec& search);

/// The stepping done right: a separate payload body of k·dm kg (k = 1, 2, ...) at the task's
/// center of mass, the links untouched.
SteppingResult increment_payload_search(const DynamicsModel& model,
                                        const TrajectorySamples& samples, const Payload& unit,
                                        const TorqueLimits& limits, const SearchSpec& search);

}  // namespace armcap
