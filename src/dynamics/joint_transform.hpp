#pragma once
// The transform between consecutive body frames, R = fixed_rotation · Rz(θ) with the origin at
// `translation`, applied to vectors from sin θ and cos θ without forming the 3×3 rotation: the
// recursions of the dynamics spend most of their time here.

#include "dynamics/detail.hpp"
#include "dynamics/fast_sincos.hpp"
#include "dynamics/vec3.hpp"

namespace armcap::detail {

/// The shape of the fixed part of every joint transform, chosen once per call so that the
/// recursions are compiled for it: any rotation and origin, or a revolute DH chain's twist
/// Rx(α) and origin (a, 0, d) (what both conventions give between the body frames of
/// consecutive revolute joints), where a rotation costs 6 operations instead of 15 and a cross
/// product with the origin 6 instead of 9.
enum class LinkForm { General, RevoluteDh };

template <LinkForm F>
bool revolute(const detail::Body& b) {
  return F == LinkForm::RevoluteDh || b.revolute;
}

/// Sets a joint's sin θ, cos θ and origin for the joint variable q (the robot's offset added).
template <LinkForm F>
void place_joint(const detail::Body& b, detail::JointState& d, double q) {
  const double v = q + b.offset;
  if (revolute<F>(b)) {
    const SinCos sc = fast_sincos(v);
    d.sin = sc.s;
    d.cos = sc.c;
    if constexpr (F == LinkForm::General) d.translation = b.fixed_translation;
  } else {
    d.sin = 0.0;
    d.cos = 1.0;
    d.translation = b.fixed_translation + v * b.fixed_rotation.col(2);
  }
}

/// p × v, p the joint's origin in the parent body frame.
template <LinkForm F>
Vec3 origin_cross(const detail::Body& b, const detail::JointState& d, const Vec3& v) {
  if constexpr (F == LinkForm::RevoluteDh) {
    const double px = b.fixed_translation.x(), pz = b.fixed_translation.z();
    return {-pz * v.y, pz * v.x - px * v.z, px * v.y};
  } else {
    return cross(Vec3(d.translation), v);
  }
}

/// Rᵀ·v: a vector given in the parent body frame, expressed in this body frame.
template <LinkForm F>
Vec3 to_child(const detail::Body& b, const detail::JointState& d, const Vec3& v) {
  Vec3 u;
  if constexpr (F == LinkForm::RevoluteDh) {
    u = {v.x, b.cos_twist * v.y + b.sin_twist * v.z, b.cos_twist * v.z - b.sin_twist * v.y};
  } else {
    const Eigen::Matrix3d& R = b.fixed_rotation;
    u = {R(0, 0) * v.x + R(1, 0) * v.y + R(2, 0) * v.z,
         R(0, 1) * v.x + R(1, 1) * v.y + R(2, 1) * v.z,
         R(0, 2) * v.x + R(1, 2) * v.y + R(2, 2) * v.z};
  }
  return {d.cos * u.x + d.sin * u.y, d.cos * u.y - d.sin * u.x, u.z};
}

/// R·v: a vector given in this body frame, expressed in the parent body frame.
template <LinkForm F>
Vec3 to_parent(const detail::Body& b, const detail::JointState& d, const Vec3& v) {
  const Vec3 u(d.cos * v.x - d.sin * v.y, d.sin * v.x + d.cos * v.y, v.z);
  if constexpr (F == LinkForm::RevoluteDh) {
    return {u.x, b.cos_twist * u.y - b.sin_twist * u.z, b.sin_twist * u.y + b.cos_twist * u.z};
  } else {
    const Eigen::Matrix3d& R = b.fixed_rotation;
    return {R(0, 0) * u.x + R(0, 1) * u.y + R(0, 2) * u.z,
            R(1, 0) * u.x + R(1, 1) * u.y + R(1, 2) * u.z,
            R(2, 0) * u.x + R(2, 1) * u.y + R(2, 2) * u.z};
  }
}

/// The joint's origin p in the parent body frame.
template <LinkForm F>
Vec3 origin(const detail::Body& b, const detail::JointState& d) {
  if constexpr (F == LinkForm::RevoluteDh)
    return {b.fixed_translation.x(), 0.0, b.fixed_translation.z()};
  else
    return Vec3(d.translation);
}

/// R·S·Rᵀ: a symmetric tensor given in this body frame, expressed in the parent body frame.
template <LinkForm F>
Sym3 to_parent(const detail::Body& b, const detail::JointState& d, Sym3 S) {
  const double c = d.cos, s = d.sin;
  rotate_in_plane(S.xx, S.yy, S.xy, S.xz, S.yz, c * c - s * s, 2.0 * c * s, c, s);  // Rz(θ)
  if constexpr (F == LinkForm::RevoluteDh) {
    rotate_in_plane(S.yy, S.zz, S.yz, S.xy, S.xz, b.cos_twice_twist, b.sin_twice_twist, b.cos_twist,
                    b.sin_twist);  // Rx(α)
    return S;
  } else {
    const Eigen::Matrix3d& R = b.fixed_rotation;
    return Sym3(R * S.eigen() * R.transpose());
  }
}

/// A wrench (force, moment about this body's origin) as the parent body receives it: both in
/// the parent frame, the moment about the parent's origin.
template <LinkForm F>
void wrench_to_parent(const detail::Body& b, const detail::JointState& d, Vec3& force,
                      Vec3& moment) {
  force = to_parent<F>(b, d, force);
  moment = to_parent<F>(b, d, moment) + origin_cross<F>(b, d, force);
}

}  // namespace armcap::detail
