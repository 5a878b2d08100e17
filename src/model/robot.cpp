#include "armcap/model/robot.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "armcap/core/error.hpp"

namespace armcap {

namespace {

// Written out rather than through AngleAxis, whose diagonal (1 − cos) + cos can miss 1 by an
// ulp: the dynamics recognize an exact Rx(α) and apply it in 6 operations instead of 15.
Eigen::Isometry3d rot_x(double angle) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const double c = std::cos(angle), s = std::sin(angle);
  t.linear() << 1, 0, 0, 0, c, -s, 0, s, c;
  return t;
}
Eigen::Isometry3d rot_z(double angle) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}
Eigen::Isometry3d trans(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

// Standard DH: A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha); the joint moves along / about z_{i-1},
// so nothing precedes the motion. Rz and Tz commute, which lets the constant part of either
// (theta of a prismatic joint, d of a revolute one) move after the motion.
// Modified DH: A_i = Rx(alpha) Tx(a) Rz(theta) Tz(d); the motion comes after the twist.
JointPlacement dh_placement(const JointDescription& j, DhConvention convention) {
  const DhParameters& p = j.dh;
  const bool revolute = j.type == JointType::Revolute;
  // The constant remainder of the z-screw: d for a revolute joint, theta for a prismatic one.
  const Eigen::Isometry3d z_constant =
      revolute ? trans(0, 0, p.d) : rot_z(p.theta) * trans(0, 0, p.d);
  if (convention == DhConvention::Standard)
    return {Eigen::Isometry3d::Identity(), z_constant * trans(p.a, 0, 0) * rot_x(p.alpha), true};
  return {rot_x(p.alpha) * trans(p.a, 0, 0), z_constant, false};
}

// URDF-style: the child frame is T(origin) · Rot(axis, q). With R_a taking z onto the axis,
// Rot(axis, q) = R_a · Rz(q) · R_aᵀ, so the motion about z sits between T(origin)·R_a and R_aᵀ.
// R_a is the shortest rotation from z to the axis: the identity for the common axis z.
JointPlacement origin_placement(const JointOrigin& o) {
  const Eigen::Matrix3d align =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), o.axis).toRotationMatrix();
  const bool along_z = o.axis == Eigen::Vector3d::UnitZ();
  Eigen::Isometry3d before = pose_transform({o.xyz, o.rpy});
  Eigen::Isometry3d after = Eigen::Isometry3d::Identity();
  if (!along_z) {
    before.linear() = before.linear() * align;
    after.linear() = align.transpose();
  }
  return {before, after, false};
}

bool all_finite(const Eigen::MatrixXd& m) {
  return m.allFinite();
}

void check(bool ok, const std::string& path, const std::string& message) {
  if (!ok) throw InputError("", path, message);
}

}  // namespace

Eigen::Isometry3d link_transform(const Robot& robot, int i, double q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  append_link(robot, i, q, t);
  return t;
}

void append_link(const Robot& robot, int i, double q, Eigen::Isometry3d& t) {
  const JointPlacement& p = robot.placement(i);
  const JointDescription& joint = robot.joint(i);
  if (!p.before_is_identity) t = t * p.before;
  const double v = q + joint.dh.offset;
  if (joint.type == JointType::Revolute) {
    // Right-multiplying by Rz(v) mixes the x and y columns.
    const double c = std::cos(v), s = std::sin(v);
    const Eigen::Vector3d x = t.linear().col(0), y = t.linear().col(1);
    t.linear().col(0) = c * x + s * y;
    t.linear().col(1) = c * y - s * x;
  } else {
    t.translation() += v * t.linear().col(2);
  }
  t = t * p.after;
}

void Robot::check_joint_vector(const JointVector& v, const char* what) const {
  if (v.size() != dof())
    throw ArgumentError(what, "needs " + std::to_string(dof()) + " values (one per joint of \"" +
                                  name() + "\"), got " + std::to_string(v.size()));
  if (v.allFinite()) return;  // the common case, vectorized; find the culprit only on failure
  for (int i = 0; i < v.size(); ++i)
    if (!std::isfinite(v(i)))
      throw ArgumentError(what, "value " + std::to_string(i + 1) + " is not a finite number");
}

Eigen::Matrix3d parallel_axis_inertia(double mass, const Eigen::Vector3d& offset) {
  return mass * (offset.squaredNorm() * Eigen::Matrix3d::Identity() - offset * offset.transpose());
}

bool is_identity(const PoseDescription& pose) {
  return pose.xyz == Eigen::Vector3d::Zero() && pose.rpy == Eigen::Vector3d::Zero();
}

Eigen::Isometry3d pose_transform(const PoseDescription& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  // Zero angles give the exact identity, which the dynamics recognize.
  if (pose.rpy != Eigen::Vector3d::Zero()) t.linear() = rpy_to_rotation(pose.rpy);
  t.translation() = pose.xyz;
  return t;
}

PoseDescription transform_pose(const Eigen::Isometry3d& t) {
  return {t.translation(), rotation_to_rpy(t.linear())};
}

Eigen::Vector3d principal_moments(const Eigen::Matrix3d& inertia) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
}

bool is_positive_semidefinite(const Eigen::Matrix3d& inertia, const Eigen::Vector3d& moments) {
  return moments.minCoeff() >= -1e-12 * std::max(inertia.cwiseAbs().maxCoeff(), 1e-300);
}

bool breaks_triangle_inequality(const Eigen::Vector3d& m) {
  const double slack = 1e-9 * std::max(m.cwiseAbs().maxCoeff(), 1e-300);
  return m(0) + m(1) < m(2) - slack || m(0) + m(2) < m(1) - slack || m(1) + m(2) < m(0) - slack;
}

std::string moments_text(const Eigen::Vector3d& m) {
  std::ostringstream out;
  out.precision(4);
  out << "(" << m.x() << ", " << m.y() << ", " << m.z() << ") kg·m²";
  return out.str();
}

Eigen::Matrix3d rpy_to_rotation(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Near pitch ±90° roll and yaw are each ill-conditioned (their sines and cosines scale with
// cos(pitch)), and taking both from R's entries would put an error of ε/cos(pitch) into the
// rotation they rebuild: 4e-11 for a URDF joint turned 90° about y to six digits. Roll is
// instead what is left once yaw and pitch are taken out, so that it makes up for yaw's error and
// rpy_to_rotation gives R back to rounding at any pitch.
Eigen::Vector3d rotation_to_rpy(const Eigen::Matrix3d& R) {
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const Eigen::Matrix3d roll_only = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                     Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                                        .toRotationMatrix()
                                        .transpose() *
                                    R;
  return {std::atan2(roll_only(2, 1), roll_only(1, 1)), pitch, yaw};
}

double joint_armature(const Actuator* actuator, double file_armature) {
  const double servo = actuator ? actuator->output_inertia() : 0.0;
  return servo > 0.0 ? servo : file_armature;
}

Friction joint_friction(const Actuator* actuator, const Friction& file_friction) {
  return actuator && actuator->friction ? Friction{} : file_friction;
}

Robot::Robot(RobotDescription description) : description_(std::move(description)) {
  const auto& joints = description_.joints;
  check(!joints.empty() && joints.size() <= static_cast<std::size_t>(kMaxJoints), "/joints",
        "a robot has 1 to " + std::to_string(kMaxJoints) + " joints, got " +
            std::to_string(joints.size()));
  check(all_finite(description_.gravity), "/gravity", "must be finite");
  for (const auto& [pose, at] : {std::pair{&description_.base, "/base"},
                                 std::pair{&description_.payload_frame, "/payload_frame"},
                                 std::pair{&description_.tool, "/tool"}})
    check(all_finite(pose->xyz) && all_finite(pose->rpy), at, "must be finite");
  for (std::size_t i = 0; i < joints.size(); ++i) {
    auto& j = description_.joints[i];
    const std::string at = "/joints/" + std::to_string(i);
    const DhParameters& p = j.dh;
    check(std::isfinite(p.a) && std::isfinite(p.alpha) && std::isfinite(p.d) &&
              std::isfinite(p.theta) && std::isfinite(p.offset),
          at + "/dh", "must be finite");
    if (j.origin) {
      check(all_finite(j.origin->xyz) && all_finite(j.origin->rpy), at + "/origin",
            "must be finite");
      const double norm = j.origin->axis.norm();
      check(std::isfinite(norm) && norm > 1e-9, at + "/axis",
            "must be a finite, non-zero direction");
      if (norm != 1.0) j.origin->axis /= norm;
    }
    check(j.limits.lower < j.limits.upper, at + "/limits/position",
          "lower limit must be below upper");
    check(std::isfinite(j.link.mass) && j.link.mass >= 0.0, at + "/link/mass",
          "must be a non-negative mass");
    check(all_finite(j.link.com) && all_finite(j.link.inertia), at + "/link", "must be finite");
    check(std::isfinite(j.armature) && j.armature >= 0.0, at + "/armature",
          "must be a non-negative inertia");
    placements_.push_back(j.origin ? origin_placement(*j.origin)
                                   : dh_placement(j, description_.convention));
  }
  if (!is_identity(description_.base)) {
    JointPlacement& first = placements_.front();
    first.before = pose_transform(description_.base) * first.before;
    first.before_is_identity = false;
  }
  tool_ = pose_transform(description_.tool);
  payload_frame_ = pose_transform(description_.payload_frame);
}

}  // namespace armcap
