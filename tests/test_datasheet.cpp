// The datasheet's figures against closed forms worked by hand, brute force and the payload
// command: force along the axes, accelerations from rest, the speed polytope, the dynamic
// payload, the rated payload.

#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <random>

#include <Eigen/SVD>

#include "armcap/capacity/dynamic_payload.hpp"
#include "armcap/capacity/tool_capability.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/dynamics/crba.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "armcap/kinematics/zonotope.hpp"
#include "armcap/model/torque_limits.hpp"
#include "armcap/sizing/datasheet.hpp"
#include "planar_arm.hpp"
#include "random_arms.hpp"
#include "support.hpp"

using namespace armcap;

namespace {

constexpr double kG = 9.81;
// Spong, Hutchinson, Vidyasagar §7.4.1's two-link arm.
constexpr double l[] = {0.3, 0.25}, lc[] = {0.15, 0.1}, m[] = {0.8, 0.5}, I[] = {6e-3, 3e-3};
constexpr double tau_max[] = {4.0, 1.5};

struct PlanarCase {
  Robot robot{test::planar_arm(2, l, lc, m, I)};
  Task task = [] {
    Task t;
    t.torque_limits = {tau_max[0], tau_max[1]};
    return t;
  }();
  TorqueLimits limits{robot, task};
  DynamicsModel model{robot};
  DynamicsData data;
};

}  // namespace

TEST_CASE("the force along each axis equals min over joints of (τmax − g·sign)/|Jᵀd| by hand") {
  PlanarCase c;
  const double q1 = 0.4, q2 = -0.9;
  const double c1 = std::cos(q1), s1 = std::sin(q1), c12 = std::cos(q1 + q2),
               s12 = std::sin(q1 + q2);
  // Spong eq. 7.87: the gravity torques; the Jacobian of x = l1·c1 + l2·c12, y = l1·s1 + l2·s12.
  const double g1 = (m[0] * lc[0] + m[1] * l[0]) * kG * c1 + m[1] * lc[1] * kG * c12;
  const double g2 = m[1] * lc[1] * kG * c12;
  const double jx[] = {-l[0] * s1 - l[1] * s12, -l[1] * s12};
  const double jy[] = {l[0] * c1 + l[1] * c12, l[1] * c12};
  JointVector q(2);
  q << q1, q2;
  const Jacobian J = jacob0(c.robot, q);
  const JointVector g = gravity_torque(c.model, c.data, q);
  for (int k = 0; k < 4; ++k) {  // ±x, ±y: the arm's plane
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    const double* lever = k < 2 ? jx : jy;
    double expected = std::numeric_limits<double>::infinity();
    const double gs[] = {g1, g2};
    for (int j = 0; j < 2; ++j) {
      const double cj = sign * lever[j];
      expected = std::min(expected, (tau_max[j] - gs[j] * (cj > 0 ? 1 : -1)) / std::abs(cj));
    }
    const DirectionalForce f = tool_force_along(J, g, c.limits, axis_direction(k));
    CAPTURE(k);
    CHECK(f.newtons == doctest::Approx(expected).epsilon(1e-12));
  }
  // Along z no joint of a planar arm feels it: the structure carries it.
  CHECK(std::isinf(tool_force_along(J, g, c.limits, axis_direction(4)).newtons));
}

TEST_CASE(
    "each joint's acceleration from rest equals min over joints of (τmax − |g|)/|M| by hand") {
  PlanarCase c;
  const double q1 = -0.3, q2 = 1.1;
  const double c1 = std::cos(q1), c2 = std::cos(q2), c12 = std::cos(q1 + q2);
  const double gs[] = {(m[0] * lc[0] + m[1] * l[0]) * kG * c1 + m[1] * lc[1] * kG * c12,
                       m[1] * lc[1] * kG * c12};
  // Spong eq. 7.84's inertia matrix.
  const double d11 = m[0] * lc[0] * lc[0] +
                     m[1] * (l[0] * l[0] + lc[1] * lc[1] + 2 * l[0] * lc[1] * c2) + I[0] + I[1];
  const double d12 = m[1] * (lc[1] * lc[1] + l[0] * lc[1] * c2) + I[1];
  const double d22 = m[1] * lc[1] * lc[1] + I[1];
  const double D[2][2] = {{d11, d12}, {d12, d22}};
  JointVector q(2);
  q << q1, q2;
  JointMatrix M;
  crba(c.model, c.data, q, M);
  const JointVector a = rest_joint_accelerations(M, gravity_torque(c.model, c.data, q), c.limits);
  for (int i = 0; i < 2; ++i) {
    double expected = std::numeric_limits<double>::infinity();
    for (int j = 0; j < 2; ++j)
      expected = std::min(expected, (tau_max[j] - std::abs(gs[j])) / std::abs(D[j][i]));
    CHECK(a(i) == doctest::Approx(expected).epsilon(1e-12));
  }
}

TEST_CASE("the tool's speed and acceleration limits equal brute force over the box's corners") {
  std::mt19937 rng(17);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 20; ++trial) {
    const Robot robot(test::random_arm(rng, 3 + trial % 4, false));
    const int n = robot.dof();
    const JointVector q = test::random_configuration(rng, robot);
    JointVector speed(n);
    for (int i = 0; i < n; ++i) speed(i) = 0.5 + std::abs(gauss(rng));
    const Jacobian J = jacob0(robot, q);
    const ToolRates rates = tool_speed(J, speed);
    // Every corner of the joint-speed box by itself.
    double farthest = 0.0;
    for (int s = 0; s < (1 << n); ++s) {
      JointVector qd(n);
      for (int i = 0; i < n; ++i) qd(i) = (s >> i & 1) ? speed(i) : -speed(i);
      farthest = std::max(farthest, (J.topRows<3>() * qd).norm());
    }
    CHECK(rates.largest == doctest::Approx(farthest).epsilon(1e-12));
    // The speed in every direction: the least, over directions, of the box's support
    // Σ|d·J_i|·q̇max_i (no direction goes below it), found by sampling the sphere and then a
    // shrinking random pattern search from the best sample (the minimum is a kink).
    const auto support = [&](const Eigen::Vector3d& d) {
      double h = 0.0;
      for (int i = 0; i < n; ++i) h += std::abs(d.dot(J.col(i).head<3>())) * speed(i);
      return h;
    };
    Eigen::Vector3d best = Eigen::Vector3d::UnitX();
    for (int k = 0; k < 5000; ++k) {
      const Eigen::Vector3d d = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
      if (support(d) < support(best)) best = d;
    }
    for (double step = 0.05; step > 1e-12; step *= 0.7)
      for (int k = 0; k < 60; ++k) {
        const Eigen::Vector3d d =
            (best + step * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng))).normalized();
        if (support(d) < support(best)) best = d;
      }
    const double least = support(best);
    CHECK(rates.guaranteed <= least + 1e-12);
    CHECK(rates.guaranteed == doctest::Approx(least).epsilon(1e-6));
  }
}

TEST_CASE("from rest the tool's acceleration equals brute force over the torque box's corners") {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 10; ++trial) {
    RobotDescription d = test::random_arm(rng, 3 + trial % 3, false);
    Task task;
    for (std::size_t j = 0; j < d.joints.size(); ++j) task.torque_limits.push_back(5.0 + j);
    const Robot robot(d);
    const TorqueLimits limits(robot, task);
    const DynamicsModel model(robot);
    DynamicsData data;
    const JointVector q = test::random_configuration(rng, robot);
    const int n = robot.dof();
    JointMatrix M;
    crba(model, data, q, M);
    const Jacobian J = jacob0(robot, q);
    const ToolRates r = tool_acceleration_at_rest(J, M, gravity_torque(model, data, q), limits);
    // Forward dynamics at every corner of the torque box, at rest.
    double farthest = 0.0;
    for (int s = 0; s < (1 << n); ++s) {
      JointVector tau(n);
      for (int i = 0; i < n; ++i)
        tau(i) = (s >> i & 1) ? task.torque_limits[i] : -task.torque_limits[i];
      const JointVector qdd = forward_dynamics(model, data, q, JointVector::Zero(n), tau);
      farthest = std::max(farthest, (J.topRows<3>() * qdd).norm());
    }
    CHECK(r.largest == doctest::Approx(farthest).epsilon(1e-9));
  }
}

TEST_CASE("zonotopes: a box's farthest corner and inscribed ball, and a flat one's") {
  ZonotopeGenerators box(3, 3);
  box << 1, 0, 0, 0, 2, 0, 0, 0, 3;
  CHECK(zonotope_farthest(box, Eigen::Vector3d::Zero()) == doctest::Approx(std::sqrt(14.0)));
  CHECK(zonotope_inradius(box, Eigen::Vector3d::Zero()) == doctest::Approx(1.0));
  // Shifted by 0.4 along x: the nearest face is 0.6 away.
  CHECK(zonotope_inradius(box, Eigen::Vector3d(0.4, 0, 0)) == doctest::Approx(0.6));
  // Outside it: no ball.
  CHECK(zonotope_inradius(box, Eigen::Vector3d(1.5, 0, 0)) == 0.0);
  ZonotopeGenerators flat(3, 2);
  flat << 1, 0, 0, 1, 0, 0;
  CHECK(zonotope_inradius(flat, Eigen::Vector3d::Zero()) == 0.0);
}

TEST_CASE("the dynamic payload of a pendulum equals its closed form along the test motion") {
  // One link of mass ma, center la, inertia Ia about its center, the payload at L, its joint
  // within ±90° of horizontal, on a servo of stall torque T and no-load speed w0 (no friction):
  // τ = (Ia + ma·la² + m·L²)·q̈ + (ma·la + m·L)·g·cos q within T·(1 − |q̇|/w0). Held still, the
  // worst pose is horizontal. The test motion (dynamic_payload.hpp): from −45° to +45° through
  // it, one trapezoid cruising at w0/2, accelerating at half the largest acceleration a* with
  // which the unloaded link keeps its limit at each of the definition's 401 samples, evaluated
  // here from the closed form: q(t) = −45° + 90°·σ(t), σ the unit trapezoid.
  const double L = 0.2, la = 0.1, ma = 0.3, Ia = 1e-3, T = 2.0, w0 = 6.0;
  const double I0 = Ia + ma * la * la, G0 = ma * kG * la, span = kPi / 2;
  RobotDescription d;
  d.gravity = Eigen::Vector3d(0, -kG, 0);
  JointDescription j;
  j.name = "j1";
  j.dh.a = L;
  j.limits = {-kPi / 2, kPi / 2, std::nullopt};
  j.link.mass = ma;
  j.link.com = Eigen::Vector3d(la - L, 0, 0);
  j.link.inertia = Eigen::Vector3d(Ia / 2, Ia / 2, Ia).asDiagonal();
  Actuator servo;
  servo.name = "servo";
  servo.stall_torque = T;
  servo.no_load_speed = w0;
  j.actuator = servo;
  d.joints.push_back(j);
  const Robot robot(d);
  const double speed = 0.5 * w0 / span;  // of σ, the line's coordinate
  // Per sample of the motion at σ̈ = a: the torque's parts τ₀ + m·τ₁ and the envelope there.
  struct Sample {
    double t0, t1, limit;
  };
  const auto samples = [&](double a) {
    const TrapezoidalProfile sigma = TrapezoidalProfile::fastest(0.0, 1.0, speed, a);
    std::vector<Sample> out;
    for (int k = 0; k < kDynamicTestSamples; ++k) {
      const ProfilePoint p = sigma.at(sigma.T * k / (kDynamicTestSamples - 1));
      const double q = -kPi / 4 + span * p.q, qd = span * p.qd, qdd = span * p.qdd;
      out.push_back({I0 * qdd + G0 * std::cos(q), L * L * qdd + kG * L * std::cos(q),
                     T * (1 - std::abs(qd) / w0)});
    }
    return out;
  };
  const auto unloaded_holds = [&](double a) {
    for (const Sample& x : samples(a))
      if (std::abs(x.t0) > x.limit * (1 + 1e-6)) return false;
    return true;
  };
  double lo = 1e-3 * speed * speed, hi = 2 * lo;
  REQUIRE(unloaded_holds(lo));
  while (unloaded_holds(hi)) lo = hi, hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i)
    (unloaded_holds(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
  // The largest m with |τ₀ + m·τ₁| within the envelope at every sample, at σ̈ = a*/2.
  double expected = std::numeric_limits<double>::infinity();
  for (const Sample& x : samples(0.5 * lo)) {
    if (x.t1 > 0) expected = std::min(expected, (x.limit - x.t0) / x.t1);
    if (x.t1 < 0) expected = std::min(expected, (x.limit + x.t0) / -x.t1);
  }
  const double rated = (T - G0) / (kG * L);
  REQUIRE(expected < rated);  // the motion, not the hold, sets it here
  DatasheetOptions options;
  options.survey_poses = 101;
  options.volume_poses = 1000;
  const Datasheet sheet = datasheet(robot, ActuatorCatalog{}, options);
  REQUIRE(sheet.payload.rated_peak);
  CHECK(sheet.payload.rated_peak->payload_kg == doctest::Approx(rated).epsilon(1e-9));
  REQUIRE(sheet.payload.dynamic.value);
  // 1e-7: the rated pose, through which the motion passes, is an optimizer's (within 1e-8 rad of
  // horizontal), and a* a bisection to 1e-12.
  CHECK(*sheet.payload.dynamic.value == doctest::Approx(expected).epsilon(1e-7));
}

TEST_CASE("spec's rated payload is payload --method optimize --region limits on the same task") {
  const std::string robot = test::source_path("robots/so101.json");
  const std::string task = test::source_path("robots/tasks/so101_pick_place.json");
  const auto spec = test::run_cli("--json spec " + robot + " --task " + task);
  REQUIRE(spec.exit_code == 0);
  const auto payload =
      test::run_cli("--json payload " + robot + " " + task + " --method optimize --region limits");
  REQUIRE(payload.exit_code == 0);
  const nlohmann::json s = nlohmann::json::parse(spec.output);
  const nlohmann::json p = nlohmann::json::parse(payload.output);
  CHECK(s["payload"]["rated"]["peak_kg"].get<double>() ==
        doctest::Approx(p["rated"]["peak"]["payload_kg"].get<double>()).epsilon(1e-12));
}

TEST_CASE("the OpenManipulator-X's datasheet against ROBOTIS's own sheet") {
  // ROBOTIS e-Manual, OpenMANIPULATOR-X Specification: reach 380 mm, joint speed 46 rpm, the
  // claims the robot file carries. The reach is computed from the URDF-derived link lengths, the
  // speed from the XM430-W350's catalog entry at 12 V (its e-Manual page).
  const auto r =
      test::run_cli("--json spec " + test::source_path("robots/open_manipulator_x.json"));
  REQUIRE(r.exit_code == 0);
  const nlohmann::json s = nlohmann::json::parse(r.output);
  CHECK(s["reach_m"].get<double>() == doctest::Approx(0.380).epsilon(0.005));
  std::map<std::string, nlohmann::json> claims;
  for (const nlohmann::json& c : s["claims"]) claims[c["what"].get<std::string>()] = c;
  REQUIRE(claims.size() == 5);
  CHECK(claims["reach"]["claim"].get<double>() == doctest::Approx(0.380));
  CHECK(claims["reach"]["ratio"].get<double>() == doctest::Approx(1.0).epsilon(0.005));
  CHECK(claims["max_speed"]["claim"].get<double>() == doctest::Approx(46 * 2 * M_PI / 60));
  CHECK(claims["payload"]["claim"].get<double>() == doctest::Approx(0.5));
  // The ratio is armcap's figure over the claim.
  CHECK(claims["payload"]["ratio"].get<double>() ==
        doctest::Approx(s["payload"]["quoted"]["kg"].get<double>() / 0.5));
  // DH tables are given for both conventions, and the force table's pose is the rated
  // payload's worst pose.
  CHECK(s["dh"]["standard"]["joints"].size() == 4);
  CHECK(s["dh"]["modified"]["joints"].size() == 4);
  CHECK(s["force"]["pose"] == s["payload"]["rated"]["worst_pose"]);
}

TEST_CASE("a robot file's claims survive convert, to JSON and to URDF") {
  test::ScratchDir dir;
  const std::string robot = test::source_path("robots/open_manipulator_x.json");
  for (const char* to : {"json", "urdf"}) {
    const std::string out = dir.path(std::string("omx.") + to);
    REQUIRE(test::run_cli("convert " + robot + " --to " + to + " --out " + out).exit_code == 0);
    const auto r = test::run_cli("--json spec " + out + " --poses 50 --catalog " +
                                 test::source_path("robots/actuators.json"));
    REQUIRE(r.exit_code == 0);
    CAPTURE(to);
    CHECK(nlohmann::json::parse(r.output)["claims"].size() == 5);
  }
}

TEST_CASE("a compliant lever's datasheet: its rated payload and its sag in closed form") {
  // A lever of length L (its own mass ma at la) on one servo of stall torque T and gear-train
  // stiffness k, turning in a vertical plane within ±90°. Held still, the worst pose is level:
  // the rated payload is (T − ma·g·la)/(g·L), and there the servo carries exactly T, so the
  // gears give by T/k and the tool point drops along the chord 2·L·sin(T/(2k)).
  const double L = 0.15, la = 0.07, ma = 0.05, T = 1.2, k = 40.0;
  RobotDescription d;
  d.name = "compliant lever";
  d.gravity = Eigen::Vector3d(0, -kG, 0);
  JointDescription j;
  j.name = "lever";
  j.dh.a = L;
  j.limits = {-kPi / 2, kPi / 2, std::nullopt};
  j.link.mass = ma;
  j.link.com = Eigen::Vector3d(la - L, 0, 0);
  Actuator servo;
  servo.name = "servo";
  servo.stall_torque = T;
  servo.no_load_speed = 6.0;
  servo.stiffness = k;
  j.actuator = servo;
  d.joints.push_back(j);
  const Robot robot(d);
  DatasheetOptions options;
  options.survey_poses = 20001;  // an odd count: the grid holds the level pose
  options.volume_poses = 1000;
  const Datasheet sheet = datasheet(robot, ActuatorCatalog{}, options);
  REQUIRE(sheet.payload.rated_peak);
  const double rated = (T - ma * kG * la) / (kG * L);
  CHECK(sheet.payload.rated_peak->payload_kg == doctest::Approx(rated).epsilon(1e-9));
  REQUIRE(sheet.accuracy_max_m.value);
  CHECK(*sheet.accuracy_max_m.value ==
        doctest::Approx(2 * L * std::sin(T / (2 * k))).epsilon(1e-9));
  // The force it pushes with upwards (+y, against gravity), level and unloaded: (T − ma·g·la)/L.
  CHECK(sheet.force_max[2].newtons == doctest::Approx((T - ma * kG * la) / L).epsilon(1e-9));
}

TEST_CASE("held still for good, a servo with thermal data holds what its heat allows") {
  // The STS3215-C018 lever bench (TheRobotStudio/SO-ARM100 issue #134): the rated continuous
  // payload solves the steady state of a constant hold in closed form; `thermal` steps the
  // hold task's cycle to its periodic steady state and bisects on the payload.
  const std::string robot = test::source_path("robots/sts3215_bench.json");
  const std::string task = test::source_path("robots/tasks/sts3215_hold_1kg.json");
  const auto spec = test::run_cli("--json spec " + robot + " --task " + task + " --poses 101");
  const auto thermal = test::run_cli("--json thermal " + robot + " " + task);
  REQUIRE(spec.exit_code == 0);
  REQUIRE(thermal.exit_code == 0);
  const double held = nlohmann::json::parse(spec.output)["payload"]["rated"]["continuous_kg"];
  const double heat = nlohmann::json::parse(thermal.output)["thermal_payload_kg"];
  CHECK(held == doctest::Approx(heat).epsilon(1e-6));
}

TEST_CASE("spec --markdown writes the datasheet and its workspace plot beside it") {
  test::ScratchDir dir;
  const std::string md = dir.path("sheet.md");
  const auto r = test::run_cli("spec " + test::source_path("robots/so101.json") +
                               " --poses 200 --markdown " + md);
  REQUIRE(r.exit_code == 0);
  const std::string text = test::read_file(md);
  CHECK(text.find("## Datasheet") != std::string::npos);
  CHECK(text.find("![workspace](sheet_workspace.svg)") != std::string::npos);
  CHECK(test::read_file(dir.path("sheet_workspace.svg")).find("<svg") != std::string::npos);
}

TEST_CASE("spec answers for every bundled arm, those without torque limits too") {
  for (const char* file :
       {"robots/sainsmart_s5.json", "robots/ipn_anthropomorphic_4dof.json", "robots/puma560.json",
        "robots/open_manipulator_x.json", "robots/so101.json", "robots/so101_12v.json",
        "robots/sts3215_bench.json", "robots/urdf/so101_new_calib.urdf",
        "robots/urdf/open_manipulator_x.urdf"}) {
    CAPTURE(file);
    const std::string robot = test::source_path(file);
    CHECK(test::run_cli("spec " + robot + " --poses 300").exit_code == 0);
    const auto r = test::run_cli("--json spec " + robot + " --poses 300");
    REQUIRE(r.exit_code == 0);
    const nlohmann::json s = nlohmann::json::parse(r.output);
    CHECK(s["dof"].get<int>() > 0);
    CHECK(s["dh"]["standard"].is_object());
  }
}

TEST_CASE("spec says on the line that accelerations leave out a rotor no one gives") {
  // The OpenManipulator-X's XM430s give no armature (ROBOTIS publishes none); the STS3215s of
  // both SO-101s give BAM's identified one (robots/bam, each voltage's m1.json).
  const auto omx =
      test::run_cli("--json spec " + test::source_path("robots/open_manipulator_x.json"));
  REQUIRE(omx.exit_code == 0);
  const nlohmann::json note = nlohmann::json::parse(omx.output)["tool"]["acceleration_note"];
  REQUIRE(note.is_string());
  CHECK(note.get<std::string>().find("joints 1, 2, 3, 4 give no armature") == 0);
  const auto text = test::run_cli("spec " + test::source_path("robots/open_manipulator_x.json"));
  CHECK(text.output.find("(optimistic: no rotor inertia)") != std::string::npos);
  for (const char* file : {"robots/so101.json", "robots/so101_12v.json"}) {
    CAPTURE(file);
    const auto r = test::run_cli("--json spec " + test::source_path(file) + " --poses 300");
    REQUIRE(r.exit_code == 0);
    CHECK(nlohmann::json::parse(r.output)["tool"]["acceleration_note"].is_null());
  }
}

TEST_CASE("spec's words where a figure is missing, and its stalled current as power gives it") {
  // The Puma 560 file gives no torque limit: the quoted payload and the gap say why, once.
  const auto puma = test::run_cli("spec " + test::source_path("robots/puma560.json"));
  REQUIRE(puma.exit_code == 0);
  CHECK(puma.output.find("quoted: none: no joint has a torque limit (a servo or an effort "
                         "limit)\n") != std::string::npos);
  CHECK(puma.output.find("the gap: no definition has a figure:") != std::string::npos);
  // The 12 V SO-101's wired supply: every servo stalled through its wiring and at the supply's
  // full voltage, the two figures power prints (one question, one answer).
  const std::string robot = test::source_path("robots/so101_12v.json");
  const auto spec = test::run_cli("--json spec " + robot + " --poses 300");
  const auto power =
      test::run_cli("--json power " + robot + " " +
                    test::source_path("robots/tasks/so101_12v_lift_hold_lower.json"));
  REQUIRE(spec.exit_code == 0);
  REQUIRE(power.exit_code == 0);
  const nlohmann::json s = nlohmann::json::parse(spec.output)["power"];
  const nlohmann::json b = nlohmann::json::parse(power.output)["bus"];
  CHECK(s["all_stalled_A"].get<double>() == b["all_stalled_wired_A"].get<double>());
  CHECK(s["all_stalled_at_supply_A"].get<double>() == b["all_stalled_A"].get<double>());
}

TEST_CASE("spec flags a force near a singular pose instead of quoting it") {
  // The SainSmart's rated worst pose, (0°, 0.27°, 89.73°, −0.27°), is a fraction of a degree
  // from a singular one: along x its joints feel under 1 % of a unit force, so the thousands of
  // newtons its hobby servos would push with there are the structure's; along z they are not.
  const auto r = test::run_cli("--json spec " + test::source_path("robots/sainsmart_s5.json"));
  REQUIRE(r.exit_code == 0);
  const nlohmann::json f = nlohmann::json::parse(r.output)["force"];
  CHECK(f["near_singular"]["+x"].get<bool>());
  CHECK(f["max_N"]["+x"].get<double>() > 1000.0);
  CHECK_FALSE(f["near_singular"]["+z"].get<bool>());
  CHECK(f["max_N"]["+z"].get<double>() < 10.0);
  const auto text = test::run_cli("spec " + test::source_path("robots/sainsmart_s5.json"));
  CHECK(text.output.find(" near-singular  ") != std::string::npos);
}

TEST_CASE("a maker's payload claim is compared with the definition its words name") {
  // Robonine rates the SO-101 at 150 g "at full extension" (roboninecom/SO-ARM-102,
  // docs/specifications.md): the claims table sets it beside the payload held at full reach,
  // which the definitions list gives, and a claim without such words beside the rated one.
  test::ScratchDir dir;
  nlohmann::json robot =
      nlohmann::json::parse(test::read_file(test::source_path("robots/so101.json")));
  robot["urdf"] = test::source_path("robots/urdf/so101_new_calib.urdf");
  robot["claims"] = {
      {"payload", {{"value", "150 g"}, {"source", "Robonine: 150 g at full extension"}}}};
  const auto full = test::run_cli("--json spec " + dir.write_json("full.json", robot) +
                                  " --catalog " + test::source_path("robots/actuators.json"));
  REQUIRE(full.exit_code == 0);
  const nlohmann::json s = nlohmann::json::parse(full.output);
  double at_full_reach = 0.0;
  for (const nlohmann::json& d : s["payload"]["definitions"])
    if (d["name"] == "full_reach") at_full_reach = d["kg"];
  REQUIRE(s["claims"].size() == 1);
  CHECK(s["claims"][0]["definition"] == "full_reach");
  CHECK(s["claims"][0]["armcap"].get<double>() == at_full_reach);
  robot["claims"]["payload"]["source"] = "a maker's one number";
  const auto plain = test::run_cli("--json spec " + dir.write_json("plain.json", robot) +
                                   " --catalog " + test::source_path("robots/actuators.json"));
  REQUIRE(plain.exit_code == 0);
  CHECK(nlohmann::json::parse(plain.output)["claims"][0]["definition"] == "rated (peak)");
}

TEST_CASE("spec --payload-definition quotes the makers' definition asked for") {
  const std::string robot = test::source_path("robots/so101.json");
  const auto r =
      test::run_cli("--json spec " + robot + " --poses 500 --payload-definition full_reach");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json p = nlohmann::json::parse(r.output)["payload"];
  double full = 0.0;
  for (const nlohmann::json& d : p["definitions"])
    if (d["name"] == "full_reach") full = d["kg"];
  CHECK(p["quoted"]["definition"] == "full_reach");
  CHECK(p["quoted"]["kg"].get<double>() == full);
  CHECK(test::run_cli("spec " + robot + " --payload-definition nowhere").exit_code == 2);
}

TEST_CASE("the guaranteed speed and acceleration leave out the poses near a singularity") {
  // The SainSmart stretched straight out (Table 1: θ3 = 90° puts the forearm in line with the
  // upper arm, θ4 = 0 the tool in line with both) cannot move its tool along its own line: there
  // the speed it reaches in every direction is 0 whatever its servos, so a survey's least would
  // be the structure's, not the arm's. The sheet takes its worst well-conditioned pose instead.
  const Robot robot = load_robot(test::source_path("robots/sainsmart_s5.json"));
  const Datasheet sheet =
      datasheet(robot, load_catalog(test::source_path("robots/actuators.json")));
  JointVector speeds(4);
  for (int j = 0; j < 4; ++j)
    speeds(j) = *sheet.joints[static_cast<std::size_t>(j)].max_speed.value;
  JointVector stretched(4);
  stretched << 0.0, 0.0, kPi / 2, 0.0;
  CHECK(tool_speed(jacob0(robot, stretched), speeds).guaranteed ==
        doctest::Approx(0.0).epsilon(1e-12));
  REQUIRE(sheet.tool_guaranteed_speed.value);
  CHECK(*sheet.tool_guaranteed_speed.value > 0.0);
  CHECK(sheet.ill_conditioned_poses > 0);
  CHECK_FALSE(sheet.guaranteed_near_singular);
  // Its pose keeps 1 % of the largest singular value in the smallest, and there the figure is
  // what the zonotope gives.
  const Jacobian J = jacob0(robot, sheet.tool_guaranteed_speed.pose);
  const Eigen::Vector3d sigma =
      Eigen::JacobiSVD<Eigen::MatrixXd>(J.topRows(3)).singularValues().head(3);
  CHECK(sigma(2) >= kWellConditioned * sigma(0));
  CHECK(tool_speed(J, speeds).guaranteed == doctest::Approx(*sheet.tool_guaranteed_speed.value));
}

TEST_CASE("spec says once why the definitions an arm without torque limits has no figure for") {
  // Corke's Puma 560 gives no torque limit: every payload definition has the same reason, one
  // line naming them; the sag tolerance is still 1 % of its reach, though no sag is computed.
  const std::string puma = test::source_path("robots/puma560.json");
  const auto text = test::run_cli("spec " + puma);
  REQUIRE(text.exit_code == 0);
  const std::string once =
      "rated (peak), rated (continuous), maximum, dynamic, within_reach_fraction, full_reach, "
      "near_base: no joint has a torque limit";
  CHECK(text.output.find(once) != std::string::npos);
  CHECK(text.output.find("  rated (continuous): no joint") == std::string::npos);
  const nlohmann::json sheet = nlohmann::json::parse(test::run_cli("--json spec " + puma).output);
  const double reach_mm = 1000.0 * sheet["reach_m"].get<double>();
  CHECK(text.output.find("within " + fixed(0.01 * reach_mm, 1) + " mm of where it is sent") !=
        std::string::npos);
}

TEST_CASE("repeatability: each servo within half its resolution, in closed form on two links") {
  // Two 10 cm links in a vertical plane, each servo stopping within half a step r/2 of its goal:
  // stretched out, the tip moves r/2 · 0.2 m for the shoulder's half step and r/2 · 0.1 m for the
  // elbow's, in the same direction, so the largest spread is 0.15 m · r (to first order). Backlash
  // (1°) repeats on a return the same way under the same load: it is in the accuracy, not here.
  test::ScratchDir dir;
  const std::string servo = R"({"name": "S", "vendor": "test", "voltage": "6 V",
      "stall_torque": "5 N*m", "no_load_speed": "6 rad/s", "resolution": 0.0015339807878856412,
      "backlash": "1 deg"})";
  const std::string robot = R"({"schema": "armcap.robot/1", "name": "two links",
    "joints": [
      {"name": "shoulder", "dh": {"a": "10 cm", "alpha": 0, "d": 0},
       "limits": {"position": ["-90 deg", "90 deg"]},
       "link": {"mass": "0.1 kg", "com": ["-5 cm", 0, 0]}, "actuator": )" +
                            servo + R"(},
      {"name": "elbow", "dh": {"a": "10 cm", "alpha": 0, "d": 0},
       "limits": {"position": ["-90 deg", "90 deg"]},
       "link": {"mass": "0.1 kg", "com": ["-5 cm", 0, 0]}, "actuator": )" +
                            servo + R"(}]})";
  const auto r = test::run_cli("--json spec " + dir.write("arm.json", robot) + " --poses 441");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json acc = nlohmann::json::parse(r.output)["accuracy_mm"];
  // Exactly, both joints turned by δ = r/2: |L1·e^{iδ} + L2·e^{2iδ} − (L1 + L2)|.
  const double d = 0.5 * 0.0015339807878856412;
  const double dx = 0.1 * std::cos(d) + 0.1 * std::cos(2 * d) - 0.2;
  const double dy = 0.1 * std::sin(d) + 0.1 * std::sin(2 * d);
  CHECK(acc["repeatability"].get<double>() ==
        doctest::Approx(1000.0 * std::hypot(dx, dy)).epsilon(1e-9));
  CHECK(acc["repeatability"].get<double>() ==
        doctest::Approx(1000.0 * 0.15 * 0.0015339807878856412).epsilon(1e-3));
  CHECK(acc["max"].get<double>() > 10.0 * acc["repeatability"].get<double>());
}
