// The dynamics engine against closed forms and an independent Euler-Lagrange derivation.

#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "armcap/core/error.hpp"
#include "armcap/core/units.hpp"
#include "armcap/dynamics/christoffel.hpp"
#include "armcap/dynamics/crba.hpp"
#include "armcap/dynamics/model.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/io/robot_file.hpp"
#include "dynamics/detail.hpp"
#include "dynamics/fast_sincos.hpp"
#include "lagrangian.hpp"
#include "planar_arm.hpp"
#include "random_arms.hpp"
#include "support.hpp"

using namespace armcap;
using armcap::test::planar_arm;

namespace {

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

}  // namespace

TEST_CASE("closed form: a 1-link pendulum") {
  const double l = 0.4, lc = 0.25, m = 1.3, I = 0.02, g = 9.81;
  const Robot robot(planar_arm(1, &l, &lc, &m, &I));
  const DynamicsModel model(robot);
  DynamicsData data;
  for (const double q : {-1.0, 0.0, 0.4, 2.5}) {
    JointVector vq(1), vqd(1), vqdd(1);
    vq << q;
    vqd << 0.7;
    vqdd << -1.9;
    const double expected = (I + m * lc * lc) * vqdd(0) + m * g * lc * std::cos(q);
    CHECK(std::abs(rnea(model, data, vq, vqd, vqdd)(0) - expected) < 1e-12);
  }
}

TEST_CASE("closed form: the textbook 2-link planar arm (M, C, g)") {
  const double l[] = {0.5, 0.4}, lc[] = {0.2, 0.15}, m[] = {2.0, 1.2}, I[] = {0.05, 0.03}, g = 9.81;
  const Robot robot(planar_arm(2, l, lc, m, I));
  const DynamicsModel model(robot);
  DynamicsData data;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    JointVector q(2), qd(2), qdd(2);
    q << u(rng), u(rng);
    qd << u(rng), u(rng);
    qdd << u(rng), u(rng);
    const double c2 = std::cos(q(1)), s2 = std::sin(q(1)), c1 = std::cos(q(0)),
                 c12 = std::cos(q(0) + q(1));
    Eigen::Matrix2d M;
    M(0, 0) = m[0] * lc[0] * lc[0] + m[1] * (l[0] * l[0] + lc[1] * lc[1] + 2 * l[0] * lc[1] * c2) +
              I[0] + I[1];
    M(0, 1) = M(1, 0) = m[1] * (lc[1] * lc[1] + l[0] * lc[1] * c2) + I[1];
    M(1, 1) = m[1] * lc[1] * lc[1] + I[1];
    const double h = -m[1] * l[0] * lc[1] * s2;
    Eigen::Matrix2d C;
    C << h * qd(1), h * (qd(0) + qd(1)), -h * qd(0), 0.0;
    const Eigen::Vector2d G((m[0] * lc[0] + m[1] * l[0]) * g * c1 + m[1] * lc[1] * g * c12,
                            m[1] * lc[1] * g * c12);
    JointMatrix Mlib;
    crba(model, data, q, Mlib);
    CHECK((Mlib - M).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((coriolis_matrix(model, q, qd) - C).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((gravity_torque(model, data, q) - G).cwiseAbs().maxCoeff() < 1e-12);
    const Eigen::Vector2d tau = M * qdd + C * qd + G;
    CHECK((rnea(model, data, q, qd, qdd) - tau).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("independent derivation: RNEA, CRBA and C agree with Euler-Lagrange on random arms") {
  std::mt19937 rng(99);
  int kernels_run[2] = {0, 0};  // general links, revolute DH chains
  for (int trial = 0; trial < 24; ++trial) {
    const DhConvention convention = trial % 2 ? DhConvention::Modified : DhConvention::Standard;
    RobotDescription d = test::random_arm(rng, 1 + trial % 6, true, convention);
    d.gravity = Eigen::Vector3d(0.3, -1.1, -9.81);
    const Robot robot(d);
    const DynamicsModel model(robot);
    ++kernels_run[detail::constants(model).revolute_dh_chain];
    DynamicsData data;
    Payload payload;
    payload.mass = 0.4;
    payload.com = Eigen::Vector3d(0.05, -0.02, 0.1);
    payload.inertia = Eigen::Vector3d(1e-3, 2e-3, 2.5e-3).asDiagonal();
    const Payload* p = trial % 3 == 0 ? &payload : nullptr;
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    const JointVector q = test::random_configuration(rng, robot);
    JointVector qd(robot.dof()), qdd(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
      qd(i) = u(rng);
      qdd(i) = u(rng);
    }
    const test::LagrangianModel el = test::euler_lagrange(d, p, q, qd);
    JointMatrix M;
    crba(model, data, q, M, p);
    CHECK(relative(M, el.M) < 1e-8);
    CHECK(relative(coriolis_matrix(model, q, qd, p), el.C) < 1e-8);
    CHECK(relative(gravity_torque(model, data, q, p), el.g) < 1e-8);
    DynamicsTerms no_friction;
    no_friction.friction = false;
    const Eigen::VectorXd tau = el.M * qdd + el.C * qd + el.g;
    CHECK(relative(rnea(model, data, q, qd, qdd, p, no_friction), tau) < 1e-8);
  }
  // Arms with a prismatic joint run the recursions compiled for general links, all-revolute
  // ones those for DH chains: both are checked.
  CHECK(kernels_run[0] >= 4);
  CHECK(kernels_run[1] >= 4);
}

TEST_CASE(
    "properties: M symmetric positive definite, Ṁ − 2C skew-symmetric, τ = Mq̈ + Cq̇ + g + "
    "friction") {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    RobotDescription d = test::random_arm(rng, 2 + trial % 5);
    for (auto& j : d.joints) j.friction = {0.1 + 0.1 * trial, 0.05};
    const Robot robot(d);
    const DynamicsModel model(robot);
    DynamicsData data;
    const JointVector q = test::random_configuration(rng, robot);
    JointVector qd = test::random_configuration(rng, robot),
                qdd = test::random_configuration(rng, robot);
    JointMatrix M;
    crba(model, data, q, M);
    CHECK((M - M.transpose()).cwiseAbs().maxCoeff() < 1e-14);
    CHECK(Eigen::SelfAdjointEigenSolver<JointMatrix>(M).eigenvalues().minCoeff() > 0.0);
    // Ṁ along q̇ by a central difference (error O(h²) ≈ 1e-10 relative).
    const double h = 1e-5;
    JointMatrix Mp, Mm;
    crba(model, data, q + h * qd, Mp);
    crba(model, data, q - h * qd, Mm);
    const JointMatrix N = (Mp - Mm) / (2 * h) - 2 * coriolis_matrix(model, q, qd);
    CHECK((N + N.transpose()).cwiseAbs().maxCoeff() < 1e-7 * std::max(1.0, M.norm()));
    const JointVector tau = M * qdd + coriolis_matrix(model, q, qd) * qd +
                            gravity_torque(model, data, q) + friction_torque(model, qd);
    CHECK(relative(rnea(model, data, q, qd, qdd), tau) < 1e-12);
    // Forward dynamics inverts inverse dynamics.
    CHECK(relative(forward_dynamics(model, data, q, qd, tau), qdd) < 1e-9);
  }
}

namespace {

// What one link's actuator inertia adds at (q, q̇, q̈): the whole τ, its part from the actuator
// (τ with it less τ without), and its part of the mass matrix's diagonal.
struct ActuatorInertiaAdded {
  double tau, tau_added, mass_added;
};

ActuatorInertiaAdded actuator_inertia_added(const Actuator& actuator, double q_value,
                                            double qd_value, double qdd_value) {
  RobotDescription d = planar_arm(1, std::array{0.3}.data(), std::array{0.1}.data(),
                                  std::array{0.5}.data(), std::array{0.01}.data());
  d.joints[0].actuator = actuator;
  const Robot robot(d);
  const DynamicsModel model(robot);
  DynamicsData data;
  JointVector q(1), qd(1), qdd(1);
  q << q_value;
  qd << qd_value;
  qdd << qdd_value;
  DynamicsTerms off;
  off.rotor_inertia = false;
  const double tau = rnea(model, data, q, qd, qdd)(0);
  JointMatrix M, M0;
  crba(model, data, q, M);
  crba(model, data, q, M0, nullptr, off);
  return {tau, tau - rnea(model, data, q, qd, qdd, nullptr, off)(0), M(0, 0) - M0(0, 0)};
}

}  // namespace

TEST_CASE("reflected rotor inertia adds N² J_m on the diagonal and N² J_m q̈ to τ") {
  Actuator motor;
  motor.name = "geared";
  motor.stall_torque = 1;
  motor.no_load_speed = 1;
  motor.gear_ratio = 100;
  motor.rotor_inertia = 2e-7;
  const ActuatorInertiaAdded added = actuator_inertia_added(motor, 0.3, 0.0, 2.0);
  CHECK(added.tau_added == doctest::Approx(100.0 * 100.0 * 2e-7 * 2.0).epsilon(1e-12));
  CHECK(added.mass_added == doctest::Approx(2e-3).epsilon(1e-12));
}

TEST_CASE("an armature is the output-side inertia: A on the diagonal and A q̈ in τ") {
  // BAM's STS3215 (params/feetech_sts3215_7_4V/m1.json, commit 1b5a1ce): armature
  // 0.02840336348682085 kg·m² at the output, of a 1:345 gearbox.
  const double A = 0.02840336348682085;
  Actuator servo;
  servo.name = "STS3215";
  servo.stall_torque = 1.9;
  servo.no_load_speed = 5.4;
  servo.gear_ratio = 345;
  servo.armature = A;
  const ActuatorInertiaAdded with_armature = actuator_inertia_added(servo, 0.3, 0.7, 2.0);
  servo.armature.reset();
  servo.rotor_inertia = A / (345.0 * 345.0);
  const ActuatorInertiaAdded with_rotor = actuator_inertia_added(servo, 0.3, 0.7, 2.0);
  CHECK(with_armature.tau_added == doctest::Approx(A * 2.0).epsilon(1e-12));
  CHECK(with_armature.tau == doctest::Approx(with_rotor.tau).epsilon(1e-14));
  CHECK(with_armature.mass_added == doctest::Approx(A).epsilon(1e-12));
}

TEST_CASE("Coulomb friction: sign, and the smooth tanh option") {
  RobotDescription d = planar_arm(1, std::array{0.3}.data(), std::array{0.1}.data(),
                                  std::array{0.5}.data(), std::array{0.01}.data());
  d.joints[0].friction = {0.2, 0.05};
  const Robot robot(d);
  const DynamicsModel model(robot);
  JointVector qd(1);
  qd << -0.5;
  CHECK(friction_torque(model, qd)(0) == doctest::Approx(0.2 * -0.5 - 0.05));
  DynamicsTerms smooth;
  smooth.smooth_coulomb = true;
  smooth.coulomb_epsilon = 0.1;
  CHECK(friction_torque(model, qd, smooth)(0) ==
        doctest::Approx(0.2 * -0.5 + 0.05 * std::tanh(-5.0)));
  qd << 0.0;
  CHECK(friction_torque(model, qd)(0) == 0.0);
}

TEST_CASE("bad input: wrong lengths, NaN, a massless chain") {
  const Robot s5 = load_robot(test::source_path("robots/sainsmart_s5.json"));
  const DynamicsModel model(s5);
  DynamicsData data;
  const JointVector z4 = JointVector::Zero(4), z3 = JointVector::Zero(3);
  CHECK_THROWS_AS(rnea(model, data, z3, z4, z4), InputError);
  JointVector bad = z4;
  bad(2) = std::nan("");
  CHECK_THROWS_AS(rnea(model, data, z4, bad, z4), InputError);
  RobotDescription d = s5.description();
  for (auto& j : d.joints) j.link = RigidBody{};
  const Robot massless(d);
  const DynamicsModel empty(massless);
  CHECK_THROWS_AS(forward_dynamics(empty, data, z4, z4, z4), InputError);
}

TEST_CASE("Corke's Puma 560: gravity load at the zero pose, as his toolbox prints it") {
  // Corke, Robotics, Vision and Control (2011), section 9.2.2: p560.gravload(qz) =
  // [0 37.4837 0.2489 0 0 0] N·m.
  const Robot puma = load_robot(test::source_path("robots/puma560.json"));
  const DynamicsModel model(puma);
  CHECK(detail::constants(model)
            .revolute_dh_chain);  // so these numbers come from the DH chain's recursions
  DynamicsData data;
  const JointVector g = gravity_torque(model, data, JointVector::Zero(6));
  const double printed[] = {0, 37.4837, 0.2489, 0, 0, 0};
  for (int i = 0; i < 6; ++i) CHECK(std::abs(g(i) - printed[i]) <= 0.5e-4);
}

TEST_CASE(
    "the dynamics' sincos agrees with std::sin and std::cos to about one unit in the last place") {
  std::mt19937 rng(17);
  double worst = 0.0;
  for (const double range : {1.0, 10.0, 1e3, 1e5}) {
    std::uniform_real_distribution<double> x(-range, range);
    for (int i = 0; i < 200000; ++i) {
      const double v = x(rng);
      const auto [s, c] = detail::fast_sincos(v);
      worst = std::max({worst, std::abs(s - std::sin(v)), std::abs(c - std::cos(v))});
    }
  }
  // Multiples of π/2, where one of the two is zero and the other ±1.
  for (int k = -1000; k <= 1000; ++k) {
    const double v = k * kPi / 2;
    const auto [s, c] = detail::fast_sincos(v);
    worst = std::max({worst, std::abs(s - std::sin(v)), std::abs(c - std::cos(v))});
  }
  CHECK(worst <= 2.3e-16);
  // Beyond its range and for non-finite input it is the library's.
  CHECK(detail::fast_sincos(3e7).s == std::sin(3e7));
  CHECK(std::isnan(detail::fast_sincos(std::nan("")).c));
}
