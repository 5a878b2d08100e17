// The kinematics of both papers, with their printed figures typed in as the expected values.
// Seed 001: Cardoso et al., SainSmart S5 (BRCD). Seed 000: Ibarra-Ontiveros et al., IPN arm.
//
// Seed 001 prints Example 1 and Tables 3 and 5 with the 3-joint Table 2, whose θ3 is measured
// from the straightened arm; robots/sainsmart_s5.json follows the 4-joint Table 1, where
// θ3(Table 1) = θ3(Table 2) + 90°. The conversion is made here, in `table2_pose`.

#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "armcap/core/units.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/kinematics/accuracy.hpp"
#include "armcap/kinematics/inverse_kinematics.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "support.hpp"

using namespace armcap;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

const Robot& sainsmart() {
  static const Robot robot = load_robot(test::source_path("robots/sainsmart_s5.json"));
  return robot;
}
const Robot& ipn() {
  static const Robot robot = load_robot(test::source_path("robots/ipn_anthropomorphic_4dof.json"));
  return robot;
}

JointVector table2_pose(double t1, double t2, double t3) {
  JointVector q(4);
  q << t1 * kDeg, t2 * kDeg, (t3 + 90.0) * kDeg, 0.0;
  return q;
}

Eigen::Vector3d tool_cm(const JointVector& q) {
  return 100.0 * fkine(sainsmart(), q).translation();
}

// Seed 001, eq. (6), typed in: the independent closed form of the tool point (Table 2 angles).
Eigen::Vector3d equation_6_cm(double t1, double t2, double t3) {
  const double a2 = 10.5, a3 = 17.0;
  const double c1 = std::cos(t1 * kDeg), s1 = std::sin(t1 * kDeg), c2 = std::cos(t2 * kDeg),
               s2 = std::sin(t2 * kDeg);
  const double c3 = std::cos(t3 * kDeg), s3 = std::sin(t3 * kDeg);
  return {a2 * c1 * c2 - a3 * c1 * s2 * s3 + a3 * c1 * c2 * c3,
          a2 * c2 * s1 - a3 * s1 * s2 * s3 + a3 * c2 * c3 * s1,
          a2 * s2 + a3 * c2 * s3 + a3 * c3 * s2};
}

// "To the printed digits": the value rounds to what the paper prints.
void check_printed(double value, double printed, int decimals) {
  const double half_unit = 0.5 * std::pow(10.0, -decimals);
  CHECK_MESSAGE(std::abs(value - printed) <= half_unit * (1 + 1e-9),
                value << " prints as " << printed);
}

}  // namespace

TEST_CASE("seed 001, Example 1: θ = (30°, 45°, 60°) -> (2.6195, 1.5123, 23.8454) cm") {
  const Eigen::Vector3d p = tool_cm(table2_pose(30, 45, 60));
  check_printed(p.x(), 2.6195, 4);
  check_printed(p.y(), 1.5123, 4);
  check_printed(p.z(), 23.8454, 4);
}

TEST_CASE("seed 001, Table 3: the 14 model positions, and eq. (6) against the library") {
  struct Row {
    double t1, t2, t3, x, y, z;
  };
  const Row rows[] = {
      {45, 0, 0, 19.4454, 19.4454, 0.0000},   {30, 0, 0, 23.8157, 13.7500, 0.0000},
      {60, 0, 0, 13.7500, 23.8157, 0.0000},   {45, 30, 0, 16.8402, 16.8402, 13.7500},
      {45, 45, 0, 13.7500, 13.7500, 19.4454}, {45, 60, 0, 9.7227, 9.7227, 23.8157},
      {30, 30, 0, 20.6250, 11.9078, 13.7500}, {60, 45, 0, 9.7227, 16.8402, 19.4454},
      {30, 60, 0, 11.9078, 6.8750, 23.8157},  {60, 60, 0, 6.8750, 11.9078, 23.8157},
      {30, 30, 30, 15.2362, 8.7966, 19.9724}, {30, 30, 45, 11.6854, 6.7466, 21.6707},
      {60, 30, 30, 8.7966, 15.2362, 19.9724}, {45, 30, 45, 9.5411, 9.5411, 21.6707},
  };
  for (const Row& r : rows) {
    CAPTURE(r.t1);
    CAPTURE(r.t2);
    CAPTURE(r.t3);
    const Eigen::Vector3d p = tool_cm(table2_pose(r.t1, r.t2, r.t3));
    check_printed(p.x(), r.x, 4);
    check_printed(p.y(), r.y, 4);
    check_printed(p.z(), r.z, 4);
    CHECK((p - equation_6_cm(r.t1, r.t2, r.t3)).norm() < 1e-12);
  }
}

TEST_CASE(
    "seed 001, Table 5: the 14 perturbed poses, their errors, the averages, the worst corner") {
  struct Row {
    double t1, t2, t3, x, y, z, ex, ey, ez;
  };
  const Row rows[] = {
      {59, 29, 44, 7.2898, 12.1322, 21.3477, 0.5432, 0.4468, 0.3230},
      {61, 31, 46, 6.2174, 11.2165, 21.9722, 0.5292, 0.4689, 0.3015},
      {60, 29, 44, 7.0769, 12.2576, 21.3477, 0.3303, 0.5722, 0.3230},
      {60, 31, 46, 6.4122, 11.1063, 21.9722, 0.3344, 0.5791, 0.3015},
      {60, 29, 46, 6.7917, 11.7636, 21.5112, 0.0451, 0.0782, 0.1595},
      {60, 31, 44, 6.7001, 11.6049, 21.8286, 0.0465, 0.0805, 0.1579},
      {59, 30, 44, 7.0968, 11.8110, 21.5914, 0.3502, 0.1256, 0.0793},
      {61, 30, 46, 6.4024, 11.5502, 21.7450, 0.3442, 0.1352, 0.0743},
      {59, 30, 46, 6.8016, 11.3197, 21.7450, 0.0550, 0.3657, 0.0743},
      {61, 30, 44, 6.6802, 12.0515, 21.5914, 0.0664, 0.3661, 0.0793},
      {61, 31, 45, 6.3573, 11.4688, 21.9029, 0.3893, 0.2166, 0.2322},
      {61, 29, 45, 6.7240, 12.1304, 21.4319, 0.0226, 0.4450, 0.2388},
      {59, 31, 45, 6.7537, 11.2400, 21.9029, 0.0071, 0.4454, 0.2322},
      {59, 29, 45, 7.1432, 11.8883, 21.4319, 0.3966, 0.2029, 0.2388},
  };
  // The true point for q = (60°, 30°, 45°): M_v = [6.7466, 11.6854, 21.6707].
  const Eigen::Vector3d mv = tool_cm(table2_pose(60, 30, 45));
  check_printed(mv.x(), 6.7466, 4);
  check_printed(mv.y(), 11.6854, 4);
  check_printed(mv.z(), 21.6707, 4);
  const Eigen::Vector3d mv_printed(6.7466, 11.6854, 21.6707);
  Eigen::Vector3d mean_printed = Eigen::Vector3d::Zero();
  double largest_row_error = 0.0;
  for (const Row& r : rows) {
    CAPTURE(r.t1);
    CAPTURE(r.t2);
    CAPTURE(r.t3);
    const Eigen::Vector3d m = tool_cm(table2_pose(r.t1, r.t2, r.t3));
    check_printed(m.x(), r.x, 4);
    check_printed(m.y(), r.y, 4);
    check_printed(m.z(), r.z, 4);
    // E_a = |M - M_v|: from the exact positions it rounds to the printed digits (within the
    // half unit of each rounded operand), and from the printed ones it is exact.
    const Eigen::Vector3d e = (m - mv).cwiseAbs();
    const Eigen::Vector3d printed(r.ex, r.ey, r.ez);
    CHECK(((e - printed).cwiseAbs().array() <= 1.0e-4 + 1e-12).all());
    CHECK(
        ((Eigen::Vector3d(r.x, r.y, r.z) - mv_printed).cwiseAbs() - printed).cwiseAbs().maxCoeff() <
        1e-9);
    mean_printed += printed / 14.0;
    largest_row_error = std::max(largest_row_error, (m - mv).norm());
  }
  // The paper prints the averages 0.198, 0.297, 0.201 cm. The printed rows average to
  // 0.2471, 0.3234, 0.2011 cm: z agrees, x and y do not (they are about 20% and 9% low), so the
  // printed x and y averages do not come from the printed rows.
  check_printed(mean_printed.z(), 0.201, 3);
  CHECK(mean_printed.x() == doctest::Approx(0.2471).epsilon(1e-3));
  CHECK(mean_printed.y() == doctest::Approx(0.3234).epsilon(1e-3));
  CHECK(std::abs(mean_printed.x() - 0.198) > 0.04);
  CHECK(std::abs(mean_printed.y() - 0.297) > 0.02);

  // The worst case over every corner of the ±1° box (joint 4 does not move the point). The
  // 14 rows hold only 2 of the 8 corners, (59, 29, 44) and (61, 31, 46). The first is a worst
  // corner for the distance (0.7739 cm, tied with (61, 29, 44)), but per axis the table misses
  // the worst y error: 0.6938 cm at the corner (61, 29, 44), against 0.5791 cm in the table.
  JointVector resolution(4);
  resolution << kDeg, kDeg, kDeg, kDeg;
  const AccuracyResult acc = position_accuracy(sainsmart(), table2_pose(60, 30, 45), resolution);
  CHECK(acc.corners == 16);
  CHECK(100 * acc.worst_norm == doctest::Approx(largest_row_error).epsilon(1e-9));
  double worst = 0.0, worst_y = 0.0;  // brute force over the 8 combinations of eq. (6)
  for (const double d1 : {-1.0, 1.0})
    for (const double d2 : {-1.0, 1.0})
      for (const double d3 : {-1.0, 1.0}) {
        const Eigen::Vector3d e =
            equation_6_cm(60 + d1, 30 + d2, 45 + d3) - equation_6_cm(60, 30, 45);
        worst = std::max(worst, e.norm());
        worst_y = std::max(worst_y, std::abs(e.y()));
      }
  CHECK(100 * acc.worst_norm == doctest::Approx(worst).epsilon(1e-9));
  CHECK(100 * acc.worst_axis.y() == doctest::Approx(worst_y).epsilon(1e-9));
  check_printed(100 * acc.worst_axis.y(), 0.6938, 4);
  check_printed(100 * acc.worst_norm, 0.7739, 4);
  // The paper's conclusion, "the deadband moves the tool point 0.2 - 0.3 cm", is an average
  // per axis; the worst corner moves it 0.77 cm.
}

TEST_CASE("seed 001, Example 2: (10, 10, 15) cm, every branch, and why the printed θ3 differs") {
  const IkResult r = inverse_kinematics(sainsmart(), Eigen::Vector3d(0.10, 0.10, 0.15));
  CHECK(r.method.find("closed-form") != std::string::npos);
  REQUIRE(r.solutions.size() == 4);  // elbow up / down, waist front / turned by π
  for (const auto& s : r.solutions) CHECK(s.residual < 1e-9);
  // In Table 2 angles the waist-front branches are (45°, -8.647°, 85.864°) and
  // (45°, 102.019°, -85.864°); the paper prints (45°, -8.6°, 85.7°) and (45°, 102°, -85.7°).
  int matched = 0;
  for (const auto& s : r.solutions) {
    const double t1 = s.q(0) / kDeg, t2 = s.q(1) / kDeg, t3 = s.q(2) / kDeg - 90.0;
    if (std::abs(t1 - 45.0) > 1e-9) continue;
    const double printed_t2 = t3 > 0 ? -8.6 : 102.0;
    const double printed_t3 = t3 > 0 ? 85.7 : -85.7;
    check_printed(t2, printed_t2, t3 > 0 ? 1 : 0);
    CHECK(std::abs(t3) == doctest::Approx(85.8637).epsilon(1e-6));
    // θ3 differs from the print by 0.16°, beyond rounding. The printed eq. (17),
    // sin θ3 = ±√((1 - C)²), would give atan2(1 - C, C) = 85.555°, not 85.7° either; with the
    // correct sin θ3 = ±√(1 - C²) the law of cosines (16) gives 85.864°, and the printed pose
    // misses the target by 0.35 / 0.43 mm (checked below), so the print is a rounding slip.
    CHECK(std::abs(std::abs(t3) - std::abs(printed_t3)) > 0.1);
    ++matched;
  }
  CHECK(matched == 2);
  const double C = (100.0 + 100.0 + 225.0 - (10.5 * 10.5 + 17.0 * 17.0)) / (2 * 10.5 * 17.0);
  CHECK(std::atan2(1 - C, C) / kDeg == doctest::Approx(85.555).epsilon(1e-4));
  const Eigen::Vector3d target(10, 10, 15);
  CHECK((equation_6_cm(45, -8.6, 85.7) - target).norm() == doctest::Approx(0.0351).epsilon(1e-2));
  CHECK((equation_6_cm(45, 102, -85.7) - target).norm() == doctest::Approx(0.0427).epsilon(1e-2));
}

TEST_CASE("seed 001, eq. (35): the Jacobian of the 4-joint Table 1 model") {
  std::mt19937 rng(35);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  const double a2 = 0.105, d4 = 0.17;
  for (int trial = 0; trial < 50; ++trial) {
    JointVector q(4);
    q << angle(rng), angle(rng), angle(rng), angle(rng);
    const double s1 = std::sin(q(0)), c1 = std::cos(q(0)), s2 = std::sin(q(1)), c2 = std::cos(q(1));
    const double s23 = std::sin(q(1) + q(2)), c23 = std::cos(q(1) + q(2));
    Eigen::Matrix<double, 6, 4> printed;
    printed << -s1 * (d4 * s23 + a2 * c2), c1 * (d4 * c23 - a2 * s2), d4 * c23 * c1, 0,  //
        c1 * (d4 * s23 + a2 * c2), s1 * (d4 * c23 - a2 * s2), d4 * c23 * s1, 0,          //
        0, d4 * s23 + a2 * c2, d4 * s23, 0,                                              //
        0, s1, s1, s23 * c1,                                                             //
        0, -c1, -c1, s23 * s1,                                                           //
        1, 0, 0, -c23;
    CHECK((jacob0(sainsmart(), q) - printed).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("seed 001, eq. (44): det of the position sub-Jacobian, and the singular poses") {
  const double a2 = 0.105, d4 = 0.17;
  std::mt19937 rng(44);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    JointVector q(4);
    q << angle(rng), angle(rng), angle(rng), angle(rng);
    const Eigen::Matrix3d Jv = jacob0(sainsmart(), q).topLeftCorner<3, 3>();
    const double formula =
        a2 * d4 * std::cos(q(2)) * (d4 * std::sin(q(1) + q(2)) + a2 * std::cos(q(1)));
    // The printed (44): det = a2 d4 c3 (d4 s23 + a2 c2), exactly.
    CHECK(std::abs(Jv.determinant() - formula) < 1e-15);
  }
  // θ3 = π/2 + kπ: the stretched or folded arm, for any θ2.
  for (const double t3 : {kDeg * 90, -kDeg * 90, kDeg * 270}) {
    JointVector q(4);
    q << 0.3, 0.7, t3, 0.0;
    CHECK(analyze_jacobian(jacob0(sainsmart(), q)).singular);
  }
  // Poses I, II, III, found numerically in the paper (printed to 4 decimals): the second
  // factor vanishes and the tool point is on the base axis. At the rounded angles the factor is
  // 1e-4 m small, not zero; solving it for θ3 near each printed value gives an exact singularity.
  const double poses[][2] = {{2.9096, -0.4129}, {-0.3844, 4.1356}, {-2.5868, 3.1395}};
  for (const auto& p : poses) {
    JointVector q(4);
    q << 0.0, p[0], p[1], 0.0;
    const double factor = d4 * std::sin(p[0] + p[1]) + a2 * std::cos(p[0]);
    CHECK(std::abs(factor) < 2e-4);
    const Eigen::Vector3d tool = fkine(sainsmart(), q).translation();
    CHECK(std::hypot(tool.x(), tool.y()) < 2e-4);
    const double t3 = std::asin(-a2 * std::cos(p[0]) / d4);
    // The root of d4 sin(θ2 + θ3) = -a2 cos θ2 nearest the printed θ3.
    double best = 1e9;
    for (const double root : {t3 - p[0], kPi - t3 - p[0]})
      for (int k = -2; k <= 2; ++k)
        if (std::abs(root + 2 * k * kPi - p[1]) < std::abs(best - p[1])) best = root + 2 * k * kPi;
    CHECK(std::abs(best - p[1]) < 1e-3);
    q(2) = best;
    CHECK(analyze_jacobian(jacob0(sainsmart(), q)).singular);
  }
}

TEST_CASE("seed 000, eq. (5): H14, H24, H34 against forward kinematics (Appendix B lengths)") {
  const double d1 = 0.030, a2 = 0.124, a3 = 0.128, a4 = 0.160;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  for (int trial = 0; trial < 50; ++trial) {
    JointVector q(4);
    q << angle(rng), angle(rng), angle(rng), angle(rng);
    const double c1 = std::cos(q(0)), s1 = std::sin(q(0)), c2 = std::cos(q(1)), s2 = std::sin(q(1));
    const double c3 = std::cos(q(2)), s3 = std::sin(q(2)), c4 = std::cos(q(3)), s4 = std::sin(q(3));
    const double H14 = a4 * c1 * c2 * c3 * c4 - a4 * s2 * s3 * c1 * c4 - a4 * c1 * c2 * s3 * s4 -
                       a4 * s2 * s4 * c1 * c3 + a3 * c1 * c2 * c3 - a3 * s2 * s3 * c1 +
                       a2 * c1 * c2;
    const double H24 = a4 * s1 * c2 * c3 * c4 - a4 * s1 * s2 * s3 * c4 - a4 * s1 * s3 * s4 * c2 -
                       a4 * s1 * s2 * s4 * c3 + a3 * c2 * c3 * s1 - a3 * s1 * s2 * s3 +
                       a2 * c2 * s1;
    const double H34 = a4 * s2 * c3 * c4 + a4 * c2 * c4 * s3 - a4 * s2 * s3 * s4 +
                       a4 * c2 * c3 * s4 + a3 * c3 * s2 + a3 * s3 * c2 + a2 * s2 + d1;
    const Eigen::Isometry3d t = fkine(ipn(), q);
    CHECK((t.translation() - Eigen::Vector3d(H14, H24, H34)).norm() < 1e-12);
    // H13 = s1, H23 = -c1, H33 = 0: the tool z axis stays horizontal.
    CHECK((t.linear().col(2) - Eigen::Vector3d(s1, -c1, 0)).norm() < 1e-12);
  }
}
