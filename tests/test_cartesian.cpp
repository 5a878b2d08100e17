// Cartesian straight lines: on the line at every sample, rates that are the derivatives of the
// sampled joint values, one inverse-kinematics branch, and no answer where the line leaves the
// workspace or passes a singularity.

#include <doctest/doctest.h>

#include "armcap/core/error.hpp"
#include "armcap/core/units.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "armcap/trajectory/trajectory.hpp"
#include "random_arms.hpp"
#include "support.hpp"

using namespace armcap;
using armcap::test::source_path;

namespace {

TrajectorySpec line(const std::vector<std::vector<double>>& points, std::vector<double> durations,
                    int samples) {
  TrajectorySpec spec;
  spec.space = TrajectorySpace::Cartesian;
  spec.profile = TrajectoryProfile::Quintic;
  spec.waypoints = points;
  spec.durations = std::move(durations);
  spec.samples_per_segment = samples;
  return spec;
}

double distance_to_line(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b) {
  const Eigen::Vector3d u = (b - a).normalized();
  return ((x - a) - (x - a).dot(u) * u).norm();
}

// Every sample on its segment's line, and q̇, q̈ equal to central differences of q on a dense
// sampling (away from steps of the acceleration).
void check_line(const Robot& robot, const TrajectorySpec& spec) {
  const TrajectorySamples s = sample_trajectory(spec, &robot);
  std::vector<double> knots = {0.0};
  for (const double T : s.durations) knots.push_back(knots.back() + T);
  std::size_t seg = 0;
  double worst = 0.0;
  for (Eigen::Index k = 0; k < s.t.size(); ++k) {
    while (seg + 2 < knots.size() && s.t(k) > knots[seg + 1]) ++seg;
    const Eigen::Vector3d a(spec.waypoints[seg].data()), b(spec.waypoints[seg + 1].data());
    worst = std::max(worst, distance_to_line(fkine(robot, s.q.col(k)).translation(), a, b));
  }
  CHECK(worst <= 1e-9);
  const Eigen::Vector3d first(spec.waypoints.front().data()), last(spec.waypoints.back().data());
  CHECK((fkine(robot, s.q.col(0)).translation() - first).norm() <= 1e-12);
  CHECK((fkine(robot, s.q.col(s.t.size() - 1)).translation() - last).norm() <= 1e-12);
  const double h = s.t(1) - s.t(0);
  double qd_error = 0.0, qdd_error = 0.0;
  for (Eigen::Index k = 1; k + 1 < s.t.size(); ++k) {
    if (std::abs(s.t(k + 1) - s.t(k) - h) > 1e-12 || std::abs(s.t(k) - s.t(k - 1) - h) > 1e-12)
      continue;  // a segment boundary
    // A trapezoid's acceleration steps at its blends, where differences do not converge.
    if ((s.qdd.col(k + 1) - s.qdd.col(k - 1)).cwiseAbs().maxCoeff() >
        1e-2 * std::max(1.0, s.qdd.cwiseAbs().maxCoeff()))
      continue;
    const Eigen::VectorXd fd1 = (s.q.col(k + 1) - s.q.col(k - 1)) / (2 * h);
    const Eigen::VectorXd fd2 = (s.q.col(k + 1) - 2 * s.q.col(k) + s.q.col(k - 1)) / (h * h);
    qd_error = std::max(qd_error, (fd1 - s.qd.col(k)).cwiseAbs().maxCoeff());
    qdd_error = std::max(qdd_error, (fd2 - s.qdd.col(k)).cwiseAbs().maxCoeff());
  }
  CHECK(qd_error <= 1e-6 * std::max(1.0, s.qd.cwiseAbs().maxCoeff()));
  CHECK(qdd_error <= 1e-4 * std::max(1.0, s.qdd.cwiseAbs().maxCoeff()));
}

}  // namespace

TEST_CASE("tool_point_bias_acceleration is the derivative of J q̇ along q̇, on random arms") {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 30; ++trial) {
    const Robot robot(test::random_arm(rng, 2 + trial % 5));
    const JointVector q = test::random_configuration(rng, robot);
    const JointVector qd = test::random_configuration(rng, robot);
    const double h = 1e-5;
    const Eigen::Vector3d fd = (jacob0(robot, q + h * qd).topRows<3>() * qd -
                                jacob0(robot, q - h * qd).topRows<3>() * qd) /
                               (2 * h);
    CHECK((tool_point_bias_acceleration(robot, q, qd) - fd).norm() <=
          1e-7 * std::max(1.0, fd.norm()));
  }
}

TEST_CASE("Cartesian lines: the SainSmart arm (the wrist roll held) and the IPN arm (pitch held)") {
  const Robot s5 = load_robot(source_path("robots/sainsmart_s5.json"));
  TrajectorySpec across =
      line({{0.15, -0.08, 0.18}, {0.15, 0.08, 0.18}, {0.10, 0.0, 0.22}}, {1.5, 1.0}, 15001);
  across.initial_joints = std::vector<double>{-0.5, 0.1, 2.6, 0.0};
  check_line(s5, across);
  across.profile = TrajectoryProfile::Trapezoidal;
  check_line(s5, across);

  const Robot ipn = load_robot(source_path("robots/ipn_anthropomorphic_4dof.json"));
  TrajectorySpec reach = line({{0.30, -0.05, 0.10}, {0.25, 0.05, 0.05}}, {1.0}, 10001);
  // The line takes the IPN arm's elbow 1e-4 rad past its -90° limit: the lines' accuracy is the
  // question here, so the motion is allowed outside the limits.
  reach.allow_outside_limits = true;
  reach.wrist_pitch = -30.0 * kPi / 180.0;
  check_line(ipn, reach);
  const TrajectorySamples s = sample_trajectory(reach, &ipn);
  for (Eigen::Index k = 0; k < s.t.size(); k += 1000)
    CHECK(s.q(1, k) + s.q(2, k) + s.q(3, k) == doctest::Approx(reach.wrist_pitch.value()));
  // Without the pitch, three coordinates cannot fix four joints.
  reach.wrist_pitch.reset();
  CHECK_THROWS_AS(sample_trajectory(reach, &ipn), InputError);
}

TEST_CASE("Cartesian lines: no answer out of reach or through a singularity, saying where") {
  const Robot s5 = load_robot(source_path("robots/sainsmart_s5.json"));
  const auto message = [&](const TrajectorySpec& spec) {
    try {
      sample_trajectory(spec, &s5);
    } catch (const NoAnswerError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Straight out beyond the reach of 27.5 cm.
  const std::string out = message(line({{0.10, 0.0, 0.16}, {0.40, 0.0, 0.16}}, {1.0}, 101));
  CHECK(out.find("leaves the workspace") != std::string::npos);
  CHECK(out.find("waypoint 1 to 2") != std::string::npos);
  // Through the waist axis, where the waist angle is undefined.
  const std::string axis = message(line({{0.10, 0.0, 0.16}, {-0.10, 0.0, 0.16}}, {1.0}, 101));
  CHECK(axis.find("singularity") != std::string::npos);
  // Starting on the waist axis: the waist moves the point everywhere but there, so the line is
  // singular at its first sample, not a description missing a constraint (exit 2).
  const std::string start = message(line({{0.0, 0.0, 0.25}, {0.10, 0.0, 0.20}}, {1.0}, 101));
  CHECK(start.find("at t = 0 s, tool point (0, 0, 0.25) m crosses a singularity") !=
        std::string::npos);
}
