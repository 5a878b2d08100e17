// Payload limits: the exact method against hand-computed static cases, the stepping and the
// optimizer against the exact method, seed 001's Table 8 through the paper's Listing 1, and the
// rated payload against a grid of poses.

#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "armcap/capacity/payload_methods.hpp"
#include "armcap/capacity/payload_optimize.hpp"
#include "armcap/capacity/payload_stepping.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/task_file.hpp"
#include "dynamics/detail.hpp"
#include "planar_arm.hpp"
#include "random_arms.hpp"
#include "support.hpp"

using namespace armcap;
using armcap::test::planar_arm;
using armcap::test::run_cli;
using armcap::test::source_path;

namespace {

constexpr double kG = 9.81;
const double kL[] = {0.3, 0.25}, kLc[] = {0.15, 0.1}, kM[] = {0.5, 0.3}, kI[] = {0.004, 0.002};

// A task that holds the pose q for one second.
Task hold_task(const std::vector<double>& q, std::vector<double> torque_limits) {
  Task task;
  task.name = "hold";
  task.trajectory.waypoints = {q, q};
  task.trajectory.durations = {1.0};
  task.trajectory.samples_per_segment = 11;
  task.torque_limits = std::move(torque_limits);
  return task;
}

PayloadLimit exact_for(const Robot& robot, const Task& task) {
  const TrajectorySamples samples = sample_trajectory(task.trajectory, &robot);
  const DynamicsModel model(robot);
  DynamicsData data;
  PayloadTorques torques;
  payload_torques(model, data, samples, unit_payload(task.payload.body), torques);
  return exact_payload_limit(torques, samples, TorqueLimits(robot, task));
}

double exact_limit(const Robot& robot, const Task& task) {
  return exact_for(robot, task).payload_kg;
}

// The planar arm with the same servo on both joints.
Robot servo_arm(double stall_torque, double no_load_speed, std::optional<double> rated_torque) {
  RobotDescription d = planar_arm(2, kL, kLc, kM, kI);
  Actuator servo;
  servo.name = "test servo";
  servo.stall_torque = stall_torque;
  servo.no_load_speed = no_load_speed;
  servo.rated_torque = rated_torque;
  for (auto& j : d.joints) j.actuator = servo;
  return Robot(d);
}

Task load_row(int row) {
  return load_task(source_path(row == 1 ? "robots/tasks/cardoso_table8_link2.json"
                                        : "robots/tasks/cardoso_table8_link3.json"));
}

}  // namespace

TEST_CASE("payload_torque is the difference a payload makes to rnea, on random arms") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const Robot robot(test::random_arm(rng, 1 + trial % 6));
    const DynamicsModel model(robot);
    DynamicsData data;
    const JointVector q = test::random_configuration(rng, robot);
    JointVector qd(robot.dof()), qdd(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) qd(i) = u(rng), qdd(i) = u(rng);
    RigidBody shape;
    shape.mass = 0.7;
    shape.com = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.2;
    shape.inertia = Eigen::Vector3d(0.01, 0.02, 0.015).asDiagonal();
    const Payload unit = unit_payload(shape);
    const JointVector bare = rnea(model, data, q, qd, qdd);
    const JointVector per_kg =
        detail::payload_torque(model, data, detail::payload_in_body(model, unit));
    const JointVector loaded = rnea(model, data, q, qd, qdd, &shape);
    CHECK((loaded - bare - 0.7 * per_kg).norm() <= 1e-12 * std::max(1.0, loaded.norm()));
  }
}

TEST_CASE("exact: a horizontal 2-link arm holding a point mass at its tip, by hand") {
  const Robot robot(planar_arm(2, kL, kLc, kM, kI));
  // Static torques at q = 0: joint 1 carries both links and the tip mass, joint 2 the outer link.
  const double base_arm = kM[0] * kLc[0] + kM[1] * (kL[0] + kLc[1]), outer_arm = kM[1] * kLc[1];
  const double L1 = 3.0, L2 = 1.0;
  const double by_joint1 = (L1 / kG - base_arm) / (kL[0] + kL[1]);
  const double by_joint2 = (L2 / kG - outer_arm) / kL[1];
  REQUIRE(by_joint1 < by_joint2);

  Task task = hold_task({0.0, 0.0}, {L1, L2});
  CHECK(exact_limit(robot, task) == doctest::Approx(by_joint1).epsilon(1e-12));
  task.check_joints = {2};
  CHECK(exact_limit(robot, task) == doctest::Approx(by_joint2).epsilon(1e-12));
  task.check_joints = {};
  task.peak_factor = 1.2;
  CHECK(exact_limit(robot, task) ==
        doctest::Approx((L1 / 1.2 / kG - base_arm) / (kL[0] + kL[1])).epsilon(1e-12));
  // The arm pointing straight up: gravity has no lever, nothing limits the payload.
  // Round-off leaves τ₁ ~ 1e-16 rather than 0, so "unbounded" shows as an enormous limit.
  CHECK(exact_limit(robot, hold_task({kPi / 2, 0.0}, {L1, L2})) > 1e12);
}

TEST_CASE("exact: even zero payload too heavy is no answer, saying which joint") {
  const Robot robot(planar_arm(2, kL, kLc, kM, kI));
  const Task task = hold_task({0.0, 0.0}, {0.5, 1.0});
  try {
    exact_limit(robot, task);
    FAIL("expected NoAnswerError");
  } catch (const NoAnswerError& e) {
    CHECK(std::string(e.what()).find("joint 1 (j1)") != std::string::npos);
    CHECK(std::string(e.what()).find("zero payload") != std::string::npos);
  }
}

TEST_CASE("exact: an RMS limit against the continuous rating, checked by direct inverse dynamics") {
  const Robot robot = servo_arm(6.0, 20.0, 2.5);
  const double base_arm = kM[0] * kLc[0] + kM[1] * (kL[0] + kLc[1]);
  // Held still at zero speed: the stall torque limits the peak, the rated torque the RMS.
  Task hold = hold_task({0.0, 0.0}, {});
  CHECK(exact_limit(robot, hold) == doctest::Approx((6.0 / kG - base_arm) / 0.55).epsilon(1e-12));
  hold.check_rms = true;
  CHECK(exact_limit(robot, hold) == doctest::Approx((2.5 / kG - base_arm) / 0.55).epsilon(1e-12));

  // Moving: the root of the quadratic makes joint 1's time-weighted RMS torque the rating.
  Task move = hold_task({0.0, 0.0}, {});
  move.trajectory.waypoints = {{0.0, 0.0}, {kPi / 2, 0.0}, {kPi / 2, 0.0}};
  move.trajectory.durations = {0.8, 0.5};
  move.trajectory.samples_per_segment = 400;
  move.check_rms = true;
  const PayloadLimit limit = exact_for(robot, move);
  REQUIRE(limit.rms);
  const TrajectorySamples samples = sample_trajectory(move.trajectory, &robot);
  const DynamicsModel model(robot);
  DynamicsData data;
  Payload payload;
  payload.mass = limit.payload_kg;
  double integral = 0.0;
  double previous = 0.0;
  for (Eigen::Index k = 0; k < samples.t.size(); ++k) {
    const double tau = rnea(model, data, samples.q.col(k), samples.qd.col(k), samples.qdd.col(k),
                            &payload)(limit.joint);
    if (k > 0) integral += 0.5 * (tau * tau + previous) * (samples.t(k) - samples.t(k - 1));
    previous = tau * tau;
  }
  CHECK(std::sqrt(integral / samples.duration) == doctest::Approx(2.5).epsilon(1e-9));
}

TEST_CASE("exact against the optimizer and the stepping, with torque-speed envelopes") {
  const Robot robot = servo_arm(8.0, 6.0, std::nullopt);
  Task task = hold_task({0.0, 0.0}, {});
  task.trajectory.waypoints = {{-0.3, 0.2}, {1.2, -0.4}, {0.4, 0.9}};
  task.trajectory.durations = {0.9, 0.7};
  task.trajectory.samples_per_segment = 300;
  task.search = {0.01, 3.0, PaperReading::AsPrinted};
  const TrajectorySamples samples = sample_trajectory(task.trajectory, &robot);
  const DynamicsModel model(robot);
  const TorqueLimits limits(robot, task);
  const Payload unit = unit_payload({});
  DynamicsData data;
  PayloadTorques torques;
  payload_torques(model, data, samples, unit, torques);
  const PayloadLimit exact = exact_payload_limit(torques, samples, limits);
  REQUIRE(exact.bounded());
  REQUIRE(exact.payload_kg > 0.1);
  const OptimizedPayload opt = optimize_payload(model, samples, unit, limits, task.search.max);
  CHECK(std::abs(opt.payload_kg - exact.payload_kg) < 1e-6);
  CHECK_FALSE(opt.at_bound);
  CHECK(opt.at.joint == exact.joint);
  const SteppingResult steps = increment_payload_search(model, samples, unit, limits, task.search);
  CHECK(steps.payload_kg == doctest::Approx(std::floor(exact.payload_kg / 0.01) * 0.01));
  CHECK(steps.failure.joint == exact.joint);
  // At the limit the binding joint is at 100 % of its envelope, by direct inverse dynamics.
  Payload at_limit = unit;
  at_limit.mass = exact.payload_kg;
  CHECK(peak_utilization(model, data, samples, &at_limit, limits).ratio ==
        doctest::Approx(1.0).epsilon(1e-12));
}

TEST_CASE("seed 001 Table 8: Listing 1 reproduces m_lim, the exact method gives the physics") {
  const Robot robot = load_robot(source_path("robots/sainsmart_s5.json"));
  const DynamicsModel model(robot);
  // Table 7 and the geometry (a2 = 10.5 cm, lc = d4 = 17 cm): the static limit of row 1 with the
  // arm horizontal, the payload a point mass at the tool.
  const double m2 = 0.0533, l2 = 0.0515, m3 = 0.15858, l3 = 0.0199, m4 = 0.1298, l4 = 0.0956;
  const double a2 = 0.105, lc = 0.17, tau_lim = 15.0 * 9.80665 / 100.0;
  const double static_row1 = (tau_lim / kG - m2 * l2 - m3 * (a2 + l3) - m4 * (a2 + l4)) / (a2 + lc);
  const double printed[] = {0.5798, 0.6298};
  for (int row = 1; row <= 2; ++row) {
    CAPTURE(row);
    const Task task = load_row(row);
    const TrajectorySamples samples = sample_trajectory(task.trajectory, &robot);
    const TorqueLimits limits(robot, task);
    const SteppingResult paper =
        paper_payload_search(robot, samples, task.payload.body, limits, task.search);
    CHECK(paper.m_lim_kg == printed[row - 1]);
    CHECK(paper.payload_kg == doctest::Approx(printed[row - 1] - m4).epsilon(1e-12));
    const Payload unit = unit_payload(task.payload.body);
    DynamicsData data;
    PayloadTorques torques;
    payload_torques(model, data, samples, unit, torques);
    const PayloadLimit exact = exact_payload_limit(torques, samples, limits);
    CHECK(exact.joint == row);  // joint 2 for row 1, joint 3 for row 2 (0-based 1 and 2)
    const SteppingResult steps =
        increment_payload_search(model, samples, unit, limits, task.search);
    CHECK(steps.payload_kg == doctest::Approx(std::floor(exact.payload_kg / 0.05) * 0.05));
    if (row == 1) {
      // As printed, the added mass drifts to l4 = 9.56 cm instead of 17 cm: an overestimate.
      CHECK(exact.payload_kg < paper.payload_kg);
    } else {
      // The cumulative reading puts all the added mass at lc, which is the physics of a point
      // payload (only the lumped link's inertia differs): the stepping agrees.
      CHECK(paper.payload_kg == doctest::Approx(steps.payload_kg));
    }
    if (row == 1) {
      // The motion starts at rest in the horizontal pose, so it can only do worse than static.
      CHECK(exact.payload_kg <= static_row1);
      // The rated payload over the joint-limit box is the static horizontal case.
      const RatedPayload rated = rated_payload(model, unit, limits, joint_limit_region(robot));
      CHECK(rated.payload_kg == doctest::Approx(static_row1).epsilon(1e-9));
      CHECK(std::abs(rated.pose(1)) < 1e-6);
    }
  }
}

TEST_CASE("a joint the payload does not load sets no limit: unbounded, not a ratio of round-off") {
  // Table 8's motion stays in the vertical plane of a waist whose axis is vertical: the
  // payload's weight has no moment about it and, with θ1 fixed, no inertial torque either, so in
  // exact arithmetic τ₁ of the waist is 0 at every sample (in floating point about 1e-17 N·m
  // per kg, which gave a "limit" of 1.2e17 kg).
  const Robot robot = load_robot(source_path("robots/sainsmart_s5.json"));
  Task task = load_row(1);
  task.check_joints = {1};
  const PayloadProblem p(robot, task);
  for (Eigen::Index k = 0; k < p.samples.t.size(); ++k)
    CHECK_FALSE(payload_felt(p.torques.tau1(0, k), p.limits.peak(0, p.samples.qd(0, k))));
  const ExactPayload exact = exact_method(p);
  CHECK_FALSE(exact.limit.bounded());
  CHECK(std::isinf(exact.limit.payload_kg));
  const RatedPayload rated = rated_payload(p.model, p.unit, p.limits, joint_limit_region(robot));
  CHECK(rated.joint == -1);
  CHECK(std::isinf(rated.payload_kg));
  // Checked again with the shoulder, the shoulder sets the limit as before.
  task.check_joints = {1, 2};
  const PayloadProblem both(robot, task);
  CHECK(exact_method(both).limit.joint == 1);
}

TEST_CASE("rated payload: the optimizer's worst pose is the minimum of an independent grid") {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 4; ++trial) {
    const Robot robot(test::random_arm(rng, 3, false));
    const DynamicsModel model(robot);
    Task task = hold_task({0.0, 0.0, 0.0}, {30.0, 30.0, 30.0});
    const TorqueLimits limits(robot, task);
    RigidBody shape;
    shape.com = Eigen::Vector3d(0.05, 0.0, 0.1);
    const Payload unit = unit_payload(shape);
    PoseRegion region{JointVector(3), JointVector(3)};
    region.lower << -1.0, -0.5, 0.2;
    region.upper << 1.0, 1.5, 2.0;
    const RatedPayload rated = rated_payload(model, unit, limits, region);
    // The grid here uses rnea with and without a 1 kg payload, not payload_torque.
    constexpr int n = 25;
    double grid = std::numeric_limits<double>::infinity();
    DynamicsData data;
    const JointVector zero = JointVector::Zero(3);
    Payload one = unit;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int c = 0; c < n; ++c) {
          JointVector q(3);
          q << -1.0 + 2.0 * a / (n - 1), -0.5 + 2.0 * b / (n - 1), 0.2 + 1.8 * c / (n - 1);
          const JointVector g0 = rnea(model, data, q, zero, zero);
          const JointVector g1 = rnea(model, data, q, zero, zero, &one) - g0;
          for (int j = 0; j < 3; ++j)
            if (g1(j) != 0.0)
              grid = std::min(grid, (30.0 - std::copysign(1.0, g1(j)) * g0(j)) / std::abs(g1(j)));
        }
    CAPTURE(trial);
    CHECK(rated.payload_kg <= grid + 1e-9);
    // The gap a grid step of 2/24 rad can leave: first order in the step, bounded loosely by the
    // variation of the limit between neighbors.
    CHECK(grid - rated.payload_kg <= 0.02 * std::max(1.0, std::abs(grid)));
    CHECK(rated.payload_kg <= rated.grid_payload_kg + 1e-12);
  }
}

TEST_CASE("time scaling by k: tau = g + (tau - g) / k^2 on a frictionless arm") {
  const Robot robot = load_robot(source_path("robots/puma560.json"));
  const DynamicsModel model(robot);
  DynamicsData data;
  TrajectorySpec spec;
  spec.waypoints = {{0.0, 0.3, -0.4, 0.1, 0.2, 0.0}, {0.8, -0.2, 0.5, -0.6, 0.7, 1.0}};
  spec.durations = {1.2};
  spec.samples_per_segment = 50;
  const double k = 2.5;
  const TrajectorySamples base = sample_trajectory(spec),
                          slow = sample_trajectory(spec, nullptr, k);
  REQUIRE(base.t.size() == slow.t.size());
  const JointVector zero = JointVector::Zero(6);
  for (Eigen::Index s = 0; s < base.t.size(); ++s) {
    const JointVector g = rnea(model, data, base.q.col(s), zero, zero);
    const JointVector tau = rnea(model, data, base.q.col(s), base.qd.col(s), base.qdd.col(s));
    const JointVector tau_k = rnea(model, data, slow.q.col(s), slow.qd.col(s), slow.qdd.col(s));
    CHECK((tau_k - (g + (tau - g) / (k * k))).norm() <= 1e-12 * std::max(1.0, tau.norm()));
  }
}

TEST_CASE("payload against duration: the shortest duration carries exactly the payload") {
  const Robot robot = load_robot(source_path("robots/sainsmart_s5.json"));
  const DynamicsModel model(robot);
  const Task task = load_row(1);
  const TorqueLimits limits(robot, task);
  const Payload unit = unit_payload(task.payload.body);
  const std::vector<DurationPoint> sweep =
      payload_vs_time_scale(model, task.trajectory, unit, limits, {0.5, 1.0, 2.0, 8.0});
  for (std::size_t i = 1; i < sweep.size(); ++i)
    CHECK(sweep[i].payload_kg > sweep[i - 1].payload_kg);
  CHECK(sweep[1].duration == doctest::Approx(2.0));
  const ShortestDuration shortest = shortest_duration(model, task.trajectory, unit, limits, 0.3);
  const TrajectorySamples at = sample_trajectory(task.trajectory, nullptr, shortest.time_scale);
  DynamicsData data;
  PayloadTorques torques;
  payload_torques(model, data, at, unit, torques);
  CHECK(exact_payload_limit(torques, at, limits).payload_kg == doctest::Approx(0.3).epsilon(1e-6));
  // Heavier than the static limit: no duration is long enough.
  CHECK_THROWS_AS(shortest_duration(model, task.trajectory, unit, limits, 0.5), NoAnswerError);
}

TEST_CASE("payload command: the paper's figure, the exact answer, and errors") {
  const std::string robot = source_path("robots/sainsmart_s5.json");
  const std::string row1 = source_path("robots/tasks/cardoso_table8_link2.json");
  const std::string row2 = source_path("robots/tasks/cardoso_table8_link3.json");
  auto r = run_cli("--json payload " + robot + " " + row1 + " --method paper");
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("\"m_lim_kg\": 0.5798") != std::string::npos);
  r = run_cli("--json payload " + robot + " " + row2 + " --method paper");
  CHECK(r.output.find("\"m_lim_kg\": 0.6298") != std::string::npos);
  // The row-1 reading on row 2 does not give the printed figure (docs/payload.md says why).
  r = run_cli("--json payload " + robot + " " + row2 + " --method paper --reading as-printed");
  CHECK(r.output.find("\"m_lim_kg\": 0.6298") == std::string::npos);

  r = run_cli("--json payload " + robot + " " + row1);
  REQUIRE(r.exit_code == 0);
  const auto out = nlohmann::json::parse(r.output);
  CHECK(out["method"] == "exact");
  CHECK(out["limiting_joint"] == 2);
  CHECK(out["joints"].size() == 4);
  CHECK(out["joints"][1]["peak_utilization"].get<double>() == doctest::Approx(1.0));
  CHECK(out["joints"][1]["utilization"].size() == out["t"].size());
  for (const char* key : {"payload_kg", "limiting_time_s", "limiting_pose"})
    CHECK(out.contains(key));

  r = run_cli("--json payload " + robot + " " + row1 + " --method optimize --for-payload 0.3");
  REQUIRE(r.exit_code == 0);
  const auto opt = nlohmann::json::parse(r.output);
  CHECK(std::abs(opt["payload_kg"].get<double>() - opt["exact_payload_kg"].get<double>()) < 1e-6);
  for (const char* key : {"algorithm", "evaluations", "tolerance", "stop_reason"}) {
    CHECK(opt["optimizer"].contains(key));
    CHECK(opt["rated"]["global"].contains(key));
  }
  CHECK(opt["duration"]["shortest"]["duration_s"].get<double>() < 2.0);

  test::ScratchDir dir;
  nlohmann::json weak = nlohmann::json::parse(std::ifstream(row1));
  weak["robot"] = robot;
  weak["torque_limits"] = {"11 kgf*cm", "1 kgf*cm", "11 kgf*cm", "11 kgf*cm"};
  r = run_cli("payload " + robot + " " + dir.write_json("weak.json", weak));
  CHECK(r.exit_code == 3);
  CHECK(r.output.find("cannot hold even zero payload: joint 2 (shoulder)") != std::string::npos);

  // A motion only too fast: the OpenManipulator-X's waist would hold its torque at rest (the
  // XM430-W350's 4.1 N·m stall torque) but not at the speed the motion turns it, at ×0.75.
  const auto fast = run_cli("payload " + test::source_path("robots/open_manipulator_x.json") + " " +
                            test::source_path("robots/tasks/open_manipulator_x_pick_place.json") +
                            " --time-scale 0.75");
  CHECK(fast.exit_code == 3);
  CHECK(fast.output.find("the motion is too fast even with zero payload: joint 1 (joint1)") !=
        std::string::npos);
  CHECK(fast.output.find("(4.1 N·m at rest)") != std::string::npos);
  // The same in optimize's duration table (and the report's): its 2 s of motion × 0.75 and
  // the 0.5 s hold at the end, which keeps its length.
  const auto table =
      run_cli("payload " + test::source_path("robots/open_manipulator_x.json") + " " +
              test::source_path("robots/tasks/open_manipulator_x_pick_place.json") +
              " --method optimize --scales 0.75,1");
  CHECK(table.exit_code == 0);
  CHECK(table.output.find("0.750       2.0000 s  too fast even with zero payload") !=
        std::string::npos);

  nlohmann::json fine = nlohmann::json::parse(std::ifstream(row1));
  fine["robot"] = robot;
  fine["search"] = {{"increment", "0.0001 kg"}, {"max", "5 kg"}};
  fine["trajectory"]["samples_per_segment"] = 1000;
  r = run_cli("payload " + robot + " " + dir.write_json("fine.json", fine) + " --method increment");
  CHECK(r.exit_code == 2);
  // 50,000 steps over 1,000 samples of 4 joints: 2·10⁸, ten times the limit.
  CHECK(r.output.find("/search: 50000 steps over 1000 samples of 4 joints is more than the limit "
                      "of 20000000") != std::string::npos);

  CHECK(run_cli("payload " + robot + " " + row1 + " --method guess").exit_code == 2);
  CHECK(run_cli("payload " + robot + " " + row1 + " --time-scale 0").exit_code == 2);
  r = run_cli("payload " + robot + " " + row1 + " --method optimize --scales 1,nan");
  CHECK(r.exit_code == 2);
}

TEST_CASE("optimize on a Cartesian task re-solves the line at every time scale") {
  const std::string robot = test::source_path("robots/sainsmart_s5.json");
  const std::string line = test::source_path("robots/tasks/sainsmart_straight_line.json");
  const auto r = run_cli("--json payload " + robot + " " + line + " --method optimize");
  REQUIRE_MESSAGE(r.exit_code == 0, r.output);
  const auto opt = nlohmann::json::parse(r.output);
  // Time scale 1 is the task itself: the sweep's point equals the exact method on it.
  bool found = false;
  for (const auto& point : opt["duration"]["sweep"])
    if (point["time_scale"].get<double>() == 1.0) {
      found = true;
      CHECK(point["payload_kg"].get<double>() ==
            doctest::Approx(opt["exact_payload_kg"].get<double>()).epsilon(1e-12));
    }
  CHECK(found);
  // The shortest duration for the task's 50 g carries it: the exact method on the motion
  // re-timed by that scale gives at least 50 g, and a 1 % faster motion less.
  const auto& shortest = opt["duration"]["shortest"];
  REQUIRE(shortest.is_object());
  const double k = shortest["time_scale"].get<double>();
  const auto at = [&](double scale) {
    std::ostringstream option;
    option.precision(17);
    option << " --time-scale " << scale;
    const auto e = run_cli("--json payload " + robot + " " + line + option.str());
    REQUIRE(e.exit_code == 0);
    return nlohmann::json::parse(e.output)["payload_kg"].get<double>();
  };
  CHECK(at(k) >= 0.05 * (1 - 1e-6));
  CHECK(at(k * 0.99) < 0.05);
}
