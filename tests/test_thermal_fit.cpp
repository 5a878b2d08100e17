// Fitting a servo's two-node network to a logged heat test: logs generated from known
// parameters by a fine Runge-Kutta integration of the network's ODE (independent of the exact
// stepping the fit uses), with a servo's noise and its rounding to whole degrees; the fit must
// recover every parameter within the uncertainty it states.

#include <cmath>
#include <random>

#include "armcap/io/thermal_log.hpp"
#include "armcap/sizing/thermal_fit.hpp"
#include "support.hpp"
#include "thermal_rk4.hpp"

using namespace armcap;
using armcap::test::ScratchDir;

namespace {

struct Truth {
  double r_wh = 1.5, r_ha = 5.0, tau_w = 40.0, tau_h = 1200.0, ambient = 23.0;
};

// A 12 V STS3215-like motor: BAM's winding resistance of 2.68 ohm (feetech_sts3215_7_4V/m1.json).
ElectricalModel motor() {
  ElectricalModel m;
  m.voltage = 7.4;
  m.resistance = 2.68;
  m.stall_current = 7.4 / 2.68;
  m.torque_constant = 1.21;
  return m;
}

// 1.2 A for 40 min, then cooling for 40 min, logged every `every` s: the winding's temperature
// by RK4 at 10 ms with the copper's coefficient, plus noise of `noise` °C, rounded to whole
// degrees.
std::string log_csv(const Truth& truth, double every, double noise, unsigned seed) {
  const double cw = truth.tau_w / truth.r_wh, ch = truth.tau_h / truth.r_ha;
  const double g = 1.0 / truth.r_wh, ga = 1.0 / truth.r_ha, r = motor().resistance;
  double w = 0.0, h = 0.0, current = 0.0;  // rises over ambient
  const auto f = [&](double ww, double hh, double& dw, double& dh) {
    const double p = current * current * r * (1.0 + 0.0039 * (truth.ambient + ww - 25.0));
    dw = (p - g * (ww - hh)) / cw;
    dh = (g * (ww - hh) - ga * hh) / ch;
  };
  std::mt19937 random(seed);
  std::normal_distribution<double> gauss(0.0, noise);
  std::string csv = "t,temperature,current,position\n";
  const double dt = 0.01, end = 4800.0;
  const long per_row = std::lround(every / dt);
  for (long step = 0;; ++step) {
    const double t = static_cast<double>(step) * dt;
    const double logged_current = t < 2400.0 ? 1.2 : 0.0;
    if (step % per_row == 0) {
      const double shown = std::round(truth.ambient + w + gauss(random));
      csv += std::to_string(t) + "," + std::to_string(shown) + "," +
             std::to_string(logged_current) + ",0\n";
    }
    if (t >= end) break;
    current = logged_current;  // the current of the row just logged holds until the next step
    test::rk4_step(f, w, h, dt);
  }
  return csv;
}

}  // namespace

TEST_CASE("the fit recovers a network from a rounded, noisy log within its stated uncertainty") {
  ScratchDir dir;
  const Truth truth;
  for (const unsigned seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    const std::string path = dir.write("log.csv", log_csv(truth, 2.0, 0.3, seed));
    const ThermalFit fit = fit_thermal_network(read_thermal_log(path), motor());
    CHECK(fit.rows == 2401);
    const ThermalNetwork& n = fit.network;
    const ThermalNetwork& u = fit.uncertainty;
    MESSAGE(n.r_winding_housing, " ± ", u.r_winding_housing, ", ", n.r_housing_ambient, " ± ",
            u.r_housing_ambient, ", ", n.tau_winding, " ± ", u.tau_winding, ", ", n.tau_housing,
            " ± ", u.tau_housing, ", ambient ", fit.ambient, " ± ", fit.ambient_uncertainty);
    CHECK(std::abs(n.r_winding_housing - truth.r_wh) <= u.r_winding_housing);
    CHECK(std::abs(n.r_housing_ambient - truth.r_ha) <= u.r_housing_ambient);
    CHECK(std::abs(n.tau_winding - truth.tau_w) <= u.tau_winding);
    CHECK(std::abs(n.tau_housing - truth.tau_h) <= u.tau_housing);
    CHECK(std::abs(fit.ambient - truth.ambient) <= fit.ambient_uncertainty);
    // The uncertainty says something: each within a third of its value.
    CHECK(u.r_housing_ambient < n.r_housing_ambient / 3.0);
    CHECK(u.tau_housing < n.tau_housing / 3.0);
    // The residual is the rounding's and the noise's: √(0.3² + 1/12) ≈ 0.42 °C.
    CHECK(fit.rms_residual == doctest::Approx(0.42).epsilon(0.15));
  }
}

TEST_CASE("a long log is fitted on stretches of its rows, and still recovers the network") {
  // The same test logged 25 times a second: 120,001 rows, fitted on 20,000 stretches of six
  // rows each (the current's step at 40 min inside one of them).
  ScratchDir dir;
  const Truth truth;
  const std::string path = dir.write("log.csv", log_csv(truth, 0.04, 0.3, 4));
  const ThermalFit fit = fit_thermal_network(read_thermal_log(path), motor());
  CHECK(fit.rows == 120001);
  CHECK(fit.fitted_rows == kThermalFitRows + 1);
  const ThermalNetwork& n = fit.network;
  const ThermalNetwork& u = fit.uncertainty;
  MESSAGE(n.r_winding_housing, " ± ", u.r_winding_housing, ", ", n.r_housing_ambient, " ± ",
          u.r_housing_ambient, ", ", n.tau_winding, " ± ", u.tau_winding, ", ", n.tau_housing,
          " ± ", u.tau_housing, ", ambient ", fit.ambient, " ± ", fit.ambient_uncertainty);
  CHECK(std::abs(n.r_winding_housing - truth.r_wh) <= u.r_winding_housing);
  CHECK(std::abs(n.r_housing_ambient - truth.r_ha) <= u.r_housing_ambient);
  CHECK(std::abs(n.tau_winding - truth.tau_w) <= u.tau_winding);
  CHECK(std::abs(n.tau_housing - truth.tau_h) <= u.tau_housing);
  CHECK(std::abs(fit.ambient - truth.ambient) <= fit.ambient_uncertainty);
  CHECK(fit.rms_residual == doctest::Approx(0.42).epsilon(0.15));
}
