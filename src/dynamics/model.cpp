// The constants a DynamicsModel derives from a robot, and the buffers of a DynamicsData.

#include "armcap/dynamics/model.hpp"

#include <cmath>

#include "dynamics/detail.hpp"

namespace armcap {

namespace detail {

void check_state(const DynamicsConstants& model, const JointVector& q, const JointVector& qd,
                 const JointVector& qdd) {
  const int n = model.dof();
  // The common case in a few instructions a joint: x·0 is 0 for every finite x and NaN for
  // infinities and NaNs, so one sum says whether all are finite.
  if (q.size() == n && qd.size() == n && qdd.size() == n) {
    double probe = 0.0;
    for (int i = 0; i < n; ++i) probe += q(i) * 0.0 + qd(i) * 0.0 + qdd(i) * 0.0;
    if (probe == 0.0) return;
  }
  const Robot& robot = model.robot;  // name the culprit
  robot.check_joint_vector(q, "q");
  robot.check_joint_vector(qd, "qd");
  robot.check_joint_vector(qdd, "qdd");
}

OriginInertia OriginInertia::of_body(double m, const Eigen::Vector3d& c,
                                     const Eigen::Matrix3d& Ic) {
  return {m, m * c, Ic + parallel_axis_inertia(m, c)};
}

namespace {

DynamicsConstants derive_constants(const Robot& robot) {
  DynamicsConstants k{robot, {}, robot.gravity(), {}, {}, false, false, {}, false};
  // Body frame i = body frame i-1 · (after_{i-1} · before_i) · motion_i(q): the joint axis is
  // the body frame's z axis through its origin.
  Eigen::Isometry3d previous_after = Eigen::Isometry3d::Identity();
  for (int i = 0; i < robot.dof(); ++i) {
    const JointDescription& j = robot.joint(i);
    const JointPlacement& p = robot.placement(i);
    const Eigen::Isometry3d fixed = previous_after * p.before;
    Body b{};
    b.fixed_rotation = fixed.linear();
    b.fixed_translation = fixed.translation();
    const Eigen::Matrix3d& F = b.fixed_rotation;
    const bool twist = F(0, 0) == 1.0 && F(0, 1) == 0.0 && F(0, 2) == 0.0 && F(1, 0) == 0.0 &&
                       F(2, 0) == 0.0 && F(1, 1) == F(2, 2) && F(1, 2) == -F(2, 1);
    b.cos_twist = F(1, 1);
    b.sin_twist = F(2, 1);
    b.cos_twice_twist = b.cos_twist * b.cos_twist - b.sin_twist * b.sin_twist;
    b.sin_twice_twist = 2.0 * b.cos_twist * b.sin_twist;
    b.revolute = j.type == JointType::Revolute;
    k.revolute_dh_chain =
        k.revolute_dh_chain && b.revolute && twist && b.fixed_translation.y() == 0.0;
    b.offset = j.dh.offset;
    // The link's center of mass and inertia move from the link frame (after `after`) into the
    // body frame.
    b.mass = j.link.mass;
    b.com = p.after * j.link.com;
    b.inertia = p.after.linear() * j.link.inertia * p.after.linear().transpose();
    b.at_origin = OriginInertia::of_body(b.mass, b.com, b.inertia);
    const Actuator* servo = j.actuator ? &*j.actuator : nullptr;
    const Friction friction = joint_friction(servo, j.friction);
    b.viscous = friction.viscous;
    b.coulomb = friction.coulomb;
    b.reflected_inertia = joint_armature(servo, j.armature);
    k.has_friction = k.has_friction || b.viscous != 0.0 || b.coulomb != 0.0;
    k.has_rotor_inertia = k.has_rotor_inertia || b.reflected_inertia != 0.0;
    k.gearbox.push_back(j.actuator ? j.actuator->friction : std::nullopt);
    k.has_gearbox_friction = k.has_gearbox_friction || k.gearbox.back().has_value();
    k.bodies.push_back(b);
    previous_after = p.after;
  }
  const Eigen::Isometry3d payload_frame = previous_after * robot.payload_frame();
  k.last_link_rotation = payload_frame.linear();
  k.last_link_translation = payload_frame.translation();
  return k;
}

}  // namespace

}  // namespace detail

DynamicsModel::DynamicsModel(const Robot& robot)
    : constants_(
          std::make_shared<const detail::DynamicsConstants>(detail::derive_constants(robot))) {}

int DynamicsModel::dof() const {
  return constants_->dof();
}
const Robot& DynamicsModel::robot() const {
  return constants_->robot;
}
const Eigen::Vector3d& DynamicsModel::gravity() const {
  return constants_->gravity;
}

DynamicsData::DynamicsData() : buffers_(std::make_unique<detail::DynamicsBuffers>()) {}
DynamicsData::~DynamicsData() = default;
DynamicsData::DynamicsData(const DynamicsData& other)
    : buffers_(std::make_unique<detail::DynamicsBuffers>(*other.buffers_)) {}
DynamicsData& DynamicsData::operator=(const DynamicsData& other) {
  if (this != &other) buffers_ = std::make_unique<detail::DynamicsBuffers>(*other.buffers_);
  return *this;
}
DynamicsData::DynamicsData(DynamicsData&&) noexcept = default;
DynamicsData& DynamicsData::operator=(DynamicsData&&) noexcept = default;

}  // namespace armcap
