#pragma once
// Inverse kinematics: every joint solution that puts the tool point at a target.
//
// For the 3- and 4-joint arm shape of both bundled papers and of the OpenManipulator-X (a waist
// turning about a vertical axis, then shoulder and elbow moving in the vertical plane through
// it, then a wrist that either rolls about the forearm or pitches in that plane) a closed-form
// geometric solution gives all branches: elbow up / down and the waist turned by π. The shape
// is recognized from the joint axes and origins, whatever the robot file's form (DH in either
// convention, origin and axis, URDF). Any other chain is solved numerically by damped least
// squares (Levenberg-Marquardt) from several seeds.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "armcap/model/robot.hpp"

namespace armcap {

struct IkOptions {
  /// Pitch of the last link (from the wrist axis to the tool point) above the horizontal, in
  /// the arm's vertical plane (rad; θ2 + θ3 + θ4 for the IPN arm's DH angles), needed by the
  /// closed form when a pitching wrist moves the tool point. An ArgumentError for any other arm.
  /// On a 5-joint arm whose last joint rolls the gripper (the SO-101): the pitch of that roll
  /// axis, pointing out of the wrist, above the horizontal; solved numerically with the roll.
  std::optional<double> wrist_pitch;
  /// With wrist_pitch on such an arm, the roll joint's angle (default: kept at `current`'s, or
  /// 0). An ArgumentError on any other arm.
  std::optional<double> wrist_roll;
  /// The tool's orientation in the base frame, for a full pose (arms of six or more joints):
  /// solved by damped least squares on the position and orientation error.
  std::optional<Eigen::Matrix3d> orientation;
  /// Joint values to keep where the target leaves them free (the waist on the base axis, a
  /// wrist roll that does not move the point). Zero when not given.
  std::optional<JointVector> current;
  int seeds = 24;                    // numerical solver: number of starting points
  double tolerance = 1e-10;          // m, target position error for a solution
  int max_iterations = 200;          // numerical solver, per seed
  unsigned random_seed = 20261214u;  // fixed: the same question gives the same answer
};

struct IkSolution {
  JointVector q;
  double residual;                    // m, |fk(q) - target|
  bool within_limits;                 // every joint inside its position limits
  std::string branch;                 // "elbow up, waist front" ..., or "numerical"
  double orientation_residual = 0.0;  // rad, fk(q)'s orientation to the target's (full pose)
};

struct IkResult {
  std::string method;  // "closed-form (...)" or "levenberg-marquardt"
  std::vector<IkSolution> solutions;
  std::vector<std::string> notes;  // free joints kept, on-axis targets
  /// The closed form would apply had the wrist pitch been given (IkOptions::wrist_pitch).
  bool closed_form_needs_pitch = false;
};

/// All solutions reaching `target` (base frame, m). Throws NoAnswerError, saying by how much it
/// misses, when the point is out of reach.
IkResult inverse_kinematics(const Robot& robot, const Eigen::Vector3d& target,
                            const IkOptions& options = {});

/// The closed form applies to this robot (see the header comment); exposed for tests.
bool has_closed_form_ik(const Robot& robot);

/// For an arm with the closed form and a pitching wrist, w with wrist pitch = w·q + a constant
/// (each entry ±1 or 0); empty for any other arm.
std::optional<JointVector> wrist_pitch_weights(const Robot& robot);

}  // namespace armcap
