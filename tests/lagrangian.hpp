#pragma once
// An independent derivation of the equations of motion, for checking the dynamics engine:
// energies computed directly from textbook Denavit-Hartenberg poses of every link, velocities
// and all derivatives by forward-mode automatic differentiation (dual.hpp), and the
// Euler-Lagrange equations τ = M q̈ + C q̇ + g with C from the Christoffel symbols of ∂M/∂q.
// Nothing here uses the library's kinematics or dynamics.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "armcap/model/robot.hpp"
#include "dual.hpp"

namespace armcap::test {

template <typename S>
struct V3 {
  S x, y, z;
};
template <typename S>
struct M3 {
  std::array<std::array<S, 3>, 3> a;
};

template <typename S>
M3<S> mul(const M3<S>& A, const M3<S>& B) {
  M3<S> C;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      C.a[i][j] = A.a[i][0] * B.a[0][j] + A.a[i][1] * B.a[1][j] + A.a[i][2] * B.a[2][j];
  return C;
}
template <typename S>
V3<S> mul(const M3<S>& A, const V3<S>& v) {
  return {A.a[0][0] * v.x + A.a[0][1] * v.y + A.a[0][2] * v.z,
          A.a[1][0] * v.x + A.a[1][1] * v.y + A.a[1][2] * v.z,
          A.a[2][0] * v.x + A.a[2][1] * v.y + A.a[2][2] * v.z};
}
template <typename S>
V3<S> add(const V3<S>& a, const V3<S>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}

// Homogeneous transform as rotation and translation.
template <typename S>
struct Pose {
  M3<S> R;
  V3<S> p;
};
template <typename S>
Pose<S> compose(const Pose<S>& A, const Pose<S>& B) {
  return {mul(A.R, B.R), add(A.p, mul(A.R, B.p))};
}
template <typename S>
Pose<S> rot_z(const S& t) {
  const S c = cos_of(t), s = sin_of(t), o(0.0), l(1.0);
  return {{{{{c, -1.0 * s, o}, {s, c, o}, {o, o, l}}}}, {o, o, o}};
}
template <typename S>
Pose<S> rot_x(const S& t) {
  const S c = cos_of(t), s = sin_of(t), o(0.0), l(1.0);
  return {{{{{l, o, o}, {o, c, -1.0 * s}, {o, s, c}}}}, {o, o, o}};
}
template <typename S>
Pose<S> translate(const S& x, const S& y, const S& z) {
  const S o(0.0), l(1.0);
  return {{{{{l, o, o}, {o, l, o}, {o, o, l}}}}, {x, y, z}};
}

struct BodySpec {
  int link;  // pose of link `link` carries it
  double m;
  Eigen::Vector3d c;
  Eigen::Matrix3d I;
};

inline std::vector<BodySpec> bodies_of(const RobotDescription& d, const RigidBody* payload) {
  std::vector<BodySpec> out;
  for (std::size_t i = 0; i < d.joints.size(); ++i)
    out.push_back({static_cast<int>(i), d.joints[i].link.mass, d.joints[i].link.com,
                   d.joints[i].link.inertia});
  if (payload)
    out.push_back(
        {static_cast<int>(d.joints.size()) - 1, payload->mass, payload->com, payload->inertia});
  return out;
}

// Link frames by the textbook products: standard A = Rz(θ) Tz(d) Tx(a) Rx(α), modified
// A = Rx(α) Tx(a) Rz(θ) Tz(d).
template <typename S>
std::vector<Pose<S>> link_poses(const RobotDescription& d, const std::vector<S>& q) {
  std::vector<Pose<S>> poses;
  Pose<S> T = translate(S(0.0), S(0.0), S(0.0));
  for (std::size_t i = 0; i < d.joints.size(); ++i) {
    const auto& j = d.joints[i];
    const bool rev = j.type == JointType::Revolute;
    const S theta = rev ? q[i] + S(j.dh.offset) : S(j.dh.theta);
    const S dd = rev ? S(j.dh.d) : q[i] + S(j.dh.offset + j.dh.d);
    const Pose<S> A =
        d.convention == DhConvention::Standard
            ? compose(compose(compose(rot_z(theta), translate(S(0.0), S(0.0), dd)),
                              translate(S(j.dh.a), S(0.0), S(0.0))),
                      rot_x(S(j.dh.alpha)))
            : compose(compose(compose(rot_x(S(j.dh.alpha)), translate(S(j.dh.a), S(0.0), S(0.0))),
                              rot_z(theta)),
                      translate(S(0.0), S(0.0), dd));
    T = compose(T, A);
    poses.push_back(T);
  }
  return poses;
}

// Kinetic energy ½ Σ m |v_c|² + ωᵀ (R I Rᵀ) ω, velocities by differentiating the poses along q̇.
template <typename S>
S kinetic(const RobotDescription& d, const std::vector<BodySpec>& bodies, const std::vector<S>& q,
          const std::vector<double>& qd) {
  std::vector<Dual<S>> qq;
  for (std::size_t i = 0; i < q.size(); ++i) qq.push_back(Dual<S>(q[i], S(qd[i])));
  const auto poses = link_poses(d, qq);
  S energy(0.0);
  for (const BodySpec& b : bodies) {
    const Pose<Dual<S>>& P = poses[static_cast<std::size_t>(b.link)];
    const V3<Dual<S>> c{Dual<S>(b.c.x()), Dual<S>(b.c.y()), Dual<S>(b.c.z())};
    const V3<Dual<S>> pc = add(P.p, mul(P.R, c));
    energy += 0.5 * (b.m * (pc.x.d * pc.x.d + pc.y.d * pc.y.d + pc.z.d * pc.z.d));
    // [ω]× = Ṙ Rᵀ
    S W[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        W[i][k] = S(0.0);
        for (int l = 0; l < 3; ++l) W[i][k] += P.R.a[i][l].d * P.R.a[k][l].v;
      }
    const S w[3] = {W[2][1], W[0][2], W[1][0]};
    // ωᵀ R I Rᵀ ω = (Rᵀω)ᵀ I (Rᵀω)
    S body_w[3];
    for (int i = 0; i < 3; ++i)
      body_w[i] = P.R.a[0][i].v * w[0] + P.R.a[1][i].v * w[1] + P.R.a[2][i].v * w[2];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) energy += 0.5 * (b.I(i, k) * (body_w[i] * body_w[k]));
  }
  return energy;
}

template <typename S>
S potential(const RobotDescription& d, const std::vector<BodySpec>& bodies,
            const std::vector<S>& q) {
  const auto poses = link_poses(d, q);
  S energy(0.0);
  for (const BodySpec& b : bodies) {
    const Pose<S>& P = poses[static_cast<std::size_t>(b.link)];
    const V3<S> pc = add(P.p, mul(P.R, V3<S>{S(b.c.x()), S(b.c.y()), S(b.c.z())}));
    energy += -b.m * 1.0 * (d.gravity.x() * pc.x + d.gravity.y() * pc.y + d.gravity.z() * pc.z);
  }
  return energy;
}

struct LagrangianModel {
  Eigen::MatrixXd M, C;
  Eigen::VectorXd g;
};

/// M by polarization of the (exactly quadratic) kinetic energy, ∂M/∂q_k by dual numbers,
/// C_kj = Σ_i ½(∂_i M_kj + ∂_j M_ki − ∂_k M_ij) q̇_i, g = ∂P/∂q.
inline LagrangianModel euler_lagrange(const RobotDescription& d, const RigidBody* payload,
                                      const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const int n = static_cast<int>(q.size());
  const auto bodies = bodies_of(d, payload);
  const auto unit = [n](int i, int j) {
    std::vector<double> e(static_cast<std::size_t>(n), 0.0);
    e[static_cast<std::size_t>(i)] += 1.0;
    if (j >= 0) e[static_cast<std::size_t>(j)] += 1.0;
    return e;
  };
  LagrangianModel out{Eigen::MatrixXd(n, n), Eigen::MatrixXd::Zero(n, n), Eigen::VectorXd(n)};
  std::vector<Eigen::MatrixXd> dM(static_cast<std::size_t>(n), Eigen::MatrixXd(n, n));
  for (int k = 0; k < n; ++k) {
    std::vector<Dual<double>> qk;
    for (int i = 0; i < n; ++i) qk.push_back(Dual<double>(q(i), i == k ? 1.0 : 0.0));
    const auto T = [&](int i, int j) { return kinetic(d, bodies, qk, unit(i, j)); };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const Dual<double> m = i == j ? 2.0 * T(i, -1) : T(i, j) - T(i, -1) - T(j, -1);
        out.M(i, j) = m.v;
        dM[static_cast<std::size_t>(k)](i, j) = m.d;
      }
    out.g(k) = potential(d, bodies, qk).d;
  }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        out.C(k, j) +=
            0.5 *
            (dM[static_cast<std::size_t>(i)](k, j) + dM[static_cast<std::size_t>(j)](k, i) -
             dM[static_cast<std::size_t>(k)](i, j)) *
            qd(i);
  return out;
}

}  // namespace armcap::test
