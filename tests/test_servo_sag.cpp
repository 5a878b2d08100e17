// The sag an arm settles at under its servos' position controllers (servo_sag.hpp), against
// hand solutions: the firmware law τm = k·(goal − q), k = (kt·V/R)·kp·error_gain, balancing the
// arm's weight within BAM's Coulomb band ±F, solved here on its own (bisection, Newton) from the
// catalog's STS3215-C001 figures: BAM's kt 1.21164135295077 N·m/A and R 2.6761663274455603 Ω
// and Coulomb friction 0.05239296084748866 N·m (robots/bam/feetech_sts3215_7_4V/m1.json), 7.4 V,
// BAM's STS3215 error gain 0.166 duty/rad per kp and max duty 0.97, the factory kp 32.

#include <doctest/doctest.h>

#include <cmath>

#include "armcap/dynamics/servo_sag.hpp"
#include "armcap/dynamics/servo_tracking.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/report/replay_answer.hpp"
#include "armcap/sizing/datasheet.hpp"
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

TEST_CASE("simulate --goal: one joint through its controller is the replay of the same pendulum") {
  // BAM's pendulum (0.49 kg at 0.1 m, hanging at BAM's zero) on an XL330 at kp 400 and 5 V,
  // sent from hanging to 0.8 rad: the replay (BAM's Euler step, one per entry) and the arm
  // simulation (Dormand-Prince, the same firmware law and motor) of the same one-link arm agree
  // as the replay's step shrinks: its error is first order in the step. Without gearbox
  // friction, which the two apply differently (BAM's clip at the stopping torque, the arm's a
  // smoothed Coulomb term).
  armcap::test::ScratchDir dir;
  const std::string catalog_file = armcap::test::edited_catalog(dir, [](nlohmann::json& a) {
    if (a["name"] == "XL330-M288") a.erase("friction");
  });
  const armcap::ActuatorCatalog catalog = armcap::load_catalog(catalog_file);
  const double l[1] = {0.1}, m[1] = {0.49}, I[1] = {1e-12};
  armcap::RobotDescription d = armcap::test::planar_arm(1, l, l, m, I);
  d.gravity = Eigen::Vector3d(0, -9.80665, 0);  // BAM's g
  d.joints[0].actuator = *catalog.find("XL330-M288");
  d.joints[0].kp = 400;
  const armcap::Robot robot(d);
  const double goal = 0.8, duration = 1.5;  // BAM's angle; the arm's is 90° less
  // The arm: its goal steps from hanging to 0.8 rad over the first 0.1 ms.
  armcap::GoalPath path;
  path.t = Eigen::Vector3d(0.0, 1e-4, duration);
  path.q = Eigen::RowVector3d(-M_PI / 2, goal - M_PI / 2, goal - M_PI / 2);
  armcap::SimulationOptions options;
  options.duration = duration;
  options.output_interval = 0.01;
  options.relative_tolerance = options.absolute_tolerance = 1e-10;
  const armcap::TrackingResult arm =
      armcap::track_goal(armcap::DynamicsModel(robot), path, options);
  double previous = 0.0;
  for (const double dt : {4e-4, 2e-4, 1e-4}) {
    nlohmann::json log = {{"mass", 0.49}, {"length", 0.1}, {"kp", 400}, {"vin", 5.0}, {"dt", dt}};
    const auto entries = static_cast<int>(std::lround(duration / dt)) + 1;
    for (int k = 0; k < entries; ++k)
      log["entries"].push_back({{"timestamp", k * dt},
                                {"position", 0.0},
                                {"goal_position", k == 0 ? 0.0 : goal},
                                {"torque_enable", true}});
    armcap::ReplayQuery q;
    q.logs = {dir.write_json("step.json", log)};
    q.actuator = "XL330-M288";
    const armcap::ReplayAnswer a = armcap::replay_answer(q, catalog);
    double worst = 0.0;
    for (std::size_t s = 0; s < arm.run.t.size(); ++s) {
      const auto k = static_cast<std::size_t>(std::lround(arm.run.t[s] / dt));
      worst = std::max(worst, std::abs(a.logs[0].rollout.position[k] - M_PI / 2 - arm.run.q[s](0)));
    }
    CAPTURE(dt);
    CAPTURE(worst);
    CHECK(worst < 2e-3);
    if (previous > 0.0) CHECK(worst == doctest::Approx(previous / 2).epsilon(0.2));
    previous = worst;
  }
}

TEST_CASE("simulate --goal: a joint without a controlled servo is exit 2 naming it") {
  const auto r = armcap::test::run_cli(
      "simulate " + armcap::test::source_path("robots/sainsmart_s5.json") + " --goal " +
      armcap::test::source_path("robots/tasks/sainsmart_pick_place.json"));
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("--goal: following a motion needs every joint's servo controller; joint 1 "
                      "(waist): its MG996R@4.8V has no position controller") != std::string::npos);
  const auto neither =
      armcap::test::run_cli("simulate " + armcap::test::source_path("robots/so101.json"));
  CHECK(neither.exit_code == 2);
  CHECK(neither.output.find("give --torque") != std::string::npos);
}

TEST_CASE("spec: the payload held within a tolerance of where it is sent, worked by hand") {
  // The 0.2 m lever of the first case with a 0.05 kg point mass at its end: lifted into its
  // worst pose q0, a payload m at the tip rests where k·e = (0.05 + m)·g·L·cos(q0 − e) + F; the
  // tip within T of where it is sent is e ≤ 2·asin(T / 2L), so
  // m = (k·e − F)/(g·L·cos(q0 − e)) − 0.05 at that e.
  const double l[1] = {0.2}, m[1] = {0.05};
  const armcap::Robot robot = arm_of_c001(1, l, m);
  const double k = kKt * kV / kR * 32.0 * kGain;
  armcap::DatasheetOptions options;
  options.survey_poses = 2000;
  options.volume_poses = 2000;
  options.sag_tolerance = 0.003;
  const armcap::Datasheet sheet = armcap::datasheet(robot, armcap::ActuatorCatalog{}, options);
  const armcap::SheetFigure& held = sheet.payload.held_within;
  REQUIRE(held.value);
  const double q0 = held.pose(0);
  CHECK(std::abs(std::cos(q0)) > 0.999);  // the lever horizontal, gravity's worst
  const double e = 2 * std::asin(0.003 / (2 * l[0]));
  const double by_hand =
      (k * e - kCoulomb) / (kG * l[0] * std::cos(q0 - std::copysign(e, std::cos(q0)))) - m[0];
  CHECK(*held.value == doctest::Approx(by_hand).epsilon(1e-5));
  CHECK(sheet.payload.held_within_tolerance_m == 0.003);
}
