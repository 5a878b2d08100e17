// Christoffel symbols and the Coriolis matrix from the exact derivatives of the mass matrix.
//
// M(q) = Σ_b m_b J_vbᵀ J_vb + J_ωbᵀ I_b J_ωb over the bodies b (links and payload), J_vb the
// Jacobian of b's center of mass and I_b its inertia in base axes. The derivatives of the
// geometric Jacobian columns are closed-form: for a revolute joint k before j, ∂z_j/∂q_k =
// z_k × z_j, and every point moved by joint k moves as z_k × (p − o_k).

#include <Eigen/Geometry>

#include "armcap/dynamics/christoffel.hpp"

#include "dynamics/detail.hpp"

namespace armcap {

namespace {

struct BodyState {
  int last_joint;  // the body moves with joints 0..last_joint
  double m;
  Eigen::Vector3d p;        // center of mass, base frame
  Eigen::Matrix3d inertia;  // about the center of mass, base axes
};

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

}  // namespace

std::vector<JointMatrix> christoffel_symbols(const DynamicsModel& model, const JointVector& q,
                                             const Payload* payload) {
  const int n = model.dof();
  model.robot().check_joint_vector(q, "q");
  const detail::DynamicsConstants& k = detail::constants(model);
  detail::DynamicsBuffers data;
  detail::joint_kinematics(k, data, q);
  std::vector<Eigen::Vector3d> z(static_cast<std::size_t>(n)), o(static_cast<std::size_t>(n));
  std::vector<BodyState> bodies;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const detail::JointState& d = data.joint(i);
    t += R * d.translation;
    R = R * d.rotation;
    z[static_cast<std::size_t>(i)] = R.col(2);
    o[static_cast<std::size_t>(i)] = t;
    const detail::Body& b = k.body(i);
    bodies.push_back({i, b.mass, t + R * b.com, R * b.inertia * R.transpose()});
  }
  if (payload) {
    const detail::PayloadInBody p = detail::payload_in_body(model, *payload);
    bodies.push_back({n - 1, p.mass, t + R * p.com, R * p.inertia * R.transpose()});
  }
  const auto revolute = [&](int j) { return k.body(j).revolute; };
  // How a point p moved by joints 0..last moves with q_k.
  const auto point_rate = [&](int k, int last, const Eigen::Vector3d& p) -> Eigen::Vector3d {
    if (k > last) return Eigen::Vector3d::Zero();
    return revolute(k) ? Eigen::Vector3d(z[static_cast<std::size_t>(k)].cross(
                             p - o[static_cast<std::size_t>(k)]))
                       : z[static_cast<std::size_t>(k)];
  };
  const auto axis_rate = [&](int k, int j) -> Eigen::Vector3d {
    return k < j && revolute(k) ? Eigen::Vector3d(z[static_cast<std::size_t>(k)].cross(
                                      z[static_cast<std::size_t>(j)]))
                                : Eigen::Vector3d::Zero();
  };

  std::vector<JointMatrix> dM(static_cast<std::size_t>(n), JointMatrix::Zero(n, n));
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jv(3, n), Jw(3, n), dJv(3, n), dJw(3, n);
  for (const BodyState& body : bodies) {
    Jv.setZero();
    Jw.setZero();
    for (int j = 0; j <= body.last_joint; ++j) {
      const Eigen::Vector3d& zj = z[static_cast<std::size_t>(j)];
      if (revolute(j)) {
        Jv.col(j) = zj.cross(body.p - o[static_cast<std::size_t>(j)]);
        Jw.col(j) = zj;
      } else {
        Jv.col(j) = zj;
      }
    }
    for (int k = 0; k <= body.last_joint; ++k) {
      dJv.setZero();
      dJw.setZero();
      const Eigen::Vector3d dp = point_rate(k, body.last_joint, body.p);
      for (int j = 0; j <= body.last_joint; ++j) {
        const Eigen::Vector3d dz = axis_rate(k, j);
        if (revolute(j)) {
          const Eigen::Vector3d doj =
              k < j ? point_rate(k, j, o[static_cast<std::size_t>(j)]) : Eigen::Vector3d::Zero();
          dJv.col(j) = dz.cross(body.p - o[static_cast<std::size_t>(j)]) +
                       z[static_cast<std::size_t>(j)].cross(dp - doj);
          dJw.col(j) = dz;
        } else {
          dJv.col(j) = dz;
        }
      }
      const Eigen::Matrix3d dI =
          revolute(k) ? Eigen::Matrix3d(skew(z[static_cast<std::size_t>(k)]) * body.inertia -
                                        body.inertia * skew(z[static_cast<std::size_t>(k)]))
                      : Eigen::Matrix3d::Zero();
      const JointMatrix linear = body.m * dJv.transpose() * Jv;
      const JointMatrix angular = dJw.transpose() * body.inertia * Jw;
      dM[static_cast<std::size_t>(k)] +=
          linear + linear.transpose() + angular + angular.transpose() + Jw.transpose() * dI * Jw;
    }
  }
  std::vector<JointMatrix> gamma(static_cast<std::size_t>(n), JointMatrix::Zero(n, n));
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        gamma[static_cast<std::size_t>(k)](i, j) =
            0.5 * (dM[static_cast<std::size_t>(i)](k, j) + dM[static_cast<std::size_t>(j)](k, i) -
                   dM[static_cast<std::size_t>(k)](i, j));
  return gamma;
}

JointMatrix coriolis_matrix(const DynamicsModel& model, const JointVector& q, const JointVector& qd,
                            const Payload* payload) {
  model.robot().check_joint_vector(qd, "qd");
  const int n = model.dof();
  const auto gamma = christoffel_symbols(model, q, payload);
  JointMatrix C = JointMatrix::Zero(n, n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) C(k, j) += gamma[static_cast<std::size_t>(k)](i, j) * qd(i);
  return C;
}

}  // namespace armcap
