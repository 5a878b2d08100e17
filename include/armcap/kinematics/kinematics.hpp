#pragma once
// Forward and velocity kinematics of a serial chain: tool pose, every link frame, the
// geometric Jacobian and what its singular values say (Spong, Hutchinson, Vidyasagar ch. 3-4;
// Corke's fkine / jacob0 / jacobe / manipulability).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "armcap/model/robot.hpp"

namespace armcap {

/// Geometric Jacobian: rows (vx, vy, vz, wx, wy, wz), one column per joint.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;

/// Tool pose in the base frame (Corke: fkine).
Eigen::Isometry3d fkine(const Robot& robot, const JointVector& q);

/// Every frame: frames[0] is the base, frames[i] link i's frame (i = 1..n), and
/// frames[n + 1] the tool.
std::vector<Eigen::Isometry3d> link_frames(const Robot& robot, const JointVector& q);

/// Geometric Jacobian of the tool point in the base frame (Corke: jacob0).
Jacobian jacob0(const Robot& robot, const JointVector& q);
/// J̇(q, q̇)·q̇ of the tool point's linear velocity: its acceleration when q̈ = 0, so that
/// p̈ = J_v q̈ + J̇_v q̇ (differentiating each column z_i × (p − o_i) along the motion).
Eigen::Vector3d tool_point_bias_acceleration(const Robot& robot, const JointVector& q,
                                             const JointVector& qd);
/// The same Jacobian with its rows expressed in the tool frame (Corke: jacobe).
Jacobian jacobe(const Robot& robot, const JointVector& q);

/// Relative threshold below which a singular value counts as lost: a configuration is singular
/// when the smallest relevant singular value is below kSingularTolerance times the largest.
inline constexpr double kSingularTolerance = 1e-6;

struct JacobianAnalysis {
  bool position_only;                    // fewer than 6 joints: the 3 x n position part counts
  int rank;                              // of the part that counts
  Eigen::VectorXd singular_values;       // of the part that counts, descending
  Eigen::VectorXd full_singular_values;  // of the whole 6 x n Jacobian, descending
  double manipulability;                 // Yoshikawa: sqrt(det(J J^T)) of the part that counts
  double condition_number;               // largest / smallest singular value (inf when singular)
  bool singular;
};

/// Rank, singular values, manipulability and condition number of J (Yoshikawa 1985).
JacobianAnalysis analyze_jacobian(const Jacobian& J);

struct TwistSolution {
  JointVector qd;            // joint rates
  Eigen::VectorXd achieved;  // J q̇, in the same rows as the request
  Eigen::VectorXd residual;  // requested - achieved: the components the arm cannot produce
  double damping;            // λ used in the damped pseudo-inverse (0 away from singularities)
};

/// Inverse velocity kinematics q̇ = J⁺ ẋ with a damped least-squares pseudo-inverse,
/// q̇ = Jᵀ (J Jᵀ + λ² I)⁻¹ ẋ, where λ grows from 0 as the smallest singular value falls below
/// `threshold` (Nakamura & Hanafusa 1986; Chiaverini 1997). `twist` has 6 rows (v, ω) or 3
/// (v only, for position-only arms).
TwistSolution resolved_rates(const Jacobian& J, const Eigen::VectorXd& twist,
                             double threshold = 1e-3, double max_damping = 1e-2);

}  // namespace armcap
