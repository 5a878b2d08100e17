// The two-node network stepped exactly over a cycle of piecewise-constant heat.

#include "armcap/model/thermal_cycle.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace armcap {

namespace {

// ∫₀ʰ e^{λs} ds, without the cancellation of (e^{λh} − 1)/λ for small λh.
double integral_of_exponential(double lambda, double h) {
  const double x = lambda * h;
  return x == 0.0 ? h : h * std::expm1(x) / x;
}

AffineStep identity_step() {
  return {Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero()};
}

}  // namespace

std::vector<HeatInterval> cycle_heat(const ElectricalModel& motor, const Eigen::VectorXd& t,
                                     const Eigen::VectorXd& speed, const Eigen::VectorXd& current,
                                     double rest, double hold_current) {
  const auto copper = [&](double i) { return i * i * motor.resistance; };
  // The no-load current's loss at speed: the back-EMF power it takes.
  const auto no_load = [&](Eigen::Index k) {
    return motor.back_emf_constant * motor.no_load_current * std::abs(speed(k));
  };
  std::vector<HeatInterval> heat;
  heat.reserve(static_cast<std::size_t>(t.size()));
  for (Eigen::Index k = 0; k + 1 < t.size(); ++k)
    heat.push_back({t(k + 1) - t(k), 0.5 * (copper(current(k)) + copper(current(k + 1))),
                    0.5 * (no_load(k) + no_load(k + 1))});
  if (rest > 0.0) heat.push_back({rest, copper(hold_current), 0.0});
  return heat;
}

AffineStep AffineStep::after(const AffineStep& first) const {
  return {phi * first.phi, phi * first.gamma + gamma};
}

AffineStep thermal_step(const ThermalNetwork& network, double ambient, const HeatInterval& heat,
                        double h) {
  const double cw = network.winding_capacity(), ch = network.housing_capacity();
  const double g = 1.0 / network.r_winding_housing, ga = 1.0 / network.r_housing_ambient;
  // The copper's loss at the winding's rise θ_w: P_cu·(1 + α·(T_a − 25 °C)) + P_cu·α·θ_w, its
  // second term a conductance of −P_cu·α that A carries.
  const double warming = heat.copper_loss * kCopperTemperatureCoefficient;
  Eigen::Matrix2d a;
  a << (warming - g) / cw, g / cw, g / ch, -(g + ga) / ch;
  const Eigen::Vector2d b((heat.copper_loss * (1.0 + kCopperTemperatureCoefficient *
                                                         (ambient - kResistanceReferenceCelsius)) +
                           heat.other_loss) /
                              cw,
                          0.0);
  // A's eigenvalues s ± q are real and distinct: q² = ((a₁₁ − a₂₂)/2)² + a₁₂·a₂₁ > 0. With the
  // spectral projectors P₊ = (A − λ₋)/(2q) and P₋ = (λ₊ − A)/(2q), f(A) = f(λ₊)·P₊ + f(λ₋)·P₋.
  const double s = 0.5 * (a(0, 0) + a(1, 1)), d = 0.5 * (a(0, 0) - a(1, 1));
  const double q = std::sqrt(d * d + a(0, 1) * a(1, 0));
  const double up = s + q, down = s - q;
  const Eigen::Matrix2d p_up = (a - down * Eigen::Matrix2d::Identity()) / (2.0 * q);
  const Eigen::Matrix2d p_down = (up * Eigen::Matrix2d::Identity() - a) / (2.0 * q);
  const Eigen::Matrix2d phi = std::exp(up * h) * p_up + std::exp(down * h) * p_down;
  const Eigen::Matrix2d gamma =
      integral_of_exponential(up, h) * p_up + integral_of_exponential(down, h) * p_down;
  return {phi, gamma * b};
}

ThermalCycle::ThermalCycle(const ThermalNetwork& network, double ambient,
                           std::vector<HeatInterval> heat)
    : network_(network), ambient_(ambient), heat_(std::move(heat)), cycle_(identity_step()) {
  from_start_.reserve(heat_.size());
  ends_.reserve(heat_.size());
  for (const HeatInterval& h : heat_) {
    cycle_ = thermal_step(network_, ambient_, h, h.duration).after(cycle_);
    period_ += h.duration;
    from_start_.push_back(cycle_);
    ends_.push_back(period_);
  }
}

Eigen::Vector2d ThermalCycle::start_of_cycle(long long n) const {
  // The n-th power of the cycle's map by squaring; from cold the rise is its gamma.
  AffineStep power = identity_step(), base = cycle_;
  for (; n > 0; n >>= 1) {
    if (n & 1) power = base.after(power);
    if (n > 1) base = base.after(base);
  }
  if (!power.gamma.allFinite())
    return Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  return power.gamma;
}

Eigen::Vector2d ThermalCycle::after_stretch(const Eigen::Vector2d& start, std::size_t k) const {
  return from_start_[k].phi * start + from_start_[k].gamma;
}

Eigen::Vector2d ThermalCycle::into_stretch(std::size_t k, const Eigen::Vector2d& before,
                                           double t) const {
  const AffineStep part = thermal_step(network_, ambient_, heat_[k], t);
  return part.phi * before + part.gamma;
}

Eigen::Vector2d ThermalCycle::rise_at(const Eigen::Vector2d& start, double t) const {
  const auto k =
      static_cast<std::size_t>(std::lower_bound(ends_.begin(), ends_.end(), t) - ends_.begin());
  if (k >= heat_.size()) return cycle_.phi * start + cycle_.gamma;
  if (k == 0) return into_stretch(0, start, t);
  return into_stretch(k, after_stretch(start, k - 1), t - ends_[k - 1]);
}

double ThermalCycle::winding_peak(const Eigen::Vector2d& start, double until) const {
  double peak = start(0);
  for (std::size_t k = 0; k < from_start_.size(); ++k) {
    if (ends_[k] > until) {  // the run ends inside this stretch: its last instant counts too
      peak = std::max(peak, rise_at(start, until)(0));
      break;
    }
    peak = std::max(peak, after_stretch(start, k)(0));
  }
  return ambient_ + peak;
}

std::optional<Eigen::Vector2d> ThermalCycle::periodic_start() const {
  // M's eigenvalues are real and positive (each stretch's Φ is similar, through the same
  // diagonal scaling by the capacities, to a symmetric positive definite matrix): the fixed point
  // θ* = (I − M)⁻¹·c attracts when the larger is below 1.
  const Eigen::Matrix2d& m = cycle_.phi;
  const double half_trace = 0.5 * m.trace();
  const double largest =
      half_trace + std::sqrt(std::max(0.0, half_trace * half_trace - m.determinant()));
  if (!(largest < 1.0)) return std::nullopt;
  return Eigen::Vector2d((Eigen::Matrix2d::Identity() - m).lu().solve(cycle_.gamma));
}

double ThermalCycle::steady_state_peak() const {
  const auto start = periodic_start();
  return start ? winding_peak(*start) : std::numeric_limits<double>::infinity();
}

std::optional<double> ThermalCycle::time_to_reach(double limit) const {
  if (limit <= ambient_) return 0.0;
  if (steady_state_peak() <= limit) return std::nullopt;  // approached from below, never reached
  const auto reached = [&](long long n) { return winding_peak(start_of_cycle(n)) >= limit; };
  // The first cycle that reaches it: the peaks rise with the cycle count.
  long long high = 0;
  while (!reached(high)) {
    if (high > (1LL << 60)) return std::nullopt;
    high = high == 0 ? 1 : 2 * high;
  }
  long long low = -1;  // not reached at low (cycle -1: before the start)
  while (high - low > 1) {
    const long long mid = low + (high - low) / 2;
    (reached(mid) ? high : low) = mid;
  }
  // Within that cycle, the first stretch whose end reaches it, and the instant inside it.
  const Eigen::Vector2d start = start_of_cycle(high);
  const double cycle_start = static_cast<double>(high) * period_;
  Eigen::Vector2d before = start;
  for (std::size_t k = 0; k < from_start_.size(); ++k) {
    const Eigen::Vector2d after = after_stretch(start, k);
    if (ambient_ + after(0) >= limit) {
      double lo = 0.0, hi = heat_[k].duration;
      for (int i = 0; i < 100 && hi - lo > 1e-12 * std::max(1.0, hi); ++i) {
        const double mid = 0.5 * (lo + hi);
        (ambient_ + into_stretch(k, before, mid)(0) >= limit ? hi : lo) = mid;
      }
      return cycle_start + (k == 0 ? 0.0 : ends_[k - 1]) + hi;
    }
    before = after;
  }
  return cycle_start;  // reached at the cycle's start
}

double heat_utilization(const ThermalNetwork& network, double ambient, double steady_state_peak) {
  const double room = network.limit - ambient;
  if (!(room > 0.0) || !std::isfinite(steady_state_peak))
    return std::numeric_limits<double>::infinity();
  return (steady_state_peak - ambient) / room;
}

double repeated_cycle_peak(const ThermalNetwork& network, double ambient,
                           const ElectricalModel& motor, const Eigen::VectorXd& t,
                           const Eigen::VectorXd& speed, const Eigen::VectorXd& torque, double rest,
                           double hold, double factor) {
  const ThermalCycle cycle(network, ambient,
                           cycle_heat(motor, t, speed, motor.motor_currents(factor * torque), rest,
                                      motor.motor_current(factor * hold)));
  return cycle.steady_state_peak();
}

}  // namespace armcap
