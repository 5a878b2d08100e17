// Mass matrix by the composite-rigid-body algorithm.

#include "armcap/dynamics/crba.hpp"

#include "dynamics/detail.hpp"
#include "dynamics/joint_transform.hpp"

namespace armcap {

namespace {

using detail::LinkForm;
using detail::Sym3;
using detail::Vec3;

// A body or a composite of bodies about a body frame's origin (detail::OriginInertia in the
// kernels' plain types).
struct Composite {
  double mass = 0.0;
  Vec3 h;  // first moment m·c
  Sym3 I;  // rotational inertia about the origin

  Composite() = default;
  explicit Composite(const detail::OriginInertia& o)
      : mass(o.mass), h(o.first_moment), I(o.rotational) {}
};

// Adds body i's composite to its parent's: h += R h_i + m_i p and I += R I_i Rᵀ + 2 (g·p) 1 −
// (g pᵀ + p gᵀ) with g = R h_i + ½ m_i p (the parallel-axis shift of an inertia known about
// the child's origin p).
template <LinkForm F>
void add_to_parent(Composite& parent, const Composite& child, const detail::Body& b,
                   const detail::JointState& d) {
  const Vec3 p = detail::origin<F>(b, d);
  const Vec3 hr = detail::to_parent<F>(b, d, child.h);
  const Sym3 Ir = detail::to_parent<F>(b, d, child.I);
  const Vec3 g = hr + 0.5 * child.mass * p;
  const double diagonal = 2.0 * dot(g, p);
  Sym3& I = parent.I;
  I += Ir;
  I.xx += diagonal - 2.0 * g.x * p.x;
  I.yy += diagonal - 2.0 * g.y * p.y;
  I.zz += diagonal - 2.0 * g.z * p.z;
  I.xy -= g.x * p.y + p.x * g.y;
  I.xz -= g.x * p.z + p.x * g.z;
  I.yz -= g.y * p.z + p.y * g.z;
  parent.h += hr + child.mass * p;
  parent.mass += child.mass;
}

template <LinkForm F>
void composite_rigid_body(const DynamicsModel& dynamics, DynamicsData& buffers,
                          const JointVector& q, JointMatrix& M, const Payload* payload) {
  const detail::DynamicsConstants& model = detail::constants(dynamics);
  detail::DynamicsBuffers& data = detail::buffers(buffers);
  const int n = model.dof();
  std::array<Composite, kMaxJoints> composite;
  for (int i = 0; i < n; ++i) {
    detail::place_joint<F>(model.body(i), data.joint(i), q(i));
    composite[static_cast<std::size_t>(i)] = Composite(model.body(i).at_origin);
  }
  if (payload) {
    const Composite p(detail::payload_in_body(dynamics, *payload).at_origin);
    Composite& last = composite[static_cast<std::size_t>(n - 1)];
    last.mass += p.mass;
    last.h += p.h;
    last.I += p.I;
  }
  for (int i = n - 1; i > 0; --i)
    add_to_parent<F>(composite[static_cast<std::size_t>(i - 1)],
                     composite[static_cast<std::size_t>(i)], model.body(i), data.joint(i));
  M.resize(n, n);
  for (int i = 0; i < n; ++i) {
    const Composite& c = composite[static_cast<std::size_t>(i)];
    // The spatial force the composite needs for a unit rate of joint i: (moment, force).
    Vec3 moment, force;
    if (detail::revolute<F>(model.body(i))) {
      moment = {c.I.xz, c.I.yz, c.I.zz};
      force = {-c.h.y, c.h.x, 0.0};  // ẑ × h
    } else {
      moment = {c.h.y, -c.h.x, 0.0};  // h × ẑ
      force = {0.0, 0.0, c.mass};
    }
    M(i, i) = detail::revolute<F>(model.body(i)) ? moment.z : force.z;
    for (int j = i; j > 0; --j) {
      detail::wrench_to_parent<F>(model.body(j), data.joint(j), force, moment);
      M(i, j - 1) = M(j - 1, i) = detail::revolute<F>(model.body(j - 1)) ? moment.z : force.z;
    }
  }
}

}  // namespace

void crba(const DynamicsModel& model, DynamicsData& data, const JointVector& q, JointMatrix& M,
          const Payload* payload, const DynamicsTerms& terms) {
  const detail::DynamicsConstants& k = detail::constants(model);
  k.robot.check_joint_vector(q, "q");
  if (k.revolute_dh_chain)
    composite_rigid_body<LinkForm::RevoluteDh>(model, data, q, M, payload);
  else
    composite_rigid_body<LinkForm::General>(model, data, q, M, payload);
  if (terms.rotor_inertia)
    for (int i = 0; i < k.dof(); ++i) M(i, i) += k.body(i).reflected_inertia;
}

}  // namespace armcap
