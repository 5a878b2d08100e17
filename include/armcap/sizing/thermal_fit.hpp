#pragma once
// A servo's two-node network fitted to a logged heat test (thermal_log.hpp) by least squares:
// the network driven by the motor's copper loss I²·R(T_w) between the log's rows (the
// electrical model's R; a logged torque turned into the motor's current) from the air's
// temperature at the first row, against the logged temperature, taken as the winding's (the
// one the servo's protection watches). Levenberg-Marquardt on the logarithms of the four
// parameters and on the ambient temperature, from a few starting splits of the time constants;
// the uncertainty from the Jacobian at the solution. Linear in the log's rows.

#include "armcap/io/thermal_log.hpp"
#include "armcap/model/electrical.hpp"
#include "armcap/model/thermal_network.hpp"

namespace armcap {

struct ThermalFit {
  ThermalNetwork network;      // the four parameters (limit and source not fitted)
  ThermalNetwork uncertainty;  // of each, in its unit: kThermalFitSigmas standard errors
  double ambient = 0.0, ambient_uncertainty = 0.0;  // °C
  double rms_residual = 0.0;                        // °C, logged − fitted
  std::size_t rows = 0;                             // the log's
  std::size_t fitted_rows = 0;  // compared with the model: every row, or kThermalFitRows + 1
};

/// A log of more rows than this (a week at 1 Hz, an hour at 5 Hz) is fitted on this many
/// stretches of consecutive rows, each driven by its rows' mean copper loss and compared at its
/// last row: exact where the current holds still within a stretch, and close where it changes
/// slowly against the winding's time constant.
inline constexpr std::size_t kThermalFitRows = 20'000;
/// The starting guesses are tried on this many stretches; the best is then finished on
/// kThermalFitRows.
inline constexpr std::size_t kThermalFitCoarseRows = 2'000;

/// The uncertainty is this many standard errors: a parameter's true value lies within it with
/// 99.7 % probability when the residuals are as the fit takes them (their correlation from row
/// to row, which the servos' rounding to whole degrees gives, widens each error by
/// √((1 + ρ)/(1 − ρ)), ρ the residuals' lag-one correlation).
inline constexpr double kThermalFitSigmas = 3.0;

/// Throws InputError naming the log when the fit finds no network (no heat in the log, or a
/// temperature that never rises).
ThermalFit fit_thermal_network(const ThermalLog& log, const ElectricalModel& motor);

}  // namespace armcap
