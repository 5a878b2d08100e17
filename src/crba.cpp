// Mass matrix by the composite-rigid-body algorithm.

#include "armcap/dynamics.hpp"
#include "dynamics_detail.hpp"

namespace armcap {

namespace {

// A rigid body (or a composite of bodies) about a frame origin: mass, first moment h = m·c and
// rotational inertia about the origin.
struct Composite {
  double m;
  Eigen::Vector3d h;
  Eigen::Matrix3d I;

  static Composite from_body(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& Ic) {
    // Parallel axis theorem: I_o = I_c + m (cᵀc 1 − c cᵀ).
    return {m, m * c, Ic + m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose())};
  }

  // Adds `child`, given in a frame with rotation R and origin p in this frame.
  void add(const Composite& child, const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
    const Eigen::Vector3d hr = R * child.h;
    Eigen::Matrix3d px, hx;
    px << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
    hx << 0, -hr.z(), hr.y(), hr.z(), 0, -hr.x(), -hr.y(), hr.x(), 0;
    I += R * child.I * R.transpose() - px * hx - hx * px - child.m * px * px;
    h += hr + child.m * p;
    m += child.m;
  }
};

}  // namespace

void crba(const DynamicsModel& model, DynamicsData& data, const JointVector& q, JointMatrix& M,
          const Payload* payload, const DynamicsTerms& terms) {
  const int n = model.dof();
  model.robot().check_joint_vector(q, "q");
  detail::joint_kinematics(model, data, q);
  std::array<Composite, kMaxJoints> composite;
  for (int i = 0; i < n; ++i) {
    const DynamicsModel::Body& b = model.body(i);
    composite[static_cast<std::size_t>(i)] = Composite::from_body(b.mass, b.com, b.inertia);
  }
  if (payload) {
    const detail::PayloadInBody p = detail::payload_in_body(model, *payload);
    composite[static_cast<std::size_t>(n - 1)].add(Composite::from_body(p.mass, p.com, p.inertia),
                                                   Eigen::Matrix3d::Identity(),
                                                   Eigen::Vector3d::Zero());
  }
  for (int i = n - 1; i > 0; --i) {
    const DynamicsData::Joint& d = data.joints[static_cast<std::size_t>(i)];
    composite[static_cast<std::size_t>(i - 1)].add(composite[static_cast<std::size_t>(i)],
                                                   d.rotation, d.translation);
  }
  M.resize(n, n);
  for (int i = 0; i < n; ++i) {
    const Composite& c = composite[static_cast<std::size_t>(i)];
    // The spatial force the composite needs for a unit rate of joint i: (moment, force).
    Eigen::Vector3d moment, force;
    if (model.body(i).revolute) {
      moment = c.I.col(2);
      force = Eigen::Vector3d::UnitZ().cross(c.h);
    } else {
      moment = c.h.cross(Eigen::Vector3d::UnitZ());
      force = c.m * Eigen::Vector3d::UnitZ();
    }
    M(i, i) = model.body(i).revolute ? moment.z() : force.z();
    for (int j = i; j > 0; --j) {
      const DynamicsData::Joint& d = data.joints[static_cast<std::size_t>(j)];
      force = d.rotation * force;
      moment = d.rotation * moment + d.translation.cross(force);
      M(i, j - 1) = M(j - 1, i) = model.body(j - 1).revolute ? moment.z() : force.z();
    }
    if (terms.rotor_inertia) M(i, i) += model.body(i).reflected_inertia;
  }
}

}  // namespace armcap
