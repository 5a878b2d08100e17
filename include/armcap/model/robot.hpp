#pragma once
// The robot model: the constant description of a serial arm, immutable once built.
//
// Internally a joint is a fixed transform, a motion along or about its local z axis, and a
// fixed transform (frame_i = frame_{i-1} · before_i · motion_i(q_i) · after_i). Standard and
// modified Denavit-Hartenberg, and URDF-style origin and axis, are three ways of filling
// `before` and `after`, so no algorithm depends on which form the file used. The robot's base
// transform is folded into the first joint's `before`: every frame is in the world.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "armcap/model/actuator.hpp"
#include "armcap/model/maker_claims.hpp"
#include "armcap/model/supply.hpp"

namespace armcap {

/// Compile-time bound on the joint count: fixed-capacity buffers, and the loader's limit.
inline constexpr int kMaxJoints = 64;

/// Joint-space vectors (q, q̇, q̈, τ): fixed capacity, so they live on the stack.
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;

enum class JointType { Revolute, Prismatic };
enum class DhConvention { Standard, Modified };

/// Denavit-Hartenberg parameters in SI. For a revolute joint the joint angle is q + offset;
/// for a prismatic joint the rotation `theta` is constant and the displacement is d + q + offset.
struct DhParameters {
  double a = 0.0;
  double alpha = 0.0;
  double d = 0.0;
  double theta = 0.0;
  double offset = 0.0;
};

/// A joint frame as URDF gives it: link i's frame is link i-1's frame · T(xyz) · R(rpy) ·
/// motion(q) about or along `axis` (a unit vector in the frame after the origin).
struct JointOrigin {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  // rad: R = Rz(yaw)·Ry(pitch)·Rx(roll)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
};

struct JointLimits {
  double lower;                    // rad or m
  double upper;                    // rad or m
  std::optional<double> velocity;  // rad/s or m/s
  /// A revolute joint that turns without end (URDF "continuous"): lower and upper are -π and π,
  /// one turn for samplers and optimizers, and no value is outside its limits.
  bool continuous = false;
};

/// A rigid body: mass, center of mass in the owning frame, inertia tensor about the center of
/// mass in that frame's axes.
struct RigidBody {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// The parallel-axis term: what a mass m at offset r adds to an inertia about the origin,
/// m (rᵀr 1 − r rᵀ).
Eigen::Matrix3d parallel_axis_inertia(double mass, const Eigen::Vector3d& offset);

/// Principal moments of a symmetric inertia tensor, ascending (kg·m²).
Eigen::Vector3d principal_moments(const Eigen::Matrix3d& inertia);
/// Whether principal moments are those of a positive semi-definite tensor (none below -1e-12 of
/// the tensor's largest entry).
bool is_positive_semidefinite(const Eigen::Matrix3d& inertia, const Eigen::Vector3d& moments);
/// Whether principal moments break the triangle inequality (each at most the sum of the other
/// two, within 1e-9 of the largest): no rigid body has them.
bool breaks_triangle_inequality(const Eigen::Vector3d& moments);
/// "(1e-05, 1e-05, 3e-05) kg·m²", for messages.
std::string moments_text(const Eigen::Vector3d& moments);

struct Friction {
  double viscous = 0.0;  // N·m·s/rad (N·s/m for prismatic)
  double coulomb = 0.0;  // N·m (N for prismatic)
};

struct JointDescription {
  std::string name;
  JointType type = JointType::Revolute;
  DhParameters dh;                    // used when `origin` is empty
  std::optional<JointOrigin> origin;  // the URDF-style frame, instead of `dh`
  JointLimits limits;
  /// The joint's torque (force) limit when neither an actuator nor the task gives one: a URDF
  /// `<limit effort>`.
  std::optional<double> effort_limit;
  /// Where effort_limit comes from, as reports name it: a URDF's "effort limit", an MJCF
  /// actuator's "mjcf forcerange" or "mjcf ctrlrange".
  std::string effort_source = "effort limit";
  /// kg·m² (kg for a prismatic joint): the inertia the file's joint itself adds at the output
  /// (an MJCF joint's `armature`), used where the actuator gives none (joint_armature below).
  double armature = 0.0;
  /// The gain its servo's firmware is written with, where the robot gives one (else the
  /// controller's factory default: controller_gain).
  std::optional<double> kp;
  RigidBody link;  // the link this joint moves, in this joint's link frame
  Friction friction;
  std::optional<Actuator> actuator;  // resolved from the catalog or given inline
  bool actuator_inline = false;      // true when the robot file held the object itself
  /// An inline actuator's robot file and JSON Pointer, for messages about its entry.
  std::string actuator_file, actuator_pointer;
};

/// The inertia a joint's servo adds at its output (kg·m²): the actuator's output_inertia when it
/// gives one, else `file_armature`, the joint's own (JointDescription::armature). `actuator` is
/// the joint's, a candidate's, or nullptr.
double joint_armature(const Actuator* actuator, double file_armature);
/// The Coulomb and viscous friction the dynamics applies at a joint: the file's
/// (JointDescription::friction), except where the servo (`actuator`: the joint's, a candidate's,
/// or nullptr) gives BAM's gearbox friction. BAM identifies the whole servo on its bench, so its
/// friction is then the joint's, and the file's would count it twice.
Friction joint_friction(const Actuator* actuator, const Friction& file_friction);

/// A frame's pose: translation, then rotation.
struct PoseDescription {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  // rad: R = Rz(yaw)·Ry(pitch)·Rx(roll)
};
/// The tool point in the last link frame.
using ToolDescription = PoseDescription;

struct RobotDescription {
  std::string name;
  std::string source;
  DhConvention convention = DhConvention::Standard;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  std::vector<JointDescription> joints;
  ToolDescription tool;
  /// Where payloads are given, in the last link frame: the identity for robot files, the tip
  /// link's frame for a URDF chain that ends in fixed joints.
  PoseDescription payload_frame;
  PoseDescription base;  // the base frame (joint 1's parent frame) in the world
  /// How the model was derived from its file, for people (a URDF's merged bodies and held
  /// joints); empty for a robot file in armcap's own form.
  std::vector<std::string> notes;
  bool link_masses_include_actuators = true;
  std::optional<Supply> supply;               // what the servos run from, when the file says
  std::optional<double> ambient_temperature;  // °C, the air around the arm, when the file says
  std::vector<MakerClaim> claims;             // what its maker says it does
};

/// The fixed parts of one joint: frame_i = frame_{i-1} · before · motion(q) · after.
struct JointPlacement {
  Eigen::Isometry3d before;
  Eigen::Isometry3d after;
  bool before_is_identity;  // standard DH: the motion comes first, nothing to multiply
};

class Robot {
 public:
  /// Builds the model; throws InputError (no file) when the description breaks an invariant
  /// the algorithms rely on (joint count, negative mass, limits out of order, non-finite data).
  explicit Robot(RobotDescription description);

  const RobotDescription& description() const { return description_; }
  const std::string& name() const { return description_.name; }
  int dof() const { return static_cast<int>(description_.joints.size()); }
  const JointDescription& joint(int i) const {
    return description_.joints[static_cast<std::size_t>(i)];
  }
  const JointPlacement& placement(int i) const { return placements_[static_cast<std::size_t>(i)]; }
  const Eigen::Vector3d& gravity() const { return description_.gravity; }
  /// Last link frame -> tool point.
  const Eigen::Isometry3d& tool() const { return tool_; }
  /// Last link frame -> the frame payloads are given in.
  const Eigen::Isometry3d& payload_frame() const { return payload_frame_; }
  /// The tool point in the payload frame: where a payload's center of mass goes to sit at the
  /// tool point (a URDF chain's payload frame is its tip link, not the last link frame).
  Eigen::Vector3d tool_point_in_payload_frame() const {
    return payload_frame_.inverse() * tool_.translation();
  }
  /// Checks a joint vector has dof() finite entries; throws InputError naming `what`.
  void check_joint_vector(const JointVector& v, const char* what) const;

 private:
  RobotDescription description_;
  std::vector<JointPlacement> placements_;
  Eigen::Isometry3d tool_;
  Eigen::Isometry3d payload_frame_;
};

/// Link i's frame relative to link i-1's frame at joint value q: before · motion(q) · after.
Eigen::Isometry3d link_transform(const Robot& robot, int i, double q);

/// t ← t · link_transform(robot, i, q), with the motion applied to t's columns directly (one
/// sin/cos pair, no 4x4 product for the motion).
void append_link(const Robot& robot, int i, double q, Eigen::Isometry3d& t);

/// Whether a pose is exactly the identity (zero translation and angles).
bool is_identity(const PoseDescription& pose);
/// The transform T(xyz)·R(rpy) of a pose.
Eigen::Isometry3d pose_transform(const PoseDescription& pose);
/// The pose of a transform: pose_transform's inverse.
PoseDescription transform_pose(const Eigen::Isometry3d& t);

/// Rotation from roll, pitch, yaw (rad): Rz(yaw)·Ry(pitch)·Rx(roll).
Eigen::Matrix3d rpy_to_rotation(const Eigen::Vector3d& rpy);
/// Roll, pitch, yaw (rad) of a rotation: the inverse of rpy_to_rotation, pitch in [-π/2, π/2].
Eigen::Vector3d rotation_to_rpy(const Eigen::Matrix3d& R);

}  // namespace armcap
