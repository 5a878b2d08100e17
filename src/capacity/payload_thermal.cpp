// The payload heat allows a servo on a repeated task.

#include "armcap/capacity/payload_thermal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace armcap {

namespace {

/// The heaviest payload the bisection tries (kg): the largest mass a file may give.
constexpr double kHeaviestPayload = 1e4;

}  // namespace

std::vector<HeatInterval> payload_cycle_heat(const PayloadTorques& torques,
                                             const TrajectorySamples& samples, int j,
                                             const ElectricalModel& motor, double m,
                                             double torque_factor) {
  const Eigen::Index count = samples.t.size();
  Eigen::VectorXd current(count);
  for (Eigen::Index k = 0; k < count; ++k)
    current(k) = motor.motor_current(torque_factor * torques.servo_torque(j, k, m).torque);
  const double hold = motor.motor_current(torque_factor * torques.servo_hold(j, m).torque);
  return cycle_heat(motor, samples.t, samples.qd.row(j).transpose(), current, samples.rest, hold);
}

double steady_state_peak(const PayloadTorques& torques, const TrajectorySamples& samples, int j,
                         const TorqueLimits::Heat& heat, double ambient, double m,
                         double torque_factor) {
  return ThermalCycle(heat.network, ambient,
                      payload_cycle_heat(torques, samples, j, heat.motor, m, torque_factor))
      .steady_state_peak();
}

double thermal_payload_bound(const PayloadTorques& torques, const TrajectorySamples& samples, int j,
                             const TorqueLimits::Heat& heat, double ambient, double torque_factor) {
  const auto within = [&](double m) {
    return steady_state_peak(torques, samples, j, heat, ambient, m, torque_factor) <=
           heat.network.limit;
  };
  if (!within(0.0)) return std::numeric_limits<double>::quiet_NaN();
  double low = 0.0, high = 0.1;
  while (within(high)) {
    low = high;
    if (high >= kHeaviestPayload) return std::numeric_limits<double>::infinity();
    high = std::min(2.0 * high, kHeaviestPayload);
  }
  // To 1e-10 of the payload: the heat at the bound is then its limit to far below any printed
  // figure, and a servo judged at the bound is at 100 % to 1e-9, as on the RMS basis.
  while (high - low > 1e-10 * high) {
    const double mid = 0.5 * (low + high);
    (within(mid) ? low : high) = mid;
  }
  return low;
}

}  // namespace armcap
