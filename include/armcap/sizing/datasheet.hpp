#pragma once
// The arm's datasheet: the figures a maker prints (TheRobotStudio/SO-ARM100 issue #99 asks for
// them), each computed by a stated definition from what the robot file says, and the maker's own
// claims set beside them.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "armcap/capacity/payload_optimize.hpp"
#include "armcap/capacity/tool_capability.hpp"
#include "armcap/kinematics/dh_form.hpp"
#include "armcap/kinematics/workspace.hpp"
#include "armcap/model/actuator.hpp"
#include "armcap/model/task.hpp"

namespace armcap {

/// A pose whose position Jacobian keeps at least this share of its largest singular value in its
/// smallest is well conditioned: the guaranteed speed and acceleration are taken over those.
inline constexpr double kWellConditioned = 0.01;

struct DatasheetOptions {
  /// The pose of the force table; none: the rated payload's worst pose.
  std::optional<JointVector> force_pose;
  /// A task (may be null): its payload's shape and safety factors, and the current along it.
  const Task* task = nullptr;
  /// Poses of the survey grid in the joint limits (guaranteed and largest figures, the dynamic
  /// payload), and of the random sample the reach and volume come from.
  long long survey_poses = 20'000;
  long long volume_poses = 200'000;
  /// Cells per side of the cube of side 2·reach_bound whose visited cells make the volume.
  int volume_cells = 100;
  /// The makers' definition the sheet quotes (PayloadDefinition::name): `anywhere`, the rated
  /// (peak) payload, unless asked.
  std::string quoted_definition = "anywhere";
  /// How far from where it is sent the tool may rest under the servos' sag for the held_within
  /// payload (m); none: kSagToleranceOfReach of the reach.
  std::optional<double> sag_tolerance;
};

/// The held_within payload's default tolerance, as a share of the reach from joint 1's axis:
/// 1 %, 4.4 mm on the SO-101 and 9.5 mm on a UR5. A gripper closing on a part finds it within a
/// few millimetres, and a small arm's owners judge its picks at that scale; a share of the reach
/// keeps the figure the same for an arm built larger or smaller.
inline constexpr double kSagToleranceOfReach = 0.01;
/// The poses (of a grid in the joint limits, besides each payload definition's worst pose) at
/// which the held_within payload is worked out: each is a bisection of the sag's fixed point.
inline constexpr long long kSagSurveyPoses = 256;

/// A figure that may have no value, with the reason.
struct SheetFigure {
  std::optional<double> value;
  std::string reason;  // why there is none
  JointVector pose;    // where it is reached, when it is a worst or best case
  int joint = -1;      // the joint that sets it, where one does
};

struct SheetJoint {
  std::string name;
  double lower = 0.0, upper = 0.0;  // rad (m)
  bool continuous = false;
  SheetFigure max_speed;         // rad/s (m/s)
  std::string speed_source;      // "no-load speed of STS3215-C001 at 7.4 V", "file's limit"
  SheetFigure max_acceleration;  // rad/s² (m/s²), from rest at its worst pose
};

/// A payload as one maker defines it (`name`): anywhere in reach, within a fraction of the reach,
/// at full reach, near the base; each held still at its worst pose of those it allows.
struct PayloadDefinition {
  std::string name;                // anywhere, within_reach_fraction, full_reach, near_base
  std::optional<double> fraction;  // of the reach, for within_reach_fraction
  SheetFigure figure;              // kg
  std::string definition;          // one sentence
};
/// The share of the reach from joint 1's axis within which Trossen's "working payload" holds, at
/// or beyond which the tool is at full reach, and within which it is near the base.
inline constexpr double kWorkingReachFraction = 0.5, kFullReachFraction = 0.95,
                        kNearBaseFraction = 0.25;

struct SheetPayload {
  std::optional<RatedPayload> rated_peak, rated_continuous;
  std::string rated_peak_reason, rated_continuous_reason;
  SheetFigure maximum;  // held still at the best pose at least half the reach out
  SheetFigure dynamic;  // along the test motion through the rated pose (dynamic_payload.hpp)
  /// The makers' definitions, `anywhere` first (the rated peak payload).
  std::vector<PayloadDefinition> definitions;
  double peak_factor = 1.0, continuous_factor = 1.0;  // the safety factors they include
  SheetFigure quoted;
  std::string quoted_definition;  // "rated (peak)"
  /// The largest payload held anywhere in reach with the tool, lifted into its pose (the larger
  /// sag), within held_within_tolerance_m of where it was sent (servo_sag.hpp); the worst of the
  /// definitions' worst poses and a grid of kSagSurveyPoses.
  SheetFigure held_within;
  double held_within_tolerance_m = 0.0;
  /// The sag at the rated (peak) payload's worst pose, lifted into it, unloaded (m, the tool's
  /// distance from where it was sent).
  SheetFigure sag;
  /// Where the payloads sit, in the robot's payload frame (m): the task's center of mass, or
  /// the tool point.
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
};

/// A rated payload's figure (kg): none where there is no rated payload or no joint bounds it.
std::optional<double> rated_figure(const std::optional<RatedPayload>& rated);

struct SheetPower {
  std::optional<double> voltage;  // V, the supply's; none: each servo at its own
  double idle_A = 0.0;            // every servo standing by
  bool idle_given = false;        // whether any servo's datasheet gives its standby current
  double hold_A = 0.0;            // holding the force pose, unloaded
  std::optional<double> typical_A, peak_A;  // mean and peak along the task
  double all_stalled_A = 0.0;               // through the wiring, where the supply gives it
  /// The same at the supply's full voltage, where wiring lowers it (power's two figures).
  std::optional<double> all_stalled_supply_A;
  std::vector<std::string> warnings;
};

struct ClaimCheck {
  MakerClaim claim;
  std::optional<double> armcap;  // SI, the figure compared
  std::string definition;        // which of armcap's figures it is
  std::string likely;            // the definition the claim most likely uses
  std::optional<double> likely_value;
};

/// The share of a unit force the joints feel (against the pose's best direction) below which a
/// force figure is flagged as near a singular pose: 1 %, where the force reaches a hundred times
/// what the same joints push with along the best direction.
inline constexpr double kNearSingularShare = 0.01;

struct Datasheet {
  std::string robot;
  int dof = 0;
  double mass_kg = 0.0, link_mass_kg = 0.0, servo_mass_kg = 0.0;
  bool servos_in_links = true;  // the file's link masses include the servos
  double reach_from_axis_m = 0.0, reach_from_base_m = 0.0;
  double volume_m3 = 0.0, volume_cell_m = 0.0;
  WorkspaceResult workspace;
  DhForm dh_standard, dh_modified;
  std::vector<SheetJoint> joints;
  SheetFigure tool_max_speed, tool_guaranteed_speed;                // m/s
  SheetFigure tool_max_acceleration, tool_guaranteed_acceleration;  // m/s², from rest
  /// Joints (0-based) whose rotor no one gives (no servo armature or rotor inertia, no joint
  /// armature in the file): every acceleration figure leaves it out and is optimistic.
  std::vector<int> joints_without_armature;
  SheetPayload payload;
  JointVector force_pose;
  std::array<DirectionalForce, 6> force_max{}, force_guaranteed{};  // kAxisDirections' order
  /// Per direction at the force pose, what the joints feel of a unit force along it against
  /// what they feel along the pose's best direction, |J_vᵀ·d| / σ_max(J_v): below
  /// kNearSingularShare the pose is near a singularity for it and the structure carries most of
  /// the force, which is then no figure to quote.
  std::array<double, 6> force_felt_share{};
  std::array<JointVector, 6> force_guaranteed_pose;
  std::string force_reason;  // why there is no force table (no joint has a torque limit)
  SheetFigure accuracy_max_m, accuracy_rms_m;
  /// The largest spread of the tool point on returning to a survey pose the same way under the
  /// same load: each servo within half its resolution of its goal (their backlash and the sag
  /// repeat then; ISO 9283's spread about the mean). What it
  /// leaves out: a firmware's deadband, heat drift, the links' own flex.
  SheetFigure repeatability_m;
  std::string accuracy_basis;  // the joint errors it counts
  std::optional<SheetPower> power;
  std::string power_reason;
  std::vector<ClaimCheck> claims;
  long long survey_poses = 0;
  int survey_per_joint = 0;
  /// Survey poses left out of the guaranteed speed and acceleration: near a singularity, where
  /// the position Jacobian's σ_min/σ_max is below kWellConditioned (there the least over
  /// directions is 0, which the structure, not the servos, decides). 0 where every pose is, or
  /// where none is and the figures are the survey's least after all (guaranteed_near_singular).
  long long ill_conditioned_poses = 0;
  bool guaranteed_near_singular = false;
  std::vector<std::string> notes;  // what a reader should know about the figures
};

/// Computes every figure. The robot is taken as it moves (its actuators' masses added where its
/// links exclude them). Throws InputError for a force pose outside the robot's joint count.
Datasheet datasheet(const Robot& robot, const ActuatorCatalog& catalog,
                    const DatasheetOptions& options = {});

/// The maker's claims beside the datasheet's figures: each claim against armcap's figure of its
/// kind, and the definition (of those the datasheet computes) whose figure is nearest the claim
/// by ratio, the one the claim most likely uses.
std::vector<ClaimCheck> check_claims(const Datasheet& sheet, const std::vector<MakerClaim>& claims);

}  // namespace armcap
