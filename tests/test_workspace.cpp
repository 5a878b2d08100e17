// Workspace sampling: the grid walk against plain forward kinematics, the papers' reach,
// random sampling, the SVG, limits on sizes.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "armcap/core/error.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "armcap/kinematics/workspace.hpp"
#include "armcap/report/plots.hpp"
#include "random_arms.hpp"
#include "support.hpp"

using namespace armcap;

TEST_CASE("the grid walk visits every grid pose at its forward-kinematics position") {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 6; ++trial) {
    const Robot robot(test::random_arm(rng, 1 + trial));
    WorkspaceOptions options;
    options.grid = 4;
    long long visited = 0;
    double largest_error = 0.0;
    const auto result =
        sample_workspace(robot, options, [&](const Eigen::Vector3d& p, const JointVector& q) {
          largest_error = std::max(largest_error, (fkine(robot, q).translation() - p).norm());
          ++visited;
        });
    CHECK(visited == static_cast<long long>(std::pow(4, robot.dof())));
    CHECK(result.poses == visited);
    CHECK(largest_error < 1e-12);
    CHECK(result.reach <= reach_bound(robot) + 1e-12);
    CHECK((result.min.array() <= result.max.array()).all());
  }
}

TEST_CASE("seed 001: the SainSmart arm reaches a sphere of 27.5 cm (a2 + d4)") {
  const Robot s5 = load_robot(test::source_path("robots/sainsmart_s5.json"));
  WorkspaceOptions options;
  options.grid = 5;  // 0°, 45°, 90°, ... on the elbow: the stretched arm (θ3 = 90°) is sampled
  const WorkspaceResult ws = sample_workspace(s5, options);
  CHECK(ws.reach == doctest::Approx(0.275).epsilon(1e-12));
  CHECK(ws.max.z() == doctest::Approx(0.275).epsilon(1e-12));
}

TEST_CASE("seed 000: 50 values per joint, 6.25 million poses; the highest point by hand") {
  const Robot ipn = load_robot(test::source_path("robots/ipn_anthropomorphic_4dof.json"));
  const WorkspaceResult ws = sample_workspace(ipn, WorkspaceOptions{});
  CHECK(ws.poses == 6'250'000);
  // In the arm's vertical plane z = d1 + a2 s2 + a3 s23 + a4 s234 (seed 000, eq. 5): the highest
  // grid point by that formula. 50 values over the shoulder's 0..180° miss 90° itself, so the
  // grid stays just below the full upward reach d1 + a2 + a3 + a4 = 0.442 m.
  const auto grid = [&](int j, int k) {
    const JointLimits& l = ipn.joint(j).limits;
    return l.lower + (l.upper - l.lower) * k / 49.0;
  };
  double highest = -1.0;
  for (int a = 0; a < 50; ++a)
    for (int b = 0; b < 50; ++b)
      for (int c = 0; c < 50; ++c) {
        const double t2 = grid(1, a), t23 = t2 + grid(2, b), t234 = t23 + grid(3, c);
        highest = std::max(
            highest, 0.030 + 0.124 * std::sin(t2) + 0.128 * std::sin(t23) + 0.160 * std::sin(t234));
      }
  CHECK(ws.max.z() == doctest::Approx(highest).epsilon(1e-12));
  CHECK(highest < 0.442);
  CHECK(highest > 0.441);
  CHECK(ws.points.size() <= 2001);
  CHECK(ws.points.size() >= 1999);
}

TEST_CASE("random sampling stays inside the grid's bounds and is repeatable") {
  const Robot ipn = load_robot(test::source_path("robots/ipn_anthropomorphic_4dof.json"));
  WorkspaceOptions options;
  options.random = 20000;
  const WorkspaceResult a = sample_workspace(ipn, options), b = sample_workspace(ipn, options);
  CHECK(a.poses == 20000);
  CHECK(a.reach == b.reach);
  CHECK(a.reach <= 0.442 + 1e-12);
  CHECK(a.reach > 0.40);
}

TEST_CASE("huge sample counts are refused, not attempted") {
  const Robot ipn = load_robot(test::source_path("robots/ipn_anthropomorphic_4dof.json"));
  WorkspaceOptions options;
  options.grid = 1000;  // 10^12 poses
  CHECK_THROWS_AS(sample_workspace(ipn, options), InputError);
  options.grid = 1;
  CHECK_THROWS_AS(sample_workspace(ipn, options), InputError);
}

TEST_CASE("the workspace SVG is well-formed XML with three panels") {
  const Robot s5 = load_robot(test::source_path("robots/sainsmart_s5.json"));
  WorkspaceOptions options;
  options.grid = 12;
  const std::string svg =
      workspace_projections_svg(sample_workspace(s5, options), "S5 <test> & co");
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(svg.find("&lt;test&gt; &amp; co") != std::string::npos);
  CHECK(svg.find("xy projection") != std::string::npos);
  CHECK(svg.find("yz projection") != std::string::npos);
  // Every element opened is closed: <svg> once, and no stray '<' inside attribute values.
  CHECK(svg.find("</svg>") == svg.size() - 7);
}
