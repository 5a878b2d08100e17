#include "armcap/capacity/tool_capability.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "armcap/dynamics/gearbox_balance.hpp"
#include "armcap/kinematics/zonotope.hpp"
#include "dynamics/detail.hpp"

namespace armcap {

namespace {

// A lever this small (N·m per N, or per unit acceleration) is the structure's, not a servo's.
bool lever_felt(double lever) {
  return std::abs(lever) > 1e-12;
}

}  // namespace

Eigen::Vector3d axis_direction(int k) {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  d(k / 2) = k % 2 == 0 ? 1.0 : -1.0;
  return d;
}

DirectionalForce tool_force_along(const Jacobian& J, const JointVector& g,
                                  const TorqueLimits& limits, const Eigen::Vector3d& d,
                                  const DynamicsModel* model) {
  const JointVector c = J.topRows<3>().transpose() * d;
  DirectionalForce out{std::numeric_limits<double>::infinity(), -1};
  for (int j = 0; j < static_cast<int>(c.size()); ++j) {
    if (!limits.checked(j) || !lever_felt(c(j))) continue;
    const double limit = limits.peak(j, 0.0);
    const double room = limit - g(j) * (c(j) > 0.0 ? 1.0 : -1.0);
    double lambda = std::max(room, 0.0) / std::abs(c(j));
    if (const auto* f =
            model ? &detail::constants(*model).gearbox[static_cast<std::size_t>(j)] : nullptr;
        f && *f) {
      const GearboxMotion rest = gearbox_motion(**f, 0.0, 0.0, 0.0);
      lambda = std::abs(motor_torque(**f, rest, g(j)).torque) > limit
                   ? 0.0
                   : payload_at_motor_limit(**f, rest, g(j), c(j), limit);
    }
    if (lambda < out.newtons) out = {lambda, j};
  }
  return out;
}

JointVector rest_joint_accelerations(const JointMatrix& M, const JointVector& g,
                                     const TorqueLimits& limits) {
  const int n = static_cast<int>(g.size());
  JointVector a = JointVector::Constant(n, std::numeric_limits<double>::infinity());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (!limits.checked(j) || !lever_felt(M(j, i))) continue;
      a(i) =
          std::min(a(i), std::max(limits.peak(j, 0.0) - std::abs(g(j)), 0.0) / std::abs(M(j, i)));
    }
  return a;
}

ToolRates tool_speed(const Jacobian& J, const JointVector& max_speed) {
  const ZonotopeGenerators generators = J.topRows<3>() * max_speed.asDiagonal();
  return {zonotope_farthest(generators, Eigen::Vector3d::Zero()),
          zonotope_inradius(generators, Eigen::Vector3d::Zero())};
}

ToolRates tool_acceleration_at_rest(const Jacobian& J, const JointMatrix& M, const JointVector& g,
                                    const TorqueLimits& limits) {
  const int n = static_cast<int>(g.size());
  JointVector torque(n);
  for (int j = 0; j < n; ++j) {
    if (!limits.checked(j))
      return {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    torque(j) = limits.peak(j, 0.0);
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  // A massless chain (a lever whose load is all payload): nothing resists the servos.
  if (llt.info() != Eigen::Success)
    return {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  // J_v·M⁻¹ as (M⁻¹·J_vᵀ)ᵀ, M symmetric.
  const Eigen::MatrixXd map = llt.solve(J.topRows<3>().transpose()).transpose();
  const ZonotopeGenerators generators = map * torque.asDiagonal();
  const Eigen::Vector3d center = -map * g;
  return {zonotope_farthest(generators, center), zonotope_inradius(generators, center)};
}

}  // namespace armcap
