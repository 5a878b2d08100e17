// BAM's gearbox friction (Rhoban/bam, bam/model.py) on BAM's own test bench, a pendulum: the
// motor torque of every model m1-m6, at rest and moving both ways, against BAM's budget worked
// by hand for the case's signs, with the MX-64's identified parameters (bam/params/mx64,
// commit 1b5a1ce, copied to tests/data/bam/mx64).

#include <cmath>
#include <random>

#include "armcap/capacity/payload_exact.hpp"
#include "armcap/capacity/payload_problem.hpp"
#include "armcap/dynamics/gearbox_balance.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/dynamics/simulate.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/model/electrical.hpp"
#include "armcap/sizing/requirements.hpp"
#include "armcap/trajectory/trajectory.hpp"
#include "planar_arm.hpp"
#include "support.hpp"

using namespace armcap;
using armcap::test::planar_arm;
using armcap::test::ScratchDir;
using armcap::test::source_path;

namespace {

constexpr double kMass = 1.0, kLength = 0.1, kInertia = 1e-4, kG = 9.81;

nlohmann::json bam_file(int model) {
  return nlohmann::json::parse(
      test::read_file(source_path("tests/data/bam/mx64/m" + std::to_string(model) + ".json")));
}

// A catalog naming the BAM file, loaded as a user's would be.
Actuator mx64(int model) {
  ScratchDir dir;
  nlohmann::json entry = {{"name", "MX-64"},      {"vendor", "ROBOTIS"},
                          {"voltage", 12.0},      {"stall_torque", 6.0},
                          {"no_load_speed", 6.6}, {"friction", {{"bam", ""}}}};
  entry["friction"]["bam"] = source_path("tests/data/bam/mx64/m" + std::to_string(model) + ".json");
  const ActuatorCatalog catalog =
      load_catalog(dir.write_json("catalog.json", nlohmann::json::array({entry})));
  return catalog.actuators.at(0);
}

// The pendulum of BAM's bench: one link, its center of mass kLength from the axis, level at q = 0.
Robot pendulum(const Actuator& servo) {
  RobotDescription d = planar_arm(1, &kLength, &kLength, &kMass, &kInertia);
  d.joints[0].actuator = servo;
  return Robot(d);
}

// The motor torque armcap gives on the pendulum at (q, q̇, q̈).
double armcap_motor_torque(const Robot& robot, double q, double qd, double qdd) {
  const DynamicsModel model(robot);
  DynamicsData data;
  JointVector vq(1), vqd(1), vqdd(1);
  vq << q;
  vqd << qd;
  vqdd << qdd;
  return motor_torques(model, vqd, vqdd, rnea(model, data, vq, vqd, vqdd))(0);
}

// BAM's balance τm = τj + d·q̇ + s·F worked by hand for a load that pulls the pendulum down
// (τe = −E, E > 0) and a motor torque 0 < τm: every absolute value in BAM's budget then has a
// known sign, |external·τe − motor·τm| = external·E + motor·τm, and τm is linear in itself
// (quadratic in m6 when the load backdrives, E > τm).
double worked_by_hand(const nlohmann::json& p, double tj, double E, double qd, double s) {
  const auto v = [&](const char* k) { return p.contains(k) ? p[k].get<double>() : 0.0; };
  const int model = p["model"].get<std::string>()[1] - '0';
  const bool stribeck = model == 2 || model >= 4;
  const double c =
      stribeck ? std::exp(-std::pow(std::abs(qd / v("dtheta_stribeck")), v("alpha"))) : 0.0;
  const double F0 = v("friction_base") + c * v("friction_stribeck");
  // The budget's shares of E and of τm.
  double share_e = 0.0, share_m = 0.0;
  if (model == 3 || model == 4)
    share_e = share_m = v("load_friction_base") + c * v("load_friction_stribeck");
  if (model >= 5) {
    share_e = v("load_friction_external") + c * v("load_friction_external_stribeck");
    share_m = v("load_friction_motor") + c * v("load_friction_motor_stribeck");
  }
  const double rhs = tj + v("friction_viscous") * qd + s * (F0 + share_e * E);
  const double linear = rhs / (1.0 - s * share_m);
  if (model != 6) return linear;
  // m6, the torques opposing: + c·external_quad·E² while τm > E, + c·motor_quad·τm² while E > τm.
  const double driving =
      (rhs + s * c * v("load_friction_external_quad") * E * E) / (1.0 - s * share_m);
  if (driving > E) return driving;
  const double a = -s * c * v("load_friction_motor_quad"), b = 1.0 - s * share_m;
  return (-b + std::sqrt(b * b - 4.0 * a * -rhs)) / (2.0 * a);  // the root near rhs / b
}

// The pendulum on an ideal servo without armature, once with BAM's m1 from its file and once
// with the same Coulomb and viscous friction as the robot file's.
struct M1Pendulums {
  Robot bam, file_friction;
};
M1Pendulums m1_pendulums() {
  const nlohmann::json p = bam_file(1);
  const double fb = p["friction_base"].get<double>(), d = p["friction_viscous"].get<double>();
  Actuator servo;
  servo.name = "ideal";
  servo.stall_torque = 6.0;
  servo.no_load_speed = 6.6;
  GearboxFriction f;
  f.model = 1;
  f.friction_base = fb;
  f.friction_viscous = d;
  Actuator with_bam = servo;
  with_bam.friction = f;
  RobotDescription coulomb = planar_arm(1, &kLength, &kLength, &kMass, &kInertia);
  coulomb.joints[0].actuator = servo;
  coulomb.joints[0].friction = {d, fb};
  return {pendulum(with_bam), Robot(coulomb)};
}

void check_close(double got, double expected) {
  CHECK(std::abs(got - expected) <= 1e-12 * std::max(1.0, std::abs(expected)));
}

}  // namespace

TEST_CASE("BAM's balance on its pendulum bench: every model, lifting, lowering and holding") {
  for (int m = 1; m <= 6; ++m) {
    CAPTURE(m);
    const nlohmann::json p = bam_file(m);
    const Actuator servo = mx64(m);
    REQUIRE(servo.friction.has_value());
    CHECK(servo.friction->model == m);
    CHECK(servo.armature.value() == p["armature"].get<double>());
    CHECK(servo.torque_constant.value() == p["kt"].get<double>());
    CHECK(servo.winding_resistance.value() == p["R"].get<double>());
    const Robot robot = pendulum(servo);
    const double q = 0.3, G = kMass * kG * kLength * std::cos(q);
    // At constant speed the joint torque is gravity's: lifting (q̇ > 0) the motor drives the
    // load, lowering (q̇ < 0) the load backdrives the motor.
    for (const double qd : {0.5, 2.0, -0.5, -2.0}) {
      CAPTURE(qd);
      const double s = qd > 0 ? 1.0 : -1.0;
      const double expected = worked_by_hand(p, G, G, qd, s);
      REQUIRE(expected > 0.0);
      check_close(armcap_motor_torque(robot, q, qd, 0.0), expected);
    }
    // Lifting it from rest (q̇ = 0, q̈ > 0): s follows q̈, the Stribeck coefficient is 1, and the
    // load on the gears is everything beyond the servo's own armature.
    const double qdd = 3.0, J = kInertia + kMass * kLength * kLength;
    check_close(
        armcap_motor_torque(robot, q, 0.0, qdd),
        worked_by_hand(p, G + (J + p["armature"].get<double>()) * qdd, G + J * qdd, 0.0, 1.0));
    // Holding at rest: the friction helps, as when the load is about to backdrive the servo.
    check_close(armcap_motor_torque(robot, q, 0.0, 0.0), worked_by_hand(p, G, G, 0.0, -1.0));
    // Nearly upright, gravity's torque is within the budget with the motor off: no torque at all.
    const double q_up = 1.5, G_up = kMass * kG * kLength * std::cos(q_up);
    REQUIRE(servo.friction->budget(0.0, -G_up, servo.friction->stribeck_coefficient(0.0)) > G_up);
    CHECK(armcap_motor_torque(robot, q_up, 0.0, 0.0) == 0.0);
    // The mirror image (the pendulum on the other side) gives the opposite torque.
    check_close(armcap_motor_torque(robot, kPi - q, -0.5, 0.0), -worked_by_hand(p, G, G, 0.5, 1.0));
  }
}

TEST_CASE(
    "BAM's m1 without armature is the robot file's Coulomb and viscous friction, to the bit") {
  const M1Pendulums pendulums = m1_pendulums();
  const DynamicsModel today(pendulums.file_friction);
  const Robot& bam = pendulums.bam;
  DynamicsData data;
  for (const double qd : {-3.0, -0.2, 0.1, 1.7})
    for (const double qdd : {-2.0, 0.0, 4.0}) {
      JointVector vq(1), vqd(1), vqdd(1);
      vq << 0.7;
      vqd << qd;
      vqdd << qdd;
      CHECK(armcap_motor_torque(bam, 0.7, qd, qdd) == rnea(today, data, vq, vqd, vqdd)(0));
    }
}

TEST_CASE("BAM's balance on random motions: its first root, and the first payload at a limit") {
  // Joint torques from 0.01 to 100 N·m (the MX-64's squares dominate past ~30 N·m), moving both
  // ways, starting from rest and at rest. Every answer is checked against BAM's budget itself:
  // the balance holds at it, and nothing before it on the way balances.
  for (int model = 1; model <= 6; ++model) {
    CAPTURE(model);
    const GearboxFriction f = *mx64(model).friction;
    std::mt19937_64 rng(static_cast<std::uint64_t>(model));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    MotorTorque before;
    for (int i = 0; i < 3000; ++i) {
      CAPTURE(i);
      const double scale = std::pow(10.0, 2.0 * u(rng));
      const double qd = i % 7 == 0 ? 0.0 : 5.0 * u(rng), qdd = i % 11 == 0 ? 0.0 : 20.0 * u(rng);
      const double armature = 0.0123 * qdd * (i % 3 == 0 ? 5.0 : 1.0);
      const GearboxMotion motion = gearbox_motion(f, armature, qd, qdd);
      const double c = motion.stribeck, viscous = f.friction_viscous * qd;
      const double tj = scale * u(rng), te = armature - tj;
      const MotorTorque m = motor_torque(f, motion, tj);
      REQUIRE(std::isfinite(m.torque));
      double s = qd != 0.0 ? std::copysign(1.0, qd) : qdd != 0.0 ? std::copysign(1.0, qdd) : 0.0;
      if (s == 0.0) {
        if (m.torque == 0.0) {
          CHECK(std::abs(tj) <= f.budget(0.0, te, c));
          continue;
        }
        s = -std::copysign(1.0, tj);
      }
      // Seen from s = +1: r(x) = x − A − F(s·x, τe) from x = A = s·(τj + d·q̇) up.
      const double A = s * (tj + viscous), X = s * m.torque;
      const auto r = [&](double x) { return x - A - f.budget(s * x, te, c); };
      CHECK(std::abs(r(X)) <= 1e-12 * (1.0 + std::abs(X)));
      bool below = true;
      for (int k = 0; k < 200; ++k) below = below && r(A + (X - A) * k / 200.0) < 0.0;
      CHECK(below);
      // The same answer from a hint solved at a nearby torque, and from one solved for the
      // case before (another motion: its sides, at this motion's Stribeck coefficient).
      const MotorTorque near = motor_torque(f, motion, tj * (1.0 + 0.01 * u(rng)));
      CHECK(std::abs(motor_torque(f, motion, tj, &near).torque - m.torque) <=
            1e-12 * (1.0 + std::abs(m.torque)));
      CHECK(std::abs(motor_torque(f, motion, tj, &before).torque - m.torque) <=
            1e-12 * (1.0 + std::abs(m.torque)));
      before = m;

      // The payload at a limit above the unloaded torque, for a load t0 + kg·t1.
      const double t0 = tj, t1 = scale * u(rng);
      const double limit = std::abs(m.torque) * (1.0 + 3.0 * std::abs(u(rng))) + 1e-3;
      const double kg = payload_at_motor_limit(f, motion, t0, t1, limit);
      CHECK(payload_at_motor_limit_lower_bound(f, motion, t0, t1, limit) <= kg);
      // Whatever the payload, the motor torque stays under its bound.
      const MotorTorqueBound most = motor_torque_bound(f, motion, t0, t1);
      for (const double at : {0.0, 0.3, 1.0, 3.0, 30.0})
        CHECK(std::abs(motor_torque(f, motion, t0 + at * t1).torque) <=
              most.at(at) * (1.0 + 1e-12));
      if (!std::isfinite(kg)) continue;
      const auto over = [&](double at) {
        return std::abs(motor_torque(f, motion, t0 + at * t1).torque) >= limit * (1.0 - 1e-12);
      };
      CHECK(over(kg + 1e-12 * (1.0 + kg)));
      bool before = true;
      for (int k = 0; k < 200; ++k) before = before && !over(kg * k / 200.0);
      CHECK(before);
    }
  }
}

TEST_CASE(
    "simulate: BAM's m1 without armature is the file's Coulomb and viscous friction, to the bit") {
  // The pendulum released at 0.7 rad under a small motor torque, swinging through rest, the
  // integrator's smoothed sign (tanh) in both.
  const M1Pendulums pendulums = m1_pendulums();
  SimulationOptions o;
  o.duration = 2.0;
  o.output_interval = 0.1;
  JointVector q0(1), tau(1);
  q0 << 0.7;
  tau << 0.05;
  const auto run = [&](const Robot& robot) {
    return simulate(DynamicsModel(robot), q0, JointVector::Zero(1), constant_torque(tau), o);
  };
  const SimulationResult today = run(pendulums.file_friction), bam = run(pendulums.bam);
  REQUIRE(today.t.size() == bam.t.size());
  for (std::size_t k = 0; k < today.t.size(); ++k) {
    CHECK(bam.q[k](0) == today.q[k](0));
    CHECK(bam.qd[k](0) == today.qd[k](0));
  }
  CHECK(today.qd.back()(0) != 0.0);  // it moved
}

TEST_CASE("simulate: a joint on BAM's m6 with no load settles where its budget meets the motor") {
  // A horizontal link (no gravity) under a constant motor torque T from rest: at the steady
  // speed v the joint torque is zero and BAM's balance, worked by hand with τe = 0, gives
  // T = (d·v + F0(v)) / (1 − share_m(v)); the first speed from rest where it does, by bisection.
  const nlohmann::json p = bam_file(6);
  RobotDescription d = planar_arm(1, &kLength, &kLength, &kMass, &kInertia);
  d.gravity = Eigen::Vector3d::Zero();
  d.joints[0].actuator = mx64(6);
  const double T = 0.5;
  const auto needs = [&](double v) { return worked_by_hand(p, 0.0, 0.0, v, 1.0); };
  REQUIRE(needs(0.0) < T);
  double lo = 0.0, hi = 0.0;
  while (needs(hi) < T) lo = hi, hi += 0.01;
  for (int i = 0; i < 100; ++i) (needs(0.5 * (lo + hi)) < T ? lo : hi) = 0.5 * (lo + hi);
  const double v = 0.5 * (lo + hi);
  REQUIRE(v > 1.0);  // well past the Stribeck speed's stick-slip
  SimulationOptions o;
  o.duration = 40.0;
  o.output_interval = 40.0;
  JointVector tau(1);
  tau << T;
  const SimulationResult r = simulate(DynamicsModel(Robot(d)), JointVector::Zero(1),
                                      JointVector::Zero(1), constant_torque(tau), o);
  CHECK(r.qd.back()(0) == doctest::Approx(v).epsilon(1e-8));
}

TEST_CASE("a servo with BAM's friction is the joint's friction: the file's gives way to it") {
  // BAM identifies the whole servo on its bench, so a joint friction the file gives beside it
  // would count the gearbox twice: the motor torque is the one without it, loading says so, and
  // a candidate servo in sizing is judged the same way, whichever of the two gives BAM's.
  const Actuator bam = mx64(3);
  Actuator ideal;
  ideal.name = "ideal";
  ideal.stall_torque = 6.0;
  ideal.no_load_speed = 6.6;
  const Friction file{0.3, 0.2};
  const auto on = [&](const Actuator& servo, const Friction& friction) {
    RobotDescription d = planar_arm(1, &kLength, &kLength, &kMass, &kInertia);
    d.joints[0].actuator = servo;
    d.joints[0].actuator_inline = true;
    d.joints[0].friction = friction;
    return Robot(d);
  };
  const Robot both = on(bam, file), bam_only = on(bam, {});
  for (const double qd : {-1.5, 0.0, 0.4})
    for (const double qdd : {-3.0, 0.0, 2.0})
      CHECK(armcap_motor_torque(both, 0.4, qd, qdd) == armcap_motor_torque(bam_only, 0.4, qd, qdd));

  ScratchDir dir;
  const Robot loaded = load_robot(dir.write_json("both.json", robot_to_json(both)));
  REQUIRE(loaded.description().notes.size() == 1);
  CHECK(loaded.description().notes[0] ==
        "joint j1: the file's friction (0.3000 N·m·s/rad viscous, 0.2000 N·m Coulomb) gives "
        "way to MX-64's gearbox friction (BAM)");

  Task task;
  task.trajectory.waypoints = {{-0.5}, {1.0}};
  task.trajectory.durations = {0.8};
  task.trajectory.samples_per_segment = 200;
  const TrajectorySamples samples = sample_trajectory(task.trajectory, &both);
  const auto judged = [&](const Robot& robot, const Actuator& candidate) {
    return servo_torques(candidate, 0, samples,
                         task_requirements(DynamicsModel(robot), samples, nullptr));
  };
  const auto own = [&](const Robot& robot) -> Eigen::VectorXd {
    return task_requirements(DynamicsModel(robot), samples, nullptr).torque.row(0).transpose();
  };
  const Robot ideal_with_file = on(ideal, file);
  // From an ideal servo with the file's friction to BAM's, and back.
  const Eigen::VectorXd to_bam = judged(ideal_with_file, bam).torque, at_bam = own(bam_only);
  const Eigen::VectorXd to_ideal = judged(both, ideal).torque, at_ideal = own(ideal_with_file);
  for (Eigen::Index k = 0; k < samples.t.size(); ++k) {
    CHECK(std::abs(to_bam(k) - at_bam(k)) <= 1e-12 * (1.0 + std::abs(at_bam(k))));
    CHECK(std::abs(to_ideal(k) - at_ideal(k)) <= 1e-12 * (1.0 + std::abs(at_ideal(k))));
  }
}

namespace {

// The SO-101 with every servo's gearbox friction replaced by the MX-64's load-dependent model
// `model`: its budget's shares reach the arm's torques, which a Coulomb model's do not. Judged
// over a cycle by the RMS against its rating, as the bisection below is: without the heat
// network the catalog estimates for the STS3215-C001.
Robot so101_with_friction(int model) {
  const Robot so101 = load_robot(source_path("robots/so101.json"));
  RobotDescription d = so101.description();
  const Actuator servo = mx64(model);
  for (auto& j : d.joints) {
    j.actuator->friction = servo.friction;
    j.actuator->thermal.reset();
  }
  return Robot(d);
}

// The largest payload with every utilization at most 1, by bisection on full evaluations:
// inverse dynamics with the payload at every sample, then BAM's balance.
double bisected_payload(const Robot& robot, const Task& task, bool rms) {
  const PayloadProblem p(robot, task);
  const auto fits = [&](double kg) {
    const Payload payload = scaled_payload(p.unit, kg);
    const TaskRequirements r = task_requirements(p.model, p.samples, &payload);
    for (int j = 0; j < robot.dof(); ++j) {
      if (!p.limits.checked(j)) continue;
      if (rms) {
        if (p.limits.has_rating(j) && r.joints[j].rms_torque > p.limits.rms(j)) return false;
        continue;
      }
      for (Eigen::Index k = 0; k < p.samples.t.size(); ++k)
        if (std::abs(r.torque(j, k)) > p.limits.peak(j, p.samples.qd(j, k))) return false;
    }
    return true;
  };
  double lo = 0.0, hi = 10.0;
  REQUIRE(fits(lo));
  REQUIRE(!fits(hi));
  for (int i = 0; i < 200 && hi - lo > 1e-13; ++i)
    (fits(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
  return lo;
}

}  // namespace

TEST_CASE("the exact payload with BAM's friction equals a bisection on full evaluations") {
  Task task = load_task(source_path("robots/tasks/so101_pick_place.json"));
  // As bundled (996 samples), and sampled finely enough (2,000 a segment) that the continuous
  // limit's Newton passes start from the answer on every 16th sample.
  for (const int per_segment : {200, 2000})
    for (int model = 1; model <= 6; ++model) {
      task.trajectory.samples_per_segment = per_segment;
      CAPTURE(per_segment);
      CAPTURE(model);
      const Robot robot = so101_with_friction(model);
      const PayloadProblem p(robot, task);
      const PayloadLimits limits = exact_payload_limits(p.torques, p.samples, p.limits);
      CHECK(std::abs(limits.peak.payload_kg - bisected_payload(robot, task, false)) < 1e-9);
      CHECK(std::abs(limits.continuous.payload_kg - bisected_payload(robot, task, true)) < 1e-9);
    }
}

TEST_CASE(
    "with BAM's friction, an arm past a limit unloaded is told what a full evaluation needs") {
  // The limits' bounds on the balance settle most samples' check that the arm holds unloaded;
  // where they cannot, the balance itself says by how much. The shoulder pan (joint 1, the first
  // checked) with every limit divided by 10^6.
  Task task = load_task(source_path("robots/tasks/so101_pick_place.json"));
  const Robot robot = so101_with_friction(6);
  // The number after `marker` in the exact method's error, which must name the shoulder pan.
  const auto stated = [](const PayloadProblem& p, const std::string& marker) {
    std::string why;
    try {
      exact_payload_limits(p.torques, p.samples, p.limits);
    } catch (const NoAnswerError& e) {
      why = e.what();
    }
    CAPTURE(why);
    CHECK(why.find("joint 1 (shoulder_pan)") != std::string::npos);
    const auto at = why.find(marker);
    REQUIRE(at != std::string::npos);
    return std::stod(why.substr(at + marker.size()));
  };
  SUBCASE("peak") {
    task.peak_factor = 1e6;
    const PayloadProblem p(robot, task);
    const TaskRequirements r = task_requirements(p.model, p.samples, nullptr);
    // A sample a payload brings back within the limit (its weight helping the motion) does not
    // settle it: the first that a gram of payload pushes further out does.
    const Payload gram = scaled_payload(p.unit, 1e-3);
    const TaskRequirements heavier = task_requirements(p.model, p.samples, &gram);
    Eigen::Index first = 0;
    while (std::abs(r.torque(0, first)) <= p.limits.peak(0, p.samples.qd(0, first)) ||
           std::abs(heavier.torque(0, first)) < std::abs(r.torque(0, first)))
      ++first;
    const double need = std::abs(r.torque(0, first));
    CHECK(std::abs(stated(p, " needs ") - need) <= 1e-5 * need);
  }
  SUBCASE("continuous") {
    task.continuous_factor = 1e6;
    task.check_rms = true;
    const PayloadProblem p(robot, task);
    const double rms = task_requirements(p.model, p.samples, nullptr).joints[0].rms_torque;
    CHECK(std::abs(stated(p, " needs an RMS of ") - rms) <= 1e-5 * rms);
  }
}

TEST_CASE("BAM's kt and R give the servo's current where the catalog has no stall current") {
  // The MX-64 entry above gives no stall current: its electrical model is BAM's motor, the
  // current kt⁻¹·|τ| (no no-load current given) and the stall current V / R.
  const nlohmann::json p = bam_file(6);
  const ElectricalModel m = ElectricalModel::of(mx64(6));
  const double kt = p["kt"].get<double>(), R = p["R"].get<double>();
  CHECK(m.motor_current(1.3) == doctest::Approx(1.3 / kt).epsilon(1e-15));
  CHECK(m.stall_current == doctest::Approx(12.0 / R).epsilon(1e-15));
  CHECK(m.resistance == R);
}

TEST_CASE("size judges a candidate servo on its own armature and friction, not the robot's") {
  // The pendulum on the MX-64 with BAM's m6 swung through a quintic: a candidate without
  // armature or friction needs exactly the pendulum's own torque, J·q̈ + m·g·lc·cos q; the robot's
  // own servo needs what the requirements say.
  const Robot robot = pendulum(mx64(6));
  Task task;
  task.name = "swing";
  task.trajectory.waypoints = {{-0.5}, {1.0}};
  task.trajectory.durations = {0.8};
  task.trajectory.samples_per_segment = 200;
  const TrajectorySamples samples = sample_trajectory(task.trajectory, &robot);
  const TaskRequirements r = task_requirements(DynamicsModel(robot), samples, nullptr);
  Actuator ideal;
  ideal.name = "ideal";
  ideal.stall_torque = 6.0;
  ideal.no_load_speed = 6.6;
  const ServoTorques bare = servo_torques(ideal, 0, samples, r);
  const ServoTorques own = servo_torques(*robot.joint(0).actuator, 0, samples, r);
  const double J = kInertia + kMass * kLength * kLength;
  for (Eigen::Index k = 0; k < samples.t.size(); ++k) {
    const double q = samples.q(0, k), qdd = samples.qdd(0, k);
    CHECK(std::abs(bare.torque(k) - (J * qdd + kMass * kG * kLength * std::cos(q))) < 1e-12);
    CHECK(own.torque(k) == r.torque(0, k));
  }
  CHECK(own.hold == r.hold(0));
}

TEST_CASE("the bundled Dynamixel MX and XL servos: the e-Manual's torque constants and BAM's m6") {
  const ActuatorCatalog catalog = load_catalog(source_path("robots/actuators.json"));
  // ROBOTIS e-Manual, MX-64(2.0) and MX-106(2.0): the stall torque, current and the N·m/A they
  // give at each voltage (no no-load current is published, so k_t is their quotient).
  const struct {
    const char* name;
    double torque_constant, armature;
  } servos[] = {
      {"MX-64@11.1V", 1.410, 0.012265893049213158},
      {"MX-64", 1.463, 0.012265893049213158},
      {"MX-64@14.8V", 1.404, 0.012265893049213158},
      {"MX-106@11.1V", 1.667, 0.026016184370993383},
      {"MX-106", 1.615, 0.026016184370993383},
      {"MX-106@14.8V", 1.587, 0.026016184370993383},
      // XL330-M288-T: 0.52 N·m at 1.47 A (5 V); XL-320: 0.39 N·m at 1.1 A, 0.18 A with no load.
      {"XL330-M288", 0.52 / 1.47, 0.0018077432831600838},
      {"XL-320", 0.39 / (1.1 - 0.18), 0.0011629864934131363}};
  for (const auto& s : servos) {
    CAPTURE(s.name);
    const Actuator* a = catalog.find(s.name);
    REQUIRE(a);
    CHECK(ElectricalModel::of(*a).torque_constant ==
          doctest::Approx(s.torque_constant).epsilon(5e-4));
    CHECK(a->output_inertia() == s.armature);
    REQUIRE(a->friction);
    CHECK(a->friction->model == 6);
  }
  // BAM identified the XL330's motor on its own bench: its k_t (0.366 N·m/A, from the file) is
  // within 4 % of the e-Manual's stall torque over stall current at 5 V.
  const Actuator* xl330 = catalog.find("XL330-M288");
  REQUIRE(xl330->torque_constant);
  CHECK(*xl330->torque_constant == doctest::Approx(0.52 / 1.47).epsilon(0.04));
}
