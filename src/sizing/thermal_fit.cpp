// Least-squares fit of a servo's two-node network to a logged heat test.

#include "armcap/sizing/thermal_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "armcap/core/error.hpp"
#include "armcap/model/thermal_cycle.hpp"

namespace armcap {

namespace {

constexpr int kParameters = 5;  // ln R_wh, ln R_ha, ln τ_w, ln τ_h, T_a
using Parameters = Eigen::Matrix<double, kParameters, 1>;

ThermalNetwork network_of(const Parameters& p) {
  ThermalNetwork n;
  n.r_winding_housing = std::exp(p(0));
  n.r_housing_ambient = std::exp(p(1));
  n.tau_winding = std::exp(p(2));
  n.tau_housing = std::exp(p(3));
  return n;
}

// The copper loss at each row: I²·R, the current the servo logs or the one its torque takes.
std::vector<double> copper_losses(const ThermalLog& log, const ElectricalModel& motor) {
  std::vector<double> copper;
  copper.reserve(log.t.size());
  for (const double v : log.load) {
    const double i = log.logged_torque ? motor.motor_current(v) : std::abs(v);
    copper.push_back(i * i * motor.resistance);
  }
  return copper;
}

// The log as the fit sees it: `stretches` consecutive stretches of its rows (every row its own
// where the log has no more), each driven by its mean copper loss over time (the rows' trapezoid)
// and compared with the temperature logged at its last row. Row by row, a stretch is one
// interval between two rows, its loss the mean of theirs.
class LogModel {
 public:
  LogModel(const ThermalLog& log, const std::vector<double>& copper, std::size_t stretches) {
    const std::size_t rows = log.t.size();
    stretches = std::clamp<std::size_t>(stretches, 1, rows - 1);
    t_.push_back(log.t[0]);
    temperature_.push_back(log.temperature[0]);
    heat_.push_back(0.0);
    double energy = 0.0;
    for (std::size_t k = 1, done = 1; k < rows; ++k) {
      energy += 0.5 * (copper[k - 1] + copper[k]) * (log.t[k] - log.t[k - 1]);
      // The last row of stretch `done` of `stretches`, spread evenly over the rows.
      if (k != (done * (rows - 1)) / stretches) continue;
      heat_.push_back(energy / (log.t[k] - t_.back()));
      t_.push_back(log.t[k]);
      temperature_.push_back(log.temperature[k]);
      energy = 0.0;
      ++done;
    }
  }

  /// Logged minus modelled temperature at every stretch's end (and at the first row).
  Eigen::VectorXd residuals(const Parameters& p) const {
    const ThermalNetwork n = network_of(p);
    const std::size_t ends = t_.size();
    Eigen::VectorXd r(static_cast<Eigen::Index>(ends));
    Eigen::Vector2d rise = Eigen::Vector2d::Zero();
    r(0) = temperature_[0] - p(4);
    for (std::size_t k = 1; k < ends; ++k) {
      const HeatInterval heat{0.0, heat_[k], 0.0};
      const AffineStep step = thermal_step(n, p(4), heat, t_[k] - t_[k - 1]);
      rise = step.phi * rise + step.gamma;
      r(static_cast<Eigen::Index>(k)) = temperature_[k] - (p(4) + rise(0));
    }
    return r;
  }

  Eigen::MatrixXd jacobian(const Parameters& p, const Eigen::VectorXd& at) const {
    Eigen::MatrixXd j(at.size(), kParameters);
    for (int i = 0; i < kParameters; ++i) {
      Parameters q = p;
      const double h = i < 4 ? 1e-6 : 1e-6 * std::max(1.0, std::abs(p(4)));
      q(i) += h;
      j.col(i) = (residuals(q) - at) / h;
    }
    return j;
  }

 private:
  std::vector<double> t_, temperature_, heat_;  // heat_[k]: W over stretch k (from k − 1)
};

struct Solution {
  Parameters p;
  Eigen::VectorXd r;
  double ssr = std::numeric_limits<double>::infinity();
};

// Levenberg-Marquardt with Marquardt's scaling of the damping by the normal matrix's diagonal.
Solution levenberg_marquardt(const LogModel& model, Parameters p) {
  Solution s{p, model.residuals(p), 0.0};
  s.ssr = s.r.squaredNorm();
  double damping = 1e-3;
  for (int iteration = 0; iteration < 200 && std::isfinite(s.ssr); ++iteration) {
    const Eigen::MatrixXd j = model.jacobian(s.p, s.r);
    const Eigen::Matrix<double, kParameters, kParameters> normal = j.transpose() * j;
    const Parameters gradient = j.transpose() * s.r;
    bool improved = false;
    while (damping < 1e12) {
      Eigen::Matrix<double, kParameters, kParameters> a = normal;
      a.diagonal() += damping * normal.diagonal().cwiseMax(1e-12);
      // J = ∂r/∂p: the step solves (JᵀJ + λ·diag(JᵀJ))·δ = −Jᵀr.
      const Parameters step = a.ldlt().solve(-gradient);
      Parameters trial = s.p + step;
      trial.head<4>() = trial.head<4>().cwiseMax(-20.0).cwiseMin(20.0);
      const Eigen::VectorXd r = model.residuals(trial);
      const double ssr = r.squaredNorm();
      if (std::isfinite(ssr) && ssr < s.ssr) {
        const double gain = (s.ssr - ssr) / s.ssr;
        s = {trial, r, ssr};
        damping = std::max(damping / 3.0, 1e-9);
        improved = true;
        if (gain < 1e-12 || step.norm() < 1e-10) return s;
        break;
      }
      damping *= 4.0;
    }
    if (!improved) return s;
  }
  return s;
}

}  // namespace

ThermalFit fit_thermal_network(const ThermalLog& log, const ElectricalModel& motor) {
  const std::vector<double> copper = copper_losses(log, motor);
  // The starts are tried on a coarse view of a long log, the best of them finished on the finer
  // one: each pass over the rows costs the same whatever the log's length, so the fit is linear
  // in rows (10⁶ rows within 2 s), and a log of kFitRows rows or fewer is fitted row by row.
  const LogModel coarse(log, copper, kThermalFitCoarseRows), model(log, copper, kThermalFitRows);
  // A start from the log itself: the rise to its hottest row over the mean heat before it gives
  // the total resistance (low where the log stops short of the steady state), the log's length
  // the housing's time constant.
  const auto hottest = static_cast<std::size_t>(
      std::max_element(log.temperature.begin(), log.temperature.end()) - log.temperature.begin());
  double heat = 0.0;
  for (std::size_t k = 1; k <= hottest; ++k)
    heat += 0.5 * (copper[k - 1] + copper[k]) * (log.t[k] - log.t[k - 1]);
  const double rise = log.temperature[hottest] - log.temperature.front();
  const double span = log.t.back() - log.t.front();
  if (!(heat > 0.0) || !(rise > 0.0))
    throw InputError(log.file, "",
                     "holds no heating to fit: the temperature must rise while current flows");
  const double total = rise / (heat / std::max(log.t[hottest] - log.t.front(), 1e-9));
  Solution best;
  for (const double share : {0.2, 0.5})
    for (const double ratio : {0.01, 0.05, 0.2}) {
      Parameters p;
      p << std::log(share * total), std::log((1.0 - share) * total), std::log(ratio * span / 4.0),
          std::log(span / 4.0), log.temperature.front();
      const Solution s = levenberg_marquardt(coarse, p);
      if (s.ssr < best.ssr) best = s;
    }
  if (log.t.size() - 1 > kThermalFitCoarseRows) best = levenberg_marquardt(model, best.p);
  const Eigen::Index n = best.r.size();
  const Eigen::MatrixXd j = model.jacobian(best.p, best.r);
  const double variance = best.ssr / static_cast<double>(n - kParameters);
  // Residuals correlated from row to row carry less information than their count says.
  const double lag1 = best.r.head(n - 1).dot(best.r.tail(n - 1)) / best.ssr;
  const double rho = std::clamp(lag1, 0.0, 0.95);
  const Eigen::Matrix<double, kParameters, kParameters> normal = j.transpose() * j;
  const Eigen::Matrix<double, kParameters, kParameters> covariance =
      variance * (1.0 + rho) / (1.0 - rho) *
      normal.ldlt().solve(Eigen::Matrix<double, kParameters, kParameters>::Identity());
  ThermalFit fit;
  fit.network = network_of(best.p);
  const auto spread = [&](int i, double value) {
    return kThermalFitSigmas * value * std::sqrt(std::max(covariance(i, i), 0.0));
  };
  fit.uncertainty.r_winding_housing = spread(0, fit.network.r_winding_housing);
  fit.uncertainty.r_housing_ambient = spread(1, fit.network.r_housing_ambient);
  fit.uncertainty.tau_winding = spread(2, fit.network.tau_winding);
  fit.uncertainty.tau_housing = spread(3, fit.network.tau_housing);
  fit.ambient = best.p(4);
  fit.ambient_uncertainty = spread(4, 1.0);
  fit.rms_residual = std::sqrt(best.ssr / static_cast<double>(n));
  fit.rows = log.t.size();
  fit.fitted_rows = static_cast<std::size_t>(n);
  return fit;
}

}  // namespace armcap
