// Kinematics properties on random arms: Jacobian against finite differences of FK, standard
// versus modified DH, IK round trips, accuracy against brute force.

#include <doctest/doctest.h>

#include <random>

#include "armcap/core/error.hpp"
#include "armcap/core/units.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/kinematics/accuracy.hpp"
#include "armcap/kinematics/inverse_kinematics.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "random_arms.hpp"
#include "support.hpp"

using namespace armcap;
using armcap::test::check_input_error;

namespace {

// Angular difference between two rotations as a rotation vector (the log map).
Eigen::Vector3d rotation_difference(const Eigen::Matrix3d& from, const Eigen::Matrix3d& to) {
  const Eigen::AngleAxisd aa(to * from.transpose());
  return aa.angle() * aa.axis();
}

// Standard DH arm rewritten in modified DH: α'_i = α_{i-1}, a'_i = a_{i-1}, and the last
// link's Tx(a_n) Rx(α_n) moves into the tool transform (Craig 3.4 versus Spong 3.2).
RobotDescription as_modified(const RobotDescription& standard) {
  RobotDescription m = standard;
  m.convention = DhConvention::Modified;
  const std::size_t n = standard.joints.size();
  for (std::size_t i = 0; i < n; ++i) {
    m.joints[i].dh.a = i == 0 ? 0.0 : standard.joints[i - 1].dh.a;
    m.joints[i].dh.alpha = i == 0 ? 0.0 : standard.joints[i - 1].dh.alpha;
  }
  Eigen::Isometry3d last = Eigen::Isometry3d::Identity();
  last.translate(Eigen::Vector3d(standard.joints[n - 1].dh.a, 0, 0));
  last.rotate(Eigen::AngleAxisd(standard.joints[n - 1].dh.alpha, Eigen::Vector3d::UnitX()));
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.linear() = rpy_to_rotation(standard.tool.rpy);
  tool.translation() = standard.tool.xyz;
  const Eigen::Isometry3d combined = last * tool;
  m.tool.xyz = combined.translation();
  const Eigen::Matrix3d R = combined.linear();
  m.tool.rpy = Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)),
                               std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2))),
                               std::atan2(R(1, 0), R(0, 0)));
  return m;
}

}  // namespace

TEST_CASE("roll, pitch, yaw give the rotation back to rounding, near pitch ±90° too") {
  std::mt19937_64 rng(90);
  std::uniform_real_distribution<double> angle(-kPi, kPi), near(-1e-3, 1e-3);
  for (int s = 0; s < 2000; ++s) {
    // Half the rotations within 1e-3 rad (down to exactly 0) of gimbal lock.
    const double pitch =
        s % 2 ? angle(rng) / 2 : (s % 4 ? 1.0 : -1.0) * (kPi / 2 - (s % 8 ? near(rng) : 0.0));
    const Eigen::Matrix3d R = rpy_to_rotation(Eigen::Vector3d(angle(rng), pitch, angle(rng)));
    const Eigen::Vector3d rpy = rotation_to_rpy(R);
    CAPTURE(s);
    // Rounding of the few products that rebuild it (the extraction from R's entries alone
    // missed by ε/cos(pitch): 1e-13 at 1e-3 rad from the lock, anything at it).
    CHECK((rpy_to_rotation(rpy) - R).cwiseAbs().maxCoeff() < 3e-15);
    CHECK(std::abs(rpy.y()) <= kPi / 2);
  }
}

TEST_CASE("the Jacobian equals central differences of forward kinematics on random arms") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const Robot robot(test::random_arm(rng, 1 + trial % 7));
    const JointVector q = test::random_configuration(rng, robot);
    const Jacobian J = jacob0(robot, q);
    const double h = 1e-6;
    for (int i = 0; i < robot.dof(); ++i) {
      JointVector plus = q, minus = q;
      plus(i) += h;
      minus(i) -= h;
      const Eigen::Isometry3d tp = fkine(robot, plus), tm = fkine(robot, minus);
      const Eigen::Vector3d v = (tp.translation() - tm.translation()) / (2 * h);
      const Eigen::Vector3d w = rotation_difference(tm.linear(), tp.linear()) / (2 * h);
      CHECK((J.col(i).head<3>() - v).norm() < 1e-7);
      CHECK((J.col(i).tail<3>() - w).norm() < 1e-7);
    }
    // jacobe is the same motion seen from the tool frame.
    const Eigen::Matrix3d R = fkine(robot, q).linear();
    const Jacobian Je = jacobe(robot, q);
    CHECK((R * Je.topRows<3>() - J.topRows<3>()).norm() < 1e-12);
  }
}

TEST_CASE("standard and modified DH descriptions of the same arm give the same tool pose") {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const RobotDescription standard = test::random_arm(rng, 2 + trial % 6);
    const Robot a(standard), b(as_modified(standard));
    const JointVector q = test::random_configuration(rng, a);
    const Eigen::Isometry3d ta = fkine(a, q), tb = fkine(b, q);
    CHECK((ta.translation() - tb.translation()).norm() < 1e-12);
    CHECK((ta.linear() - tb.linear()).norm() < 1e-12);
    CHECK((jacob0(a, q) - jacob0(b, q)).norm() < 1e-12);
  }
}

TEST_CASE("a planar 2R arm: Jacobian determinant a1 a2 sin θ2 (Spong, Example 4.9)") {
  RobotDescription d;
  d.name = "planar 2R";
  for (int i = 0; i < 2; ++i) {
    JointDescription j;
    j.name = "j" + std::to_string(i + 1);
    j.dh.a = i == 0 ? 0.4 : 0.3;
    j.limits = {-kPi, kPi, std::nullopt};
    d.joints.push_back(j);
  }
  const Robot robot(d);
  for (const double t2 : {0.3, 1.2, -2.0, 0.0}) {
    JointVector q(2);
    q << 0.7, t2;
    const Jacobian J = jacob0(robot, q);
    const double det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
    CHECK(det == doctest::Approx(0.4 * 0.3 * std::sin(t2)).epsilon(1e-12));
    const auto a = analyze_jacobian(J);
    CHECK(a.singular == (t2 == 0.0));
  }
}

TEST_CASE("resolved rates: exact away from singularities, damped and honest at them") {
  const Robot s5 = load_robot(test::source_path("robots/sainsmart_s5.json"));
  JointVector q(4);
  q << 0.3, 0.6, 2.0, 0.1;
  const Jacobian J = jacob0(s5, q);
  JointVector qd(4);
  qd << 0.2, -0.4, 0.5, 0.0;
  const Eigen::VectorXd v = (J * qd).head<3>();
  const TwistSolution s = resolved_rates(J, v);
  CHECK(s.damping == 0.0);
  CHECK(s.residual.norm() < 1e-12);
  CHECK((J.topRows<3>() * s.qd - v).norm() < 1e-12);
  // A full twist the 4-joint arm cannot make: the part outside J's range is reported.
  Eigen::VectorXd twist(6);
  twist << 0, 0, 0, 0, 0, 1;  // spin about the base z without moving the point: not possible here
  const TwistSolution t = resolved_rates(J, twist);
  const Eigen::VectorXd in_range = J * t.qd;
  CHECK((t.achieved - in_range).norm() < 1e-12);
  CHECK(t.residual.norm() > 1e-3);
  // At the stretched-arm singularity (θ3 = 90°) motion along the arm is impossible.
  q << 0.0, 0.5, kPi / 2, 0.0;
  const Jacobian Js = jacob0(s5, q);
  const Eigen::Vector3d along = fkine(s5, q).translation().normalized();
  const TwistSolution u = resolved_rates(Js, Eigen::VectorXd(along * 0.1));
  CHECK(u.damping > 0.0);
  CHECK(u.residual.norm() == doctest::Approx(0.1).epsilon(1e-6));
  CHECK(u.qd.allFinite());
}

TEST_CASE("inverse kinematics round trip, closed form: every branch reaches the point") {
  const Robot s5 = load_robot(test::source_path("robots/sainsmart_s5.json"));
  const Robot ipn = load_robot(test::source_path("robots/ipn_anthropomorphic_4dof.json"));
  CHECK(has_closed_form_ik(s5));
  CHECK(has_closed_form_ik(ipn));
  std::mt19937 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const bool sainsmart = trial % 2 == 0;
    const Robot& robot = sainsmart ? s5 : ipn;
    JointVector q = test::random_configuration(rng, robot);
    if (sainsmart) q(3) = 0.0;  // the wrist roll is free; the solver keeps it at 0
    const Eigen::Vector3d x = fkine(robot, q).translation();
    IkOptions options;
    if (!sainsmart) options.wrist_pitch = q(1) + q(2) + q(3);
    const IkResult r = inverse_kinematics(robot, x, options);
    REQUIRE(!r.solutions.empty());
    bool found_original = false;
    for (const auto& s : r.solutions) {
      CHECK(s.residual < 1e-9);
      CHECK((fkine(robot, s.q).translation() - x).norm() < 1e-9);
      if ((s.q - q).cwiseAbs().maxCoeff() < 1e-6) found_original = true;
    }
    CHECK_MESSAGE(found_original, "trial " << trial);
    CHECK(r.solutions.size() <= 4);
  }
}

TEST_CASE("inverse kinematics round trip, Levenberg-Marquardt on random arms") {
  std::mt19937 rng(5);
  int solved = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Robot robot(test::random_arm(rng, 5, false));
    REQUIRE(!has_closed_form_ik(robot));
    const JointVector q = test::random_configuration(rng, robot);
    const Eigen::Vector3d x = fkine(robot, q).translation();
    const IkResult r = inverse_kinematics(robot, x);
    CHECK(r.method.find("levenberg-marquardt") != std::string::npos);
    for (const auto& s : r.solutions) {
      CHECK((fkine(robot, s.q).translation() - x).norm() < 1e-9);
      CHECK(s.within_limits);
    }
    solved += r.solutions.empty() ? 0 : 1;
  }
  CHECK(solved == 20);
}

TEST_CASE("inverse kinematics: out of reach is an answer-less question with the miss distance") {
  const Robot s5 = load_robot(test::source_path("robots/sainsmart_s5.json"));
  try {
    inverse_kinematics(s5, Eigen::Vector3d(0.3, 0.0, 0.0));
    FAIL("expected NoAnswerError");
  } catch (const NoAnswerError& e) {
    // Reach is a2 + d4 = 27.5 cm from the shoulder at the origin: 30 cm misses by 2.5 cm.
    CHECK(std::string(e.what()).find("misses the reachable set by 0.025") != std::string::npos);
  }
  CHECK_THROWS_AS(inverse_kinematics(s5, Eigen::Vector3d(0.0, 0.0, 0.0)),
                  NoAnswerError);  // |a2 - d4| = 6.5 cm
  CHECK_THROWS_AS(inverse_kinematics(s5, Eigen::Vector3d(std::nan(""), 0.0, 0.0)), InputError);
}

TEST_CASE("inverse kinematics on the base axis keeps the waist angle and says so") {
  const Robot s5 = load_robot(test::source_path("robots/sainsmart_s5.json"));
  IkOptions options;
  options.current = JointVector::Zero(4);
  (*options.current)(0) = 0.4;
  const IkResult r = inverse_kinematics(s5, Eigen::Vector3d(0, 0, 0.2), options);
  REQUIRE(!r.solutions.empty());
  for (const auto& s : r.solutions) {
    CHECK(s.q(0) == doctest::Approx(0.4));
    CHECK(s.residual < 1e-9);
  }
  CHECK(r.notes.at(0).find("base axis") != std::string::npos);
}

TEST_CASE("accuracy: worst case and RMS equal a brute-force enumeration; first order is close") {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 10; ++trial) {
    const Robot robot(test::random_arm(rng, 3 + trial % 3));
    const JointVector q = test::random_configuration(rng, robot);
    const JointVector res = JointVector::Constant(robot.dof(), 1e-3);
    const AccuracyResult r = position_accuracy(robot, q, res);
    const Eigen::Vector3d p0 = fkine(robot, q).translation();
    double worst = 0.0, sum = 0.0;
    const int n = robot.dof();
    for (int corner = 0; corner < (1 << n); ++corner) {
      JointVector d(n);
      for (int i = 0; i < n; ++i) d(i) = (corner & (1 << i)) ? 1e-3 : -1e-3;
      const double e = (fkine(robot, q + d).translation() - p0).norm();
      worst = std::max(worst, e);
      sum += e * e;
    }
    CHECK(r.worst_norm == doctest::Approx(worst).epsilon(1e-12));
    CHECK(r.rms_norm == doctest::Approx(std::sqrt(sum / (1 << n))).epsilon(1e-12));
    CHECK(r.linear_norm ==
          doctest::Approx(r.worst_norm).epsilon(1e-2));  // 1 mrad: first order holds
  }
}

TEST_CASE("inverse kinematics by geometry: the OpenManipulator-X from its URDF, with the pitch") {
  const Robot omx = load_robot(test::source_path("robots/urdf/open_manipulator_x.urdf"), nullptr,
                               nullptr, {"end_effector_link", "", {}});
  REQUIRE(has_closed_form_ik(omx));
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector q = test::random_configuration(rng, omx);
    // The pitch from forward kinematics alone: the last link, from joint 4's axis (the origin of
    // link 5's frame) to the tool point, against the arm's horizontal direction, which the
    // waist (about z, the arm along x at 0 in the URDF) turns to (cos q1, sin q1, 0).
    const std::vector<Eigen::Isometry3d> frames = link_frames(omx, q);
    const Eigen::Vector3d last = frames.back().translation() - frames[4].translation();
    IkOptions options;
    options.wrist_pitch =
        std::atan2(last.z(), last.x() * std::cos(q(0)) + last.y() * std::sin(q(0)));
    const Eigen::Vector3d x = frames.back().translation();
    const IkResult r = inverse_kinematics(omx, x, options);
    CHECK(r.method.find("closed-form") != std::string::npos);
    bool found_original = false;
    for (const auto& s : r.solutions) {
      CHECK((fkine(omx, s.q).translation() - x).norm() < 1e-9);
      if ((s.q - q).cwiseAbs().maxCoeff() < 1e-6) found_original = true;
    }
    CHECK_MESSAGE(found_original, "trial " << trial);
  }
}

TEST_CASE("inverse kinematics: a pitch where it cannot apply is refused, never ignored") {
  const Robot s5 = load_robot(test::source_path("robots/sainsmart_s5.json"));
  IkOptions options;
  options.wrist_pitch = 0.3;
  check_input_error([&] { inverse_kinematics(s5, Eigen::Vector3d(0.1, 0.1, 0.15), options); },
                    "pitch", "does not move the tool point");
  const Robot puma = load_robot(test::source_path("robots/puma560.json"));
  check_input_error([&] { inverse_kinematics(puma, Eigen::Vector3d(0.5, 0.2, 0.3), options); },
                    "pitch", "does not have that shape");
  options.wrist_pitch.reset();
  options.orientation = Eigen::Matrix3d::Identity();
  check_input_error([&] { inverse_kinematics(s5, Eigen::Vector3d(0.1, 0.1, 0.15), options); },
                    "rpy", "needs six joints");
}

TEST_CASE("inverse kinematics of a full pose on the PUMA 560: every solution checked by FK") {
  const Robot puma = load_robot(test::source_path("robots/puma560.json"));
  std::mt19937 rng(13);
  for (int trial = 0; trial < 10; ++trial) {
    const JointVector q = test::random_configuration(rng, puma);
    const Eigen::Isometry3d pose = fkine(puma, q);
    IkOptions options;
    options.orientation = pose.linear();
    const IkResult r = inverse_kinematics(puma, pose.translation(), options);
    REQUIRE(!r.solutions.empty());
    for (const auto& s : r.solutions) {
      const Eigen::Isometry3d reached = fkine(puma, s.q);
      CHECK((reached.translation() - pose.translation()).norm() < 1e-9);
      CHECK(Eigen::AngleAxisd(reached.linear().transpose() * pose.linear()).angle() < 1e-9);
      CHECK(s.orientation_residual < 1e-9);
    }
  }
}
