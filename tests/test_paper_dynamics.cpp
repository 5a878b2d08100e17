// Seed 001, eqs. (61) and (63): the printed mass matrix D(q) and gravity vector G(q) of the
// SainSmart arm at the Table 7 parameters, against the engine. Where a printed term is wrong,
// the test states the corrected term and checks both the correction and the size of the slip.

#include <doctest/doctest.h>

#include <random>

#include "armcap/dynamics/christoffel.hpp"
#include "armcap/dynamics/crba.hpp"
#include "armcap/dynamics/model.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/io/robot_file.hpp"
#include "support.hpp"

using namespace armcap;

TEST_CASE("seed 001, eqs. (61) and (63): D(q) and G(q) at the Table 7 parameters") {
  const Robot s5 = load_robot(test::source_path("robots/sainsmart_s5.json"));
  const DynamicsModel model(s5);
  DynamicsData data;
  // Table 1 and Table 7, typed in.
  const double a2 = 0.105, d4 = 0.17, g = 9.81;
  const double m2 = 0.0533, m3 = 0.15858, m4 = 0.1298;
  const double l2 = 0.0515, l3 = 0.0199, l4 = 0.0956;
  const double I1y = 2e-5, I2x = 8e-5, I2y = 3e-5, I2z = 5e-5;
  const double I3x = 6e-5, I3y = 11e-5, I3z = 9e-5, I4x = 8e-5, I4y = 18e-5, I4z = 15e-5;
  std::mt19937 rng(61);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 30; ++trial) {
    JointVector q(4);
    q << u(rng), u(rng), u(rng), u(rng);
    const double c2 = std::cos(q(1)), s3 = std::sin(q(2)), c3 = std::cos(q(2)), s4 = std::sin(q(3)),
                 c4 = std::cos(q(3));
    const double s23 = std::sin(q(1) + q(2)), c23 = std::cos(q(1) + q(2));
    JointMatrix D;
    crba(model, data, q, D);

    // d11 as printed has (I3x c3² + I3y s3² − I3z) s23²; link 3's inertia enters as
    // (I3x − I3z) s23², without the c3² / s3² factors.
    const double d11_printed =
        I1y + I2x + I3z + I4z + (I2y - I2x + l2 * l2 * m2) * c2 * c2 +
        (I3x * c3 * c3 + I3y * s3 * s3 + I4x * c4 * c4 + I4y * s4 * s4 - I3z - I4z) * s23 * s23 +
        m3 * std::pow(l3 * s23 + a2 * c2, 2) + m4 * std::pow(l4 * s23 + a2 * c2, 2);
    const double d11 = d11_printed + (I3x - I3y) * s3 * s3 * s23 * s23;
    CHECK(D(0, 0) == doctest::Approx(d11).epsilon(1e-12));
    // d12 = d13 as printed carry (I3x − I3y) c3 s3 s23, which does not belong: only link 4's
    // (I4x − I4y) c4 s4 s23 couples the waist with the shoulder and elbow.
    const double d12_printed = (I3x - I3y) * c3 * s3 * s23 + (I4x - I4y) * c4 * s4 * s23;
    const double d12 = (I4x - I4y) * c4 * s4 * s23;
    CHECK(std::abs(D(0, 1) - d12) < 1e-15);
    CHECK(std::abs(D(0, 2) - d12) < 1e-15);
    CHECK(std::abs(std::abs(d12_printed - d12) - std::abs((I3x - I3y) * c3 * s3 * s23)) < 1e-15);
    // d14 = -I4z c23: as printed.
    CHECK(std::abs(D(0, 3) + I4z * c23) < 1e-15);
    // d22 as printed: I3x s3² + I3y c3² should be I3y (joint 3 turns link 3 about its own y
    // axis), and m4 (... + d4²) should be m4 (... + l4²).
    const double d22_printed = I2z + I3x * s3 * s3 + I4x * s4 * s4 + I3y * c3 * c3 + I4y * c4 * c4 +
                               l2 * l2 * m2 + m3 * (l3 * l3 + 2 * a2 * l3 * s3 + a2 * a2) +
                               m4 * (a2 * a2 + 2 * a2 * l4 * s3 + d4 * d4);
    const double d22 = d22_printed - (I3x - I3y) * s3 * s3 - m4 * (d4 * d4 - l4 * l4);
    CHECK(D(1, 1) == doctest::Approx(d22).epsilon(1e-12));
    // d23 and d33: the same I3x s3² + I3y c3² slip; the rest as printed.
    const double d23_printed = I3y * c3 * c3 + I4y * c4 * c4 + I3x * s3 * s3 + I4x * s4 * s4 +
                               l4 * l4 * m4 + l3 * l3 * m3 + a2 * s3 * (l4 * m4 + l3 * m3);
    const double d33_printed =
        I3y * c3 * c3 + I4y * c4 * c4 + I3x * s3 * s3 + I4x * s4 * s4 + l4 * l4 * m4 + l3 * l3 * m3;
    CHECK(D(1, 2) == doctest::Approx(d23_printed - (I3x - I3y) * s3 * s3).epsilon(1e-12));
    CHECK(D(2, 2) == doctest::Approx(d33_printed - (I3x - I3y) * s3 * s3).epsilon(1e-12));
    // d24 = d34 = 0 and d44 = I4z: as printed.
    CHECK(std::abs(D(1, 3)) < 1e-15);
    CHECK(std::abs(D(2, 3)) < 1e-15);
    CHECK(D(3, 3) == doctest::Approx(I4z).epsilon(1e-12));

    // (63), all four terms as printed.
    const JointVector G = gravity_torque(model, data, q);
    CHECK(std::abs(G(0)) < 1e-14);
    CHECK(std::abs(G(1) - (g * m4 * (l4 * s23 + a2 * c2) + g * m3 * (l3 * s23 + a2 * c2) +
                           g * l2 * m2 * c2)) < 1e-14);
    CHECK(std::abs(G(2) - g * s23 * (l4 * m4 + l3 * m3)) < 1e-14);
    CHECK(std::abs(G(3)) < 1e-14);
  }
}

TEST_CASE("seed 001, eq. (62): what the printed Christoffel symbols are") {
  const Robot s5 = load_robot(test::source_path("robots/sainsmart_s5.json"));
  const DynamicsModel model(s5);
  const double a2 = 0.105, m3 = 0.15858, m4 = 0.1298, l3 = 0.0199, l4 = 0.0956;
  const double I3x = 6e-5, I3y = 11e-5, I4x = 8e-5, I4y = 18e-5, I4z = 15e-5;
  std::mt19937 rng(62);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 30; ++trial) {
    JointVector q(4);
    q << u(rng), u(rng), u(rng), u(rng);
    const double s3 = std::sin(q(2)), c3 = std::cos(q(2)), s4 = std::sin(q(3)), c4 = std::cos(q(3));
    const double s23 = std::sin(q(1) + q(2));
    const auto gamma = christoffel_symbols(model, q);
    // c_ijk of eq. (59), 1-based as printed: Γ[k](i, j).
    const auto c = [&](int i, int j, int k) { return gamma[k - 1](i - 1, j - 1); };
    // Of the index relations printed beside the symbols, c_211 = −c_112, c_311 = −c_113,
    // c_411 = −c_114 and c_322 = −c_223 hold for the exact ones; c_121 = c_112 does not: (59)
    // is symmetric in i and j, so c_121 = c_211 = −c_112.
    CHECK(std::abs(c(2, 1, 1) + c(1, 1, 2)) < 1e-15);
    CHECK(std::abs(c(3, 1, 1) + c(1, 1, 3)) < 1e-15);
    CHECK(std::abs(c(4, 1, 1) + c(1, 1, 4)) < 1e-15);
    CHECK(std::abs(c(3, 2, 2) + c(2, 2, 3)) < 1e-15);
    CHECK(std::abs(c(1, 2, 1) - c(2, 1, 1)) < 1e-15);
    CHECK(std::abs(c(1, 2, 1) + c(1, 1, 2)) < 1e-15);
    // c_114 and c_214 (link 4 only, untouched by the slips in (61)) are printed with the
    // opposite sign of definition (59): exact c_114 = (I4x − I4y) s23² c4 s4.
    const double c114_printed = (I4y - I4x) * s23 * s23 * c4 * s4;
    const double c214_printed = 0.5 * (I4y - I4x - I4z + 2 * (I4x - I4y) * c4 * c4) * s23;
    CHECK(std::abs(c114_printed + c(1, 1, 4)) < 1e-15);
    CHECK(std::abs(c214_printed + c(2, 1, 4)) < 1e-15);
    // c_223 is printed as −Γ_223 of the printed D, whose d22 slip adds (I3x − I3y) c3 s3;
    // exact: c_223 = −a2 c3 (l3 m3 + l4 m4).
    const double c223_printed = (I3x - I3y) * c3 * s3 + a2 * c3 * (l4 * m4 + l3 * m3);
    CHECK(std::abs(c(2, 2, 3) + a2 * c3 * (l4 * m4 + l3 * m3)) < 1e-15);
    CHECK(std::abs(c223_printed - (-c(2, 2, 3) + (I3x - I3y) * c3 * s3)) < 1e-15);
    // The remaining printed symbols (c112, c113, c122, c123, c124, c133, c213, c224, c233) match
    // neither sign of the symbols of either D (checked numerically when this test was written);
    // the engine's exact symbols are held instead against the independent Euler-Lagrange
    // derivation in test_dynamics.cpp.
  }
}
