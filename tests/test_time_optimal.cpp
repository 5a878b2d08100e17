// The time-optimal timing against closed forms (bang-bang, the trapezoid), against a brute-force
// dynamic-programming search written here, and its properties on the bundled arms: never slower
// than the uniform scaling, the path unchanged, some limit active almost everywhere, every sample
// within its limits by an inverse-dynamics pass of this file's own.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "armcap/capacity/fastest_motion.hpp"
#include "armcap/capacity/payload_exact.hpp"
#include "armcap/capacity/payload_methods.hpp"
#include "armcap/core/error.hpp"
#include "armcap/dynamics/gearbox_balance.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/model/actuator_masses.hpp"
#include "armcap/trajectory/time_optimal.hpp"
#include "planar_arm.hpp"
#include "support.hpp"

using namespace armcap;
using armcap::test::planar_arm;
using armcap::test::source_path;

namespace {

constexpr double kL = 0.3, kLc = 0.15, kMass = 0.5, kIzz = 0.002;
// The link's inertia about its joint: m·lc² + Izz.
constexpr double kJointInertia = kMass * kLc * kLc + kIzz;

// One link turning about z: horizontal (gravity along the axis: no gravity torque) or a vertical
// pendulum (gravity along -y, q measured from the horizontal).
RobotDescription one_link(bool vertical) {
  const double l = kL, lc = kLc, m = kMass, I = kIzz;
  RobotDescription d = planar_arm(1, &l, &lc, &m, &I);
  if (!vertical) d.gravity = Eigen::Vector3d(0, 0, -9.81);
  return d;
}

// A rest-to-rest quintic from q0 to q1 (its duration only names s: the timing replaces it).
Task quintic_task(double q0, double q1) {
  Task task;
  task.name = "move";
  task.trajectory.profile = TrajectoryProfile::Quintic;
  task.trajectory.waypoints = {{q0}, {q1}};
  task.trajectory.durations = {1.0};
  return task;
}

TimeOptimalTiming timing_of(const Robot& robot, const Task& task, int grid = 1000) {
  const DynamicsModel model(robot);
  const TorqueLimits limits(robot, task);
  TimingOptions options;
  options.grid_points = grid;
  return time_optimal_timing(model, task.trajectory, limits, nullptr, options);
}

}  // namespace

TEST_CASE("a horizontal link under a constant torque limit moves bang-bang") {
  // Accelerating at τ/I for half the angle and braking for the other half: T = 2·sqrt(θ·I/τ).
  const Robot robot(one_link(false));
  Task task = quintic_task(0.0, 1.2);
  const double tau = 0.5;
  task.torque_limits = {tau};
  const double exact = 2.0 * std::sqrt(1.2 * kJointInertia / tau);
  const TimeOptimalTiming at_1000 = timing_of(robot, task, 1000);
  const TimeOptimalTiming at_100 = timing_of(robot, task, 100);
  // A rest-to-rest quintic is a straight line in joint space, timed along its length, where a
  // constant acceleration is a constant p̈: the grid holds the bang-bang timing exactly but for
  // the interval in which it switches, an error of second order in the grid spacing: never
  // faster than the exact optimum, within 1e-4 at 100 points and 1e-6 at 1,000.
  CHECK(at_100.duration >= exact * (1 - 1e-12));
  CHECK(at_1000.duration >= exact * (1 - 1e-12));
  CHECK(at_100.duration <= exact * (1 + 1e-4));
  CHECK(at_1000.duration <= exact * (1 + 1e-6));
  CHECK(at_1000.max.utilization <= 1 + 1e-6);
  // The peak joint acceleration is τ/I: bang-bang, not the quintic's shape.
  CHECK(at_1000.motion.qdd.cwiseAbs().maxCoeff() ==
        doctest::Approx(tau / kJointInertia).epsilon(1e-6));
}

TEST_CASE("with a velocity limit the timing is the trapezoid's closed form") {
  // Accelerate at α = τ/I to v, cruise, brake: T = θ/v + v/α when θ > v²/α.
  RobotDescription d = one_link(false);
  const double v = 3.0, tau = 0.5, theta = 1.2, alpha = tau / kJointInertia;
  d.joints[0].limits.velocity = v;
  const Robot robot(d);
  Task task = quintic_task(0.0, theta);
  task.torque_limits = {tau};
  REQUIRE(theta > v * v / alpha);
  const double exact = theta / v + v / alpha;
  const TimeOptimalTiming r = timing_of(robot, task, 1000);
  CHECK(r.duration >= exact * (1 - 1e-12));
  CHECK(r.duration <= exact * 1.002);
  CHECK(r.motion.qd.cwiseAbs().maxCoeff() <= v * (1 + 1e-9));
  CHECK(r.motion.qd.cwiseAbs().maxCoeff() >= v * (1 - 1e-6));  // it cruises at the limit
}

TEST_CASE("kinematic timing: velocity and acceleration limits only, the trapezoid, no dynamics") {
  // A joint with a velocity and an acceleration limit and no torque limit anywhere (no actuator,
  // effort or task torque_limits: an industrial URDF and a planner's accelerations) is timed, not
  // refused: accelerate at α to v, cruise, brake, T = θ/v + v/α, whatever the arm weighs.
  const double v = 2.0, alpha = 8.0, theta = 1.2;
  REQUIRE(theta > v * v / alpha);
  const double exact = theta / v + v / alpha;
  Task task = quintic_task(0.0, theta);
  task.trajectory.max_acceleration = {alpha};
  std::vector<double> durations;
  for (const double mass_factor : {1.0, 1000.0}) {
    RobotDescription d = one_link(true);  // a vertical pendulum: gravity would matter
    d.joints[0].limits.velocity = v;
    d.joints[0].link.mass *= mass_factor;
    d.joints[0].link.inertia *= mass_factor;
    const Robot robot(d);
    const TimeOptimalTiming r = fastest_motion(robot, task, 0.0);
    CHECK(r.kinematic);
    CHECK(r.duration >= exact * (1 - 1e-12));
    CHECK(r.duration <= exact * 1.002);
    CHECK(r.motion.qd.cwiseAbs().maxCoeff() <= v * (1 + 1e-9));
    CHECK(r.motion.qdd.cwiseAbs().maxCoeff() <= alpha * (1 + 1e-9));
    durations.push_back(r.duration);
    // The grid's error estimate (half the grid) against the closed form's: never below it. On
    // a straight segment the error falls faster than the spacing, and the estimate is larger.
    TimingOptions options;
    for (const int grid : {250, 1000, 4000}) {
      CAPTURE(grid);
      options.grid_points = grid;
      const TimeOptimalTiming at = fastest_motion(robot, task, 0.0, options);
      const double estimate = grid_error_estimate(robot, task, 0.0, options, at);
      const double actual = at.duration / exact - 1.0;
      CHECK(actual > 0.0);
      CHECK(estimate >= actual);
      CHECK(estimate < 1e-4);
    }
  }
  CHECK(durations[0] == durations[1]);  // no dynamics in it
}

namespace {

// The fastest rest-to-rest motion of a 1-joint arm from q0 to q1 by dynamic programming over a
// grid of (q, q̇²): between neighbouring positions the acceleration is constant, and a step is
// allowed when the torque, I·q̈ + B·q̇ + G·cos q, is within the envelope at both of its ends. Steps
// that would need more than the stall torque plus gravity and friction are not tried.
double brute_force_fastest(double q0, double q1, double inertia, double viscous,
                           double gravity_moment, const Actuator& servo, int positions,
                           int speeds) {
  const double dq = (q1 - q0) / positions, top = servo.no_load_speed * servo.no_load_speed;
  const double inf = std::numeric_limits<double>::infinity();
  const double most =
      (servo.stall_torque + gravity_moment + viscous * servo.no_load_speed) / inertia;
  const int band = static_cast<int>(std::ceil(2 * dq * most / (top / speeds))) + 1;
  std::vector<double> best(static_cast<std::size_t>(speeds) + 1, inf), next(best.size()),
      x(best.size()), v(best.size());
  for (int a = 0; a <= speeds; ++a) {
    x[static_cast<std::size_t>(a)] = top * a / speeds;
    v[static_cast<std::size_t>(a)] = std::sqrt(x[static_cast<std::size_t>(a)]);
  }
  best[0] = 0.0;
  const auto within = [&](double gravity, double speed, double acceleration) {
    const double tau = inertia * acceleration + viscous * speed + gravity;
    return std::abs(tau) <= servo.peak_torque_at(speed);
  };
  for (int i = 0; i < positions; ++i) {
    std::fill(next.begin(), next.end(), inf);
    const double ga = gravity_moment * std::cos(q0 + i * dq),
                 gb = gravity_moment * std::cos(q0 + (i + 1) * dq);
    for (int a = 0; a <= speeds; ++a) {
      const std::size_t ia = static_cast<std::size_t>(a);
      if (!std::isfinite(best[ia])) continue;
      for (int b = std::max(0, a - band); b <= std::min(speeds, a + band); ++b) {
        const std::size_t ib = static_cast<std::size_t>(b);
        if (v[ia] + v[ib] == 0.0) continue;
        const double acceleration = (x[ib] - x[ia]) / (2 * dq);
        if (!within(ga, v[ia], acceleration) || !within(gb, v[ib], acceleration)) continue;
        next[ib] = std::min(next[ib], best[ia] + 2 * dq / (v[ia] + v[ib]));
      }
    }
    best.swap(next);
  }
  return best[0];
}

}  // namespace

TEST_CASE("a vertical pendulum on a servo with friction agrees with a brute-force search") {
  // The torque-speed envelope and viscous friction make the limits depend on ṡ, which the
  // timing linearizes; the search takes them exactly, on its own grid. Both restrict the exact
  // problem to a grid (limits at the ends of each step, constant acceleration within it), so both
  // converge to its optimum from above at first order; the search's error at 200 positions and
  // 4,000 speed levels is about 1.5 % (0.1538 s, against 0.1530 s at 200 x 32,000 and 0.1519 s
  // extrapolated), the timing's at 1,000 points about 0.05 % (0.15158 s; 0.15150 s at 16,000).
  RobotDescription d = one_link(true);
  Actuator servo;
  servo.name = "servo";
  servo.stall_torque = 3.0;
  servo.no_load_speed = 8.0;
  d.joints[0].actuator = servo;
  d.joints[0].friction.viscous = 0.03;
  const Robot robot(d);
  const double q0 = -0.2, q1 = 0.4;
  const Task task = quintic_task(q0, q1);
  const TimeOptimalTiming r = timing_of(robot, task, 1000);
  const auto search = [&](int positions, int speeds) {
    return brute_force_fastest(q0, q1, kJointInertia, 0.03, kMass * 9.81 * kLc, servo, positions,
                               speeds);
  };
  const double coarse = search(100, 2000), fine = search(200, 4000);
  CHECK(r.max.utilization <= 1 + 1e-6);
  CHECK(r.envelope_gap <= 1e-6);
  // The search approaches the timing from above as its grid is refined, and ends within 2 %.
  CHECK(r.duration < fine);
  CHECK(fine < coarse);
  CHECK(fine - r.duration < 0.7 * (coarse - r.duration));
  CHECK(r.duration > fine * 0.98);
}

TEST_CASE("a servo with BAM's m1 in place of the joint's friction times as BAM's friction alone") {
  // BAM's m1 is a Coulomb and a viscous term, so the timing holds it exactly; a joint friction
  // the robot gives beside it is the same servo's, not counted twice (joint_friction).
  GearboxFriction m1;
  m1.model = 1;
  m1.friction_base = 0.05;
  m1.friction_viscous = 0.04;
  Actuator servo;
  servo.name = "servo";
  servo.stall_torque = 3.0;
  servo.no_load_speed = 8.0;
  servo.friction = m1;
  RobotDescription bam_only = one_link(true);
  bam_only.joints[0].actuator = servo;
  RobotDescription both = bam_only;
  both.joints[0].friction = {0.3, 0.2};
  RobotDescription coulomb = one_link(true);
  coulomb.joints[0].actuator = servo;
  coulomb.joints[0].actuator->friction.reset();
  coulomb.joints[0].friction = {m1.friction_viscous, m1.friction_base};
  const Task task = quintic_task(-0.2, 0.4);
  const double alone = timing_of(Robot(bam_only), task).duration;
  CHECK(timing_of(Robot(both), task).duration == alone);
  CHECK(timing_of(Robot(coulomb), task).duration == doctest::Approx(alone).epsilon(1e-12));
}

namespace {

struct BundledTask {
  const char* robot;
  const char* task;
};

// Full inverse dynamics at every sample of the timing, with this file's reading of the limits.
double largest_utilization(const Robot& moving, const Task& task, const TimeOptimalTiming& r,
                           const Payload* payload) {
  const DynamicsModel model(moving);
  DynamicsData data;
  const TorqueLimits limits(moving, task);
  double worst = 0.0;
  for (Eigen::Index k = 0; k < r.motion.t.size(); ++k) {
    const JointVector q = r.motion.q.col(k), qd = r.motion.qd.col(k), qdd = r.motion.qdd.col(k);
    // A joint at rest at a sample is judged by the way it moves next, or else by the way it
    // arrived (a waypoint carries the acceleration leaving it, the motion's end the arriving one).
    JointVector heading = JointVector::Zero(moving.dof());
    for (int j = 0; j < moving.dof(); ++j) {
      if (qd(j) != 0.0) continue;
      const double next = k + 1 < r.motion.t.size() ? r.motion.qd(j, k + 1) : 0.0;
      const double before = k > 0 ? r.motion.qd(j, k - 1) : 0.0;
      heading(j) = next != 0.0 ? (next > 0.0 ? 1.0 : -1.0) : (before > 0.0) - (before < 0.0);
    }
    // The servos' torques: through their gearbox friction, where BAM gives it.
    const JointVector tau =
        motor_torques(model, qd, qdd, rnea(model, data, q, qd, qdd, payload), nullptr, &heading);
    for (int j = 0; j < moving.dof(); ++j) {
      if (limits.checked(j))
        worst = std::max(worst, utilization_ratio(tau(j), limits.peak(j, qd(j))));
      if (const auto& v = moving.joint(j).limits.velocity)
        worst = std::max(worst, std::abs(qd(j)) / *v);
    }
  }
  return worst;
}

}  // namespace

TEST_CASE(
    "on a servo with BAM's load-dependent friction the timing keeps the motor torque within") {
  // The MX-64's m6 (Rhoban/bam, params/mx64/m6.json, commit 1b5a1ce, in tests/data/bam): its
  // budget grows with the torques, which the timing's linear limits cannot hold exactly; the
  // motion it finds still keeps BAM's motor torque within the torque-speed envelope everywhere.
  const nlohmann::json p =
      nlohmann::json::parse(test::read_file(source_path("tests/data/bam/mx64/m6.json")));
  GearboxFriction m6;
  m6.model = 6;
  const auto v = [&](const char* k) { return p[k].get<double>(); };
  m6.friction_base = v("friction_base");
  m6.friction_stribeck = v("friction_stribeck");
  m6.load_friction_motor = v("load_friction_motor");
  m6.load_friction_external = v("load_friction_external");
  m6.load_friction_motor_stribeck = v("load_friction_motor_stribeck");
  m6.load_friction_external_stribeck = v("load_friction_external_stribeck");
  m6.load_friction_motor_quad = v("load_friction_motor_quad");
  m6.load_friction_external_quad = v("load_friction_external_quad");
  m6.dtheta_stribeck = v("dtheta_stribeck");
  m6.alpha = v("alpha");
  m6.friction_viscous = v("friction_viscous");
  RobotDescription d = one_link(true);
  Actuator servo;
  servo.name = "MX-64";
  servo.stall_torque = 3.0;
  servo.no_load_speed = 8.0;
  servo.friction = m6;
  servo.armature = v("armature");
  d.joints[0].actuator = servo;
  const Robot robot(d);
  const Task task = quintic_task(-0.2, 0.4);
  const TimeOptimalTiming r = timing_of(robot, task);
  CHECK(r.max.utilization <= 1.0 + 1e-6);
  CHECK(largest_utilization(robot, task, r, nullptr) <= 1.0 + 1e-6);
  CHECK(r.max.utilization >= 1.0 - 1e-3);  // and the limit is reached
}

TEST_CASE("on the bundled arms: faster than uniform, the same path, limits active, all within") {
  for (const BundledTask& b :
       {BundledTask{"sainsmart_s5.json", "sainsmart_pick_place.json"},
        BundledTask{"sainsmart_s5.json", "cardoso_table8_link2.json"},
        BundledTask{"sainsmart_s5.json", "sainsmart_straight_line.json"},
        BundledTask{"open_manipulator_x.json", "open_manipulator_x_pick_place.json"},
        BundledTask{"so101.json", "so101_pick_place.json"},
        BundledTask{"ipn_anthropomorphic_4dof.json", "ipn_reach_hold.json"}}) {
    CAPTURE(b.task);
    const Robot robot = load_robot(source_path(std::string("robots/") + b.robot));
    const Task task = load_task(source_path(std::string("robots/tasks/") + b.task), &robot);
    const TimeOptimalTiming r = fastest_motion(robot, task, task.payload.body.mass);
    CHECK(r.duration <= r.uniform_duration);
    CHECK(r.active_share >= 0.95);
    const Robot moving = with_own_actuator_masses(robot);
    const Payload payload = scaled_payload(unit_payload(task.payload.body), task.payload.body.mass);
    CHECK(largest_utilization(moving, task, r, task.payload.carried() ? &payload : nullptr) <=
          1 + 1e-6);

    // The path: every sample's q is the task's at s, sampled on its own (the task's time k·dt
    // hits every sample's s when the grid is uniform per segment, as for these equal segments).
    const TrajectorySamples own = sample_trajectory(task.trajectory, &robot);
    double off = 0.0;
    std::size_t compared = 0;
    for (Eigen::Index k = 0; k < r.s.size(); ++k)
      for (Eigen::Index i = 0; i < own.t.size(); ++i)
        if (std::abs(own.t(i) - r.s(k)) <= 1e-12) {
          off = std::max(off, (own.q.col(i) - r.motion.q.col(k)).cwiseAbs().maxCoeff());
          ++compared;
        }
    CHECK(compared >= own.durations.size() + 1);  // at least every waypoint
    CHECK(off <= 1e-9);

    // The timing is consistent: q̇ integrated over t gives back q, to the grid's accuracy.
    double drift = 0.0;
    Eigen::VectorXd q = r.motion.q.col(0);
    for (Eigen::Index k = 1; k < r.motion.t.size(); ++k) {
      q +=
          0.5 * (r.motion.t(k) - r.motion.t(k - 1)) * (r.motion.qd.col(k - 1) + r.motion.qd.col(k));
      drift = std::max(drift, (q - r.motion.q.col(k)).cwiseAbs().maxCoeff());
    }
    CHECK(drift <= 1e-3);
  }
}

TEST_CASE("the grid's error estimate where the error is first order: the blended trapezoids") {
  // so101_fast_transfer.json's blends, timed in the task's time, converge as the spacing: the
  // estimate from half the grid is within a factor of two of the difference from a grid 16 times
  // finer (itself 1/16 of the error left, the error being first order), at 500 and 1,000 points.
  const Robot robot = load_robot(source_path("robots/so101.json"));
  const Task task = load_task(source_path("robots/tasks/so101_fast_transfer.json"), &robot);
  for (const int grid : {500, 1000}) {
    CAPTURE(grid);
    TimingOptions options, fine;
    options.grid_points = grid;
    fine.grid_points = 16 * grid;
    const TimeOptimalTiming at = fastest_motion(robot, task, 0.1, options);
    const double reference = fastest_motion(robot, task, 0.1, fine).duration;
    const double actual = (at.duration / reference - 1.0) * 16.0 / 15.0;
    const double estimate = grid_error_estimate(robot, task, 0.1, options, at);
    CHECK(actual > 1e-3);
    CHECK(estimate >= 0.5 * actual);
    CHECK(estimate <= 2.0 * actual);
  }
}

TEST_CASE("a hold inside a blended path keeps its own time in both timings") {
  // Corke's mstraj through three via points and a repeat of the last (a hold): its last segment
  // stands still from the end of the blend at via point 3 (c₃ + blend/2) to the end, 1 s.
  const Robot robot = load_robot(source_path("robots/sainsmart_s5.json"));
  Task task = load_task(source_path("robots/tasks/sainsmart_pick_place.json"), &robot);
  TrajectorySpec& path = task.trajectory;
  path.profile = TrajectoryProfile::Blended;
  path.waypoints.resize(3);  // three via points, then a repeat of the last: a hold
  path.waypoints.push_back(path.waypoints.back());
  path.durations = {1.0, 1.0, 1.0};
  path.blend_time = 0.2;
  path.samples_per_segment = 100;
  path.dt.reset();
  const TimeOptimalTiming r = fastest_motion(robot, task, task.payload.body.mass);
  REQUIRE(std::isfinite(r.duration));
  CHECK(r.duration <= r.uniform_duration);
  const Robot moving = with_own_actuator_masses(robot);
  const Payload payload = scaled_payload(unit_payload(task.payload.body), task.payload.body.mass);
  CHECK(largest_utilization(moving, task, r, &payload) <= 1 + 1e-6);
  // The still stretch at the end: from the first sample of the hold to the last, the hold's 1 s
  // to within one grid interval of the task's time (3.2 ms here).
  Eigen::Index first_still = r.motion.t.size() - 1;
  while (first_still > 0 && r.motion.qd.col(first_still - 1).cwiseAbs().maxCoeff() == 0.0)
    --first_still;
  const double interval = r.s(1) - r.s(0);
  CHECK(interval < 0.004);
  CHECK(std::abs(r.motion.t(r.motion.t.size() - 1) - r.motion.t(first_still) - 1.0) <= interval);
  CHECK(r.uniform_segment_durations.back() >= 1.0);
  CHECK(r.motion.durations.back() >= 1.0);
}

TEST_CASE("a pose the arm cannot hold has no timing; a grid beyond the limits is refused") {
  const Robot robot(one_link(true));
  Task task = quintic_task(-0.5, 1.0);
  task.torque_limits = {0.5 * kMass * 9.81 * kLc};  // half of what holding it level takes
  CHECK_THROWS_AS(timing_of(robot, task), NoAnswerError);
  task.torque_limits = {1.0};
  CHECK_THROWS_AS(timing_of(robot, task, kMaxGridPoints + 1), ArgumentError);
  CHECK_THROWS_AS(timing_of(robot, task, 2), ArgumentError);
}

TEST_CASE("the grid follows the task: a long task is timed, and one past any grid is named") {
  // A back-and-forth of the SainSmart's shoulder in N quintic segments, which validate, payload
  // and size take.
  const auto many = [](int segments) {
    nlohmann::json w = nlohmann::json::array();
    for (int i = 0; i <= segments; ++i) w.push_back({0, 0.5 + 0.2 * (i % 2), 1.57, 0});
    return nlohmann::json{{"schema", "armcap.task/1"},
                          {"name", "many"},
                          {"trajectory",
                           {{"profile", "quintic"},
                            {"waypoints", w},
                            {"durations", std::vector<std::string>(segments, "0.5 s")},
                            {"samples_per_segment", 3}}}};
  };
  const armcap::test::ScratchDir dir;
  const std::string robot = source_path("robots/sainsmart_s5.json");
  const std::string t500 = dir.write_json("t500.json", many(500));
  const auto r = armcap::test::run_cli("--json timing " + robot + " " + t500);
  REQUIRE_MESSAGE(r.exit_code == 0, r.output);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  CHECK(j["grid_points"] == 20 * 500 + 1);  // 20 a segment
  CHECK(j["duration_s"].get<double>() <= j["uniform_duration_s"].get<double>());
  CHECK(
      armcap::test::run_cli("report " + robot + " " + t500 + " --out " + dir.path("r")).exit_code ==
      0);
  const auto coarse = armcap::test::run_cli("timing " + robot + " " + t500 + " --grid 1000");
  CHECK(coarse.exit_code == 2);
  CHECK(coarse.output.find("error: --grid: must be between 1001 (3 a segment of the task's 500)") !=
        std::string::npos);
  // 10,000 segments need 20,001 points: past the largest grid, named in the task.
  const std::string t10k = dir.write_json("t10k.json", many(10'000));
  const auto too_long = armcap::test::run_cli("timing " + robot + " " + t10k);
  CHECK(too_long.exit_code == 2);
  CHECK(too_long.output.find("t10k.json: /trajectory/waypoints: make 10000 segments") !=
        std::string::npos);
}

TEST_CASE("the fastest motion for a payload carries exactly that payload") {
  // Some limit is active along the whole fastest motion, so the exact method (τ = τ₀ + m·τ₁, an
  // algorithm of its own) finds that motion's payload limit at the payload it was timed for.
  const Robot robot = load_robot(source_path("robots/sainsmart_s5.json"));
  const Task task = load_task(source_path("robots/tasks/sainsmart_pick_place.json"), &robot);
  for (const double kg : {0.05, 0.1, 0.3}) {
    CAPTURE(kg);
    const TimeOptimalTiming r = fastest_motion(robot, task, kg);
    const PayloadProblem p(robot, task, r.motion);
    const double limit = exact_peak_limit(p.torques, p.samples, p.limits).payload_kg;
    CHECK(limit >= kg * (1 - 1e-6));
    CHECK(limit <= kg * (1 + 1e-3));
  }
}

TEST_CASE("armcap timing: the contract's keys, the CSV, and bad input") {
  const std::string robots = source_path("robots");
  const std::string args =
      robots + "/sainsmart_s5.json " + robots + "/tasks/sainsmart_pick_place.json";
  const armcap::test::ScratchDir dir;
  const auto r = armcap::test::run_cli("--json timing " + args + " --out " + dir.path("t.csv"));
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  for (const char* key :
       {"duration_s", "uniform_duration_s", "segments", "max_utilization", "t", "q", "qd", "qdd"})
    CHECK_MESSAGE(j.contains(key), key);
  CHECK(j["segments"].size() == 4);
  CHECK(j["segments"][0]["limiting_joint"] == 2);
  CHECK(j["segments"][3]["hold"] == true);
  CHECK(j["duration_s"].get<double>() < j["uniform_duration_s"].get<double>());
  CHECK(j["max_utilization"].get<double>() <= 1 + 1e-6);
  CHECK(j["t"].size() == j["q"].size());
  const std::string csv = armcap::test::read_file(dir.path("t.csv"));
  CHECK(csv.rfind("t_s,s_s,q1,", 0) == 0);
  CHECK(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')) == j["t"].size() + 1);

  // Payload by option, and the other commands on the fastest motion.
  const auto heavier = armcap::test::run_cli("--json timing " + args + " --payload 300g");
  REQUIRE(heavier.exit_code == 0);
  CHECK(nlohmann::json::parse(heavier.output)["duration_s"].get<double>() >
        j["duration_s"].get<double>());
  const auto payload = armcap::test::run_cli("--json payload " + args + " --timing optimal");
  REQUIRE(payload.exit_code == 0);
  CHECK(nlohmann::json::parse(payload.output)["payload_kg"].get<double>() ==
        doctest::Approx(0.1).epsilon(1e-3));
  CHECK(armcap::test::run_cli("size " + args + " --timing optimal").exit_code == 0);

  CHECK(armcap::test::run_cli("timing " + args + " --grid 2").exit_code == 2);
  CHECK(armcap::test::run_cli("timing " + args + " --payload -1kg").exit_code == 2);
  CHECK(armcap::test::run_cli("payload " + args + " --timing optimal --time-scale 2").exit_code ==
        2);
  const auto heavy = armcap::test::run_cli("timing " + args + " --payload 5kg");
  CHECK(heavy.exit_code == 3);
  CHECK(heavy.output.find("cannot hold the pose") != std::string::npos);
}

TEST_CASE("between its samples the fastest motion of a straight path keeps its limits") {
  // Within a grid interval of a straight segment the arm moves along q₀ + σ·Δq with x = ṗ²
  // linear in p and p̈ constant (p = s₀ + T·σ), so every state inside it follows from the samples
  // at its ends alone. Inverse dynamics at a quarter, half and three quarters of every interval,
  // from the output only: within the limits to 10⁻⁶ (the measured worst is 0.99998).
  for (const BundledTask& b :
       {BundledTask{"sainsmart_s5.json", "sainsmart_pick_place.json"},
        BundledTask{"open_manipulator_x.json", "open_manipulator_x_pick_place.json"},
        BundledTask{"ipn_anthropomorphic_4dof.json", "ipn_reach_hold.json"}}) {
    CAPTURE(b.task);
    const Robot robot = load_robot(source_path(std::string("robots/") + b.robot));
    const Task task = load_task(source_path(std::string("robots/tasks/") + b.task), &robot);
    const TimeOptimalTiming r = fastest_motion(robot, task, task.payload.body.mass);
    const Robot moving = with_own_actuator_masses(robot);
    const DynamicsModel model(moving);
    DynamicsData data;
    const TorqueLimits limits(moving, task);
    const Payload payload = scaled_payload(unit_payload(task.payload.body), task.payload.body.mass);
    const auto& w = task.trajectory.waypoints;
    const std::vector<double> durations = segment_durations(task.trajectory);
    double worst = 0.0, knot = 0.0;
    std::size_t segment = 0;
    for (Eigen::Index k = 0; k + 1 < r.s.size(); ++k) {
      while (segment + 1 < durations.size() && r.s(k) >= knot + durations[segment] - 1e-12)
        knot += durations[segment++];
      const int n = moving.dof();
      const Eigen::VectorXd q0 = Eigen::Map<const Eigen::VectorXd>(w[segment].data(), n),
                            q1 = Eigen::Map<const Eigen::VectorXd>(w[segment + 1].data(), n);
      const double T = durations[segment];
      const Eigen::VectorXd dq = (q1 - q0) / T;  // q' in p
      if (dq.norm() == 0.0) continue;            // a hold
      // p and x = ṗ² at the interval's ends, from the samples' q and q̇.
      const double pa = (r.motion.q.col(k) - q0).dot(dq) / dq.squaredNorm(),
                   pb = (r.motion.q.col(k + 1) - q0).dot(dq) / dq.squaredNorm();
      const double xa = r.motion.qd.col(k).squaredNorm() / dq.squaredNorm(),
                   xb = r.motion.qd.col(k + 1).squaredNorm() / dq.squaredNorm();
      if (!(pb > pa)) continue;
      const double u = (xb - xa) / (2 * (pb - pa));
      for (const double f : {0.25, 0.5, 0.75}) {
        const double p = pa + f * (pb - pa), x = xa + 2 * u * (p - pa);
        const JointVector q = q0 + dq * p, qd = dq * std::sqrt(std::max(0.0, x)), qdd = dq * u;
        const JointVector tau =
            rnea(model, data, q, qd, qdd, task.payload.carried() ? &payload : nullptr);
        for (int j = 0; j < n; ++j)
          if (limits.checked(j))
            worst = std::max(worst, utilization_ratio(tau(j), limits.peak(j, qd(j))));
      }
    }
    CHECK(worst <= 1 + 1e-6);
    CHECK(worst >= 0.99);  // the limits are active, so the check has something to find
  }
}

TEST_CASE("payload along the fastest timing is the payload it was timed for, 0 kg included") {
  // The timing reaches its limits within 1e-6 (its max_utilization): along it the exact payload
  // is the task's own payload, and a task timed with none carries none (not "no answer").
  struct Case {
    std::string robot, task;
    double kg;  // the task file's payload
  };
  for (const Case& c :
       std::vector<Case>{{"sainsmart_s5", "cardoso_table8_link2", 0.0},
                         {"sainsmart_s5", "cardoso_table8_link3", 0.0},
                         {"sainsmart_s5", "sainsmart_pick_place", 0.1},
                         {"open_manipulator_x", "open_manipulator_x_pick_place", 0.5}}) {
    CAPTURE(c.task);
    const auto r = test::run_cli(
        "--json payload " + test::source_path("robots/" + c.robot + ".json") + " " +
        test::source_path("robots/tasks/" + c.task + ".json") + " --method exact --timing optimal");
    REQUIRE_MESSAGE(r.exit_code == 0, r.output);
    const double kg = nlohmann::json::parse(r.output)["peak"]["payload_kg"];
    CHECK(kg == doctest::Approx(c.kg).epsilon(1e-6).scale(1.0));
  }
}
