// The servo's own protection: a current limit that caps its torque at every speed, and an
// overload protection that trips when the torque stays above a threshold for a protection time.
// Closed forms on a horizontal link held still, and a bisection on full evaluations.

#include <doctest/doctest.h>

#include <cmath>

#include "armcap/capacity/payload_methods.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/sizing/requirements.hpp"
#include "planar_arm.hpp"
#include "support.hpp"

using namespace armcap;
using armcap::test::planar_arm;
using armcap::test::source_path;

namespace {

constexpr double kG = 9.81, kL = 0.3, kLc = 0.2, kMass = 0.5;

// One link of 0.5 kg (center 0.2 m out, tip 0.3 m) on a servo of 3 N·m and 2 A at stall.
Robot link_on(const Actuator& servo) {
  const double l = kL, lc = kLc, m = kMass, I = 0.001;
  RobotDescription d = planar_arm(1, &l, &lc, &m, &I);
  d.joints[0].actuator = servo;
  return Robot(d);
}
Actuator servo() {
  Actuator a;
  a.name = "servo";
  a.stall_torque = 3.0;
  a.no_load_speed = 5.0;
  a.stall_current = 2.0;
  a.no_load_current = 0.2;
  return a;
}

// Held horizontal for `seconds`, the payload at the tip: |τ| = (m·lc + M·l)·g throughout.
Task hold(double seconds, double rest = 0.0) {
  Task task;
  task.name = "hold";
  task.trajectory.waypoints = {{0.0}, {0.0}};
  task.trajectory.durations = {seconds};
  task.trajectory.rest = rest;
  task.payload.body.com = Eigen::Vector3d(0, 0, 0);
  return task;
}

// The payload whose holding torque is `torque`.
double held_by(double torque) {
  return (torque / kG - kMass * kLc) / kL;
}

}  // namespace

TEST_CASE("a current limit caps the torque at every speed, and the payload says it governs") {
  Actuator a = servo();
  a.current_limit = 1.1;  // on the line from 0.2 A (no load) to 2 A (stall): 1.5 N·m
  const Robot robot = link_on(a);
  const PayloadProblem p(robot, hold(2.0));
  CHECK(p.limits.peak(0, 0.0) == doctest::Approx(1.5).epsilon(1e-14));
  CHECK(p.limits.current_limited(0, 0.0));
  // Past 2.5 rad/s the envelope (3 N·m falling to 0 at 5 rad/s) is below the cap again.
  CHECK(!p.limits.current_limited(0, 3.0));
  CHECK(p.limits.peak(0, 3.0) == doctest::Approx(3.0 * (1.0 - 3.0 / 5.0)).epsilon(1e-14));
  const ExactPayload r = exact_method(p);
  CHECK(r.limits.peak.payload_kg == doctest::Approx(held_by(1.5)).epsilon(1e-12));
  CHECK(!r.limits.overload_checked);
}

TEST_CASE("the overload protection: a hold longer than its time trips it at its threshold") {
  Actuator a = servo();
  a.overload_torque = 1.2;
  a.overload_time = 0.5;
  const Robot robot = link_on(a);
  SUBCASE("held 2 s, longer than the protection time") {
    const ExactPayload r = exact_method(PayloadProblem(robot, hold(2.0)));
    REQUIRE(r.limits.overload_checked);
    CHECK(r.limits.overload.payload_kg == doctest::Approx(held_by(1.2)).epsilon(1e-12));
    CHECK(std::string(r.limits.governing_name()) == "overload");
    CHECK(r.limit.payload_kg == r.limits.overload.payload_kg);
    CHECK(r.limits.peak.payload_kg == doctest::Approx(held_by(3.0)).epsilon(1e-12));
  }
  SUBCASE("held 0.4 s, shorter: never, unless the cycle's rest holds it on") {
    a.overload_time = 0.45;
    const Robot quick = link_on(a);
    CHECK(!exact_method(PayloadProblem(quick, hold(0.4))).limits.overload.bounded());
    const ExactPayload rested = exact_method(PayloadProblem(quick, hold(0.4, 1.0)));
    CHECK(rested.limits.overload.payload_kg == doctest::Approx(held_by(1.2)).epsilon(1e-12));
  }
  SUBCASE("held by a gearbox with BAM's Stribeck friction, the cycle's rest too") {
    // BAM's m2 at rest holds friction_base + friction_stribeck of the load (the Stribeck
    // coefficient is 1 there), the motor the rest: it passes 1.2 N·m when the load does 1.35,
    // during the hold and during the cycle's rest alike. A protection time of 0 trips at any one
    // point, the rest's included.
    GearboxFriction f;
    f.model = 2;
    f.friction_base = 0.1;
    f.friction_stribeck = 0.05;
    f.dtheta_stribeck = 1.0;
    f.alpha = 2.0;
    a.friction = f;
    a.overload_time = 0.0;
    const ExactPayload rested = exact_method(PayloadProblem(link_on(a), hold(0.4, 1.0)));
    CHECK(rested.limits.overload.payload_kg == doctest::Approx(held_by(1.35)).epsilon(1e-12));
  }
  SUBCASE("even unloaded above the threshold for longer: no answer") {
    a.overload_torque = 0.9;  // the link alone needs 0.981 N·m
    const Robot weak = link_on(a);
    CHECK_THROWS_AS(exact_method(PayloadProblem(weak, hold(2.0))), NoAnswerError);
  }
}

TEST_CASE("the overload limit along a motion equals a bisection on full evaluations") {
  // The SO-101's pick and place, its servos tripping above 0.9 N·m held for 0.2 s: which
  // stretch trips first depends on the payload, which the sliding-window maximum must get right.
  const Robot so101 = load_robot(source_path("robots/so101.json"));
  RobotDescription d = so101.description();
  for (auto& j : d.joints) {
    j.actuator->overload_torque = 0.9;
    j.actuator->overload_time = 0.2;
  }
  const Robot robot(d);
  Task task = load_task(source_path("robots/tasks/so101_pick_place.json"));
  const PayloadProblem p(robot, task);
  const PayloadLimits limits = exact_payload_limits(p.torques, p.samples, p.limits);
  REQUIRE(limits.overload.bounded());
  // Trips: some joint's servo torque stays above 0.9 N·m for 0.2 s or more.
  const auto trips = [&](double kg) {
    const Payload payload = scaled_payload(p.unit, kg);
    const TaskRequirements r = task_requirements(p.model, p.samples, &payload);
    for (int j = 0; j < robot.dof(); ++j) {
      double since = -1.0;
      for (Eigen::Index k = 0; k < p.samples.t.size(); ++k) {
        if (std::abs(r.torque(j, k)) <= 0.9) {
          since = -1.0;
          continue;
        }
        if (since < 0.0) since = p.samples.t(k);
        if (p.samples.t(k) - since >= 0.2) return true;
      }
    }
    return false;
  };
  double lo = 0.0, hi = 5.0;
  REQUIRE(!trips(lo));
  REQUIRE(trips(hi));
  for (int i = 0; i < 200 && hi - lo > 1e-13; ++i)
    (trips(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
  CHECK(limits.overload.payload_kg == doctest::Approx(hi).epsilon(1e-9));
}
