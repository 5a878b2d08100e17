#pragma once
// Payload capacity: the largest mass the arm can carry along a sampled motion without any
// checked joint exceeding its torque limit.
//
// Four answers to the same question:
//  - paper (payload_stepping.hpp): seed 001's Listing 1 (Cardoso et al.), the payload lumped into
//  the last link by
//    moving its center of mass, the mass stepped until a torque reaches the limit;
//  - increment (payload_stepping.hpp): the same stepping with the payload as a separate body (the
//  link untouched);
//  - exact (this header): τ(t) = τ₀(t) + m·τ₁(t) is affine in the payload mass for a fixed center
//  of mass and
//    shape, so the limit is a minimum of ratios over samples and joints (a quadratic for an RMS
//    limit): two passes, no step size;
//  - optimize (payload_optimize.hpp): NLopt, for what the closed form cannot answer.

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "armcap/dynamics/gearbox_balance.hpp"
#include "armcap/dynamics/model.hpp"
#include "armcap/model/task.hpp"
#include "armcap/model/torque_limits.hpp"
#include "armcap/trajectory/trajectory.hpp"

namespace armcap {

/// The payload's shape per kilogram: the task's center of mass, and its inertia divided by its
/// mass (a point mass when the task gives no mass or no inertia), so m kg is m times this body.
Payload unit_payload(const RigidBody& task_payload);
/// `kg` kilograms of the unit payload's shape.
Payload scaled_payload(const Payload& unit, double kg);

/// A joint feels the payload where one kilogram of it adds more than this fraction of the
/// joint's limit: 10⁻⁶ per kg, so a joint whose limit the payload would reach only beyond
/// 10⁶ kg (a hundred times the largest mass accepted) sets no limit. Below it τ₁ is round-off
/// (the waist under a vertical load carries 10⁻¹⁷ N·m per kg) and the ratio would be noise.
inline constexpr double kFeltFractionPerKg = 1e-6;
inline bool payload_felt(double t1, double limit) {
  return std::abs(t1) > kFeltFractionPerKg * limit;
}

/// Why a payload limit is unbounded, for people and for JSON.
inline constexpr const char* kUnfeltReason =
    "no checked joint feels the payload (1 kg adds less than 1e-6 of every checked joint's limit)";
/// Why a continuous limit is unbounded where no checked joint has a rating to hold it to.
inline constexpr const char* kUnratedReason =
    "no continuous rating: the file's effort limits are peak torques (a servo on a joint gives "
    "a rating or a heat network)";

/// The largest payload mass m with |t0 + m·t1| ≤ limit, on the side the payload pushes the
/// torque towards (t1 ≠ 0): negative when t0 alone is already beyond the limit.
inline double payload_bound(double t0, double t1, double limit) {
  return (limit - std::copysign(1.0, t1) * t0) / std::abs(t1);
}

/// τ = tau0 + m·tau1 at every sample (joints x samples), friction and rotor inertia included,
/// and hold0 + m·hold1 holding the last pose at rest (the cycle's rest): the joint torques. A
/// joint whose servo gives gearbox friction (BAM's) delivers the motor torque of BAM's balance on
/// them, which is not affine in m: `gearbox` holds its friction, `motions` what the
/// balance needs of every sample and `bounds` its motor_torque_bound there, which the payload
/// limits skip samples and joints by (both empty for the other joints).
struct PayloadTorques {
  Eigen::MatrixXd tau0, tau1;
  JointVector hold0, hold1;
  std::vector<std::optional<GearboxFriction>> gearbox;
  std::vector<std::vector<GearboxMotion>> motions;
  std::vector<std::vector<MotorTorqueBound>> bounds;

  /// The servo's torque at sample k with payload m: the joint torque, or BAM's balance on it
  /// (`near`: its answer at a nearby payload, motor_torque's hint).
  MotorTorque servo_torque(int j, Eigen::Index k, double m,
                           const MotorTorque* near = nullptr) const;
  /// The same holding the last pose.
  MotorTorque servo_hold(int j, double m, const MotorTorque* near = nullptr) const;
};
/// One inverse dynamics pass and one backward pass of the unit payload per sample.
void payload_torques(const DynamicsModel& model, DynamicsData& data,
                     const TrajectorySamples& samples, const Payload& unit, PayloadTorques& out);

/// Where a payload limit binds.
struct PayloadLimit {
  /// inf: no checked joint feels the payload (payload_felt) anywhere along the motion; NaN:
  /// even zero payload is beyond the limit (a continuous limit the task does not check)
  double payload_kg = std::numeric_limits<double>::infinity();
  int joint = -1;          // 0-based limiting joint, -1 when there is none
  std::size_t sample = 0;  // limiting sample (peak limits)
  double time = 0.0;       // s
  bool rms = false;        // the joint's RMS limit binds, not a peak
  std::string reason;      // why there is no finite answer, when there is none
  bool overload = false;   // the servo's overload protection trips
  bool thermal = false;    // a continuous limit from the servo's heat, not its RMS rating
  /// The least payload the limit holds with (a peak limit only): above 0 kg where the motion is
  /// beyond a limit unloaded and the payload's weight brings it back (a motion timed to its
  /// limits for a payload), so that the payloads that hold are [least.kg, payload_kg].
  struct Least {
    double kg = 0.0;
    int joint = -1;
    std::size_t sample = 0;
    double time = 0.0;  // s
  };
  Least least = {};
  bool bounded() const { return joint >= 0 && std::isfinite(payload_kg); }
};

/// The peak limit: every checked joint's |τ| within its peak limit (the torque-speed envelope at
/// the joint's speed, or the task's limit) at every sample. The payloads that hold are an
/// interval (each servo's torque is monotone in the payload); where zero payload is beyond a
/// limit that a heavier one brings back, `least` is its lower end. Throws NoAnswerError, saying
/// which joint, when and by how much, when no payload holds.
PayloadLimit exact_peak_limit(const PayloadTorques& torques, const TrajectorySamples& samples,
                              const TorqueLimits& limits);

/// The continuous limit: every checked joint's RMS torque over the cycle (the rest included)
/// within its continuous rating, joints without one left out: the larger root of a quadratic in
/// m; a joint whose servo gives thermal data (TorqueLimits::heat) is held instead to its
/// winding's temperature limit in the periodic steady state (payload_thermal.hpp). When even
/// zero payload exceeds a rating, payload_kg is NaN with the reason, or, when the task checks
/// RMS, NoAnswerError is thrown.
PayloadLimit exact_continuous_limit(const PayloadTorques& torques, const TrajectorySamples& samples,
                                    const TorqueLimits& limits);

/// The overload limit: no checked joint's servo torque above its overload threshold for as long
/// as its protection time, over the motion and the cycle's rest (which holds the last pose). The
/// stretch of samples that trips it first: the least, over every stretch lasting the protection
/// time, of the largest payload at which one of its samples is still below the threshold (a
/// sliding-window maximum). Throws NoAnswerError when even zero payload trips it.
PayloadLimit exact_overload_limit(const PayloadTorques& torques, const TrajectorySamples& samples,
                                  const TorqueLimits& limits);

/// What a continuous limit holds the servos to, for people, in every command and the report:
/// the heat where a servo's thermal data judged it (PayloadLimit::thermal), else its RMS rating.
inline const char* continuous_basis_text(bool thermal) {
  return thermal ? "the servo's heat: its winding within its temperature limit, the cycle repeated"
                 : "the RMS torque over the cycle against the continuous rating";
}

/// Both limits side by side, and the one the task's checks ask for: the peak, or the lower of
/// the two when the task checks RMS (check_rms).
struct PayloadLimits {
  PayloadLimit peak, continuous;
  bool continuous_checked = false;
  /// The overload protection's limit, where a checked joint's servo has one: it always counts.
  PayloadLimit overload;
  bool overload_checked = false;
  const PayloadLimit& governing() const;
  /// "peak", "continuous" or "overload": which governs, for people and for JSON.
  const char* governing_name() const {
    return &governing() == &peak ? "peak" : &governing() == &overload ? "overload" : "continuous";
  }
};
PayloadLimits exact_payload_limits(const PayloadTorques& torques, const TrajectorySamples& samples,
                                   const TorqueLimits& limits);

/// The governing limit of exact_payload_limits.
PayloadLimit exact_payload_limit(const PayloadTorques& torques, const TrajectorySamples& samples,
                                 const TorqueLimits& limits);

/// |τ_j| / limit_j at every sample with payload m (joints x samples); unchecked joints too.
Eigen::MatrixXd torque_utilization(const PayloadTorques& torques, const TrajectorySamples& samples,
                                   const TorqueLimits& limits, double payload_kg);

/// The largest |τ_j| / limit_j over the checked joints and samples, by direct inverse dynamics
/// with `payload` (nullptr: none), and where it occurs; the stepping methods and the optimizer
/// judge a payload by it.
struct PeakUtilization {
  double ratio = 0.0;
  int joint = -1;
  std::size_t sample = 0;
  bool rms = false;  // the joint's RMS over the cycle, which has no instant
};
PeakUtilization peak_utilization(const DynamicsModel& model, DynamicsData& data,
                                 const TrajectorySamples& samples, const Payload* payload,
                                 const TorqueLimits& limits);

/// A joint torque (or motor torque) above its limit by no more than this fraction is at the
/// limit, in every payload method: the fastest timing of a motion reaches its limits within it
/// (timing's max_utilization is 1 within 1e-6), and the payload that motion carries is then the
/// one it was timed for, 0 kg where that was none, not "no answer".
inline constexpr double kPayloadAtLimit = 1e-6;

/// Throws NoAnswerError, saying which joint reaches what share of its limit and when, when even
/// zero payload exceeds a limit by more than kPayloadAtLimit (by direct inverse dynamics).
void require_unloaded_arm_holds(const DynamicsModel& model, DynamicsData& data,
                                const TrajectorySamples& samples, const TorqueLimits& limits);

}  // namespace armcap
