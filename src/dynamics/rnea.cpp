// Inverse dynamics by the recursive Newton-Euler algorithm, and what is built on it: gravity,
// friction, forward dynamics, energy.

#include <Eigen/Cholesky>
#include <cmath>

#include "armcap/dynamics/rnea.hpp"

#include "armcap/core/error.hpp"
#include "armcap/dynamics/crba.hpp"
#include "armcap/dynamics/gearbox_balance.hpp"
#include "dynamics/detail.hpp"
#include "dynamics/joint_transform.hpp"

namespace armcap {

namespace detail {

void joint_kinematics(const DynamicsConstants& model, DynamicsBuffers& data, const JointVector& q) {
  for (int i = 0; i < model.dof(); ++i) {
    const detail::Body& b = model.body(i);
    detail::JointState& d = data.joint(i);
    place_joint<LinkForm::General>(b, d, q(i));
    // R = F · Rz(θ): mix F's first two columns.
    d.rotation.col(0) = d.cos * b.fixed_rotation.col(0) + d.sin * b.fixed_rotation.col(1);
    d.rotation.col(1) = d.cos * b.fixed_rotation.col(1) - d.sin * b.fixed_rotation.col(0);
    d.rotation.col(2) = b.fixed_rotation.col(2);
  }
}

PayloadInBody payload_in_body(const DynamicsModel& model, const Payload& payload) {
  return payload_in_body(constants(model), payload);
}

PayloadInBody payload_in_body(const DynamicsConstants& model, const Payload& payload) {
  const Eigen::Matrix3d& R = model.last_link_rotation;
  const Eigen::Vector3d com = R * payload.com + model.last_link_translation;
  const Eigen::Matrix3d inertia = R * payload.inertia * R.transpose();
  return {payload.mass, com, inertia, OriginInertia::of_body(payload.mass, com, inertia)};
}

}  // namespace detail

namespace {

using detail::Sym3;
using detail::Vec3;

struct Wrench {
  Vec3 force, moment;
};

// Newton-Euler force and moment on a body about its frame origin, from its inertia about that
// origin: F = m a + ω̇ × h + ω × (ω × h), N = I_o ω̇ + ω × I_o ω + h × a (h = m c; Featherstone
// eq. 2.64 written out in 3-vectors).
Wrench body_wrench(const detail::OriginInertia& body, const Vec3& w, const Vec3& wd,
                   const Vec3& a) {
  const Vec3 h(body.first_moment);
  const Sym3 I(body.rotational);
  return {body.mass * a + cross(wd, h) + cross(w, cross(w, h)),
          I * wd + cross(w, I * w) + cross(h, a)};
}

// Body 0 turns or slides on the fixed base, so its rates lie along its axis (ω = q̇ ẑ and
// ω̇ = q̈ ẑ for a revolute joint, zero for a prismatic one), and only the axis components of its
// wrench are ever used (the base's reaction is not an output): N_z = I_zz q̈ + (h × a)_z and
// F_z = m a_z, which is body_wrench's z row with those rates.
Wrench first_body_axis_wrench(const detail::OriginInertia& body, const Vec3& wd, const Vec3& a) {
  const Eigen::Vector3d& h = body.first_moment;
  return {{0.0, 0.0, body.mass * a.z},
          {0.0, 0.0, body.rotational(2, 2) * wd.z + h.x() * a.y - h.y() * a.x}};
}

template <detail::LinkForm F>
JointVector newton_euler_recursions(const detail::DynamicsConstants& model,
                                    detail::DynamicsBuffers& data, const JointVector& q,
                                    const JointVector& qd, const JointVector& qdd,
                                    const Payload* payload, bool gravity) {
  const int n = model.dof();
  // Outward: velocities and accelerations; gravity enters as an upward base acceleration.
  Vec3 w, wd, a = gravity ? -Vec3(model.gravity) : Vec3();
  for (int i = 0; i < n; ++i) {
    const detail::Body& b = model.body(i);
    detail::JointState& d = data.joint(i);
    detail::place_joint<F>(b, d, q(i));
    if (i == 0) {
      a = detail::to_child<F>(b, d, a);  // the base is at rest: no rates to carry
    } else {
      // a + ω̇ × p + ω × (ω × p), written with p × (·) only.
      a = a - detail::origin_cross<F>(b, d, wd) + cross(detail::origin_cross<F>(b, d, w), w);
      a = detail::to_child<F>(b, d, a);
      w = detail::to_child<F>(b, d, w);
      wd = detail::to_child<F>(b, d, wd);
    }
    if (detail::revolute<F>(b)) {
      // ω × (0, 0, q̇), written out: the joint axis is the body's z axis.
      wd.x += w.y * qd(i);
      wd.y -= w.x * qd(i);
      wd.z += qdd(i);
      w.z += qd(i);
    } else {
      // Coriolis 2 ω × (0, 0, ḋ) and the sliding acceleration.
      a.x += 2.0 * w.y * qd(i);
      a.y -= 2.0 * w.x * qd(i);
      a.z += qdd(i);
    }
    Wrench own =
        i == 0 ? first_body_axis_wrench(b.at_origin, wd, a) : body_wrench(b.at_origin, w, wd, a);
    if (payload && i == n - 1) {
      const Wrench load = body_wrench(detail::payload_in_body(model, *payload).at_origin, w, wd, a);
      own.force += load.force;
      own.moment += load.moment;
    }
    d.force = own.force.eigen();
    d.moment = own.moment.eigen();
  }
  data.last_omega = w.eigen();
  data.last_omega_dot = wd.eigen();
  data.last_accel = a.eigen();
  // Inward: each body passes its own wrench and its children's to its parent; the axis
  // component is the joint's torque (or force).
  JointVector tau(n);
  Vec3 force, moment;
  for (int i = n - 1; i >= 0; --i) {
    const detail::Body& b = model.body(i);
    const detail::JointState& d = data.joint(i);
    force += Vec3(d.force);
    moment += Vec3(d.moment);
    tau(i) = detail::revolute<F>(b) ? moment.z : force.z;
    if (i > 0) detail::wrench_to_parent<F>(b, d, force, moment);
  }
  return tau;
}

// The payload's wrench alone through the backward recursion (which is linear in the wrenches).
template <detail::LinkForm F>
JointVector payload_recursion(const detail::DynamicsConstants& model,
                              const detail::DynamicsBuffers& data, const detail::PayloadInBody& p) {
  const int n = model.dof();
  Wrench load = body_wrench(p.at_origin, Vec3(data.last_omega), Vec3(data.last_omega_dot),
                            Vec3(data.last_accel));
  JointVector tau(n);
  for (int i = n - 1; i >= 0; --i) {
    const detail::Body& b = model.body(i);
    tau(i) = detail::revolute<F>(b) ? load.moment.z : load.force.z;
    if (i > 0) detail::wrench_to_parent<F>(b, data.joint(i), load.force, load.moment);
  }
  return tau;
}

}  // namespace

JointVector rnea(const DynamicsModel& model, DynamicsData& data, const JointVector& q,
                 const JointVector& qd, const JointVector& qdd, const Payload* payload,
                 const DynamicsTerms& terms) {
  const detail::DynamicsConstants& k = detail::constants(model);
  detail::DynamicsBuffers& b = detail::buffers(data);
  detail::check_state(k, q, qd, qdd);
  JointVector tau = k.revolute_dh_chain ? newton_euler_recursions<detail::LinkForm::RevoluteDh>(
                                              k, b, q, qd, qdd, payload, terms.gravity)
                                        : newton_euler_recursions<detail::LinkForm::General>(
                                              k, b, q, qd, qdd, payload, terms.gravity);
  if (terms.friction && k.has_friction) tau += friction_torque(model, qd, terms);
  if (terms.rotor_inertia && k.has_rotor_inertia) tau += rotor_inertia_torque(model, qdd);
  return tau;
}

JointVector detail::payload_torque(const DynamicsModel& model, const DynamicsData& data,
                                   const PayloadInBody& p) {
  const DynamicsConstants& k = constants(model);
  const DynamicsBuffers& b = buffers(data);
  return k.revolute_dh_chain ? payload_recursion<LinkForm::RevoluteDh>(k, b, p)
                             : payload_recursion<LinkForm::General>(k, b, p);
}

JointVector rotor_inertia_torque(const DynamicsModel& model, const JointVector& qdd) {
  const detail::DynamicsConstants& k = detail::constants(model);
  JointVector tau(k.dof());
  for (int i = 0; i < k.dof(); ++i) tau(i) = k.body(i).reflected_inertia * qdd(i);
  return tau;
}

JointVector gravity_torque(const DynamicsModel& model, DynamicsData& data, const JointVector& q,
                           const Payload* payload) {
  const JointVector zero = JointVector::Zero(model.dof());
  DynamicsTerms terms;
  terms.friction = false;
  terms.rotor_inertia = false;
  return rnea(model, data, q, zero, zero, payload, terms);
}

JointVector friction_torque(const DynamicsModel& model, const JointVector& qd,
                            const DynamicsTerms& terms) {
  const detail::DynamicsConstants& k = detail::constants(model);
  JointVector tau(k.dof());
  for (int i = 0; i < k.dof(); ++i) {
    const detail::Body& b = k.body(i);
    const double v = qd(i);
    tau(i) = b.viscous * v + b.coulomb * detail::friction_direction(v, terms);
  }
  return tau;
}

JointVector forward_dynamics(const DynamicsModel& model, DynamicsData& data, const JointVector& q,
                             const JointVector& qd, const JointVector& tau, const Payload* payload,
                             const DynamicsTerms& terms) {
  const int n = model.dof();
  if (tau.size() != n)
    throw ArgumentError(
        "torque", "needs " + std::to_string(n) + " values, got " + std::to_string(tau.size()));
  if (!tau.allFinite()) throw ArgumentError("torque", "values must be finite");
  JointMatrix M(n, n);
  crba(model, data, q, M, payload, terms);
  JointVector bias = rnea(model, data, q, qd, JointVector::Zero(n), payload, terms);
  if (terms.friction) bias += gearbox_friction_torques(model, qd, tau, bias, terms);
  const Eigen::LLT<JointMatrix> llt(M);
  if (llt.info() != Eigen::Success || M.diagonal().minCoeff() <= 0.0)
    throw InputError(
        "", "robot",
        "the mass matrix is not positive definite (a joint moves no mass or inertia), so the arm's "
        "accelerations are undefined");
  return llt.solve(tau - bias);
}

double kinetic_energy(const DynamicsModel& model, DynamicsData& data, const JointVector& q,
                      const JointVector& qd, const Payload* payload, const DynamicsTerms& terms) {
  JointMatrix M(model.dof(), model.dof());
  crba(model, data, q, M, payload, terms);
  return 0.5 * qd.dot(M * qd);
}

double potential_energy(const DynamicsModel& model, const JointVector& q, const Payload* payload) {
  const detail::DynamicsConstants& k = detail::constants(model);
  detail::DynamicsBuffers data;
  detail::joint_kinematics(k, data, q);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  double energy = 0.0;
  for (int i = 0; i < model.dof(); ++i) {
    const detail::JointState& d = data.joint(i);
    p += R * d.translation;
    R = R * d.rotation;
    energy -= k.body(i).mass * k.gravity.dot(p + R * k.body(i).com);
  }
  if (payload) {
    const detail::PayloadInBody b = detail::payload_in_body(model, *payload);
    energy -= b.mass * k.gravity.dot(p + R * b.com);
  }
  return energy;
}

}  // namespace armcap
