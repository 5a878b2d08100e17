// Simulation: energy conservation, the work-energy balance with friction, two integrators on
// seed 000's run, stopping at joint limits.

#include <doctest/doctest.h>

#include "armcap/core/error.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/dynamics/simulate.hpp"
#include "armcap/io/robot_file.hpp"
#include "support.hpp"

using namespace armcap;

namespace {

const Robot& ipn() {
  static const Robot robot = load_robot(test::source_path("robots/ipn_anthropomorphic_4dof.json"));
  return robot;
}

double total_energy(const DynamicsModel& model, const JointVector& q, const JointVector& qd) {
  DynamicsData data;
  return kinetic_energy(model, data, q, qd) + potential_energy(model, q);
}

}  // namespace

TEST_CASE(
    "energy is conserved to 1e-8 over 5 s of frictionless free motion (adaptive integrator)") {
  RobotDescription d = ipn().description();
  for (auto& j : d.joints) j.friction = {};
  const Robot robot(d);
  const DynamicsModel model(robot);
  JointVector q0(4), qd0(4);
  q0 << 0.3, 0.8, -0.6, 0.4;
  qd0 << 1.0, -0.5, 2.0, 0.0;
  SimulationOptions o;
  o.duration = 5.0;
  o.output_interval = 0.5;
  o.relative_tolerance = o.absolute_tolerance = 1e-12;
  const SimulationResult r = simulate(model, q0, qd0, constant_torque(JointVector::Zero(4)), o);
  REQUIRE(r.t.back() == doctest::Approx(5.0));
  const double e0 = total_energy(model, q0, qd0);
  const double swing = std::abs(kinetic_energy(model, *std::make_unique<DynamicsData>(), q0, qd0)) +
                       std::abs(potential_energy(model, q0));
  for (std::size_t k = 0; k < r.t.size(); ++k)
    CHECK(std::abs(total_energy(model, r.q[k], r.qd[k]) - e0) < 1e-8 * swing);
}

TEST_CASE("with friction and torque, the work done equals the change in energy plus the losses") {
  const DynamicsModel model(ipn());
  JointVector tau(4);
  tau << 0.1, 0.3, 0.1, 0.2;
  SimulationOptions o;
  // The paper's friction makes the light waist stiff (time constant M11 / B below 1 ms), so the
  // loss integral needs fine samples.
  o.duration = 0.5;
  o.output_interval = 1e-5;
  const SimulationResult r =
      simulate(model, JointVector::Zero(4), JointVector::Zero(4), constant_torque(tau), o);
  // Constant torque: W = τ·(q(T) − q(0)). Viscous loss: ∫ q̇ᵀ B q̇ dt, by Simpson's rule.
  const double work = tau.dot(r.q.back() - r.q.front());
  double loss = 0.0;
  const std::size_t m = r.t.size() - 1;
  REQUIRE(m % 2 == 0);
  for (std::size_t k = 0; k <= m; ++k) {
    const double w = (k == 0 || k == m) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    loss += w * 0.1668 * r.qd[k].squaredNorm();
  }
  loss *= (r.t[1] - r.t[0]) / 3.0;
  const double delta_e =
      total_energy(model, r.q.back(), r.qd.back()) - total_energy(model, r.q.front(), r.qd.front());
  CHECK(std::abs(work - loss - delta_e) < 1e-6 * std::abs(work));
}

TEST_CASE("seed 000: 5 s under τ0 = [0.1, 0.3, 0.1, 0.2] N·m from rest, two integrators agree") {
  const DynamicsModel model(ipn());
  JointVector tau(4);
  tau << 0.1, 0.3, 0.1, 0.2;
  SimulationOptions adaptive;
  adaptive.duration = 5.0;
  adaptive.output_interval = 1.0;
  SimulationOptions fixed = adaptive;
  fixed.integrator = Integrator::RungeKutta4;
  // Explicit RK4 is stable only for steps below about 2.8 M_min / B ≈ 1.7e-4 s here: the
  // friction of seed 000 (B = 0.1668) on links of 1e-5 kg·m² makes the system stiff.
  fixed.fixed_step = 5e-5;
  const auto a =
      simulate(model, JointVector::Zero(4), JointVector::Zero(4), constant_torque(tau), adaptive);
  const auto b =
      simulate(model, JointVector::Zero(4), JointVector::Zero(4), constant_torque(tau), fixed);
  REQUIRE(a.t.size() == 6);
  REQUIRE(b.t.size() == 6);
  for (std::size_t k = 0; k < 6; ++k) {
    CHECK(a.t[k] == doctest::Approx(static_cast<double>(k)));
    CHECK((a.q[k] - b.q[k]).cwiseAbs().maxCoeff() < 1e-7);
  }
  // The waist carries no gravity load: with τ1 = 0.1 N·m against B = 0.1668 it settles to a
  // steady rate below τ1 / B = 0.5995 rad/s.
  CHECK(a.qd.back()(0) > 0.5);
  CHECK(a.qd.back()(0) < 0.1 / 0.1668);
}

TEST_CASE("a run can stop where a joint reaches its limit") {
  const DynamicsModel model(ipn());
  JointVector tau(4);
  tau << 0.1, 0.3, 0.1, 0.2;
  SimulationOptions o;
  o.duration = 5.0;
  o.output_interval = 0.1;
  o.stop_at_limits = true;
  const auto r =
      simulate(model, JointVector::Zero(4), JointVector::Zero(4), constant_torque(tau), o);
  REQUIRE(r.stopped_at_limit);
  // q0 = 0 sits on the shoulder's lower limit (0°) and gravity pulls it below at once.
  CHECK(r.limit_joint == 1);
  CHECK(r.t.back() < 0.1);
  CHECK(r.stop_reason.find("shoulder") != std::string::npos);
}

TEST_CASE("simulation input is checked") {
  const DynamicsModel model(ipn());
  SimulationOptions o;
  o.duration = -1;
  CHECK_THROWS_AS(simulate(model, JointVector::Zero(4), JointVector::Zero(4),
                           constant_torque(JointVector::Zero(4)), o),
                  InputError);
  o.duration = 1e9;
  o.output_interval = 1e-6;
  CHECK_THROWS_AS(simulate(model, JointVector::Zero(4), JointVector::Zero(4),
                           constant_torque(JointVector::Zero(4)), o),
                  InputError);
  o = SimulationOptions{};
  CHECK_THROWS_AS(simulate(model, JointVector::Zero(3), JointVector::Zero(4),
                           constant_torque(JointVector::Zero(4)), o),
                  InputError);
}
