// The sag an arm settles at under its servos' position controllers (servo_sag.hpp), against
// hand solutions: the firmware law τm = k·(goal − q), k = (kt·V/R)·kp·error_gain, balancing the
// arm's weight within BAM's Coulomb band ±F, solved here on its own (bisection, Newton) from the
// catalog's STS3215-C001 figures: BAM's kt 1.21164135295077 N·m/A and R 2.6761663274455603 Ω
// and Coulomb friction 0.05239296084748866 N·m (robots/bam/feetech_sts3215_7_4V/m1.json), 7.4 V,
// BAM's STS3215 error gain 0.166 duty/rad per kp and max duty 0.97, the factory kp 32.

#include <doctest/doctest.h>

#include <cmath>

#include "armcap/dynamics/servo_sag.hpp"
#include "armcap/io/catalog_file.hpp"
#include "planar_arm.hpp"
#include "support.hpp"

namespace {

constexpr double kKt = 1.21164135295077, kR = 2.6761663274455603, kV = 7.4;
constexpr double kCoulomb = 0.05239296084748866, kGain = 0.166;
constexpr double kG = 9.81;  // planar_arm's gravity

armcap::Robot arm_of_c001(int links, const double* l, const double* m,
                          std::optional<double> kp = std::nullopt) {
  static const armcap::ActuatorCatalog catalog =
      armcap::load_catalog(armcap::test::source_path("robots/actuators.json"));
  const double I[2] = {1e-6, 1e-6};
  armcap::RobotDescription d = armcap::test::planar_arm(links, l, l, m, I);
  for (auto& j : d.joints) {
    j.actuator = *catalog.find("STS3215-C001");
    j.kp = kp;
  }
  return armcap::Robot(d);
}

double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST_CASE("sag: one servo holding a lever, lifting and lowering, as worked by hand") {
  // A 0.5 kg point mass on a 0.2 m lever sent horizontal (q = 0): gravity's torque at q is
  // m·g·L·cos q, and at rest k·e = m·g·L·cos(−e) ± F, e = goal − q.
  const double l[1] = {0.2}, m[1] = {0.5};
  for (const std::optional<double> kp : {std::optional<double>(), std::optional<double>(16.0)}) {
    const armcap::Robot robot = arm_of_c001(1, l, m, kp);
    const armcap::DynamicsModel model(robot);
    const double k = kKt * kV / kR * kp.value_or(32.0) * kGain;
    const armcap::JointVector goal = armcap::JointVector::Zero(1);
    for (const double side : {1.0, -1.0}) {
      const auto balance = [&](double e) {
        return k * e - (m[0] * kG * l[0] * std::cos(-e) + side * kCoulomb);
      };
      const double by_hand = bisect(balance, 0.0, 0.5);
      const auto r = armcap::servo_sag(
          model, goal, side > 0 ? armcap::Arrival::Lifting : armcap::Arrival::Lowering);
      REQUIRE(r.held);
      CHECK(r.error(0) == doctest::Approx(by_hand).epsilon(1e-9));
      // The lever's tip drops by the chord of the angle.
      CHECK(r.tool_distance == doctest::Approx(2 * l[0] * std::sin(by_hand / 2)).epsilon(1e-9));
    }
  }
}

TEST_CASE("sag: beyond the servo's stall torque the lever falls, and the output says what binds") {
  // 1.1 kg on 0.2 m: 2.158 N·m, more than the C001's 1.912 N·m stall torque, less than its
  // largest duty's kt·V/R·0.97 = 3.250 N·m: the stall torque binds.
  const double l[1] = {0.2}, m[1] = {1.1};
  const armcap::Robot robot = arm_of_c001(1, l, m);
  const auto r = armcap::servo_sag(armcap::DynamicsModel(robot), armcap::JointVector::Zero(1),
                                   armcap::Arrival::Lowering);
  CHECK_FALSE(r.held);
  CAPTURE(r.reason);
  CHECK(r.reason.find("beyond the stall torque (1.912 N·m)") != std::string::npos);
}

TEST_CASE("sag: a two-joint arm's static sag against a hand solution by Newton's method") {
  // Point masses 0.3 kg and 0.2 kg at the ends of 0.15 m and 0.12 m links, sent to
  // q = (20°, −50°): τ1 = g·(m1·l1·c1 + m2·(l1·c1 + l2·c12)), τ2 = g·m2·l2·c12, and each joint
  // k·e_i = τ_i(goal − e) + s_i·F, s_i the sign of τ_i lifting, its opposite lowering.
  const double l[2] = {0.15, 0.12}, m[2] = {0.3, 0.2};
  const armcap::Robot robot = arm_of_c001(2, l, m);
  const armcap::DynamicsModel model(robot);
  const double k = kKt * kV / kR * 32.0 * kGain;
  armcap::JointVector goal(2);
  goal << 20.0 * M_PI / 180, -50.0 * M_PI / 180;
  const auto torques = [&](const Eigen::Vector2d& q) {
    const double c1 = std::cos(q(0)), c12 = std::cos(q(0) + q(1));
    return Eigen::Vector2d(kG * (m[0] * l[0] * c1 + m[1] * (l[0] * c1 + l[1] * c12)),
                           kG * m[1] * l[1] * c12);
  };
  for (const double side : {1.0, -1.0}) {
    const auto residual = [&](const Eigen::Vector2d& e) {
      const Eigen::Vector2d t = torques(Eigen::Vector2d(goal(0), goal(1)) - e);
      return Eigen::Vector2d(k * e(0) - t(0) - side * (t(0) > 0 ? 1 : -1) * kCoulomb,
                             k * e(1) - t(1) - side * (t(1) > 0 ? 1 : -1) * kCoulomb);
    };
    Eigen::Vector2d e = Eigen::Vector2d::Zero();
    for (int it = 0; it < 50; ++it) {
      Eigen::Matrix2d J;
      for (int c = 0; c < 2; ++c) {
        Eigen::Vector2d h = Eigen::Vector2d::Zero();
        h(c) = 1e-7;
        J.col(c) = (residual(e + h) - residual(e - h)) / 2e-7;
      }
      e -= J.lu().solve(residual(e));
    }
    REQUIRE(residual(e).norm() < 1e-12);
    const auto r = armcap::servo_sag(
        model, goal, side > 0 ? armcap::Arrival::Lifting : armcap::Arrival::Lowering);
    REQUIRE(r.held);
    CHECK(r.error(0) == doctest::Approx(e(0)).epsilon(1e-8));
    CHECK(r.error(1) == doctest::Approx(e(1)).epsilon(1e-8));
  }
}
